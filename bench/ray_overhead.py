"""The per-job overhead of `python -m uavnav.ray` against `uavnav experiment`,
and the speed-up from one to two Ray worker processes (issue 15).

    scripts/test-ray                                   # builds target/ray-venv, target/ray-driver, the wheel
    bench/ray-overhead [--jobs-per-study 8] [--steps 3000] [--pairs 3]

A small study (sac on simple-avoid, N seeds of S steps each) runs, in
interleaved pairs, as `uavnav experiment --jobs J` and on a local Ray
cluster of J one-CPU nodes (J = 1, then 2), each into a fresh directory.
The Ray side is timed from the driver's call to its return (the cluster is
already up; task start, the runtime environment, result transfer and the
report are inside). The wheel's runtime environment is built once per
cluster: the first Ray run of a cluster is reported apart ("cold") and left
out of the medians. Per-job overhead = (Ray − experiment) / N.
"""

from __future__ import annotations

import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

os.environ["RAY_USAGE_STATS_ENABLED"] = "0"
if os.environ.get("UAVNAV_DRIVER_PATH"):
    sys.path.insert(0, os.environ["UAVNAV_DRIVER_PATH"])

import ray  # noqa: E402
from ray.cluster_utils import Cluster  # noqa: E402

import uavnav.ray as uray  # noqa: E402


def study_text(seeds: int, steps: int) -> str:
    return f"""name = "overhead"
scenario = "simple-avoid"
methods = ["sac"]
proposed = "sac"
seeds = {seeds}
steps = {steps}
set = ["train.learning_starts=400", "eval.every=1000", "eval.episodes=2", "eval.test_episodes=10"]
"""


def timed(f) -> float:
    t = time.perf_counter()
    f()
    return time.perf_counter() - t


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--jobs-per-study", type=int, default=8)
    p.add_argument("--steps", type=int, default=3000)
    p.add_argument("--pairs", type=int, default=3)
    a = p.parse_args()
    binary = os.environ.get("UAVNAV_BIN", "target/release/uavnav")
    wheel = os.environ["UAVNAV_WHEEL"]
    work = Path(tempfile.mkdtemp(prefix="uavnav-ray-bench-"))
    toml = work / "overhead.toml"
    toml.write_text(study_text(a.jobs_per_study, a.steps))
    n = a.jobs_per_study
    rows = []
    for workers in (1, 2):
        c = Cluster(initialize_head=True, head_node_args={"num_cpus": 1, "node_ip_address": "127.0.0.1", "include_dashboard": False})
        extra = []
        for _ in range(workers - 1):
            extra.append(tempfile.mkdtemp(prefix="ray-node-", dir="/tmp"))
            c.add_node(num_cpus=1, node_ip_address="127.0.0.1", temp_dir=extra[-1])
        c.wait_for_nodes()
        ray.init(address=c.address, log_to_driver=False)

        def via_ray(tag):
            r = uray.run(str(toml), work / tag, wheel=wheel, progress=False)
            assert r["failed"] == [] and r["finished"] == n, r

        def via_experiment(tag):
            subprocess.run([binary, "experiment", str(toml), "--out", str(work / tag), "--jobs", str(workers)],
                           check=True, capture_output=True)

        cold = timed(lambda: via_ray(f"cold{workers}"))
        exp, rays = [], []
        for i in range(a.pairs):
            exp.append(timed(lambda: via_experiment(f"e{workers}-{i}")))
            rays.append(timed(lambda: via_ray(f"r{workers}-{i}")))
        # Same runs, byte for byte, whichever path ran them.
        for s in range(n):
            for f in ("model.safetensors", "test.json"):
                assert (work / f"e{workers}-0" / "sac" / f"seed{s}" / f).read_bytes() == \
                    (work / f"r{workers}-0" / "sac" / f"seed{s}" / f).read_bytes()
        ray.shutdown()
        c.shutdown()
        for d in extra:
            shutil.rmtree(d, ignore_errors=True)
        rows.append((workers, statistics.median(exp), min(exp), max(exp), statistics.median(rays), min(rays), max(rays), cold))
    print(f"study: sac on simple-avoid, {n} jobs of {a.steps} steps; {a.pairs} interleaved pairs per row; seconds, median [min, max]")
    print("| workers | `uavnav experiment --jobs J` | `uavnav.ray`, J one-CPU nodes | Ray / experiment | overhead per job | first Ray run (builds the wheel's env) |")
    print("|---|---|---|---|---|---|")
    for w, e, e0, e1, r, r0, r1, cold in rows:
        print(f"| {w} | {e:.2f} [{e0:.2f}, {e1:.2f}] | {r:.2f} [{r0:.2f}, {r1:.2f}] | {r / e:.2f}× | {(r - e) / n * 1000:.0f} ms | {cold:.2f} |")
    (w1, w2) = rows
    print(f"speed-up from 1 to 2 workers: experiment {w1[1] / w2[1]:.2f}×, Ray {w1[4] / w2[4]:.2f}×")
    shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
