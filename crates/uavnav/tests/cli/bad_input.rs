//! Bad input through the real binary: every case exits with code 2 and one
//! line that names the field or file, its value, and what is allowed, and no
//! run directory is left behind.

use super::common::{uavnav, uavnav_owned};

#[test]
fn every_bad_input_is_one_clear_line_and_exit_code_2() {
    let tmp_dir = tempfile::tempdir().unwrap();
    let d = tmp_dir.path().to_path_buf();
    let p = |n: &str| d.join(n).to_str().unwrap().to_string();
    // A published study (in the repository) and one of its runs, read only.
    let study_dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/results/main-3d").to_string();
    let published = format!("{study_dir}/sac/seed0");
    let ros2_node = |flags: &[&str]| -> Vec<String> {
        ["ros2", "node", published.as_str()].iter().chain(flags).map(|s| s.to_string()).collect()
    };
    std::fs::write(d.join("lr0.toml"), "[train]\nlr = 0.0\n").unwrap();
    std::fs::write(d.join("junk.toml"), "this is not toml").unwrap();
    std::fs::write(d.join("trunc.json"), "{\"version\":1").unwrap();
    std::fs::write(d.join("partial.toml"), "name=\"x\"\n[map]\ngenerator=\"simple-avoid\"\n").unwrap();
    // Studies whose declared analysis names something that is not there.
    let study = "name = \"s\"\nscenario = \"simple-avoid\"\nmethods = [\"sac\", \"per-sac\"]\nproposed = \"per-sac\"\nseeds = 1\nsteps = 500\n";
    std::fs::write(d.join("bad_reference.toml"), format!("{study}reference = \"td3\"\n")).unwrap();
    std::fs::write(d.join("bad_primary.toml"), format!("{study}primary = \"best\"\n")).unwrap();
    // Confirmatory studies: too few seeds, then enough but no margin.
    std::fs::write(d.join("thin_confirmatory.toml"), format!("{study}confirmatory = true\n")).unwrap();
    std::fs::write(
        d.join("marginless_confirmatory.toml"),
        format!("{study}confirmatory = true\n").replace("seeds = 1", "seeds = 20"),
    )
    .unwrap();
    std::fs::write(
        d.join("confirmatory.toml"),
        format!("{study}confirmatory = true\n[equivalence]\nmargins = {{ success_rate = 0.1 }}\n")
            .replace("seeds = 1", "seeds = 20"),
    )
    .unwrap();
    let factor = "[[grid.factor]]\nname = \"kappa\"\nkey = \"per.kappa\"\nlevels = [0.6, 0.8]\n";
    std::fs::write(d.join("bad_grid_default.toml"), format!("{study}[grid]\n{factor}default = 0.7\n")).unwrap();
    std::fs::write(
        d.join("bad_grid_key.toml"),
        format!("{study}[grid]\n{factor}default = 0.6\n").replace("per.kappa", "per.kapa").replace("500", "5000"),
    )
    .unwrap();
    // Scene files: the built-in map saved, then broken one way each.
    let base = d.join("base.json");
    let saved = uavnav(&["scene", "save", "simple-avoid", "--out", base.to_str().unwrap()]);
    assert!(saved.status.success());
    let scene: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&base).unwrap()).unwrap();
    let broken = |name: &str, edit: &dyn Fn(&mut serde_json::Value)| -> String {
        let mut v = scene.clone();
        edit(&mut v["scene"]);
        std::fs::write(d.join(name), serde_json::to_string(&v).unwrap()).unwrap();
        p(name)
    };
    let pillar = |x: f64, y: f64| serde_json::json!({"type": "cylinder", "center": [x, y], "radius": 2.0, "z_min": 0.0, "z_max": 20.0});
    let empty = broken("empty.json", &|s| s["obstacles"] = serde_json::json!([]));
    let on_start = broken("on_start.json", &|s| s["obstacles"].as_array_mut().unwrap().push(pillar(0.5, 0.0)));
    let on_goal = broken("on_goal.json", &|s| {
        s["goal"] = serde_json::json!({"type": "fixed", "position": [40.0, 40.0, 5.0]});
        s["obstacles"].as_array_mut().unwrap().push(pillar(40.0, 40.0));
    });
    let outside = broken("outside.json", &|s| s["start"] = serde_json::json!([500.0, 0.0, 5.0]));
    let neg_radius = broken("neg_radius.json", &|s| s["obstacles"][1]["radius"] = serde_json::json!(-1.0));
    let zero_ws = broken("zero_ws.json", &|s| s["workspace"]["x"] = serde_json::json!([10.0, 10.0]));
    // Found by the scene fuzzer: a workspace this large once overflowed the obstacle grid.
    let vast = broken("vast.json", &|s| s["workspace"]["y"] = serde_json::json!([-20.0, 2.0e33]));
    let extra_key = broken("extra_key.json", &|s| s["colour"] = serde_json::json!("red"));
    let fast_mover = broken("fast_mover.json", &|s| {
        s["movers"] = serde_json::json!([{
            "shape": { "type": "sphere", "center": [20.0, 0.0, 5.0], "radius": 0.4 },
            "path": { "type": "orbit", "center": [10.0, 0.0], "speed": 120.0 }
        }])
    });
    // Scenarios flown in AirSim: nh-center's preset with an [airsim] table.
    let preset =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../configs/scenarios/nh-center.toml"));
    let airsim = |name: &str, table: &str| -> String {
        std::fs::write(d.join(name), format!("{}\n[airsim]\n{table}\n", preset.as_ref().unwrap())).unwrap();
        p(name)
    };
    let port0 = airsim("port0.toml", "port = 0");
    let closed = airsim("closed.toml", "port = 1");
    let fly = airsim("fly.toml", "motion = \"fly\"");
    let huge = d.join("huge.json");
    std::fs::write(&huge, std::fs::read_to_string(&base).unwrap().replacen("60.0", "1e999", 1)).unwrap();
    let out = p("run");
    let train = |extra: &[&str]| -> Vec<String> {
        let mut v: Vec<String> = ["train", "--method", "sac", "--scenario", "simple-avoid", "--out", &out]
            .iter()
            .map(|s| s.to_string())
            .collect();
        v.extend(extra.iter().map(|s| s.to_string()));
        v
    };
    let set = |kv: &str| train(&["--set", kv]);
    let on_scene = |scene: &str| -> Vec<String> {
        ["train", "--method", "sac", "--scenario", scene, "--out", &out].iter().map(|s| s.to_string()).collect()
    };
    let cases: Vec<(Vec<String>, &str)> = vec![
        (
            vec![
                "train".into(),
                "--method".into(),
                "nope".into(),
                "--scenario".into(),
                "simple-avoid".into(),
                "--out".into(),
                out.clone(),
            ],
            "unknown method `nope`: allowed are sac,",
        ),
        (
            vec![
                "train".into(),
                "--method".into(),
                "sac".into(),
                "--scenario".into(),
                "nowhere".into(),
                "--out".into(),
                out.clone(),
            ],
            "unknown scenario `nowhere`: allowed are simple-avoid, nh-center, simple-avoid-dynamic, nh-center-dynamic, nh-center-thin, pendulum",
        ),
        (train(&["--steps", "0"]), "train.steps = 0 is not allowed: expected a whole number > 0"),
        (set("train.lr=-1"), "train.lr = -1 is not allowed: expected a finite number > 0"),
        (set("train.lr=0"), "train.lr = 0 is not allowed"),
        (set("train.lr=nan"), "train.lr = NaN is not allowed"),
        (set("train.lr=inf"), "train.lr = inf is not allowed"),
        (set("train.batch_size=0"), "train.batch_size = 0"),
        (set("train.batch_size=60000"), "expected at most train.buffer_size (50000)"),
        // Settings that size memory or work are bounded, the range named.
        (
            train(&["--set", "train.buffer_size=200000", "--set", "train.batch_size=100000"]),
            "train.batch_size = 100000 is not allowed: expected a whole number in [1, 65536]",
        ),
        (
            set("train.gradient_steps=1000000000"),
            "train.gradient_steps = 1000000000 is not allowed: expected a whole number in [1, 1000]",
        ),
        (set("eval.episodes=1000000000"), "eval.episodes = 1000000000 is not allowed: expected a whole number in [1, 10000]"),
        (
            set("eval.test_episodes=1000000000"),
            "eval.test_episodes = 1000000000 is not allowed: expected a whole number in [1, 10000]",
        ),
        (set("train.steps=10000000000"), "train.steps = 10000000000 is not allowed: expected a whole number in [1, 1000000000]"),
        (set("train.hidden=[64, 100000]"), "train.hidden = [64, 100000] is not allowed: expected a list of 1 to 16"),
        (
            set("env.obs_latency=1000000000"),
            "imperfections.obs_latency = 1000000000 is not allowed: expected a whole number of steps in [0, 1000]",
        ),
        (
            vec![
                "eval".into(),
                "--policy".into(),
                "apf".into(),
                "--scenario".into(),
                "simple-avoid".into(),
                "--episodes".into(),
                "1000000000".into(),
            ],
            "--episodes = 1000000000 is not allowed: expected a whole number in [1, 10000]",
        ),
        (set("train.learning_starts=999999"), "expected less than train.steps (200000)"),
        (set("train.learning_starts=10"), "at least train.batch_size (128)"),
        (set("train.gamma=0"), "train.gamma = 0 is not allowed: expected a number in (0, 1]"),
        (set("train.gamma=1.01"), "train.gamma = 1.01"),
        (set("train.tau=2"), "train.tau = 2"),
        (set("train.hidden=[0]"), "train.hidden = [0]"),
        (set("train.hidden=[]"), "train.hidden = []"),
        (set("train.steps=-5"), "integer `-5`, expected u64 in `train.steps`"),
        (set("train.lr=\"fast\""), "invalid type"),
        (set("nonsense"), "--set nonsense: expected key=value"),
        (set("train.bogus=1"), "unknown field `bogus`"),
        (set("replay=fifo"), "unknown variant `fifo`, expected `uniform` or `per`"),
        (set("actor_body=cnn"), "unknown variant `cnn`"),
        (set("eval.every=0"), "eval.every = 0"),
        (set("eval.test_episodes=0"), "eval.test_episodes = 0"),
        (set("per.beta0=2"), "per.beta0 = 2 is not allowed: expected a number in [0, 1]"),
        // A key of the flat layout before sections is still read, at its new place.
        (set("train.per_beta0=2"), "per.beta0 = 2 is not allowed: expected a number in [0, 1]"),
        (set("td3.action_noise=-0.1"), "td3.action_noise = -0.1"),
        (set("dpca.hidden=0"), "dpca.hidden = 0 is not allowed"),
        (set("env.wind=3"), "unknown field `wind`"),
        (set("env.movers=5000"), "map.movers = 5000 is not allowed: expected at most 1000"),
        (set("arf.k.goal=0.5"), "k_g < 0"),
        (set("arf.k.obstacle=-1"), "k_o"),
        (train(&["--config", &p("lr0.toml")]), "train.lr = 0 is not allowed"),
        (train(&["--config", &p("junk.toml")]), "junk.toml"),
        (train(&["--config", &p("missing.toml")]), "missing.toml: cannot read"),
        (
            vec![
                "train".into(),
                "--method".into(),
                "sac".into(),
                "--scenario".into(),
                p("trunc.json"),
                "--out".into(),
                out.clone(),
            ],
            "trunc.json: EOF while parsing",
        ),
        (
            vec![
                "train".into(),
                "--method".into(),
                "sac".into(),
                "--scenario".into(),
                p("partial.toml"),
                "--out".into(),
                out.clone(),
            ],
            "missing field `task`",
        ),
        (on_scene(&empty), "empty.json"),
        (on_scene(&empty), "no obstacles"),
        (on_scene(&on_start), "start"),
        (on_scene(&on_start), "crash distance"),
        (on_scene(&on_goal), "no goal of"),
        (on_scene(&outside), "outside the workspace"),
        (on_scene(&neg_radius), "radius must be > 0"),
        (on_scene(&zero_ws), "workspace"),
        (on_scene(&extra_key), "unknown field `colour`"),
        (on_scene(&vast), "at most 10000 m apart"),
        (on_scene(&fast_mover), "movers[0]: path speed must be finite with |speed| <= 50 m/s, got 120"),
        (on_scene(huge.to_str().unwrap()), "huge.json"),
        (set("train.gradient_steps=0"), "train.gradient_steps = 0"),
        (set("train.buffer_size=-1"), "train.buffer_size"),
        (set("train.tau=nan"), "train.tau = NaN is not allowed"),
        (set("sac.initial_alpha=-inf"), "sac.initial_alpha = -inf is not allowed"),
        (vec!["eval".into(), p("no-such-run")], "no-such-run/config.toml: cannot read"),
        (vec!["resume".into(), p("no-such-run")], "no-such-run/config.toml: cannot read"),
        (vec!["export".into(), p("no-such-run"), "--out".into(), p("x.onnx")], "no-such-run/config.toml: cannot read"),
        (vec!["view".into(), p("no-such-run"), "--out".into(), p("x.html")], "no-such-run/config.toml: cannot read"),
        (vec!["airsim-server".into(), "--scenario".into(), "nope".into()], "unknown scenario `nope`: allowed are"),
        (on_scene(&port0), "airsim.port = 0 is not allowed: expected a port in 1..=65535"),
        (on_scene(&closed), "cannot reach the AirSim server at 127.0.0.1:1"),
        (on_scene(&fly), "unknown variant `fly`, expected `teleport` or `velocity`"),
        (
            [on_scene(&closed), vec!["--set".into(), "env.wind_mean=[1.0, 0.0, 0.0]".into()]].concat(),
            "imperfections = set is not allowed: expected none with [airsim]",
        ),
        (vec!["airsim-server".into(), "--bind".into(), "no.such.host.invalid".into()], "cannot listen on no.such.host.invalid:41451"),
        (vec!["airsim-server".into(), "--max-images".into(), "0".into()], "--max-images = 0 is not allowed: expected at least 1"),
        (vec!["ros2".into(), "node".into(), "/nonexistent".into()], "/nonexistent/config.toml: cannot read"),
        (ros2_node(&["--max-age", "0"]), "--max-age = 0 is not allowed: expected seconds > 0"),
        (ros2_node(&["--period=-1"]), "--period = -1 is not allowed: expected seconds in [0, 10]"),
        (ros2_node(&["--domain-id", "300"]), "--domain-id = 300 is not allowed: expected 0 to 232"),
        (vec!["airsim-server".into(), "--max-request-bytes".into(), "10".into()], "--max-request-bytes = 10 is not allowed: expected at least 1024"),
        (
            vec!["view".into(), published.clone(), "--episodes".into(), "3,50".into(), "--out".into(), p("x.html")],
            "--episodes 50: ",
        ),
        (
            vec!["view".into(), published.clone(), "--episodes".into(), "1,x".into(), "--out".into(), p("x.html")],
            "--episodes 1,x: expected test episode indices such as 1,5,9, or `all`",
        ),
        (
            vec!["view".into(), published.clone(), "--seeds".into(), "1".into(), "--out".into(), p("x.html")],
            "--methods and --seeds choose within a study directory",
        ),
        (
            vec!["view".into(), study_dir.clone(), "--methods".into(), "sac,foo".into(), "--out".into(), p("x.html")],
            "--methods foo: the study has no such method or arm; it has ddpg, td3, sac, am-sac, dpca-arf-per-sac",
        ),
        (vec!["eval".into(), "--policy".into(), "apf".into()], "--policy needs --scenario"),
        (vec!["bench".into(), "train".into(), "--method".into(), "nope".into()], "unknown method `nope`"),
        (
            vec!["experiment".into(), p("bad_reference.toml"), "--out".into(), out.clone()],
            "reference = td3 is not allowed: expected one of the study's methods (sac, per-sac)",
        ),
        (
            vec!["experiment".into(), p("bad_primary.toml"), "--out".into(), out.clone()],
            "primary = best is not allowed: expected one of success_rate, collision_rate",
        ),
        (
            vec!["experiment".into(), p("thin_confirmatory.toml"), "--out".into(), out.clone()],
            "seeds = 1 is not allowed in a confirmatory study: expected at least 20",
        ),
        (
            vec!["experiment".into(), p("marginless_confirmatory.toml"), "--out".into(), out.clone()],
            "a confirmatory study needs a margin on its primary metric: expected [equivalence] margins = { success_rate = ... }",
        ),
        (
            vec!["experiment".into(), p("confirmatory.toml"), "--out".into(), out.clone(), "--seeds".into(), "10".into()],
            "--seeds 10: seeds = 10 is not allowed in a confirmatory study: expected at least 20",
        ),
        (
            vec!["experiment".into(), p("bad_grid_default.toml"), "--out".into(), out.clone()],
            "grid factor kappa: default = 0.7 is not allowed: expected one of its levels",
        ),
        (
            vec!["experiment".into(), p("bad_grid_key.toml"), "--out".into(), out.clone()],
            "arm sac@kappa=0.8: configuration: unknown field `kapa`",
        ),
        (set("arf.scale=0"), "arf.scale = 0 is not allowed: expected a finite number > 0"),
        (set("env.vehicle=\"rocket\""), "unknown variant `rocket`, expected one of `kinematic`, `quadrotor`, `betaflight`"),
        (
            set("env.vehicle=\"betaflight\""),
            "env.vehicle = betaflight is not allowed: expected kinematic or quadrotor to train (Betaflight flies evaluations only",
        ),
        (set("env.airframe=\"s500\""), "vehicle.kind = kinematic is not allowed"),
        (set("env.camera_mount=\"body\""), "vehicle.kind = kinematic is not allowed"),
        (
            train(&["--set", "env.vehicle=\"quadrotor\"", "--set", "env.camera_mount=\"tilted\""]),
            "unknown variant `tilted`, expected `gimballed` or `body`",
        ),
        (
            train(&["--set", "env.vehicle=\"quadrotor\"", "--set", "env.airframe=\"blimp\""]),
            "unknown airframe `blimp`: allowed are s500, crazyflie, fpv5, or a path to an airframe .toml",
        ),
        (
            train(&["--set", "env.vehicle=\"quadrotor\"", "--set", "env.physics_hz=50"]),
            "vehicle.physics_hz = 50 is not allowed: expected a rate in [500, 10000] Hz",
        ),
        // Past its bound; then within it but refused before anything is
        // allocated or written (1e9 transitions: about 100 GB).
        (set("train.buffer_size=10000000000"), "train.buffer_size = 10000000000 is not allowed: expected a whole number in [1, 1000000000]"),
        (set("train.buffer_size=1000000000"), "not enough memory: this run (1000000000 transitions of replay, 50 recorded test episodes) needs"),
        (
            vec![
                "experiment".into(),
                "main-3d".into(),
                "--out".into(),
                out.clone(),
                "--set".into(),
                "train.buffer_size=1000000000".into(),
            ],
            "not enough memory: 2 × the largest run of main-3d at once needs",
        ),
        (set("env.camera_rows=\"below\""), "unknown variant `below`, expected `all` or `above_horizon`"),
        (set("env.observation=\"pixels\""), "unknown variant `pixels`, expected one of `bands`, `grid`, `image`"),
        (set("env.cells=[0,5]"), "cells = [0, 5]: a grid or an image needs 1 to 60 rows (the rows read) and 1 to 90 columns (the width)"),
        (
            train(&["--set", "env.observation=\"grid\"", "--set", "env.cells=[5,91]"]),
            "cells = [5, 91]: a grid or an image needs 1 to 60 rows",
        ),
        (
            train(&["--set", "env.observation=\"image\"", "--set", "env.cells=[12,0]"]),
            "cells = [12, 0]: a grid or an image needs 1 to 60 rows",
        ),
        // An encoder that does not fit its image: cnn_gap's third pooling on a 3 × 4 image.
        (
            train(&["--set", "env.observation=\"image\"", "--set", "env.cells=[3,4]", "--set", "encoder.layout=\"cnn_gap\""]),
            "is not allowed: expected an encoder that fits the 3×4 image (stage 3 (MaxPool { k: 2 }) does not fit its 16×1×2 input)",
        ),
        (set("env.poles=10"), "map.poles = 10 is not allowed: expected 0 unless map.generator = \"nh-center\""),
        (set("encoder.layout=\"resnet\""), "unknown variant `resnet`, expected `small` or `cnn_gap`"),
        (
            train(&["--set", "env.observation=\"image\"", "--set", "encoder.stages=[{op = \"conv\", channels = 8, kernel = 3, stride = 1, padding = 1}]"]),
            "expected an encoder that fits the 12×16 image (the encoder does not end in `gap` or `flatten`)",
        ),
        (
            train(&["--set", "env.observation=\"image\"", "--set", "encoder.stages=[{op = \"conv\", channels = 100000, kernel = 3, stride = 1, padding = 1}, {op = \"gap\"}]"]),
            "(stage 0 (Conv { channels: 100000, kernel: 3, stride: 1, padding: 1 }) is out of bounds: channels from 1 to 4096",
        ),
        (
            train(&["--set", "env.observation=\"image\"", "--set", "env.depth_noise_a=0.05"]),
            "imperfections.depth_noise_a = set is not allowed: expected unset with camera.observation = image",
        ),
        (
            train(&["--set", "env.observation=\"grid\"", "--set", "env.depth_noise_a=0.05"]),
            "imperfections.depth_noise_a = set is not allowed: expected unset with camera.observation = grid",
        ),
        (set("env.wind_speed=3.0"), "unknown field `wind_speed`, expected one of `reward_form`"),
        (set("env.dt_jitter=1.5"), "imperfections.dt_jitter = 1.5 is not allowed: expected a number in [0, 1)"),
        (
            vec![
                "train".into(),
                "--method".into(),
                "sac".into(),
                "--scenario".into(),
                "pendulum".into(),
                "--out".into(),
                out.clone(),
                "--set".into(),
                "env.success=\"3d\"".into(),
                "--set".into(),
                "train.steps=5000".into(),
            ],
            "success = \"3d\" is not allowed: expected no env options for pendulum",
        ),
    ];
    assert!(cases.len() >= 30);
    for (args, needle) in cases {
        let o = uavnav_owned(&args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: `{err}` lacks `{needle}`");
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: not one line: {err}");
        assert!(!err.contains("panicked") && !err.contains("RUST_BACKTRACE"), "{err}");
        assert!(!d.join("run").join("config.toml").exists(), "{args:?} left a run behind");
        assert!(!d.join("x.onnx").exists(), "{args:?} wrote a model");
        assert!(!d.join("x.html").exists(), "{args:?} wrote a page");
    }
}
