//! The design variants (task::variant, the camera's rows) against values
//! worked out by hand, and the env options that switch them.

use common::make_envs;
use glam::DVec3;
use std::f64::consts::PI;
use std::sync::Arc;
use uavnav_sim::env::{Env, Outcome};
use uavnav_sim::env_options::Variants;
use uavnav_sim::geometry::{Primitive, Sphere};
use uavnav_sim::registry::EnvOptions;
use uavnav_sim::sensor::CameraRows;
use uavnav_sim::task::variant::{RewardForm, StartYaw, SuccessDistance};
use uavnav_sim::uav_env::UavEnv;
use uavnav_sim::{ScenarioConfig, World};

mod common;
use common::open_scene;

fn env_3d(scene: uavnav_sim::scene::Scene, change: impl FnOnce(&mut ScenarioConfig)) -> UavEnv {
    let mut cfg = ScenarioConfig::builtin("nh-center").unwrap();
    change(&mut cfg);
    UavEnv::with_world(&cfg, Arc::new(World::new(scene))).unwrap()
}

/// One step of the code base's reward, every term by hand: a ball ahead
/// and to the left, the goal up and to the right of the start–goal line's
/// start, a climb with a turn.
#[test]
fn code_base_reward_by_hand() {
    let goal = DVec3::new(40.0, 10.0, 8.0);
    let ball = Primitive::Sphere(Sphere { center: DVec3::new(6.0, 1.0, 5.5), radius: 1.5 });
    let mut env = env_3d(open_scene(goal, vec![ball]), |c| c.task.reward_form = RewardForm::CodeBase);
    env.reset(Some(3));
    let (v, vz, w) = (0.6f32, 0.5f32, -0.4f32);
    let step = env.step(&[v, vz, w]).unwrap();
    let t = env.telemetry().unwrap();
    let p = DVec3::from_array(t.position);
    // Eq. 36: v_xy ∈ [0, 5], v_z ∈ ±2, ω ∈ ±30°/s.
    let (v_xy, v_z, omega) = ((v as f64 + 1.0) / 2.0 * 5.0, vz as f64 * 2.0, w as f64 * 30f64.to_radians());
    let d0 = (goal - DVec3::new(0.0, 0.0, 5.0)).truncate().length();
    let d1 = (goal - p).truncate().length();
    let goal_term = 500.0 / d0 * (d0 - d1);
    // The whole image's minimum depth from the band risks: range (1 − max p).
    let d_min = 15.0 * (1.0 - t.risks.iter().copied().fold(0.0, f64::max));
    assert!(d_min < 6.0, "the ball must be inside the 6 m the penalty reaches: {d_min}");
    let obstacle = -0.2 * (1.0 - ((d_min - 1.0) / 5.0).clamp(0.0, 1.0));
    let dz = p.z - goal.z;
    let altitude = -0.01 * dz.max(0.0) - 0.1 * (dz / 5.0).powi(2);
    // Distance to the line through (0, 0) and (40, 10).
    let cross = (40.0 * p.y - 10.0 * p.x).abs() / (40.0f64.powi(2) + 10.0f64.powi(2)).sqrt();
    let heading =
        -0.1 * (cross / 10.0).clamp(0.0, 1.0) - 0.1 * ((v_z / 2.0).powi(2) + omega.abs() / 30f64.to_radians());
    let s = step.terms;
    assert!((p.z - 5.0 - v_z * 0.1).abs() < 1e-12 && v_xy > 0.0);
    for (name, got, want) in [
        ("goal", s.goal, goal_term),
        ("obstacle", s.obstacle, obstacle),
        ("altitude", s.altitude, altitude),
        ("heading", s.heading, heading),
    ] {
        assert!((got - want).abs() < 1e-12, "{name}: {got} vs {want}");
    }
    assert!(s.obstacle < 0.0 && s.heading < 0.0 && s.terminal == 0.0);
}

/// The code base pays a terminal step only its terminal reward; the paper's
/// form keeps the shaped terms there.
#[test]
fn code_base_terminal_step_pays_only_the_terminal_reward() {
    let wall = Primitive::Sphere(Sphere { center: DVec3::new(8.0, 0.0, 5.0), radius: 3.0 });
    for form in [RewardForm::Paper, RewardForm::CodeBase] {
        let mut env = env_3d(open_scene(DVec3::new(40.0, 0.0, 5.0), vec![wall]), |c| c.task.reward_form = form);
        env.reset(Some(0));
        let last = loop {
            let s = env.step(&[1.0, 0.0, 0.0]).unwrap();
            if s.terminated {
                break s;
            }
        };
        assert_eq!(last.outcome, Outcome::Collision);
        assert_eq!(last.terms.terminal, -20.0);
        let shaped = [last.terms.goal, last.terms.obstacle, last.terms.altitude, last.terms.heading];
        match form {
            RewardForm::CodeBase => assert_eq!(shaped, [0.0; 4]),
            RewardForm::Paper => assert!(shaped[0] > 0.0 && shaped[1] < 0.0),
        }
    }
}

/// A goal 2.5 m ahead and 3 m up: one step (0.5 m) brings d_xy to 2 m,
/// a success by Eq. 24's horizontal distance, not by the 3D one (3.6 m).
#[test]
fn success_by_3d_distance_counts_the_altitude_error() {
    let goal = DVec3::new(2.5, 0.0, 8.0);
    for (success, want) in
        [(SuccessDistance::Horizontal, Outcome::Success), (SuccessDistance::ThreeD, Outcome::Running)]
    {
        let mut env = env_3d(open_scene(goal, vec![]), |c| c.task.success = success);
        env.reset(Some(0));
        assert_eq!(env.step(&[1.0, 0.0, 0.0]).unwrap().outcome, want, "{success:?}");
    }
    // Climbing while hovering over the point 2 m short: success once
    // √(2² + Δz²) ≤ 2, i.e. at the goal's altitude.
    let mut env = env_3d(open_scene(DVec3::new(2.0, 0.0, 6.0), vec![]), |c| c.task.success = SuccessDistance::ThreeD);
    env.reset(Some(0));
    let hover_up = [-1.0, 0.5, 0.0]; // v_xy = 0, v_z = 1 m/s
    let steps = (1..=20).find(|_| env.step(&hover_up).unwrap().outcome == Outcome::Success);
    assert_eq!(steps, Some(10), "1 m at 0.1 m a step");
}

/// Uniform start yaw: headings spread over the circle, drawn after the
/// goal, so the goals of a seed are those of the fixed-yaw env.
#[test]
fn uniform_start_yaw_keeps_the_goals_of_fixed() {
    let cfg = ScenarioConfig::builtin("nh-center").unwrap();
    let mut fixed = UavEnv::new(&cfg).unwrap();
    let mut uniform = UavEnv::new(
        &EnvOptions {
            variants: Variants { start_yaw: Some(StartYaw::Uniform), ..Default::default() },
            ..Default::default()
        }
        .apply(cfg),
    )
    .unwrap();
    let mut yaws = Vec::new();
    for seed in 0..200 {
        fixed.reset(Some(seed));
        uniform.reset(Some(seed));
        assert_eq!(fixed.goal(), uniform.goal(), "seed {seed}");
        assert_eq!(fixed.pose().1, 0.0);
        yaws.push(uniform.pose().1);
    }
    assert!(yaws.iter().all(|y| (-PI..PI).contains(y)));
    // Each quarter of the circle holds a quarter of 200 draws (±4 sd).
    for q in 0..4 {
        let lo = -PI + q as f64 * PI / 2.0;
        let n = yaws.iter().filter(|y| (lo..lo + PI / 2.0).contains(*y)).count() as f64;
        assert!((n - 50.0).abs() < 4.0 * (200.0f64 * 0.25 * 0.75).sqrt(), "quarter {q}: {n}");
    }
}

/// `[env] camera_rows = "above_horizon"` through `make_envs`: at 5 m over
/// open ground the full image sees the ground at 5 / tan(vfov/2)·… m in
/// every band, the cropped one sees nothing.
#[test]
fn env_options_reach_the_env() {
    let read = |options: &EnvOptions| {
        let mut env = make_envs("nh-center", options, 1).unwrap().remove(0);
        env.reset(Some(0));
        env.telemetry().unwrap()
    };
    let full = read(&EnvOptions::default());
    let cropped = read(&EnvOptions {
        variants: Variants { camera_rows: Some(CameraRows::AboveHorizon), ..Default::default() },
        ..Default::default()
    });
    assert_eq!(full.position, cropped.position);
    // The start of nh-center looks down its street: the ground bounds every
    // band of the full image, the cropped image sees less or the same.
    let v_bottom = (45f64.to_radians().tan() * 60.0 / 90.0) * (1.0 - 1.0 / 60.0);
    let ground_risk = 1.0 - (5.0 / v_bottom) / 15.0;
    for (f, c) in full.risks.iter().zip(&cropped.risks) {
        assert!(*f >= ground_risk - 1e-12 && c <= f, "full {f} cropped {c} ground {ground_risk}");
    }
    assert!(cropped.risks.iter().zip(&full.risks).any(|(c, f)| c < f));
    // Pendulum has no such options.
    let err = make_envs(
        "pendulum",
        &EnvOptions {
            variants: Variants { success: Some(SuccessDistance::ThreeD), ..Default::default() },
            ..Default::default()
        },
        1,
    )
    .err()
    .expect("refused");
    assert!(err.to_string().contains("no env options for pendulum"), "{err}");
}
