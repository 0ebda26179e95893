//! Betaflight's SITL flying our quadrotor, end to end. Its servers bind
//! every address on fixed ports, so each test runs itself again inside a
//! network namespace of its own (`unshare -rn`, loopback up). Needs the
//! SITL binary (`scripts/build-betaflight`; `UAVNAV_BETAFLIGHT_SITL`).

use glam::DVec3;
use uavnav_sim::env::Env;
use uavnav_sim::vehicle::VehicleKind;
use uavnav_sim::ScenarioConfig;

const INSIDE: &str = "UAVNAV_TEST_NETNS";

/// One SITL flies at a time: it keeps wall-clock time, and two of them
/// with their tests on two cores starve each other.
static SERIAL: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// Runs test `name` again in a namespace of its own; true if this is that run.
fn namespaced(name: &str) -> bool {
    if std::env::var_os(INSIDE).is_some() {
        return true;
    }
    let _one = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    if std::env::var_os(uavnav_betaflight::sitl::SITL_VAR).is_none() {
        let built = concat!(env!("CARGO_MANIFEST_DIR"), "/../../target/betaflight/betaflight_SITL.elf");
        std::env::set_var(uavnav_betaflight::sitl::SITL_VAR, built);
    }
    if uavnav_betaflight::sitl::binary().is_err() {
        panic!("Betaflight's SITL is missing: run scripts/build-betaflight (or set UAVNAV_BETAFLIGHT_SITL)");
    }
    let exe = std::env::current_exe().unwrap();
    let status = std::process::Command::new("unshare")
        .args(["-rn", "sh", "-c", "ip link set lo up && exec \"$0\" \"$@\""])
        .arg(exe)
        .args(["--exact", name, "--nocapture", "--test-threads", "1"])
        .env(INSIDE, "1")
        .status()
        .unwrap();
    assert!(status.success(), "{name} in its namespace: {status}");
    false
}

fn env() -> Box<dyn Env> {
    let mut cfg = ScenarioConfig::builtin("nh-center").unwrap();
    cfg.vehicle.kind = VehicleKind::Betaflight;
    let mut envs = uavnav_betaflight::make_envs(&cfg, 1).unwrap();
    Box::new(envs.remove(0))
}

/// The same scenario flown by our own flight controller.
fn ours() -> Box<dyn Env> {
    let mut cfg = ScenarioConfig::builtin("nh-center").unwrap();
    cfg.vehicle.kind = VehicleKind::Quadrotor;
    Box::new(uavnav_sim::uav_env::UavEnv::new(&cfg).unwrap())
}

fn position(env: &dyn Env) -> DVec3 {
    DVec3::from_array(env.telemetry().unwrap().position)
}

/// Holding still for 10 s, Betaflight in ANGLE mode under our velocity
/// loop keeps the vehicle within 0.3 m of where it started.
#[test]
fn betaflight_hovers() {
    if !namespaced("betaflight_hovers") {
        return;
    }
    let mut env = env();
    env.reset(Some(0));
    let p0 = position(env.as_ref());
    let mut worst = 0.0f64;
    for k in 0..100 {
        env.step(&[-1.0, 0.0, 0.0]).unwrap();
        let d = (position(env.as_ref()) - p0).length();
        println!("t {:.1} s: {:?} off {d:.3}", (k + 1) as f64 * 0.1, position(env.as_ref()) - p0);
        worst = worst.max(d);
    }
    // Within 0.1 m: Betaflight reads its throttle from `min_check` (1050
    // µs) up; a stick mapped from 1000 sags 0.2 m before our velocity
    // loop's integrator catches it.
    assert!(worst < 0.1, "drifted {worst} m");
}

/// A turn on the spot (2 s at half the yaw rate, and back) and a cruise
/// at half speed turning at 0.3 of the yaw rate (5 s): Betaflight under our velocity loop turns as far as
/// our own controller (within 5 %), holds the speed it holds (within 5 %
/// over the last second) and its height (within 0.05 m), and ends within
/// 0.5 m of where our controller does — the sticks' yaw rate, angles and
/// throttle mean what they say. (With Betaflight's default acro rates
/// under ANGLE mode, a small stick asks a tenth of its angle: it got up to
/// speed 2.6 m behind.)
#[test]
fn betaflight_flies_what_our_controller_flies() {
    if !namespaced("betaflight_flies_what_our_controller_flies") {
        return;
    }
    let (mut bf, mut us) = (env(), ours());
    bf.reset(Some(0));
    us.reset(Some(0));
    let start = position(us.as_ref());
    assert_eq!(position(bf.as_ref()), start);
    let mut worst_height = 0.0f64;
    let mut fly = |action: [f32; 3], steps: usize| {
        for _ in 0..steps {
            bf.step(&action).unwrap();
            us.step(&action).unwrap();
            worst_height = worst_height.max((position(bf.as_ref()).z - start.z).abs());
        }
        (position(bf.as_ref()), position(us.as_ref()), bf.telemetry().unwrap().yaw, us.telemetry().unwrap().yaw)
    };
    let (.., yb, yu) = fly([-1.0, 0.0, 0.5], 20);
    fly([-1.0, 0.0, -0.5], 20);
    let (b0, u0, ..) = fly([0.0, 0.0, 0.3], 40);
    let (b1, u1, ..) = fly([0.0, 0.0, 0.3], 10);
    let (b, u) = ((b1 - b0).length(), (u1 - u0).length());
    println!(
        "yaw {yb:.3} vs {yu:.3} rad; speed {b:.3} vs {u:.3} m/s, {:.2} m apart; height within {worst_height:.3} m",
        (b1 - u1).length()
    );
    assert!((yb - yu).abs() < 0.05 * yu.abs(), "yaw {yb} against {yu}");
    assert!(u > 2.0, "our controller cruises: {u}");
    assert!((b - u).abs() < 0.05 * u, "speed {b} against {u}");
    assert!(worst_height < 0.05, "height off by {worst_height} m");
    assert!((b1 - u1).length() < 0.5, "{} m apart", (b1 - u1).length());
}

/// A square of velocity setpoints flown by the vehicle alone, no world
/// around it: four legs of 4 s at 2 m/s, each followed by a quarter turn
/// on the spot (3 s at π/6 rad/s). Through Betaflight under our velocity
/// loop each side is 8 m long within 5 % (corner to corner, the ramp up
/// and down included; ours is 8.04), each turn a quarter within 3° (its yaw loop falls about
/// 1.5° short; with no heading loop of ours the shortfall adds up over the
/// turns), and the square closes within 1 m.
#[test]
fn betaflight_flies_a_square() {
    use rand_xoshiro::rand_core::SeedableRng;
    use uavnav_sim::dynamics::Command;
    use uavnav_sim::vehicle::airframe::Airframe;
    use uavnav_sim::vehicle::pilot::Pilot;
    use uavnav_sim::vehicle::quadrotor::Quadrotor;
    if !namespaced("betaflight_flies_a_square") {
        return;
    }
    let s500 = Airframe::resolve("s500").unwrap();
    let hz = uavnav_betaflight::pilot::PHYSICS_HZ;
    let mut bf = Quadrotor::new(s500, hz, 0.0, rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(0));
    let start = DVec3::new(0.0, 0.0, 5.0);
    bf.reset(start, 0.0, Default::default());
    let mut pilot = uavnav_betaflight::pilot::Betaflight::new(uavnav_betaflight::sitl::binary().unwrap()).unwrap();
    pilot.begin(&bf.state().body, bf.airframe()).unwrap();
    let quarter = std::f64::consts::FRAC_PI_2;
    let mut fly = |c: Command, steps: usize| {
        let before = bf.state().body;
        for _ in 0..steps {
            bf.fly_piloted(&mut pilot, c, DVec3::ZERO, 0.1, |_| {}).unwrap();
        }
        let after = bf.state().body;
        (after.p, uavnav_sim::task::state::wrap_angle(after.yaw() - before.yaw()))
    };
    let mut corner = start;
    for side in 1..=4 {
        fly(Command { v_xy: 2.0, v_z: 0.0, omega: 0.0 }, 40);
        let (next, turn) = fly(Command { v_xy: 0.0, v_z: 0.0, omega: quarter / 3.0 }, 30);
        // The side: corner to corner, the slowing down in the turn included.
        let leg = (next - corner).length();
        corner = next;
        println!("side {side}: leg {leg:.2} m, turn {:.1}°", turn.to_degrees());
        assert!((leg - 8.0).abs() < 0.4, "side {side}: leg {leg} m");
        assert!((turn - quarter).abs() < 3f64.to_radians(), "side {side}: turn {} °", turn.to_degrees());
    }
    let closed = (corner - start).length();
    println!("closes within {closed:.2} m");
    assert!(closed < 1.0, "the square closes {closed} m off");
}

/// The frames and the motor order, through the firmware: armed at rest
/// (level, at hover throttle), a body rate about each axis makes it answer
/// with the torque that opposes it, on the rotors that give that torque —
/// a roll to the right (FLU +x) with the right rotors (0 front right, 3
/// back right) faster, a pitch nose down (FLU +y) with the front ones (0,
/// 2), a turn counter-clockwise (FLU +z) with the counter-clockwise ones
/// (0, 1), whose reaction turns the body clockwise.
#[test]
fn betaflight_opposes_each_body_rate_with_the_right_rotors() {
    use uavnav_sim::dynamics::Command;
    use uavnav_sim::vehicle::airframe::Airframe;
    use uavnav_sim::vehicle::pilot::{Pilot, Sensed};
    use uavnav_sim::vehicle::rigid_body::Body;
    if !namespaced("betaflight_opposes_each_body_rate_with_the_right_rotors") {
        return;
    }
    let s500 = Airframe::resolve("s500").unwrap();
    let rest = Body::at_rest(DVec3::new(0.0, 0.0, 5.0), 0.0);
    let mut pilot = uavnav_betaflight::pilot::Betaflight::new(uavnav_betaflight::sitl::binary().unwrap()).unwrap();
    pilot.begin(&rest, &s500).unwrap();
    let hover = Command { v_xy: 0.0, v_z: 0.0, omega: 0.0 };
    let g = DVec3::new(0.0, 0.0, 9.81);
    for (w, faster, name) in [
        (DVec3::new(0.5, 0.0, 0.0), [0, 3], "roll right"),
        (DVec3::new(0.0, 0.5, 0.0), [0, 2], "pitch nose down"),
        (DVec3::new(0.0, 0.0, 0.5), [0, 1], "yaw counter-clockwise"),
    ] {
        let spinning = Body { w, ..rest };
        let mut u = [0.0; 4];
        for _ in 0..20 {
            u = pilot.step(Sensed { body: &spinning, specific_force: g, command: hover, h: 0.001 }).unwrap();
        }
        let others: Vec<usize> = (0..4).filter(|i| !faster.contains(i)).collect();
        let (up, down) = (u[faster[0]] + u[faster[1]], u[others[0]] + u[others[1]]);
        println!("{name}: rotor speeds {u:.1?}");
        assert!(up > down + 1.0, "{name}: rotors {faster:?} at {up:.1} against {others:?} at {down:.1}");
        for _ in 0..300 {
            pilot.step(Sensed { body: &rest, specific_force: g, command: hover, h: 0.001 }).unwrap();
        }
    }
}
