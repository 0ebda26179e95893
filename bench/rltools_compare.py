#!/usr/bin/env python3
"""Training speed against RLtools, side by side on identical settings.

RLtools (header-only C++, on PyPI as `rltools`, whose wheel ships its
headers and its C++ Pendulum-v1) trains SAC and TD3 with its own loop, built
by `bench/rltools_driver.cpp` (ours: a small driver; RLtools' algorithms
unchanged) with -O3 -ffast-math -march=native and OpenBLAS, as RLtools'
benchmark builds do. Ours is `uavnav train --scenario pendulum` with the same
settings. Both train 10 000 steps on one core (pinned with taskset where it
exists, OpenBLAS limited to one thread); each timed run is a whole process,
ours with a one-episode final evaluation and test and RLtools with none, as
in its benchmark mode. Runs alternate in pairs (RLtools first in even pairs,
ours first in odd ones) so that the machine's drift hits both; the script
prints per side the median and range of the wall times and the median of the
per-pair ratios.

So that nobody is faster by learning less, each side's final Pendulum
return over 20 deterministic episodes is printed too (untimed: our runs are
re-tested with `uavnav eval`, RLtools' driver is rebuilt with a 20-episode
evaluation after the last step and run once per seed).

Configurations:
  table   actor and critics [64, 64] ReLU, batch 100, warm-up 100, buffer 10 000
  ours    [64, 64, 64] tanh, batch 128, warm-up 128 (RLtools' MLPs have one hidden width)

Usage (from the repository root):
    python3 bench/rltools_compare.py                 # both configurations, 7 pairs each
    python3 bench/rltools_compare.py --pairs 11 --configs table

It fetches `rltools==2.2.1` from PyPI (headers only, into target/rltools) and
installs Debian's `libopenblas-dev` if its headers are missing (apt-get).
"""

import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
WORK = ROOT / "target" / "rltools"
RLTOOLS = "rltools==2.2.1"
OPENBLAS_INCLUDE = Path("/usr/include/x86_64-linux-gnu/openblas-pthread")
STEPS = 10_000

CONFIGS = {
    "table": dict(hidden=[64, 64], activation="relu", batch=100, warmup=100, buffer=10_000),
    "ours": dict(hidden=[64, 64, 64], activation="tanh", batch=128, warmup=128, buffer=10_000),
}


def run(cmd, **kw):
    return subprocess.run(cmd, check=True, **kw)


def headers() -> Path:
    """RLtools' include directory, from its wheel."""
    inc = WORK / "wheel" / "rltools" / "external" / "rl_tools" / "include"
    if not inc.exists():
        WORK.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryDirectory() as d:
            run([sys.executable, "-m", "pip", "download", "--quiet", "--no-deps", "-d", d, RLTOOLS])
            (wheel,) = Path(d).glob("rltools-*.whl")
            zipfile.ZipFile(wheel).extractall(WORK / "wheel")
    return inc


def openblas():
    if not (OPENBLAS_INCLUDE / "cblas.h").exists():
        env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
        if subprocess.run(["apt-get", "install", "-y", "-q", "libopenblas-dev"], env=env,
                          capture_output=True).returncode != 0:
            run(["apt-get", "update", "-q"], env=env, capture_output=True)
            run(["apt-get", "install", "-y", "-q", "libopenblas-dev"], env=env, capture_output=True)


def build_driver(inc: Path, algo: str, cfg: dict, eval_episodes: int) -> Path:
    name = f"{algo}-{'x'.join(map(str, cfg['hidden']))}-{cfg['activation']}-b{cfg['batch']}-e{eval_episodes}"
    exe = WORK / "bin" / name
    src = ROOT / "bench" / "rltools_driver.cpp"
    if exe.exists() and exe.stat().st_mtime > src.stat().st_mtime:
        return exe
    exe.parent.mkdir(parents=True, exist_ok=True)
    widths = set(cfg["hidden"])
    assert len(widths) == 1, "RLtools' MLPs have one hidden width"
    defs = {
        f"ALGORITHM_{algo.upper()}": None,
        "CFG_HIDDEN_DIM": widths.pop(),
        "CFG_NUM_LAYERS": len(cfg["hidden"]) + 1,
        "CFG_ACTIVATION": cfg["activation"].upper(),
        "CFG_BATCH_SIZE": cfg["batch"],
        "CFG_WARMUP_STEPS": cfg["warmup"],
        "CFG_STEP_LIMIT": STEPS,
        "CFG_BUFFER_CAP": cfg["buffer"],
        "CFG_EVAL_EPISODES": eval_episodes,
        "RL_TOOLS_BACKEND_ENABLE_OPENBLAS": None,
    }
    flags = [f"-D{k}" if v is None else f"-D{k}={v}" for k, v in defs.items()]
    run(["g++", "-std=c++17", "-O3", "-ffast-math", "-march=native", f"-I{inc}", f"-I{OPENBLAS_INCLUDE}",
         *flags, str(src), "-o", str(exe), "-lopenblas"])
    return exe


def ours_args(algo: str, cfg: dict, out: Path, seed: int) -> list:
    sets = {
        "train.hidden": "[" + ",".join(map(str, cfg["hidden"])) + "]",
        "train.activation": cfg["activation"],
        "train.batch_size": cfg["batch"],
        "train.learning_starts": cfg["warmup"],
        "train.buffer_size": cfg["buffer"],
        "eval.every": STEPS,
        "eval.episodes": 1,
        "eval.test_episodes": 1,
    }
    args = [str(ROOT / "target" / "release" / "uavnav"), "train", "--method", algo, "--scenario", "pendulum",
            "--steps", str(STEPS), "--seed", str(seed), "--out", str(out), "--force"]
    for k, v in sets.items():
        args += ["--set", f"{k}={v}"]
    return args


def pinned(cmd: list) -> list:
    return (["taskset", "-c", "0"] if shutil.which("taskset") else []) + cmd


def timed(cmd: list) -> float:
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    t = time.perf_counter()
    run(pinned(cmd), env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - t


def summary(xs):
    return f"{statistics.median(xs):.3f} s [{min(xs):.3f}, {max(xs):.3f}]"


def compare(inc: Path, algo: str, name: str, cfg: dict, pairs: int, runs: Path) -> dict:
    bench = build_driver(inc, algo, cfg, 0)
    rl_t, our_t = [], []
    for i in range(pairs):
        out = runs / f"{name}-{algo}-seed{i}"
        sides = [("rltools", [str(bench), str(i)]), ("ours", ours_args(algo, cfg, out, i))]
        if i % 2:
            sides.reverse()
        for side, cmd in sides:
            (rl_t if side == "rltools" else our_t).append(timed(cmd))
    ratios = [o / r for o, r in zip(our_t, rl_t)]
    # Returns, untimed: 20 deterministic episodes per trained policy.
    evaluate = build_driver(inc, algo, cfg, 20)
    rl_ret, our_ret = [], []
    for i in range(pairs):
        text = run([str(evaluate), str(i)], env=dict(os.environ, OPENBLAS_NUM_THREADS="1"), capture_output=True,
                   text=True).stdout
        rl_ret.append(float(text.strip().splitlines()[-1].split()[1]))
        res = run([str(ROOT / "target" / "release" / "uavnav"), "eval", str(runs / f"{name}-{algo}-seed{i}"),
                   "--episodes", "20", "--json"], capture_output=True, text=True).stdout
        our_ret.append(json.loads(res)["avg_return"])
    r = statistics.median(ratios)
    verdict = f"ours {1 / r:.2f}x faster" if r < 1 else f"ours {r:.2f}x slower"
    print(f"{algo.upper():4} {name:5}  RLtools {summary(rl_t)}  ours {summary(our_t)}  "
          f"ours/RLtools {r:.3f} (pairs {min(ratios):.3f}-{max(ratios):.3f}): {verdict}")
    print(f"{'':10} return over 20 episodes, mean of {pairs} seeds: RLtools {statistics.mean(rl_ret):.1f}, "
          f"ours {statistics.mean(our_ret):.1f}")
    return dict(algo=algo, config=name, rltools_s=rl_t, ours_s=our_t, ratio_median=r,
                rltools_return=rl_ret, ours_return=our_ret)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--pairs", type=int, default=7, help="interleaved pairs per algorithm and configuration")
    ap.add_argument("--configs", nargs="+", choices=list(CONFIGS), default=list(CONFIGS))
    ap.add_argument("--algos", nargs="+", choices=["sac", "td3"], default=["sac", "td3"])
    ap.add_argument("--json", type=Path, help="also write every measurement here")
    a = ap.parse_args()
    if a.pairs < 1:
        sys.exit("--pairs must be at least 1")
    inc = headers()
    openblas()
    run(["cargo", "build", "--release", "--quiet", "--bin", "uavnav"], cwd=ROOT)
    print(f"{STEPS} steps of Pendulum-v1 per run, one core; medians and ranges over {a.pairs} interleaved pairs")
    results = []
    with tempfile.TemporaryDirectory() as d:
        for name in a.configs:
            for algo in a.algos:
                results.append(compare(inc, algo, name, CONFIGS[name], a.pairs, Path(d)))
    if a.json:
        a.json.write_text(json.dumps(results, indent=1))


if __name__ == "__main__":
    main()
