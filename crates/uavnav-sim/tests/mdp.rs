//! The MDP of the paper's Section 3, checked on hand-built scenes where every
//! number can be worked out on paper.

use glam::{DVec2, DVec3};
use std::f64::consts::PI;
use std::sync::Arc;
use uavnav_sim::env::{ActionError, Env, Outcome};
use uavnav_sim::geometry::{OrientedBox, Primitive};
use uavnav_sim::scene::Scene;
use uavnav_sim::uav_env::UavEnv;
use uavnav_sim::vec_env::VecEnv;
use uavnav_sim::{RewardWeights, ScenarioConfig, World};

mod common;
use common::open_scene;

fn env_on(preset: &str, scene: Scene) -> UavEnv {
    let cfg = ScenarioConfig::builtin(preset).unwrap();
    UavEnv::with_world(&cfg, Arc::new(World::new(scene))).unwrap()
}

/// Full speed straight ahead, no turn: 2D `[1, 0]`, 3D `[1, 0, 0]`.
fn ahead(env: &UavEnv) -> Vec<f32> {
    let mut a = vec![0.0; env.spec().act_dim];
    a[0] = 1.0;
    a
}

fn run_until_done(env: &mut UavEnv, action: &[f32]) -> (usize, Outcome, f64) {
    let mut ret = 0.0;
    for n in 1..=10_000 {
        let s = env.step(action).unwrap();
        ret += s.terms.total(&RewardWeights::REFERENCE);
        if s.terminated || s.truncated {
            return (n, s.outcome, ret);
        }
    }
    panic!("episode never ended");
}

#[test]
fn straight_flight_reaches_an_open_goal_in_the_expected_steps() {
    // 5 m/s for 0.1 s = 0.5 m a step; success once d_xy ≤ 2: after 36 steps.
    let mut env = env_on("simple-avoid", open_scene(DVec3::new(20.0, 0.0, 5.0), vec![]));
    env.reset(Some(1));
    let action = ahead(&env);
    let (n, outcome, ret) = run_until_done(&mut env, &action);
    assert_eq!((n, outcome), (36, Outcome::Success));
    // Return by hand: progress 18 m at c_g = 50/20 per m = 45, plus R_goal 10,
    // heading error 0, and the ground's risk every step: at 5 m the bottom row
    // meets it at 5/((2/3)(59/60)) m, so p = 1 − that/15 and r_o = −0.2 p.
    let p = 1.0 - 5.0 / ((2.0 / 3.0) * (59.0 / 60.0)) / 15.0;
    let expected = 45.0 + 10.0 - 36.0 * 0.2 * p;
    assert!((ret - expected).abs() < 1e-9, "return {ret}, expected {expected}");
    assert!((env.pose().0 - DVec3::new(18.0, 0.0, 5.0)).length() < 1e-9);
}

#[test]
fn reward_terms_by_hand_in_3d() {
    // Goal 30 m away at 45°; start facing +x, so Δψ₀ = π/4.
    let goal = DVec3::new(30.0 / 2f64.sqrt(), 30.0 / 2f64.sqrt(), 5.0);
    let mut env = env_on("nh-center", open_scene(goal, vec![]));
    env.reset(Some(0));
    // Action [0, 1, 1]: v_xy = 2.5 m/s, v_z = +2 m/s, ω = +30°/s.
    let s = env.step(&[0.0, 1.0, 1.0]).unwrap();
    let (pos, yaw) = env.pose();
    // Eq. 17 by hand: moves along the old heading (+x), then turns.
    assert!((pos - DVec3::new(0.25, 0.0, 5.2)).length() < 1e-12);
    assert!((yaw - 3f64.to_radians()).abs() < 1e-12);
    let d = (goal.truncate() - DVec2::new(0.25, 0.0)).length();
    let c_g = 500.0 / 30.0;
    assert!((s.terms.goal - c_g * (30.0 - d)).abs() < 1e-9);
    assert!((s.terms.altitude - (-0.05 * 0.2)).abs() < 1e-12);
    let dpsi = (goal.y - 0.0).atan2(goal.x - 0.25) - 3f64.to_radians();
    assert!((s.terms.heading - (-0.5 / (PI / 2.0) * dpsi.abs())).abs() < 1e-12);
    // Open ground at 5.2 m: p = 1 − 5.2/((2/3)(59/60))/15 in every band.
    let p = 1.0 - 5.2 / ((2.0 / 3.0) * (59.0 / 60.0)) / 15.0;
    assert!((s.terms.obstacle - (-0.2 * p)).abs() < 1e-12);
    assert_eq!(s.terms.terminal, 0.0);
    // The state (Eq. 9), each component normalised to [0, 1].
    let o = env.observation();
    let expect = [p, p, p, p, p, d / 30.0, 0.2 / 10.0 + 0.5, dpsi / (2.0 * PI) + 0.5, 2.5 / 5.0, 2.0 / 4.0 + 0.5];
    for (i, (a, b)) in o.iter().zip(expect).enumerate() {
        assert!((*a as f64 - b).abs() < 1e-6, "state[{i}] = {a}, expected {b}");
    }
    // Weighted sum (Eq. 19).
    let w = RewardWeights { goal: 0.5, obstacle: 2.0, altitude: 3.0, heading: 4.0 };
    let t = s.terms;
    assert!((t.total(&w) - (0.5 * t.goal + 2.0 * t.obstacle + 3.0 * t.altitude + 4.0 * t.heading)).abs() < 1e-12);
}

#[test]
fn flying_into_a_wall_is_a_collision_at_the_crash_distance() {
    // Wall face at x = 10: the centre is within 1 m once x > 9, i.e. after
    // step 19 (x = 9.5).
    let wall = Primitive::Box(OrientedBox::upright(DVec2::new(10.5, 0.0), DVec2::new(0.5, 20.0), 0.0, 15.0, 0.0));
    let mut env = env_on("simple-avoid", open_scene(DVec3::new(40.0, 0.0, 5.0), vec![wall]));
    env.reset(Some(0));
    let action = ahead(&env);
    let (n, outcome, _) = run_until_done(&mut env, &action);
    assert_eq!((n, outcome), (19, Outcome::Collision));
    let s = env.step(&action);
    assert_eq!(s, Err(ActionError::EpisodeOver("collision")));
}

#[test]
fn a_side_strike_outside_the_camera_view_counts() {
    // A wall parallel to the flight path 0.9 m to the left: never in view
    // ahead, yet within the crash distance at the first step.
    let wall = Primitive::Box(OrientedBox::upright(DVec2::new(5.0, 1.0), DVec2::new(5.0, 0.1), 0.0, 15.0, 0.0));
    let mut scene = open_scene(DVec3::new(40.0, 0.0, 5.0), vec![wall]);
    scene.start = DVec3::new(-1.5, 0.0, 5.0); // 1.5 m from the wall's end: a valid start
    let mut env = env_on("simple-avoid", scene);
    env.reset(Some(0));
    let action = ahead(&env);
    let (n, outcome, _) = run_until_done(&mut env, &action);
    // The wall's end (x = 0) is within 1 m once x > −√(1 − 0.9²) ≈ −0.436: step 3 (x = 0).
    assert_eq!((n, outcome), (3, Outcome::Collision));
}

#[test]
fn descending_into_the_ground_is_a_collision() {
    let mut env = env_on("nh-center", open_scene(DVec3::new(40.0, 0.0, 5.0), vec![]));
    env.reset(Some(0));
    // Straight down at 1.5 m/s (a = −0.75): z = 5 − 0.15k, below 1 m after k = 27 (z = 0.95).
    let (n, outcome, _) = run_until_done(&mut env, &[-1.0, -0.75, 0.0]);
    assert_eq!((n, outcome), (27, Outcome::Collision));
}

#[test]
fn leaving_the_workspace_is_out_of_bounds() {
    // Climbing at 2 m/s from 5 m: above the 20 m ceiling after 76 steps (z = 20.2).
    let mut env = env_on("nh-center", open_scene(DVec3::new(40.0, 0.0, 5.0), vec![]));
    env.reset(Some(0));
    let (n, outcome, ret) = run_until_done(&mut env, &[-1.0, 1.0, 0.0]);
    assert_eq!((n, outcome), (76, Outcome::OutOfBounds));
    assert!(ret < -10.0 + 1e-9, "R_out is part of the return: {ret}");
    // Sideways out of the ±60 m box in 2D: x > 60 after 121 steps; the goal is behind.
    let mut env = env_on("simple-avoid", open_scene(DVec3::new(-40.0, 0.0, 5.0), vec![]));
    env.reset(Some(0));
    let (n, outcome, _) = run_until_done(&mut env, &[1.0, 0.0]);
    assert_eq!((n, outcome), (121, Outcome::OutOfBounds));
}

#[test]
fn the_step_limit_truncates_without_terminating() {
    let mut env = env_on("simple-avoid", open_scene(DVec3::new(40.0, 0.0, 5.0), vec![]));
    env.reset(Some(0));
    // Hover and spin in place (v_xy = 0).
    for k in 1..=600 {
        let s = env.step(&[-1.0, 1.0]).unwrap();
        if k < 600 {
            assert_eq!(s.outcome, Outcome::Running);
        } else {
            assert_eq!(s.outcome, Outcome::Timeout);
            assert!(s.truncated && !s.terminated);
            assert_eq!(s.terms.terminal, 0.0);
        }
    }
}

#[test]
fn bad_actions_are_errors_and_out_of_range_values_are_clipped() {
    let mut env = env_on("simple-avoid", open_scene(DVec3::new(40.0, 0.0, 5.0), vec![]));
    env.reset(Some(0));
    assert_eq!(env.step(&[1.0]), Err(ActionError::WrongLength { got: 1, expected: 2 }));
    assert_eq!(env.step(&[1.0, 0.0, 0.0]), Err(ActionError::WrongLength { got: 3, expected: 2 }));
    assert!(matches!(env.step(&[f32::NAN, 0.0]), Err(ActionError::NotFinite { index: 0, .. })));
    assert!(matches!(env.step(&[0.0, f32::INFINITY]), Err(ActionError::NotFinite { index: 1, .. })));
    // Nothing moved on the errors; [7, 0] is clipped to [1, 0]: 0.5 m ahead.
    assert_eq!(env.steps(), 0);
    env.step(&[7.0, 0.0]).unwrap();
    assert!((env.pose().0 - DVec3::new(0.5, 0.0, 5.0)).length() < 1e-12);
}

#[test]
fn same_seed_same_trajectory_on_both_maps_and_randomised_maps() {
    for (name, randomize) in
        [("simple-avoid", false), ("nh-center", false), ("simple-avoid", true), ("nh-center", true)]
    {
        let mut cfg = ScenarioConfig::builtin(name).unwrap();
        cfg.map.randomize = randomize;
        let roll = |seed: u64| {
            let mut env = UavEnv::new(&cfg).unwrap();
            let mut out = Vec::new();
            for ep in 0..3 {
                let obs = env.reset(if ep == 0 { Some(seed) } else { None }).to_vec();
                out.extend(obs);
                for k in 0..200 {
                    let a: Vec<f32> =
                        (0..env.spec().act_dim).map(|i| (((k * 7 + i * 3) % 11) as f32 / 5.0) - 1.0).collect();
                    let s = env.step(&a).unwrap();
                    out.extend_from_slice(env.observation());
                    out.push(s.terms.total(&RewardWeights::REFERENCE) as f32);
                    if s.terminated || s.truncated {
                        break;
                    }
                }
            }
            out
        };
        let a = roll(5);
        assert_eq!(a, roll(5), "{name} randomize={randomize}: not deterministic");
        assert_ne!(a, roll(6), "{name} randomize={randomize}: the seed has no effect");
    }
}

#[test]
fn long_random_rollouts_stay_finite_and_in_bounds() {
    for name in ["simple-avoid", "nh-center"] {
        let cfg = ScenarioConfig::builtin(name).unwrap();
        let mut env = UavEnv::new(&cfg).unwrap();
        env.reset(Some(11));
        let mut state = 0x1234_5678_u64;
        let mut episodes = 0;
        for _ in 0..100_000 {
            let a: Vec<f32> = (0..env.spec().act_dim)
                .map(|_| {
                    state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
                    ((state >> 33) as f32 / (1u64 << 31) as f32) * 2.4 - 1.2 // some outside [-1, 1]
                })
                .collect();
            let s = env.step(&a).unwrap();
            for (i, o) in env.observation().iter().enumerate() {
                assert!(o.is_finite() && (0.0..=1.0).contains(o), "{name}: state[{i}] = {o}");
            }
            let t = s.terms;
            assert!([t.goal, t.obstacle, t.altitude, t.heading, t.terminal].iter().all(|x| x.is_finite()));
            if s.terminated || s.truncated {
                episodes += 1;
                env.reset(None);
            }
        }
        assert!(episodes > 50, "{name}: {episodes} episodes");
    }
}

#[test]
fn vec_env_matches_single_envs_with_auto_reset() {
    let cfg = ScenarioConfig::builtin("simple-avoid").unwrap();
    let n = 4;
    let mut singles: Vec<UavEnv> = (0..n).map(|_| UavEnv::new(&cfg).unwrap()).collect();
    for (i, e) in singles.iter_mut().enumerate() {
        e.reset(Some(100 + i as u64));
    }
    let mut vec = VecEnv::new((0..n).map(|_| UavEnv::new(&cfg).unwrap()).collect(), 100);
    let d = singles[0].spec().obs_dim;
    let mut resets = 0;
    for k in 0..1500 {
        let actions: Vec<f32> = (0..n * 2).map(|j| (((k + j) % 7) as f32 / 3.0) - 1.0).collect();
        vec.step(&actions).unwrap();
        for (i, e) in singles.iter_mut().enumerate() {
            let s = e.step(&actions[i * 2..i * 2 + 2]).unwrap();
            assert_eq!(vec.terms[i], s.terms);
            assert_eq!(&vec.final_observations()[i * d..(i + 1) * d], e.observation());
            if s.terminated || s.truncated {
                resets += 1;
                e.reset(None);
            }
            assert_eq!(&vec.observations()[i * d..(i + 1) * d], e.observation());
        }
    }
    assert!(resets > 10);
    assert_eq!(vec.step(&[0.0; 3]), Err(ActionError::WrongLength { got: 3, expected: 8 }));
}

/// A recorded episode holds what a replay needs, and it is the episode:
/// stepping a fresh env from the same seed with the recorded actions gives
/// the recorded poses, sensor readings and reward terms, and the terms sum
/// to the recorded return.
#[test]
fn recorded_steps_replay_the_episode() {
    use uavnav_sim::rollout::run_episode;
    use uavnav_sim::Stop;
    let cfg = ScenarioConfig::builtin("nh-center").unwrap();
    let mut env = UavEnv::new(&cfg).unwrap();
    let mut policy = uavnav_sim::heuristics::by_name("apf", &cfg).unwrap();
    let ep = run_episode(&mut env, policy.as_mut(), 1_000_003, true, &Stop::new()).unwrap().unwrap();
    let s = ep.steps.as_ref().expect("a UAV episode records its steps");
    assert_eq!((s.yaw.len(), s.risks.len(), ep.trajectory.len()), (ep.length + 1, ep.length + 1, ep.length + 1));
    assert_eq!((s.action.len(), s.terms.len()), (ep.length, ep.length));
    let total: f64 = s.terms.iter().flatten().sum();
    assert!((total - ep.reference_return).abs() < 1e-9, "{total} vs {}", ep.reference_return);
    let mut fresh = UavEnv::new(&cfg).unwrap();
    fresh.reset(Some(1_000_003));
    for t in 0..ep.length {
        let tel = fresh.telemetry().unwrap();
        assert_eq!(tel.position, ep.trajectory[t], "step {t}: position");
        assert_eq!(tel.yaw, s.yaw[t], "step {t}: yaw");
        assert_eq!(tel.risks.iter().map(|&r| r as f32).collect::<Vec<_>>(), s.risks[t], "step {t}: risks");
        let st = fresh.step(&s.action[t]).unwrap();
        let r = st.terms;
        assert_eq!([r.goal, r.obstacle, r.altitude, r.heading, r.terminal], s.terms[t], "step {t}: terms");
    }
    assert_eq!(fresh.telemetry().unwrap().position, *ep.trajectory.last().unwrap());
    // Not recorded, nothing is kept but the path's length.
    let quiet = run_episode(&mut env, policy.as_mut(), 1_000_003, false, &Stop::new()).unwrap().unwrap();
    assert!(quiet.steps.is_none() && quiet.trajectory.is_empty());
    // Metres flown: the recorded trajectory's segments, summed here; ℓ the
    // straight line from the start to this episode's goal.
    let flown: f64 = ep.trajectory.windows(2).map(|w| DVec3::from(w[0]).distance(DVec3::from(w[1]))).sum();
    assert!((quiet.path_length.unwrap() - flown).abs() < 1e-9 && flown > 0.0);
    fresh.reset(Some(1_000_003));
    let ell = fresh.goal().distance(DVec3::from(ep.trajectory[0]));
    assert_eq!(quiet.straight_line, Some(ell));
}

/// SPL and the successful episodes' length, by hand on three episodes:
/// a success flown 20 m for ℓ = 16 m (16/20), a success shorter than ℓ
/// (counts 1: max(p, ℓ) = ℓ), a collision (0); lengths 100 and 60 steps.
#[test]
fn spl_and_success_length_by_hand() {
    use uavnav_sim::rollout::{Episode, Summary};
    let ep = |outcome, length, p: f64, l: f64| Episode {
        seed: 0,
        outcome,
        length,
        reference_return: 0.0,
        normalized_return: 0.0,
        path_length: Some(p),
        straight_line: Some(l),
        trajectory: Vec::new(),
        steps: None,
    };
    let s = Summary::of(&[
        ep(Outcome::Success, 100, 20.0, 16.0),
        ep(Outcome::Success, 60, 9.0, 10.0),
        ep(Outcome::Collision, 30, 5.0, 16.0),
    ]);
    assert!((s.spl.unwrap() - (0.8 + 1.0 + 0.0) / 3.0).abs() < 1e-15);
    assert_eq!(s.success_length, Some(80.0));
    assert_eq!(Summary::of(&[ep(Outcome::Collision, 30, 5.0, 16.0)]).success_length, None);
}
