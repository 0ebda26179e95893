"""Image in -> setpoint out through `uavnav ros2 node`, as a ROS 2 user
sees it: Eclipse Cyclone DDS publishes a 848x480 16UC1 depth image
(814 KB, fragmented) and waits for the node's setpoint stamped with it;
the time between the write and the setpoint's arrival, over N images.
The node runs pinned to one core (taskset), stepping on every image
(--period 0). Run inside a network namespace as scripts/test-ros2 sets it
up (bench/ros2-latency does), with the suite's virtualenv:

    bench/ros2-latency [N]
"""

import statistics
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "tests" / "ros2"))  # the suite's modules
import test_node as t  # noqa: E402  (the suite's types and inputs)
from conftest import RUN, uavnav_binary  # noqa: E402


def main(n: int) -> None:
    node = subprocess.Popen(["taskset", "-c", "0", uavnav_binary(), "ros2", "node", str(RUN), "--period", "0",
                             "--max-age", "5"], stderr=subprocess.DEVNULL)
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
        ms.sort()
        p99 = ms[min(len(ms) - 1, int(0.99 * len(ms)))]
        print(f"{len(ms)} images 848x480 16UC1: median {statistics.median(ms):.2f} ms, p99 {p99:.2f} ms, "
              f"min {ms[0]:.2f} ms, max {ms[-1]:.2f} ms")
    finally:
        node.terminate()
        node.wait(timeout=20)


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 500)
