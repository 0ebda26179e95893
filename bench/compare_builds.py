#!/usr/bin/env python3
"""Two builds' runs of one study, method by method: the seed means of the
test success rate and normalized return, their difference, and a two-sided
exact permutation test of the difference (docs/results/README.md declares
the test and alpha = 0.01 before a rerun).

    python3 bench/compare_builds.py OLD_STUDY_DIR NEW_STUDY_DIR [--alpha 0.01]

Each directory is an experiment directory (METHOD/seedS/test.json). Only
the standard library is used. Exit code 1 if any test rejects at alpha.
"""

import argparse
import itertools
import json
import sys
from pathlib import Path

METRICS = ["success_rate", "normalized_return"]


def results(study: Path):
    """{method: {seed: summary}} from METHOD/seedS/test.json."""
    out = {}
    for test in sorted(study.glob("*/seed*/test.json")):
        method, seed = test.parent.parent.name, int(test.parent.name[4:])
        out.setdefault(method, {})[seed] = json.loads(test.read_text())["summary"]
    return out


def permutation_p(a, b):
    """Two-sided exact permutation p-value of mean(b) - mean(a): the share
    of all splits of a + b into groups of len(a) and len(b) whose
    difference is at least as large in magnitude (ties count, with a
    1e-12 allowance for rounding)."""
    pooled = a + b
    observed = abs(sum(b) / len(b) - sum(a) / len(a))
    total = sum(pooled)
    hits = count = 0
    for group in itertools.combinations(range(len(pooled)), len(a)):
        sa = sum(pooled[i] for i in group)
        diff = abs((total - sa) / len(b) - sa / len(a))
        hits += diff >= observed - 1e-12
        count += 1
    return hits / count


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("old", type=Path)
    ap.add_argument("new", type=Path)
    ap.add_argument("--alpha", type=float, default=0.01)
    args = ap.parse_args()
    old, new = results(args.old), results(args.new)
    if not old or not new:
        sys.exit(f"error: no METHOD/seedS/test.json under {args.old if not old else args.new}")
    rejected = False
    print(f"| method | metric | old mean | new mean | new - old | p (exact permutation) | at alpha {args.alpha} |")
    print("|---|---|---|---|---|---|---|")
    for method in old:
        if method not in new:
            print(f"| `{method}` | missing in the new study | | | | | |")
            continue
        seeds = sorted(set(old[method]) & set(new[method]))
        for metric in METRICS:
            a = [old[method][s][metric] for s in seeds]
            b = [new[method][s][metric] for s in seeds]
            p = permutation_p(a, b)
            verdict = "differs" if p < args.alpha else "no difference detected"
            rejected |= p < args.alpha
            ma, mb = sum(a) / len(a), sum(b) / len(b)
            print(f"| `{method}` | {metric} | {ma:.3f} | {mb:.3f} | {mb - ma:+.3f} | {p:.3f} | {verdict} |")
    sys.exit(1 if rejected else 0)


if __name__ == "__main__":
    main()
