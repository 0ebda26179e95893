#!/usr/bin/env python3
"""What stepping the envs from Python costs, against the same envs stepped
natively (`uavnav bench env`, same forward-biased random actions).

    python bench/python_env.py [--steps 300000] [--repeats 3]

Reports, per scenario, the median over repeats of: native µs/step; one env
stepped from Python (the `UavNavEnv` class, and through `gym.make` with its
checker wrappers) and the extra µs/step; the vector env at N = 64 in env
steps/s and as a fraction of native.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import time

import gymnasium as gym
import numpy as np

import uavnav

IDS = {"simple-avoid": "uavnav/SimpleAvoid-v0", "nh-center": "uavnav/NHCenter-v0"}


def actions(n: int, k: int, seed: int = 7) -> np.ndarray:
    a = np.random.default_rng(seed).uniform(-1, 1, size=(n, k)).astype(np.float32)
    a[:, 0] = 0.5 + 0.5 * a[:, 0]  # forward-biased, as the native bench
    return a


def native_us(binary: str, scenario: str, steps: int) -> float:
    out = subprocess.run([binary, "bench", "env", "--scenario", scenario, "--steps", str(steps), "--json"],
                         capture_output=True, text=True, check=True).stdout
    return 1e6 / json.loads(out)["steps_per_sec"]


def single_us(env, acts: np.ndarray) -> float:
    env.reset(seed=0)
    t = time.perf_counter()
    for a in acts:
        _, _, term, trunc, _ = env.step(a)
        if term or trunc:
            env.reset()
    return (time.perf_counter() - t) / len(acts) * 1e6


def vector_sps(scenario: str, n: int, steps: int) -> float:
    vec = uavnav.UavNavVectorEnv(n, scenario=scenario)
    vec.reset(seed=0)
    k = vec.single_action_space.shape[0]
    calls = max(1, steps // n)
    acts = actions(calls * n, k).reshape(calls, n, k)
    t = time.perf_counter()
    for a in acts:
        vec.step(a)
    return calls * n / (time.perf_counter() - t)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--steps", type=int, default=300_000)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--num-envs", type=int, default=64)
    ap.add_argument("--bin", default=os.environ.get("UAVNAV_BIN", "target/release/uavnav"))
    a = ap.parse_args()
    print(f"`python bench/python_env.py --steps {a.steps} --repeats {a.repeats}` (medians of {a.repeats})\n")
    print(f"| scenario | native µs/step | Python env µs/step | extra | via gym.make | extra | "
          f"vector N={a.num_envs} steps/s | of native |")
    print("|---|---|---|---|---|---|---|---|")
    for scen, env_id in IDS.items():
        nat, py, made, vec = [], [], [], []
        for _ in range(a.repeats):
            nat.append(native_us(a.bin, scen, a.steps))
            env = gym.make(env_id)
            acts = actions(a.steps, env.action_space.shape[0])
            py.append(single_us(env.unwrapped, acts))
            made.append(single_us(env, acts))
            vec.append(vector_sps(scen, a.num_envs, a.steps))
        n, p, m, v = (statistics.median(x) for x in (nat, py, made, vec))
        print(f"| {scen} | {n:.2f} | {p:.2f} | +{p - n:.2f} | {m:.2f} | +{m - n:.2f} | {v:,.0f} | "
              f"{v * n / 1e6:.0%} |")


if __name__ == "__main__":
    main()
