"""Steps per second of an AirSim-API client loop against `uavnav
airsim-server` (docs/benchmarks.md, "AirSim protocol").

Each step of the official client's loop is what the paper's code base does
per step: `simSetVehiclePose` (teleport), `simGetImages` (one 90×60 depth
image), `simGetCollisionInfo`, `simGetVehiclePose`. Beside it, our own env
backend (`UavNavEnv` on a scenario with an `[airsim]` table: the same four
calls from Rust) and our native env, as references. Rounds interleave the
loops; medians and the spread over rounds are printed.

Run in the AirSim suite's venv (scripts/test-airsim builds it):
    target/airsim-venv/bin/python bench/airsim_loop.py [--steps 2000] [--rounds 5]
"""

import argparse
import socket
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

import airsim
import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start_server(port):
    proc = subprocess.Popen([str(ROOT / "target/release/uavnav"), "airsim-server", "--scenario", "nh-center",
                             "--port", str(port)], stderr=subprocess.DEVNULL)
    for _ in range(400):
        try:
            socket.create_connection(("127.0.0.1", port), timeout=0.2).close()
            return proc
        except OSError:
            time.sleep(0.05)
    raise SystemExit("the server did not start")


def client_loop(c, steps, kind, as_float):
    rng = np.random.default_rng(0)
    t0 = time.perf_counter()
    for _ in range(steps):
        x, y = rng.uniform(-20, 20, 2)
        c.simSetVehiclePose(airsim.Pose(airsim.Vector3r(x, y, -5), airsim.to_quaternion(0, 0, rng.uniform(-3, 3))), True)
        (img,) = c.simGetImages([airsim.ImageRequest("0", kind, as_float, False)])
        c.simGetCollisionInfo()
        c.simGetVehiclePose()
    return steps / (time.perf_counter() - t0)


def image_loop(c, steps, kind, as_float):
    t0 = time.perf_counter()
    for _ in range(steps):
        c.simGetImages([airsim.ImageRequest("0", kind, as_float, False)])
    return steps / (time.perf_counter() - t0)


def env_loop(env, steps):
    rng = np.random.default_rng(0)
    env.reset(seed=0)
    t0 = time.perf_counter()
    for _ in range(steps):
        _, _, term, trunc, _ = env.step(rng.uniform(-1, 1, 3).astype(np.float32))
        if term or trunc:
            env.reset()
    return steps / (time.perf_counter() - t0)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("--rounds", type=int, default=5)
    a = ap.parse_args()
    from uavnav.envs import UavNavEnv

    port = free_port()
    server = start_server(port)
    try:
        c = airsim.MultirotorClient(port=port)
        c.confirmConnection()
        scenario = Path(tempfile.mkdtemp()) / "airsim-nh-center.toml"
        scenario.write_text((ROOT / "configs/scenarios/nh-center.toml").read_text() + f"\n[airsim]\nport = {port}\n")
        backend, native = UavNavEnv(str(scenario)), UavNavEnv("nh-center")
        loops = {
            "airsim client 1.8.1, DepthPlanar floats": lambda: client_loop(c, a.steps, airsim.ImageType.DepthPlanar, True),
            "airsim client 1.8.1, DepthVis bytes": lambda: client_loop(c, a.steps, airsim.ImageType.DepthVis, False),
            "airsim client 1.8.1, simGetImages DepthVis alone": lambda: image_loop(c, a.steps, airsim.ImageType.DepthVis, False),
            "UavNavEnv on [airsim] (our Rust client)": lambda: env_loop(backend, a.steps),
            "UavNavEnv native (no RPC)": lambda: env_loop(native, a.steps),
        }
        rows = {k: [] for k in loops}
        for _ in range(a.rounds):
            for k, f in loops.items():
                rows[k].append(f())
    finally:
        server.terminate()
    print(f"| loop ({a.steps} steps × {a.rounds} rounds) | steps/s, median [min, max] |")
    print("|---|---|")
    for k, v in rows.items():
        med, lo, hi = (f"{x:,.0f}".replace(",", " ") for x in (statistics.median(v), min(v), max(v)))
        print(f"| {k} | {med} [{lo}, {hi}] |")


if __name__ == "__main__":
    main()
