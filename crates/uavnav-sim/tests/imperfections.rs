//! The imperfections (`imperfection`) against hand-computed and
//! statistical expectations, through the env where they act.

use common::make_envs;
use glam::DVec3;
use std::sync::Arc;
use uavnav_sim::env::Env;
use uavnav_sim::imperfection::perturber::Perturber;
use uavnav_sim::imperfection::wind::Wind;
use uavnav_sim::imperfection::Imperfections;
use uavnav_sim::registry::EnvOptions;
use uavnav_sim::uav_env::UavEnv;
use uavnav_sim::{ScenarioConfig, World};

mod common;
use common::open_scene;

fn env_with(imp: Imperfections) -> UavEnv {
    let mut cfg = ScenarioConfig::builtin("nh-center").unwrap();
    cfg.imperfections = imp;
    let goal = DVec3::new(45.0, 0.0, 5.0);
    UavEnv::with_world(&cfg, Arc::new(World::new(open_scene(goal, vec![])))).unwrap()
}

fn position(env: &UavEnv) -> DVec3 {
    DVec3::from_array(env.telemetry().unwrap().position)
}

/// Hovering (v_xy = 0, v_z = 0, ω = 0) in a steady wind drifts by w·t.
#[test]
fn steady_wind_drifts_by_wind_times_time() {
    let w = [1.5, -0.5, 0.2];
    let mut env = env_with(Imperfections { wind_mean: Some(w), ..Default::default() });
    env.reset(Some(1));
    let p0 = position(&env);
    for k in 1..=20 {
        env.step(&[-1.0, 0.0, 0.0]).unwrap();
        let expect = p0 + DVec3::from_array(w) * (k as f64 * 0.1);
        assert!((position(&env) - expect).length() < 1e-9, "step {k}");
    }
}

/// From rest, full speed ahead through a lag of τ = 0.5 s: the distance
/// flown after t is the integral of v(1 − e^(−s/τ)) with the speed held
/// over each step (the env integrates the step's rate), and the state's
/// v_xy component reads the lagged speed.
#[test]
fn lagged_speed_and_distance_by_hand() {
    let tau = 0.5;
    let mut env = env_with(Imperfections { tau_velocity: Some(tau), ..Default::default() });
    env.reset(Some(2));
    let (dt, v) = (0.1, 5.0);
    let mut x = 0.0;
    for k in 1..=15 {
        env.step(&[1.0, 0.0, 0.0]).unwrap();
        let u = v * (1.0 - (-(k as f64) * dt / tau).exp());
        x += u * dt;
        assert!((position(&env).x - x).abs() < 1e-9, "step {k}");
        let obs = env.observation();
        assert!((obs[5 + 3] as f64 - u / 5.0).abs() < 1e-6, "v_xy in the state at step {k}");
    }
}

/// Gusts: stationary standard deviation σ and lag-one autocorrelation
/// e^(−dt/τ), estimated from 200 000 steps.
#[test]
fn gusts_have_the_declared_variance_and_correlation() {
    use rand::SeedableRng;
    let w = Wind { mean: DVec3::ZERO, gust_sigma: 1.2, gust_tau: 2.0 };
    let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(5);
    let mut g = w.initial_gust(&mut rng);
    let n = 200_000;
    let (mut s2, mut s11) = (0.0, 0.0);
    for _ in 0..n {
        let next = w.next_gust(g, 0.1, &mut rng);
        s2 += g[0] * g[0];
        s11 += g[0] * next[0];
        g = next;
    }
    let var = s2 / n as f64;
    let rho = s11 / s2;
    // The series is correlated over τ/dt = 20 steps: about 10 000
    // effective samples, so the variance is good to a few per cent.
    assert!((var / 1.44 - 1.0).abs() < 0.06, "variance {var}");
    assert!((rho - (-0.05f64).exp()).abs() < 0.005, "autocorrelation {rho}");
}

/// GNSS and compass: the told pose differs from the truth by a bias whose
/// variance grows as σ_w²·t plus white noise of variance σ², across episodes.
#[test]
fn estimate_error_variance_grows_as_the_random_walk() {
    let imp = Imperfections {
        gnss_sigma: Some(0.3),
        gnss_bias_walk: Some(0.2),
        compass_sigma_deg: Some(2.0),
        ..Default::default()
    };
    let mut p = Perturber::new(&imp).unwrap();
    let (episodes, steps, dt) = (4000, 50, 0.1);
    let (mut ex, mut ex2, mut ey2) = (0.0, 0.0, 0.0);
    for e in 0..episodes {
        p.reset(Some(e));
        p.estimate(DVec3::ZERO, 0.0, 0.0);
        let mut last = (DVec3::ZERO, 0.0);
        for _ in 0..steps {
            last = p.estimate(DVec3::ZERO, 0.0, dt);
        }
        ex += last.0.x;
        ex2 += last.0.x * last.0.x;
        ey2 += last.1 * last.1;
    }
    let n = episodes as f64;
    let var = ex2 / n - (ex / n).powi(2);
    let expect = 0.2f64.powi(2) * steps as f64 * dt + 0.3f64.powi(2);
    assert!((ex / n).abs() < 4.0 * (expect / n).sqrt(), "mean error {}", ex / n);
    assert!((var / expect - 1.0).abs() < 0.08, "variance {var}, expected {expect}");
    let yaw_var = 2f64.to_radians().powi(2);
    assert!((ey2 / n / yaw_var - 1.0).abs() < 0.08, "heading variance {}", ey2 / n);
}

/// The policy is told a noisy pose, but the flight, the reward and the
/// end of the episode are the truth's: the same actions give the same
/// path and rewards with and without the estimate error, and other
/// observations.
#[test]
fn estimate_error_changes_what_is_seen_not_what_happens() {
    let mut clean = env_with(Imperfections::default());
    let mut noisy =
        env_with(Imperfections { gnss_sigma: Some(1.0), compass_sigma_deg: Some(5.0), ..Default::default() });
    clean.reset(Some(4));
    noisy.reset(Some(4));
    let mut differ = 0;
    for k in 0..40 {
        let a = [0.5, (k as f32 * 0.3).sin() * 0.2, (k as f32 * 0.2).cos() * 0.5];
        let (s1, s2) = (clean.step(&a).unwrap(), noisy.step(&a).unwrap());
        assert_eq!(s1.terms, s2.terms, "step {k}");
        assert_eq!(position(&clean), position(&noisy));
        differ += (clean.observation() != noisy.observation()) as usize;
    }
    assert_eq!(differ, 40);
}

/// Jittered periods average Δt with variance (jΔt)²/3; they move the UAV
/// by v·Δt_k, so the distance over many steps is v·ΣΔt_k.
#[test]
fn jitter_has_the_uniform_mean_and_variance() {
    let j = 0.3;
    let mut p = Perturber::new(&Imperfections { dt_jitter: Some(j), ..Default::default() }).unwrap();
    p.reset(Some(9));
    let n = 100_000;
    let d: Vec<f64> = (0..n).map(|_| p.period(0.1)).collect();
    let mean = d.iter().sum::<f64>() / n as f64;
    let var = d.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
    assert!((mean - 0.1).abs() < 4.0 * (0.03f64.powi(2) / 3.0 / n as f64).sqrt());
    assert!((var / (0.03f64.powi(2) / 3.0) - 1.0).abs() < 0.02, "variance {var}");
    assert!(d.iter().all(|x| (0.07..=0.13).contains(x)));
}

/// A snapshot taken mid-episode continues exactly: streams, gust and bias.
#[test]
fn a_restored_env_continues_exactly() {
    let imp = Imperfections {
        tau_velocity: Some(0.3),
        accel_max_xy: Some(2.0),
        gust_sigma: Some(0.8),
        gnss_sigma: Some(0.2),
        gnss_bias_walk: Some(0.1),
        compass_bias_walk_deg: Some(1.0),
        dt_jitter: Some(0.1),
        sensor_model: Some(uavnav_sim::imperfection::SensorModel::Pixel),
        depth_noise_a: Some(0.05),
        depth_noise_b: Some(0.02),
        depth_dropout: Some(0.02),
        depth_uint8: Some(true),
        obs_latency: Some(2),
        ..Default::default()
    };
    let mut a = env_with(imp.clone());
    a.reset(Some(11));
    for _ in 0..7 {
        a.step(&[0.8, 0.1, 0.2]).unwrap();
    }
    let snap = Env::snapshot(&a);
    let mut b = env_with(imp);
    Env::restore(&mut b, &snap).unwrap();
    common::step_alike(&mut a, &mut b, 20);
}

/// As options: flat keys of `[env]`, over the scenario's; bad values and
/// unknown keys are refused with the key's name.
#[test]
fn options_switch_them_and_refuse_bad_values() {
    let opts: EnvOptions = toml::from_str("tau_velocity = 0.4\nwind_mean = [1.0, 0.0, 0.0]").unwrap();
    assert_eq!(opts.imperfections.tau_velocity, Some(0.4));
    let cfg = opts.apply(ScenarioConfig::builtin("nh-center").unwrap());
    assert_eq!(cfg.imperfections.wind_mean, Some([1.0, 0.0, 0.0]));
    let err = toml::from_str::<EnvOptions>("wind_speed = 3.0").unwrap_err().to_string();
    assert!(err.contains("unknown field `wind_speed`"), "{err}");
    let bad: EnvOptions = toml::from_str("tau_velocity = -1.0").unwrap();
    let err = make_envs("nh-center", &bad, 1).err().unwrap().to_string();
    assert!(err.contains("imperfections.tau_velocity = -1") && err.contains("> 0"), "{err}");
    let err = make_envs("pendulum", &opts, 1).err().unwrap().to_string();
    assert!(err.contains("pendulum"), "{err}");
}

fn risks_of(env: &UavEnv) -> Vec<f32> {
    env.observation()[..5].to_vec()
}

/// With a latency of k steps the policy sees at step t the risks seen at
/// t − k (the first frame before that); the flight is unchanged.
#[test]
fn latency_delays_the_band_risks_by_k_steps() {
    use uavnav_sim::geometry::{OrientedBox, Primitive};
    // A wall ahead, so the risks change as the UAV closes in.
    let wall =
        Primitive::Box(OrientedBox::upright(glam::DVec2::new(12.0, 0.0), glam::DVec2::new(0.2, 6.0), 0.0, 15.0, 0.0));
    let make = |imp: Imperfections| {
        let mut cfg = ScenarioConfig::builtin("nh-center").unwrap();
        cfg.imperfections = imp;
        // No ground in view: the wall alone sets the risks, closer every step.
        cfg.camera.rows = uavnav_sim::sensor::CameraRows::AboveHorizon;
        UavEnv::with_world(&cfg, Arc::new(World::new(open_scene(DVec3::new(45.0, 0.0, 5.0), vec![wall])))).unwrap()
    };
    let (mut now, mut late) =
        (make(Imperfections::default()), make(Imperfections { obs_latency: Some(3), ..Default::default() }));
    now.reset(Some(1));
    late.reset(Some(1));
    let mut seen = vec![risks_of(&now)];
    assert_eq!(risks_of(&late), seen[0]);
    for t in 1..15usize {
        now.step(&[0.2, 0.0, 0.0]).unwrap();
        late.step(&[0.2, 0.0, 0.0]).unwrap();
        seen.push(risks_of(&now));
        assert_eq!(risks_of(&late), seen[t.saturating_sub(3)], "step {t}");
        assert_eq!(position(&now), position(&late));
    }
    assert!(seen.windows(2).all(|w| w[0] != w[1]), "the wall comes closer every step");
}

/// Per-pixel depth errors change what the policy sees, not the reward,
/// which follows the true risks.
#[test]
fn depth_errors_change_the_seen_risks_not_the_reward() {
    use uavnav_sim::imperfection::SensorModel::Pixel;
    let clean = Imperfections { sensor_model: Some(Pixel), ..Default::default() };
    let noisy = Imperfections { depth_noise_a: Some(0.3), depth_noise_b: Some(0.05), ..clean.clone() };
    let mut cfg = ScenarioConfig::builtin("nh-center").unwrap();
    cfg.imperfections = clean;
    let mut a = UavEnv::new(&cfg).unwrap();
    cfg.imperfections = noisy;
    let mut b = UavEnv::new(&cfg).unwrap();
    a.reset(Some(2));
    b.reset(Some(2));
    let mut differ = 0;
    for _ in 0..30 {
        let (sa, sb) = (a.step(&[0.3, 0.0, 0.1]).unwrap(), b.step(&[0.3, 0.0, 0.1]).unwrap());
        assert_eq!(sa.terms, sb.terms);
        differ += (risks_of(&a) != risks_of(&b)) as usize;
        if sa.terminated {
            break;
        }
    }
    assert!(differ > 0);
    // With the band sensor the same keys act in their band form, and still
    // only on what is seen.
    let band: EnvOptions = toml::from_str("depth_noise_a = 0.3\ndepth_noise_b = 0.05").unwrap();
    let mut c = make_envs("nh-center", &band, 1).unwrap().remove(0);
    let mut d = make_envs("nh-center", &EnvOptions::default(), 1).unwrap().remove(0);
    c.reset(Some(2));
    d.reset(Some(2));
    let mut differ = 0;
    for _ in 0..30 {
        let (sc, sd) = (c.step(&[0.3, 0.0, 0.1]).unwrap(), d.step(&[0.3, 0.0, 0.1]).unwrap());
        assert_eq!(sc.terms, sd.terms);
        differ += (c.observation() != d.observation()) as usize;
        if sc.terminated {
            break;
        }
    }
    assert!(differ > 0);
}

/// The band form of the depth noise against the pixel model: the change
/// the noise makes to a band risk, over 1 000 free views of each built-in
/// map, has nearly the same law under both (Kolmogorov–Smirnov distance at
/// most 0.15; means within 0.006 and spreads within 20 % of each other;
/// `examples/fit_band_noise.rs` measured 0.04–0.11 at σ = 0.05 + 0.02·d).
/// Quantisation alone is exact in the band form.
#[test]
fn band_form_agrees_with_the_pixel_model() {
    use uavnav_sim::imperfection::band_fit::{free_views, ks_distance, risk_changes};
    use uavnav_sim::imperfection::depth::{DepthNoise, BAND_TIES};
    use uavnav_sim::sensor::DepthCamera;
    let cam = DepthCamera::default();
    let mean_sd = |x: &[f64]| {
        let m = x.iter().sum::<f64>() / x.len() as f64;
        (m, (x.iter().map(|v| (v - m).powi(2)).sum::<f64>() / x.len() as f64).sqrt())
    };
    for name in ["simple-avoid", "nh-center"] {
        let cfg = ScenarioConfig::builtin(name).unwrap();
        let world = World::new(cfg.scene(cfg.map.seed).unwrap());
        let views = free_views(&world, 1000, 11);
        let noise = DepthNoise { a: 0.05, b: 0.02, ..Default::default() };
        let pixel = risk_changes(&world, &cam, &noise, &views, None, 12);
        let band = risk_changes(&world, &cam, &noise, &views, Some(BAND_TIES), 13);
        let ((pm, ps), (bm, bs)) = (mean_sd(&pixel), mean_sd(&band));
        let ks = ks_distance(&pixel, &band);
        assert!(ks <= 0.15, "{name}: KS {ks}");
        assert!((pm - bm).abs() <= 0.006, "{name}: mean change pixel {pm} band {bm}");
        assert!((bs / ps - 1.0).abs() <= 0.2, "{name}: sd pixel {ps} band {bs}");
        let uint8 = DepthNoise { uint8: true, ..Default::default() };
        let (p8, b8) = (
            risk_changes(&world, &cam, &uint8, &views, None, 1),
            risk_changes(&world, &cam, &uint8, &views, Some(BAND_TIES), 1),
        );
        for (p, b) in p8.iter().zip(&b8) {
            assert!((p - b).abs() < 1e-12, "{name}: quantised pixel {p} band {b}");
        }
    }
}

/// Domain randomisation: each episode draws τ_v from its range (read back
/// from the first step's lagged speed, u₁ = v(1 − e^(−Δt/τ))), the same
/// episode seed draws the same τ, and a restored env continues exactly.
#[test]
fn randomised_settings_are_drawn_per_episode_from_their_ranges() {
    use uavnav_sim::imperfection::randomize::Ranges;
    let ranges = Ranges([("tau_velocity".to_string(), [0.2, 0.8])].into_iter().collect());
    let imp = Imperfections { randomize: Some(ranges), gnss_sigma: Some(0.1), ..Default::default() };
    let mut env = env_with(imp.clone());
    let tau_of = |env: &mut UavEnv, seed: u64| {
        env.reset(Some(seed));
        env.step(&[1.0, 0.0, 0.0]).unwrap();
        let u1 = env.observation()[5 + 3] as f64 * 5.0;
        -0.1 / (1.0 - u1 / 5.0).ln()
    };
    let taus: Vec<f64> = (0..40).map(|s| tau_of(&mut env, s)).collect();
    assert!(taus.iter().all(|t| (0.2 - 1e-3..0.8 + 1e-3).contains(t)), "{taus:?}");
    let spread =
        taus.iter().cloned().fold(f64::NEG_INFINITY, f64::max) - taus.iter().cloned().fold(f64::INFINITY, f64::min);
    assert!(spread > 0.4, "{taus:?}");
    assert!((tau_of(&mut env, 7) - taus[7]).abs() < 1e-9);
    // Exact continuation from a snapshot mid-episode.
    env.reset(Some(3));
    for _ in 0..5 {
        env.step(&[0.7, 0.0, 0.1]).unwrap();
    }
    let snap = Env::snapshot(&env);
    let mut other = env_with(imp);
    Env::restore(&mut other, &snap).unwrap();
    for _ in 0..10 {
        let (a, b) = (env.step(&[0.4, 0.1, -0.1]).unwrap(), other.step(&[0.4, 0.1, -0.1]).unwrap());
        assert_eq!(a.terms, b.terms);
        assert_eq!(env.observation(), other.observation());
    }
    // A range whose end the setting refuses is refused.
    let bad: EnvOptions = toml::from_str("randomize = { tau_velocity = [0.0, 0.5] }").unwrap();
    let err = make_envs("nh-center", &bad, 1).err().unwrap().to_string();
    assert!(err.contains("imperfections.randomize.tau_velocity = 0 is not allowed"), "{err}");
}
