"""`uavnav export --format onnx`, run by ONNX Runtime: the graph acts as our
policy on random observations and on a trained run's recorded test
episodes, for every actor body; the ONNX checker accepts it; the front end
(in the graph, and the NumPy reference `uavnav.front_end`) reads the
camera's image and the pose as the env does; and a run that keeps only
`model.safetensors` (as published runs do) evaluates and exports."""

import json
import shutil
import subprocess

import numpy as np
import onnx
import onnxruntime as ort
import pytest

import uavnav
from uavnav.envs import UavNavEnv
from uavnav.front_end import FrontEnd

# One method per actor: the MLP, DPCA, attention, scale and widened bodies
# under SAC's Gaussian actor, and TD3's deterministic actor.
METHODS = ["sac", "dpca-sac", "am-sac", "scale-sac", "wide-sac", "td3"]
SETS = ["train.learning_starts=500", "eval.every=1500", "eval.test_episodes=3", "eval.episodes=1"]
TOL = 1e-5


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    base = tmp_path_factory.mktemp("export")
    for m in METHODS:
        uavnav.train(method=m, scenario="nh-center", steps=1500, seed=2, out=base / m, set=SETS)
    return base


def export(uavnav_bin, run, out, *flags):
    res = subprocess.run([uavnav_bin, "export", str(run), "--out", str(out), *flags], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    return out


def session(path):
    return ort.InferenceSession(str(path), providers=["CPUExecutionProvider"])


@pytest.mark.parametrize("method", METHODS)
def test_the_graph_acts_as_our_policy(runs, uavnav_bin, tmp_path, method):
    path = export(uavnav_bin, runs / method, tmp_path / "p.onnx")
    model = onnx.load(str(path))
    onnx.checker.check_model(model, full_check=True)
    props = {p.key: p.value for p in model.metadata_props}
    assert props["uavnav.method"] == method and props["uavnav.scenario"] == "nh-center"
    assert [c["name"] for c in json.loads(props["uavnav.observation"])] == [
        "p1", "p2", "p3", "p4", "p5", "d_xy", "dz", "dpsi", "v_xy", "v_z"]
    interface = json.loads(props["uavnav.command_interface"])
    assert interface["trained_on"] == "kinematic" and interface["frame"].startswith("world ENU")
    policy, s = uavnav.load_policy(runs / method), session(path)
    obs = np.random.default_rng(3).uniform(-0.25, 1.25, size=(10_000, 10)).astype(np.float32)
    np.testing.assert_allclose(s.run(None, {"observation": obs})[0], policy(obs), rtol=0, atol=TOL)

    # The recorded test episodes: the graph's action at every step is the one recorded.
    env = UavNavEnv("nh-center")
    episodes = [json.loads(line) for line in (runs / method / "test_episodes.jsonl").read_text().splitlines()]
    steps = 0
    for ep in episodes:
        obs, _ = env.reset(seed=ep["seed"])
        for recorded in ep["steps"]["action"]:
            got = s.run(None, {"observation": obs[None]})[0][0]
            np.testing.assert_allclose(got, recorded, rtol=0, atol=TOL)
            obs, *_ = env.step(np.array(recorded, np.float32))
            steps += 1
    assert steps == sum(ep["length"] for ep in episodes) > 30


def test_physical_units_are_eq_36(runs, uavnav_bin, tmp_path):
    unit = session(export(uavnav_bin, runs / "sac", tmp_path / "a.onnx"))
    phys_path = export(uavnav_bin, runs / "sac", tmp_path / "b.onnx", "--physical-units")
    bounds = json.loads({p.key: p.value for p in onnx.load(str(phys_path)).metadata_props}["uavnav.action"])
    assert [(b["name"], b["unit"]) for b in bounds] == [("v_xy", "m/s"), ("v_z", "m/s"), ("omega", "rad/s")]
    obs = np.random.default_rng(4).uniform(0, 1, size=(1000, 10)).astype(np.float32)
    a = unit.run(None, {"observation": obs})[0]
    lo, hi = np.array([b["low"] for b in bounds]), np.array([b["high"] for b in bounds])
    want = lo + 0.5 * (a + 1.0) * (hi - lo)
    np.testing.assert_allclose(session(phys_path).run(None, {"observation": obs})[0], want, rtol=1e-6, atol=1e-6)
    # nh-center.toml: 5 m/s, 2 m/s, 30 deg/s.
    np.testing.assert_allclose(hi, [5.0, 2.0, np.radians(30.0)])


@pytest.mark.parametrize("options", [{}, {"camera_rows": "above_horizon"}])
def test_the_front_end_reads_the_image_and_pose_as_the_env_does(runs, uavnav_bin, tmp_path, options):
    run = runs / "dpca-sac"
    if options:
        # The same policy flown with the cropped camera: export it from a copy whose config says so.
        run = tmp_path / "cropped"
        shutil.copytree(runs / "dpca-sac", run)
        cfg = (run / "config.toml").read_text()
        (run / "config.toml").write_text(cfg.replace("[env]\n", '[env]\ncamera_rows = "above_horizon"\n'))
        assert 'camera_rows = "above_horizon"' in (run / "config.toml").read_text()
    path = export(uavnav_bin, run, tmp_path / "f.onnx", "--front-end")
    s = session(path)
    assert [i.name for i in s.get_inputs()] == ["depth", "position", "yaw", "goal", "start_distance", "velocity_command"]
    reference = FrontEnd.from_metadata(s.get_modelmeta().custom_metadata_map)
    policy = uavnav.load_policy(run)
    env = UavNavEnv("nh-center", **options)
    n = 0
    for seed in (11, 12, 13):
        obs, _ = env.reset(seed=seed)
        rng = np.random.default_rng(seed)
        for _ in range(80):
            t, depth = env.telemetry(), env.depth_image()
            d0 = np.hypot(t["goal"][0] - t["start"][0], t["goal"][1] - t["start"][1])
            feeds = {
                "depth": depth[None].astype(np.float32),
                "position": np.array([t["position"]], np.float32),
                "yaw": np.array([[t["yaw"]]], np.float32),
                "goal": np.array([t["goal"]], np.float32),
                "start_distance": np.array([[d0]], np.float32),
                "velocity_command": np.array([t["command"][:2]], np.float32),
            }
            got_obs, got_act = (x[0] for x in s.run(None, feeds))
            np.testing.assert_allclose(got_obs, obs, rtol=0, atol=TOL)
            ref = reference.observation(depth, t["position"], t["yaw"], t["goal"], d0, t["command"][:2])
            np.testing.assert_allclose(ref, obs, rtol=0, atol=1e-6)
            np.testing.assert_allclose(got_act, policy(obs), rtol=0, atol=1e-4)
            n += 1
            # Random actions: the image and the pose cover more than the policy's path.
            obs, _, term, trunc, _ = env.step(rng.uniform(-1, 1, 3).astype(np.float32))
            if term or trunc:
                break
    assert n > 100


def test_a_run_with_only_its_model_evaluates_and_exports(runs, uavnav_bin, tmp_path):
    run = tmp_path / "published"
    shutil.copytree(runs / "sac", run)
    shutil.rmtree(run / "checkpoint")
    res = subprocess.run([uavnav_bin, "eval", str(run), "--episodes", "3"], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    assert res.stdout.splitlines()[0] == f"policy from model {run / 'model.safetensors'}"
    # The model is the final networks: the test episodes fly again as recorded.
    summary = json.loads((run / "test.json").read_text())["summary"]
    res = subprocess.run([uavnav_bin, "eval", str(run), "--episodes", "3", "--json"], capture_output=True, text=True)
    assert json.loads(res.stdout) == summary
    export(uavnav_bin, run, tmp_path / "p.onnx")
    (run / "model.safetensors").unlink()
    res = subprocess.run([uavnav_bin, "eval", str(run)], capture_output=True, text=True)
    assert res.returncode == 2 and "no complete checkpoint and no model.safetensors" in res.stderr


def test_the_sb3_name_map():
    """Our Linear layer i is SB3's nn.Sequential module 2i (the activations
    count); names without a layer number are the same. The export itself is
    tested with SB3 in tests/interop (scripts/test-interop)."""
    from uavnav.sb3 import sb3_name

    assert sb3_name("actor.latent_pi.1.weight") == "actor.latent_pi.2.weight"
    assert sb3_name("actor.mu.weight") == "actor.mu.weight"
    assert sb3_name("actor.mu.3.bias") == "actor.mu.6.bias"
    assert sb3_name("critic_target.qf1.2.weight") == "critic_target.qf1.4.weight"
    assert sb3_name("log_ent_coef") == "log_ent_coef"


def test_sb3_export_refuses_a_dpca_actor_before_anything(runs, tmp_path):
    with pytest.raises(ValueError, match=r"'dpca-sac' has a 'dpca' actor body.*--format onnx"):
        uavnav.export_sb3(runs / "dpca-sac", tmp_path / "model.zip")
    assert not (tmp_path / "model.zip").exists()


def test_an_image_policy_exports_and_acts_as_ours(tmp_path, uavnav_bin):
    """A policy on the 12 x 16 depth image (issue 36): the exported graph
    (Conv, MaxPool-free small encoder, GlobalAveragePool, Concat) passes
    the ONNX checker and, under ONNX Runtime, acts as our policy on random
    images and along the run's recorded test episodes."""
    run = tmp_path / "image"
    uavnav.train(method="sac", scenario="nh-center", steps=1500, seed=2, out=run,
                 set=SETS + ['env.observation="image"'])
    path = export(uavnav_bin, run, tmp_path / "image.onnx")
    model = onnx.load(str(path))
    onnx.checker.check_model(model, full_check=True)
    ops = {n.op_type for n in model.graph.node}
    assert {"Conv", "Relu", "GlobalAveragePool", "Concat"} <= ops, ops
    props = {p.key: p.value for p in model.metadata_props}
    names = [c["name"] for c in json.loads(props["uavnav.observation"])]
    assert names[0] == "d_r0_c0" and names[191] == "d_r11_c15" and len(names) == 192 + 5
    policy, s = uavnav.load_policy(run), session(path)
    rng = np.random.default_rng(5)
    obs = np.concatenate([rng.integers(0, 256, size=(2000, 192)) / 255.0, rng.uniform(0, 1, size=(2000, 5))], axis=1)
    obs = obs.astype(np.float32)
    np.testing.assert_allclose(s.run(None, {"observation": obs})[0], policy(obs), rtol=0, atol=TOL)
    env = UavNavEnv("nh-center", observation="image")
    # The NumPy front end (a flight stack's): the image's pixel minima per
    # cell, never nearer than the simulator's exact ones; the rest the same.
    front = FrontEnd.from_metadata(props)
    episodes = [json.loads(line) for line in (run / "test_episodes.jsonl").read_text().splitlines()]
    steps = 0
    for ep in episodes:
        obs, _ = env.reset(seed=ep["seed"])
        assert obs.shape == (197,)
        for recorded in ep["steps"]["action"]:
            t = env.telemetry()
            d0 = np.hypot(t["goal"][0] - t["start"][0], t["goal"][1] - t["start"][1])
            ref = front.observation(env.depth_image(), t["position"], t["yaw"], t["goal"], d0, t["command"][:2])
            assert np.all(ref[:192] >= obs[:192] - 1e-6)
            np.testing.assert_allclose(ref[192:], obs[192:], rtol=0, atol=1e-6)
            np.testing.assert_allclose(s.run(None, {"observation": obs[None]})[0][0], recorded, rtol=0, atol=TOL)
            obs, *_ = env.step(np.array(recorded, np.float32))
            steps += 1
    assert steps == sum(ep["length"] for ep in episodes) > 30
