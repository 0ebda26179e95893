//! Scene generators, scene files, scenario presets and the difficulty that
//! the classical controllers measure on the default maps.

use glam::{DVec2, DVec3};
use uavnav_sim::env::Env;
use uavnav_sim::geometry::{Cylinder, Primitive};
use uavnav_sim::heuristics;
use uavnav_sim::rollout::{evaluate, Summary, TEST_SEED_BASE};
use uavnav_sim::scene::{file, GoalSpec};
use uavnav_sim::uav_env::UavEnv;
use uavnav_sim::{ScenarioConfig, Stop, World};

#[test]
fn generators_are_deterministic_and_seeded() {
    for name in ["simple-avoid", "nh-center"] {
        let cfg = ScenarioConfig::builtin(name).unwrap();
        assert_eq!(cfg.scene(3).unwrap(), cfg.scene(3).unwrap());
        assert_ne!(cfg.scene(3).unwrap().obstacles, cfg.scene(4).unwrap().obstacles);
    }
}

#[test]
fn starts_and_goals_are_clear_on_many_maps() {
    // Every generated map: the start and a fine ring of possible goals are
    // farther than the crash distance from everything.
    for name in ["simple-avoid", "nh-center"] {
        let cfg = ScenarioConfig::builtin(name).unwrap();
        for seed in 0..40 {
            let world = World::new(cfg.scene(seed).unwrap());
            let s = world.scene.start;
            assert!(world.clearance_exact(s, 0.0) > 3.0, "{name} seed {seed}: start too close to an obstacle");
            for i in 0..720 {
                let b = (i as f64 / 2.0).to_radians();
                let (sn, c) = b.sin_cos();
                let g = match world.scene.goal {
                    GoalSpec::Ring { radius, altitude } => DVec3::new(radius * c, radius * sn, altitude),
                    GoalSpec::SquareBoundary { half, altitude } => {
                        let k = half / c.abs().max(sn.abs());
                        DVec3::new(k * c, k * sn, altitude)
                    }
                    GoalSpec::Fixed { position } => position,
                };
                assert!(world.clearance_exact(g, 0.0) > 3.0, "{name} seed {seed}: goal {g:?} too close");
            }
        }
    }
}

#[test]
fn scene_files_round_trip_exactly() {
    let cfg = ScenarioConfig::builtin("nh-center").unwrap();
    let scene = cfg.scene(cfg.map.seed).unwrap();
    let tmp_dir = tempfile::tempdir().unwrap();
    let dir = tmp_dir.path().to_path_buf();
    let path = dir.join("map.json");
    file::save(&scene, &path).unwrap();
    let back = file::load(&path).unwrap();
    assert_eq!(back.obstacles.len(), scene.obstacles.len());
    for (a, b) in back.obstacles.iter().zip(&scene.obstacles) {
        // Yaw passes through degrees in the file: equal to rounding.
        match (a, b) {
            (Primitive::Box(x), Primitive::Box(y)) => {
                assert_eq!(x.center, y.center);
                assert!((x.yaw - y.yaw).abs() < 1e-12);
            }
            _ => assert_eq!(a, b),
        }
    }
    // A scenario from the file flies the same as the generated one.
    let from_file = ScenarioConfig::resolve(path.to_str().unwrap()).unwrap();
    let mut e1 = UavEnv::new(&from_file).unwrap();
    let mut e2 = UavEnv::new(&cfg).unwrap();
    assert_eq!(e1.reset(Some(9)), e2.reset(Some(9)));
}

#[test]
fn bad_scene_files_name_the_problem() {
    let tmp_dir = tempfile::tempdir().unwrap();
    let dir = tmp_dir.path().to_path_buf();
    let cfg = ScenarioConfig::builtin("simple-avoid").unwrap();
    let good = file::to_json(&cfg.scene(1).unwrap());
    let cases: Vec<(&str, String, &str)> = vec![
        ("truncated", good[..good.len() / 2].to_string(), "EOF"),
        ("unknown key", good.replacen("\"name\"", "\"nmae\"", 1), "unknown field `nmae`"),
        ("version", good.replacen("\"version\": 1", "\"version\": 9", 1), "version = 9"),
        (
            "no obstacles",
            {
                let mut s = cfg.scene(1).unwrap();
                s.obstacles.clear();
                file::to_json(&s)
            },
            "no obstacles",
        ),
        (
            "negative radius",
            {
                let mut s = cfg.scene(1).unwrap();
                s.obstacles[0] = Primitive::Cylinder(Cylinder {
                    center: DVec2::new(20.0, 0.0),
                    radius: -1.0,
                    z_min: 0.0,
                    z_max: 5.0,
                });
                file::to_json(&s)
            },
            "radius must be > 0",
        ),
        (
            "start outside",
            {
                let mut s = cfg.scene(1).unwrap();
                s.start = DVec3::new(500.0, 0.0, 5.0);
                file::to_json(&s)
            },
            "outside the workspace",
        ),
    ];
    for (what, text, needle) in cases {
        let path = dir.join(format!("{}.json", what.replace(' ', "_")));
        std::fs::write(&path, text).unwrap();
        let err = ScenarioConfig::resolve(path.to_str().unwrap())
            .and_then(|c| UavEnv::new(&c).map(|_| ()))
            .unwrap_err()
            .to_string();
        assert!(err.contains(needle), "{what}: `{err}` lacks `{needle}`");
        assert!(err.contains(path.to_str().unwrap()), "{what}: `{err}` does not name the file");
        assert!(!err.contains('\n'), "{what}: not one line: {err}");
    }
    // An obstacle over the start: rejected when the env is built.
    let mut s = cfg.scene(1).unwrap();
    s.obstacles.push(Primitive::Cylinder(Cylinder {
        center: DVec2::new(0.5, 0.0),
        radius: 0.3,
        z_min: 0.0,
        z_max: 10.0,
    }));
    let path = dir.join("covered.json");
    file::save(&s, &path).unwrap();
    let err = UavEnv::new(&ScenarioConfig::resolve(path.to_str().unwrap()).unwrap()).unwrap_err().to_string();
    assert!(err.contains("start") && err.contains("crash distance"), "{err}");
}

#[test]
fn presets_are_the_documented_defaults() {
    let sa = ScenarioConfig::builtin("simple-avoid").unwrap();
    assert_eq!((sa.task.max_steps, sa.task.dt, sa.task.accept_radius, sa.task.crash_distance), (600, 0.1, 2.0, 1.0));
    assert_eq!((sa.task.v_xy_max, sa.task.v_z_max, sa.task.yaw_rate_max_deg), (5.0, 2.0, 30.0));
    assert_eq!((sa.task.reward.c_g_total, sa.task.reward.c_o, sa.task.reward.c_psi_at_90deg), (50.0, 0.2, 0.5));
    assert_eq!((sa.task.reward.r_goal, sa.task.reward.r_col, sa.task.reward.r_out), (10.0, 20.0, 10.0));
    let nh = ScenarioConfig::builtin("nh-center").unwrap();
    assert_eq!((nh.task.reward.c_g_total, nh.task.reward.c_z), (500.0, 0.05));
    assert_eq!(
        (nh.camera.width, nh.camera.height, nh.camera.hfov_deg, nh.camera.range, nh.camera.bands),
        (90, 60, 90.0, 15.0, 5)
    );
    let e = UavEnv::new(&nh).unwrap();
    assert_eq!((e.spec().obs_dim, e.spec().act_dim), (10, 3));
    assert_eq!(UavEnv::new(&sa).unwrap().spec().obs_dim, 8);
}

#[test]
fn bad_scenario_values_name_field_value_and_what_is_allowed() {
    let base = include_str!("../../../configs/scenarios/nh-center.toml");
    let cases = [
        ("dt = 0.1", "dt = 0.0", "task.dt = 0"),
        ("dt = 0.1", "dt = nan", "task.dt = NaN"),
        ("max_steps = 600", "max_steps = 0", "task.max_steps = 0"),
        ("crash_distance = 1.0", "crash_distance = -1.0", "task.crash_distance = -1"),
        ("r_col = 20.0", "r_col = inf", "task.reward.r_col = inf"),
        ("bands = 5", "bands = 7", "multiple of bands"),
        ("mode = \"3d\"", "mode = \"4d\"", "unknown variant `4d`"),
        ("seed = 1", "seed = \"one\"", "invalid type"),
        ("randomize = false", "randomise = false", "unknown field `randomise`"),
    ];
    for (from, to, needle) in cases {
        assert!(base.contains(from), "{from}");
        let err = ScenarioConfig::from_toml_str(&base.replacen(from, to, 1), "test.toml").unwrap_err().to_string();
        assert!(err.contains(needle), "`{to}`: `{err}` lacks `{needle}`");
        assert!(!err.contains('\n'), "not one line: {err}");
    }
    let err = ScenarioConfig::resolve("simple-avoidd").unwrap_err().to_string();
    assert!(err.contains("simple-avoid, nh-center"), "{err}");
}

fn measure(name: &str, policy: &str) -> Summary {
    let cfg = ScenarioConfig::builtin(name).unwrap();
    let mut env = UavEnv::new(&cfg).unwrap();
    let mut p = heuristics::by_name(policy, &cfg).unwrap();
    Summary::of(
        &evaluate(&mut env, p.as_mut(), (0..50).map(|i| TEST_SEED_BASE + i), false, &Stop::new()).unwrap().unwrap(),
    )
}

#[test]
fn the_default_maps_are_hard_for_flying_straight() {
    let sa = measure("simple-avoid", "straight");
    assert!(sa.success_rate <= 0.40, "simple-avoid straight succeeds {}", sa.success_rate);
    let nh = measure("nh-center", "straight");
    assert!(nh.success_rate <= 0.20, "nh-center straight succeeds {}", nh.success_rate);
    let high = measure("nh-center", "straight-high");
    assert!(high.success_rate < 0.5, "nh-center straight-high succeeds {}", high.success_rate);
    // The obstacles are what stops them: collisions, not timeouts.
    assert!(sa.collision_rate >= 0.6 && nh.collision_rate >= 0.8 && high.collision_rate >= 0.5);
}
