#!/usr/bin/env python3
"""Whether a rerun of a study wrote the same runs as the published one:
every run's `model.safetensors` and `test.json` byte for byte, every field
of every published test episode equal (publishing keeps fewer fields and
episodes than a run writes, and trajectories to the millimetre:
scripts/publish-study), and the evaluations equal but for their timing.
Exit 0 if all are the same, 1 if any differs, 2 if a run is missing.

    python3 bench/same_runs.py docs/results/main-3d /path/to/rerun/main-3d
"""

import filecmp
import json
import math
import pathlib
import sys

TIMING = {"steps_per_sec", "wall_seconds"}


def lines(path):
    with open(path) as f:
        return [json.loads(line) for line in f]


def rounded(trajectory):
    """A trajectory to the millimetre, as a publication keeps it."""
    return [[mm(v) for v in p] for p in trajectory]


def mm(x):
    """As scripts/publish-study and uavnav_study::precision::mm round."""
    a = abs(x * 1e3)
    whole = math.floor(a)
    if a - whole >= 0.5:
        whole += 1
    return math.copysign(whole, x) / 1e3


def untimed(record):
    return {k: v for k, v in record.items() if k not in TIMING}


def main():
    if len(sys.argv) != 3:
        raise SystemExit(__doc__.split("\n\n")[-1].strip())
    pub, new = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    runs = sorted(p.parent for p in pub.glob("*/seed*/model.safetensors"))
    if not runs:
        print(f"same_runs: no runs (METHOD/seedK/model.safetensors) under {pub}", file=sys.stderr)
        sys.exit(2)
    bad = episodes = 0
    for run in runs:
        other = new / run.relative_to(pub)
        for f in ["model.safetensors", "test.json", "evals.jsonl"] + (
                ["test_episodes.jsonl"] if (run / "test_episodes.jsonl").is_file() else []):
            if not (other / f).is_file():
                print(f"same_runs: the rerun has no {other / f}", file=sys.stderr)
                sys.exit(2)
        for f in ["model.safetensors", "test.json"]:
            if not filecmp.cmp(run / f, other / f, shallow=False):
                bad += 1
                print(f"differs: {run / f}")
        a = lines(run / "test_episodes.jsonl") if (run / "test_episodes.jsonl").is_file() else []
        b = lines(other / "test_episodes.jsonl") if a else []
        if len(a) > len(b):
            bad += 1
            print(f"differs: {run} has {len(a)} test episodes, the rerun {len(b)}")
        for x, y in zip(a, b):
            episodes += 1
            if "trajectory" in x and "trajectory" in y and rounded(x["trajectory"]) == x["trajectory"]:
                y = dict(y, trajectory=rounded(y["trajectory"]))
            if any(x[k] != y.get(k) for k in x):
                bad += 1
                print(f"differs: {run} test episode seed {x.get('seed')}")
        a, b = lines(run / "evals.jsonl"), lines(other / "evals.jsonl")
        if len(a) != len(b) or any(untimed(x) != untimed(y) for x, y in zip(a, b)):
            bad += 1
            print(f"differs: {run / 'evals.jsonl'} (timing aside)")
    print(f"{len(runs)} runs, {episodes} test episodes, {bad} differences")
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
