"""Our trainer and envs flying in an AirSim server (the `[airsim]` backend),
and an env written the way the paper's code base writes its AirSim env, both
against `uavnav airsim-server`, compared with our native env on the same
episode seeds."""

import json
import math
import subprocess

import airsim
import numpy as np

from conftest import ROOT, uavnav_binary

RANGE, BANDS = 15.0, 5  # nh-center's camera


def airsim_scenario(tmp_path, port, **table):
    """nh-center's preset with an [airsim] table naming the server."""
    text = (ROOT / "configs" / "scenarios" / "nh-center.toml").read_text()
    lines = [f"port = {port}"] + [f'{k} = "{v}"' for k, v in table.items()]
    path = tmp_path / "airsim-nh-center.toml"
    path.write_text(text + "\n[airsim]\n" + "\n".join(lines) + "\n")
    return str(path)


class PaperStyleEnv:
    """The paper's code base's AirSim env, in outline: its own kinematics
    (Eq. 17), the vehicle teleported by `simSetVehiclePose`, the depth from
    `simGetImages` DepthVis (8 bits, 255 at the range), crashes from
    `simGetCollisionInfo`. The goal is given (our env draws it)."""

    def __init__(self, port, dt=0.1, v_xy=5.0, v_z=2.0, w=math.radians(30.0)):
        self.c = airsim.MultirotorClient(port=port)
        self.c.confirmConnection()
        self.c.enableApiControl(True)
        self.dt, self.v_xy, self.v_z, self.w = dt, v_xy, v_z, w

    def teleport(self, ignore):
        x, y, z = self.pos
        pose = airsim.Pose(airsim.Vector3r(x, -y, -z), airsim.to_quaternion(0, 0, -self.yaw))
        self.c.simSetVehiclePose(pose, ignore)

    def risks(self):
        (r,) = self.c.simGetImages([airsim.ImageRequest("0", airsim.ImageType.DepthVis, False, False)])
        img = np.frombuffer(r.image_data_uint8, dtype=np.uint8).reshape(r.height, r.width, 3)[:, :, 0]
        depth = img.astype(np.float64) / 255.0 * RANGE
        return 1.0 - depth.reshape(r.height, BANDS, r.width // BANDS).min(axis=(0, 2)) / RANGE

    def reset(self, start, yaw):
        self.pos, self.yaw = np.array(start, dtype=np.float64), yaw
        self.teleport(True)
        return self.risks()

    def step(self, a):
        v = (a[0] + 1) / 2 * self.v_xy
        vz, w = a[1] * self.v_z, a[2] * self.w
        self.pos = self.pos + self.dt * np.array([v * math.cos(self.yaw), v * math.sin(self.yaw), vz])
        self.yaw = math.remainder(self.yaw + w * self.dt, math.tau)
        self.teleport(False)
        return self.risks(), self.c.simGetCollisionInfo().has_collided


def test_a_paper_style_airsim_env_sees_what_our_env_sees(server):
    from uavnav.envs import UavNavEnv

    env, paper = UavNavEnv("nh-center"), PaperStyleEnv(server)
    rng = np.random.default_rng(7)
    crashes, steps = 0, 0
    for seed in range(1_000_000, 1_000_006):
        obs, _ = env.reset(seed=seed)
        t = env.unwrapped.telemetry()
        risks = paper.reset(t["position"], t["yaw"])
        np.testing.assert_allclose(risks, obs[:BANDS], atol=0.5 / 255 + 1e-9)
        while True:
            a = rng.uniform(-1, 1, 3).astype(np.float32)
            a[0] = abs(a[0])
            obs, _, term, trunc, info = env.step(a)
            risks, crashed = paper.step(a.astype(np.float64))
            steps += 1
            t = env.unwrapped.telemetry()
            np.testing.assert_allclose(paper.pos, t["position"], atol=1e-6)
            np.testing.assert_allclose(np.clip(risks, 0, 1), obs[:BANDS], atol=0.5 / 255 + 1e-9)
            assert crashed == (info["outcome"] == "collision"), (seed, steps, info["outcome"])
            crashes += crashed
            if term or trunc:
                break
    assert crashes >= 1 and steps > 50, (crashes, steps)


def test_the_gymnasium_env_flies_in_airsim_as_natively(server, tmp_path):
    """`UavNavEnv(scenario)` with an [airsim] table: the native episode, to
    1e-4 m and in risk, with the same actions."""
    from uavnav.envs import UavNavEnv

    native, remote = UavNavEnv("nh-center"), UavNavEnv(airsim_scenario(tmp_path, server))
    rng = np.random.default_rng(3)
    for seed in [5, 6, 7]:
        o1, _ = native.reset(seed=seed)
        o2, _ = remote.reset(seed=seed)
        np.testing.assert_allclose(o1, o2, atol=1e-4)
        done = False
        while not done:
            a = rng.uniform(-1, 1, 3).astype(np.float32)
            o1, r1, t1, u1, i1 = native.step(a)
            o2, r2, t2, u2, i2 = remote.step(a)
            np.testing.assert_allclose(o1, o2, atol=1e-4)
            np.testing.assert_allclose(native.unwrapped.telemetry()["position"],
                                       remote.unwrapped.telemetry()["position"], atol=1e-4)
            assert (t1, u1, i1["outcome"]) == (t2, u2, i2["outcome"])
            assert abs(r1 - r2) < 1e-3
            done = t1 or u1


def uavnav(*args):
    out = subprocess.run([uavnav_binary(), *args], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    return out


def episodes(path):
    return [json.loads(line) for line in path.read_text().splitlines()]


def test_uavnav_train_and_eval_run_against_the_server(server, tmp_path):
    """`uavnav train` on the AirSim scenario trains and tests through the
    server; `uavnav eval --scenario` of that run flies its test episodes in
    AirSim as in our simulator."""
    scenario = airsim_scenario(tmp_path, server)
    run = tmp_path / "run"
    sets = ["train.learning_starts=200", "eval.every=400", "eval.episodes=1", "eval.test_episodes=3"]
    uavnav("train", "--method", "sac", "--scenario", scenario, "--steps", "600", "--out", str(run),
           *[x for s in sets for x in ("--set", s)])
    assert len(episodes(run / "test_episodes.jsonl")) == 3
    assert any(json.loads(line)["step"] == 400 for line in (run / "evals.jsonl").read_text().splitlines())

    uavnav("eval", str(run), "--scenario", "nh-center", "--episodes", "4", "--name", "native")
    uavnav("eval", str(run), "--scenario", scenario, "--episodes", "4", "--name", "airsim")
    native = episodes(run / "transfer" / "native" / "test_episodes.jsonl")
    remote = episodes(run / "transfer" / "airsim" / "test_episodes.jsonl")
    assert len(native) == len(remote) == 4
    for a, b in zip(native, remote):
        assert (a["seed"], a["outcome"], a["length"]) == (b["seed"], b["outcome"], b["length"])
        np.testing.assert_allclose(a["trajectory"], b["trajectory"], atol=1e-4)
