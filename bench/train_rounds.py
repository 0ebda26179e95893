#!/usr/bin/env python3
"""Training-loop speed of several builds and methods, interleaved: every
round runs each method on each build once (`uavnav bench train --method M
--scenario S --steps N`, pinned to one core), so that the machine's drift
between minutes falls on all of them alike. Prints per build and method the
median steps/s and range, the median over rounds of the ratio to the first
build, and the median over rounds of the ratio to the round's first method.

    python3 bench/train_rounds.py --rounds 5 --methods sac dpca-arf-per-sac am-sac \\
        /tmp/uavnav-old target/release/uavnav
"""

import argparse
import re
import statistics
import subprocess
from collections import defaultdict


def steps_per_sec(binary, method, scenario, steps, core):
    out = subprocess.run(
        ["taskset", "-c", str(core), binary, "bench", "train", "--method", method, "--scenario", scenario,
         "--steps", str(steps)],
        check=True, capture_output=True, text=True)
    found = re.findall(r"(\d+) env steps/s", out.stdout + out.stderr)
    if not found:
        raise SystemExit(f"{binary} printed no 'env steps/s' line for {method}")
    return int(found[-1])


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("builds", nargs="+", help="uavnav binaries; the first is the one ratios are taken to")
    p.add_argument("--rounds", type=int, default=5)
    p.add_argument("--methods", nargs="+", default=["sac", "dpca-arf-per-sac", "am-sac"])
    p.add_argument("--scenario", default="nh-center")
    p.add_argument("--steps", type=int, default=10000)
    p.add_argument("--core", type=int, default=0)
    a = p.parse_args()
    runs = defaultdict(dict)  # (round, build) -> method -> steps/s
    for r in range(a.rounds):
        for m in a.methods:
            for b in a.builds:
                runs[(r, b)][m] = steps_per_sec(b, m, a.scenario, a.steps, a.core)
                print(f"round {r + 1} {m:18} {b}: {runs[(r, b)][m]}", flush=True)
    first_build, first_method = a.builds[0], a.methods[0]
    print(f"\n{a.rounds} rounds, {a.scenario}, {a.steps} steps per run, core {a.core}")
    for b in a.builds:
        for m in a.methods:
            v = [runs[(r, b)][m] for r in range(a.rounds)]
            to_build = statistics.median(runs[(r, b)][m] / runs[(r, first_build)][m] for r in range(a.rounds))
            to_method = statistics.median(runs[(r, b)][m] / runs[(r, b)][first_method] for r in range(a.rounds))
            print(f"{b}  {m:18} median {statistics.median(v):6.0f} [{min(v)}, {max(v)}]"
                  f"  x{to_build:.3f} of {first_build}  {to_method:.3f} x {first_method}")


if __name__ == "__main__":
    main()
