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
