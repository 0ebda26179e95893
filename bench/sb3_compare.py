#!/usr/bin/env python3
"""Stable-Baselines3 SAC against uavnav's Rust `sac`, on identical work.

Both train SAC with the paper's Table 1 settings (net_arch [64, 32, 16],
Tanh, lr 3e-4, batch 128, buffer 50 000, learning_starts 2 000, train_freq 1,
gradient_steps 1, gamma 0.99, tau 0.005, automatic entropy from alpha = 1)
on `uavnav/NHCenter-v0` for the same seeds and step budget; each then flies
the same 50 test episodes (seeds 1 000 000 ... 1 000 049, deterministic
actions). Every training process gets one core (torch uses one thread), and
`--jobs` of them run at a time; SB3's runs come first, then ours, never
together. Env steps/s is total steps over the whole training wall time, for
both (ours includes its periodic evaluations; SB3's has none).

    pip install -r bench/requirements.txt   # plus the uavnav package (scripts/test-python builds it)
    python bench/sb3_compare.py --steps 200000 --seeds 0 1 --jobs 2 --out target/sb3-compare

After a change on our side only, `--reuse-sb3 OLD/sb3_compare.json ...` takes
SB3's rows (same seeds and steps) from earlier runs instead of training SB3
again (about 17 minutes per seed); the table says so.

Prints a Markdown table (and writes it, with the raw numbers, to OUT).
"""

from __future__ import annotations

import argparse
import json
import multiprocessing as mp
import os
import platform
import statistics
import time
from pathlib import Path

TEST_SEED_BASE = 1_000_000
TEST_EPISODES = 50
ENV_ID = "uavnav/NHCenter-v0"


def test_success(env, act) -> tuple[float, float]:
    """Success rate and mean length of the 50 shared test episodes."""
    successes, lengths = 0, []
    for i in range(TEST_EPISODES):
        obs, _ = env.reset(seed=TEST_SEED_BASE + i)
        n = 0
        while True:
            obs, _, term, trunc, info = env.step(act(obs))
            n += 1
            if term or trunc:
                break
        successes += info["outcome"] == "success"
        lengths.append(n)
    return successes / TEST_EPISODES, statistics.fmean(lengths)


def sb3_sac(env, seed=None):
    """SB3's SAC with the paper's Table 1 settings (also used by sac_trace.py)."""
    import torch
    from stable_baselines3 import SAC

    return SAC(
        "MlpPolicy",
        env,
        learning_rate=3e-4,
        buffer_size=50_000,
        learning_starts=2000,
        batch_size=128,
        tau=0.005,
        gamma=0.99,
        train_freq=1,
        gradient_steps=1,
        ent_coef="auto",
        policy_kwargs=dict(net_arch=[64, 32, 16], activation_fn=torch.nn.Tanh),
        seed=seed,
        device="cpu",
        verbose=0,
    )


def run_sb3(seed: int, steps: int, out: str) -> dict:
    import torch

    torch.set_num_threads(1)
    import gymnasium as gym

    import uavnav  # noqa: F401  (registers the envs)

    model = sb3_sac(gym.make(ENV_ID), seed)
    t = time.perf_counter()
    model.learn(total_timesteps=steps)
    wall = time.perf_counter() - t
    model.save(os.path.join(out, f"sb3-seed{seed}"))
    sr, length = test_success(gym.make(ENV_ID).unwrapped, lambda o: model.predict(o, deterministic=True)[0])
    return {"trainer": "sb3", "seed": seed, "steps": steps, "wall_s": wall, "steps_per_sec": steps / wall,
            "success_rate": sr, "avg_episode_length": length}


def run_uavnav(seed: int, steps: int, out: str) -> dict:
    import gymnasium as gym

    import uavnav

    run_dir = Path(out) / f"uavnav-seed{seed}"
    t = time.perf_counter()
    metrics = uavnav.train(method="sac", scenario="nh-center", steps=steps, seed=seed, out=run_dir, force=True)
    wall = time.perf_counter() - t
    policy = uavnav.load_policy(run_dir)
    # The same test episodes flown through the Gymnasium env, as SB3's are.
    sr, length = test_success(gym.make(ENV_ID).unwrapped, policy)
    assert sr == metrics["success_rate"], (sr, metrics["success_rate"])
    return {"trainer": "uavnav", "seed": seed, "steps": steps, "wall_s": wall, "steps_per_sec": steps / wall,
            "success_rate": sr, "avg_episode_length": length}


def _resampled_means(x, rng, resamples=20_000):
    import numpy as np

    x = np.asarray(x, float)
    return x[rng.integers(0, len(x), (resamples, len(x)))].mean(axis=1)


def _interval(samples) -> tuple[float, float]:
    import numpy as np

    return float(np.quantile(samples, 0.025)), float(np.quantile(samples, 0.975))


def bootstrap_ci(x, seed=0) -> tuple[float, float]:
    """95 % percentile-bootstrap interval of the mean (as `uavnav report`, Monte Carlo)."""
    import numpy as np

    return _interval(_resampled_means(x, np.random.default_rng(seed)))


def bootstrap_diff_ci(x, y, seed=0) -> tuple[float, float]:
    """95 % percentile-bootstrap interval of mean(x) − mean(y), the two resampled independently."""
    import numpy as np

    rng = np.random.default_rng(seed)
    return _interval(_resampled_means(x, rng) - _resampled_means(y, rng))


def probability_of_improvement(x, y) -> float:
    """P(a run of x beats a run of y) + ½ P(tie): the Mann–Whitney statistic our reports use."""
    return sum((a > b) + 0.5 * (a == b) for a in x for b in y) / (len(x) * len(y))


def permutation_p(x, y, exact_up_to=2_000_000, resamples=200_000, seed=0) -> float:
    """One-sided p of mean(x) − mean(y) being this low under exchangeability:
    the share of all splits of the pooled values into groups of len(x) and
    len(y) whose difference is at most the observed one (every split when
    there are at most `exact_up_to`, else a fixed-seed sample of them)."""
    import itertools
    import math

    import numpy as np

    pooled, n = list(x) + list(y), len(x)
    total = sum(pooled)
    observed = sum(x) / n - (total - sum(x)) / len(y)

    def diff(s):
        return s / n - (total - s) / len(y)

    if math.comb(len(pooled), n) <= exact_up_to:
        diffs = [diff(sum(c)) for c in itertools.combinations(pooled, n)]
    else:
        rng = np.random.default_rng(seed)
        diffs = [diff(sum(rng.permutation(pooled)[:n])) for _ in range(resamples)]
    return sum(d <= observed + 1e-12 for d in diffs) / len(diffs)


def _call(args):
    fn, seed, steps, out = args
    return fn(seed, steps, out)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=200_000)
    ap.add_argument("--seeds", type=int, nargs="+", default=[0, 1])
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", default="target/sb3-compare")
    ap.add_argument("--reuse-sb3", nargs="+", default=[], metavar="JSON",
                    help="take SB3's rows from these earlier sb3_compare.json files")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    rows = []
    if a.reuse_sb3:
        old = [r for f in a.reuse_sb3 for r in json.loads(Path(f).read_text()) if r["trainer"] == "sb3"]
        for s in a.seeds:
            found = [r for r in old if r["seed"] == s and r["steps"] == a.steps]
            if not found:
                raise SystemExit(f"--reuse-sb3: no SB3 row for seed {s} with {a.steps} steps in {a.reuse_sb3}")
            rows.append(dict(found[0], reused=True))
    ctx = mp.get_context("spawn")
    for fn in (run_uavnav,) if a.reuse_sb3 else (run_sb3, run_uavnav):
        with ctx.Pool(a.jobs) as pool:
            rows += pool.map(_call, [(fn, s, a.steps, a.out) for s in a.seeds])
    by = {t: [r for r in rows if r["trainer"] == t] for t in ("sb3", "uavnav")}
    med = {t: statistics.median(r["steps_per_sec"] for r in rs) for t, rs in by.items()}
    lines = [
        f"`python bench/sb3_compare.py --steps {a.steps} --seeds {' '.join(map(str, a.seeds))} --jobs {a.jobs}"
        + (f" --reuse-sb3 {' '.join(a.reuse_sb3)}" if a.reuse_sb3 else "")
        + f"` on {platform.node()} ({os.cpu_count()} cores), {time.strftime('%Y-%m-%d')}"
        + (" (SB3's rows reused from the earlier run)" if a.reuse_sb3 else ""),
        "",
        "| trainer | seed | wall (s) | env steps/s | test success (50 eps) | avg test length |",
        "|---|---|---|---|---|---|",
    ]
    for r in rows:
        lines.append(f"| {r['trainer']} | {r['seed']} | {r['wall_s']:.0f} | {r['steps_per_sec']:.0f} | "
                     f"{r['success_rate']:.2f} | {r['avg_episode_length']:.1f} |")
    sr = {t: [r["success_rate"] for r in rs] for t, rs in by.items()}
    means = {t: statistics.fmean(v) for t, v in sr.items()}
    ci = {t: bootstrap_ci(v) for t, v in sr.items()}
    lo, hi = bootstrap_diff_ci(sr["uavnav"], sr["sb3"])
    each = ", ".join(f"{name} {means[t]:.3f} [{ci[t][0]:.3f}, {ci[t][1]:.3f}]"
                     for t, name in (("sb3", "SB3"), ("uavnav", "uavnav")))
    lines += ["", f"Median env steps/s: SB3 {med['sb3']:.0f}, uavnav {med['uavnav']:.0f} — "
              f"**{med['uavnav'] / med['sb3']:.1f}×**.",
              "", f"Mean test success over seeds (95 % percentile-bootstrap interval): {each}; "
              f"uavnav − SB3 {means['uavnav'] - means['sb3']:+.3f} [{lo:+.3f}, {hi:+.3f}]; "
              f"P(uavnav > SB3) = {probability_of_improvement(sr['uavnav'], sr['sb3']):.2f}; one-sided "
              f"permutation p of a difference this low = {permutation_p(sr['uavnav'], sr['sb3']):.3f}."]
    table = "\n".join(lines)
    print(table)
    Path(a.out, "sb3_compare.md").write_text(table + "\n")
    Path(a.out, "sb3_compare.json").write_text(json.dumps(rows, indent=2) + "\n")


if __name__ == "__main__":
    main()
