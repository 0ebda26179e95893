"""Image in -> setpoint out through `uavnav ros2 node`: Eclipse Cyclone
DDS publishes a 848x480 16UC1 depth image (814 KB, fragmented) and waits
for the node's setpoint stamped with it, N times. Two numbers: the node's
own (its report: from the wake at which the image was taken from DDS,
its fragments reassembled, to the setpoint's publication), and the round
trip seen from Cyclone's Python binding (the write, its serialisation and
fragments included, to the setpoint's arrival). The node runs pinned to
one core (taskset), stepping on every image (--period 0). Run inside a network namespace as scripts/test-ros2 sets it
up (bench/ros2-latency does), with the suite's virtualenv:

    bench/ros2-latency [N]
"""

import math
import subprocess
import tempfile
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "tests" / "ros2"))  # the suite's modules
import test_node as t  # noqa: E402  (the suite's types and inputs)
from conftest import RUN, uavnav_binary  # noqa: E402


def main(n: int) -> None:
    log = tempfile.NamedTemporaryFile(mode="w+", suffix=".log")
    node = subprocess.Popen(["taskset", "-c", "0", uavnav_binary(), "ros2", "node", str(RUN), "--period", "0",
                             "--max-age", "5"], stderr=log)
    try:
        world = t.World()
        world.wait_matched()
        for _ in range(3):
            world.info.write(t.camera_info())
            world.odom.write(t.odometry((0.0, 0.0, 5.0), 0.0))
            time.sleep(0.2)
        world.goal.write(t.goal((40.0, 0.0, 5.0)))
        time.sleep(0.5)
        images = [t.image(t.depth_mm(k % 8), 0) for k in range(8)]
        ms = []
        for k in range(n + 20):
            img = images[k % 8]
            img.header.stamp = t.ros.Time(1000 + k, 0)
            world.odom.write(t.odometry((0.0, 0.0, 5.0), 0.0))
            t0 = time.perf_counter()
            world.image.write(img)
            world.setpoint((1000 + k, 0), timeout=5.0)
            if k >= 20:  # the first ones warm the caches
                ms.append(1e3 * (time.perf_counter() - t0))
            time.sleep(0.02)
    finally:
        node.terminate()
        node.wait(timeout=20)
    log.seek(0)
    last = [line for line in log.read().splitlines() if "image in to setpoint out" in line]
    print("node:", last[-1].split("image in to setpoint out: ")[1] if last else "(no report)")
    print(f"round trip from Cyclone, {len(ms)} images 848x480 16UC1: median {quantile(ms, 0.5):.2f} ms, "
          f"p99 {quantile(ms, 0.99):.2f} ms")


def quantile(xs, q):
    v = sorted(xs)
    return v[max(1, math.ceil(q * len(v))) - 1]


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 500)
