"""`uavnav ros2 sim`, our simulator as a ROS 2 world. In lockstep with
`uavnav ros2 node --lockstep` it flies the test episodes the in-process
`uavnav eval` flies, with the same outcome in each; its rosbag2 recording
is read back by `rosbags` (an independent reader): every step's odometry
is the episode's recorded state, every setpoint answers the image of its
stamp, and each channel's `.msg` schema declares ROS 2 Humble's fields.
Against Cyclone DDS standing in for a node, setpoints that are not finite,
in another frame or stamped with no time are dropped with a line and never
flown, 10 000 of them leave the world's memory within 50 MiB, and a reset
message starts the episode again. Bad flags exit 2 before anything is
written."""

import json
import math
import shutil
import subprocess
import time
from pathlib import Path

import pytest
from conftest import RUN, Uavnav, uavnav_binary
from cyclonedds.core import Policy, Qos
from cyclonedds.domain import DomainParticipant
from cyclonedds.pub import DataWriter
from cyclonedds.sub import DataReader
from cyclonedds.topic import Topic
from rosbags.rosbag2 import Reader
from rosbags.typesys import Stores, get_typestore, get_types_from_msg

import ros_types as ros

RELIABLE = Qos(Policy.Reliability.Reliable(1_000_000_000), Policy.History.KeepLast(10))
EPISODES = 3


def Sim(*args) -> Uavnav:
    """`uavnav ros2 sim`."""
    return Uavnav("sim", *args)


@pytest.fixture
def procs():
    started = []
    yield started
    for p in started:
        if p.poll() is None:
            p.kill()
            p.wait()


def episodes(path: Path) -> list[dict]:
    return [json.loads(line) for line in path.read_text().splitlines()]


def stamp_ns(header) -> int:
    return header.stamp.sec * 1_000_000_000 + header.stamp.nanosec


def test_lockstep_flies_the_in_process_evaluation_and_records_a_bag(tmp_path, procs):
    run = tmp_path / "run"
    shutil.copytree(RUN, run)
    res = subprocess.run([uavnav_binary(), "eval", run, "--episodes", str(EPISODES)], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    evaluated = episodes(run / "eval_episodes.jsonl")

    node = subprocess.Popen([uavnav_binary(), "ros2", "node", run, "--lockstep"],
                            stderr=subprocess.DEVNULL)
    procs.append(node)
    bag, out = tmp_path / "flight", tmp_path / "world.jsonl"
    sim = Sim("nh-center", "--lockstep", "--episodes", EPISODES, "--record", bag, "--out", out)
    procs.append(sim.proc)
    assert sim.proc.wait(timeout=600) == 0, sim.text()
    node.terminate()
    assert node.wait(timeout=20) == 0
    flown = episodes(out)

    # The same episodes with the same outcomes. The node's observation is
    # the env's to float rounding (the image is 32-bit), so a trajectory may
    # part from the in-process one by millimetres, or by a step at the end.
    assert [e["seed"] for e in flown] == [e["seed"] for e in evaluated] == [1_000_000 + i for i in range(EPISODES)]
    assert [e["outcome"] for e in flown] == [e["outcome"] for e in evaluated]
    for a, b in zip(flown, evaluated):
        assert abs(a["length"] - b["length"]) <= 2, (a["seed"], a["length"], b["length"])
        early = zip(a["trajectory"][:50], b["trajectory"][:50])
        assert max(math.dist(p, q) for p, q in early) < 1e-3, a["seed"]

    # The recording, read by rosbags.
    store = get_typestore(Stores.ROS2_HUMBLE)
    with Reader(bag) as reader:
        by_topic = {c.topic: c for c in reader.connections}
        assert {t: c.msgtype for t, c in by_topic.items()} == {
            "/clock": "rosgraph_msgs/msg/Clock", "/camera/depth/image_rect_raw": "sensor_msgs/msg/Image",
            "/camera/depth/camera_info": "sensor_msgs/msg/CameraInfo", "/odom": "nav_msgs/msg/Odometry",
            "/goal_pose": "geometry_msgs/msg/PoseStamped", "/uavnav/setpoint": "geometry_msgs/msg/TwistStamped",
            "/uavnav/reset": "std_msgs/msg/Empty"}
        for c in reader.connections:
            declared = get_types_from_msg(c.msgdef.data, c.msgtype)
            for name, fields in declared.items():
                if name != "std_msgs/msg/Empty":  # its IDL adds a dummy byte the .msg does not declare
                    assert store.fielddefs[name] == fields, name
        msgs = {t: [] for t in by_topic}
        for conn, _, raw in reader.messages():
            msgs[conn.topic].append(store.deserialize_cdr(raw, conn.msgtype))
    steps = sum(e["length"] for e in flown)
    for topic in ["/clock", "/camera/depth/image_rect_raw", "/camera/depth/camera_info", "/odom"]:
        assert len(msgs[topic]) == steps, topic
    assert len(msgs["/goal_pose"]) == EPISODES
    # Every state the world published is the episode's own, to the bit.
    states = [p for e in flown for p in e["trajectory"][:-1]]
    odom = [(m.pose.pose.position.x, m.pose.pose.position.y, m.pose.pose.position.z) for m in msgs["/odom"]]
    assert odom == [tuple(p) for p in states]
    # Each episode's goal is given in the odometry's frame at its first step.
    firsts = [sum(e["length"] for e in flown[:k]) for k in range(EPISODES)]
    assert [stamp_ns(m.header) for m in msgs["/goal_pose"]] == [stamp_ns(msgs["/odom"][i].header) for i in firsts]
    assert {m.header.frame_id for m in msgs["/goal_pose"]} == {m.header.frame_id for m in msgs["/odom"]} == {"odom"}
    # Stamps: the image, odometry and clock of a step share one, strictly
    # increasing; each step's setpoint carries it.
    images = [stamp_ns(m.header) for m in msgs["/camera/depth/image_rect_raw"]]
    assert images == [stamp_ns(m.header) for m in msgs["/odom"]]
    assert images == [m.clock.sec * 1_000_000_000 + m.clock.nanosec for m in msgs["/clock"]]
    assert all(a < b for a, b in zip(images, images[1:]))
    answered = [stamp_ns(m.header) for m in msgs["/uavnav/setpoint"]]
    assert sorted(set(answered)) == images
    # The image is the camera's depth in metres, as the camera info describes it.
    img, info = msgs["/camera/depth/image_rect_raw"][0], msgs["/camera/depth/camera_info"][0]
    assert (img.encoding, img.width, img.height, info.width, info.height) == ("32FC1", 90, 60, 90, 60)
    assert info.k[0] == pytest.approx(90 / (2 * math.tan(math.radians(45))))


def test_hostile_setpoints_are_dropped_and_a_reset_starts_the_episode_again(tmp_path, procs):
    sim = Sim("nh-center", "--lockstep", "--episodes", 1, "--max-wait", 120, "--record", tmp_path / "bag")
    procs.append(sim.proc)
    sim.wait_for("ros2 sim: publishing")
    dp = DomainParticipant(0)
    images = DataReader(dp, Topic(dp, "rt/camera/depth/image_rect_raw", ros.Image), qos=RELIABLE)
    goals = DataReader(dp, Topic(dp, "rt/goal_pose", ros.PoseStamped), qos=RELIABLE)
    accepted = DataWriter(dp, Topic(dp, "rt/uavnav/goal_accepted", ros.PoseStamped), qos=RELIABLE)
    setpoints = DataWriter(dp, Topic(dp, "rt/uavnav/setpoint", ros.TwistStamped), qos=RELIABLE)
    reset = DataWriter(dp, Topic(dp, "rt/uavnav/reset", ros.Empty), qos=RELIABLE)

    def take(reader, timeout=20.0):
        deadline = time.time() + timeout
        while time.time() < deadline:
            got = reader.take(N=100)
            if got:
                return got
            time.sleep(0.01)
        raise AssertionError(f"nothing arrived: {sim.text()}")

    def accept_goal():
        g = take(goals)[-1]
        accepted.write(g)
        return g

    def newest_image_stamp():
        return max(stamp_ns(m.header) for m in take(images))

    def setpoint(stamp_ns_, vx=1.0, frame="odom", nanosec=None):
        sec, ns = divmod(stamp_ns_, 1_000_000_000)
        return ros.TwistStamped(header=ros.Header(stamp=ros.Time(sec, ns if nanosec is None else nanosec), frame_id=frame),
                                twist=ros.Twist(linear=ros.Vector3(vx, 0.0, 0.0)))

    accept_goal()
    t0 = newest_image_stamp()
    hostile = [setpoint(t0, vx=math.nan), setpoint(t0, vx=math.inf), setpoint(t0, frame="map"),
               setpoint(t0, nanosec=2_000_000_000)]
    for m in hostile:
        setpoints.write(m)
    for needle in ["setpoint dropped: twist holds NaN", "setpoint dropped: twist holds inf",
                   'setpoint dropped: frame_id "map" is not the world\'s "odom"', "is not a time"]:
        sim.wait_for(needle, timeout=10)
    # None was flown: the world still waits on the first step (it sends it again).
    time.sleep(0.7)
    assert newest_image_stamp() == t0
    before = rss_kib(sim.proc.pid)
    for k in range(10_000):
        setpoints.write(hostile[k % len(hostile)])
    time.sleep(1.5)
    grown = (rss_kib(sim.proc.pid) - before) / 1024
    assert grown <= 50, f"the world grew by {grown:.1f} MiB over 10 000 hostile setpoints"
    assert newest_image_stamp() == t0
    # A valid answer flies the step: the next image is a step later.
    setpoints.write(setpoint(t0))
    deadline = time.time() + 10
    t1 = t0
    while t1 == t0 and time.time() < deadline:
        t1 = newest_image_stamp()
    assert t1 == t0 + 100_000_000, (t0, t1)
    # A reset: the episode starts again from its seed, its goal offered anew.
    reset.write(ros.Empty())
    sim.wait_for("ros2 sim: reset: episode 0 (seed 1000000) starts again")
    again = accept_goal()
    assert stamp_ns(again.header) > t1
    sim.proc.terminate()
    assert sim.proc.wait(timeout=20) == 0, sim.text()
    text = sim.text()
    assert len(text.splitlines()) < 400, len(text.splitlines())
    assert "more messages dropped in the last second" in text
    # Stopped, the recording is whole: rosbags reads it, the hostile setpoints in it.
    with Reader(tmp_path / "bag") as reader:
        counts = {c.topic: c.msgcount for c in reader.connections}
    assert counts["/uavnav/setpoint"] >= 1_000 and counts["/uavnav/reset"] == 1
    assert not (tmp_path / "bag.partial").exists()


def test_in_real_time_the_world_hovers_without_setpoints_and_flies_the_newest(procs):
    sim = Sim("nh-center", "--episodes", 1, "--max-age", 0.3)
    procs.append(sim.proc)
    sim.wait_for("ros2 sim: publishing")
    dp = DomainParticipant(0)
    best_effort = Qos(Policy.Reliability.BestEffort, Policy.History.KeepLast(50))
    odoms = DataReader(dp, Topic(dp, "rt/odom", ros.Odometry), qos=best_effort)
    setpoints = DataWriter(dp, Topic(dp, "rt/uavnav/setpoint", ros.TwistStamped), qos=best_effort)

    def states(n):
        """The next `n` states, one per step (the odometry the goal is
        offered with, once a second, repeats its step's)."""
        got = {}
        deadline = time.time() + 30
        while len(got) < n and time.time() < deadline:
            for m in odoms.take(N=100):
                got.setdefault(stamp_ns(m.header), m)
            time.sleep(0.02)
        assert len(got) >= n, sim.text()
        return [got[t] for t in sorted(got)]

    # No setpoint: it hovers, saying so, while simulated time goes on by Δt a step.
    hovering = states(5)
    sim.wait_for("ros2 sim: hover: no setpoint yet")
    stamps = [stamp_ns(m.header) for m in hovering]
    assert all(b - a == 100_000_000 for a, b in zip(stamps, stamps[1:])), stamps
    p = [m.pose.pose.position for m in hovering]
    assert max(abs(a.x - b.x) + abs(a.y - b.y) + abs(a.z - b.z) for a, b in zip(p, p[1:])) == 0.0
    # 2 m/s east, sent faster than the world steps: it flies 0.2 m a step
    # along its heading's share of east (it flies forward only).
    for _ in range(40):
        setpoints.write(ros.TwistStamped(header=ros.Header(frame_id="odom"),
                                         twist=ros.Twist(linear=ros.Vector3(2.0, 0.0, 0.0))))
        time.sleep(0.025)
        odoms.take(N=100)
    moving = states(3)
    q = moving[0].pose.pose.orientation
    yaw = math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y ** 2 + q.z ** 2))
    v = max(2.0 * math.cos(yaw), 0.0)
    # The command in force is the setpoint's (through the env's 32-bit action).
    assert moving[-1].twist.twist.linear.x == pytest.approx(v, rel=1e-6)
    pairs = [(a, b) for a, b in zip(moving, moving[1:])
             if stamp_ns(b.header) - stamp_ns(a.header) == 100_000_000 and b.twist.twist.linear.x > 0]
    a, b = pairs[-1][0].pose.pose.position, pairs[-1][1].pose.pose.position
    assert math.hypot(b.x - a.x, b.y - a.y) == pytest.approx(v * 0.1, rel=1e-6)
    sim.proc.terminate()
    assert sim.proc.wait(timeout=20) == 0, sim.text()


def rss_kib(pid: int) -> int:
    with open(f"/proc/{pid}/status") as f:
        return next(int(line.split()[1]) for line in f if line.startswith("VmRSS:"))


@pytest.mark.parametrize("args, says", [
    (["--episodes", "0"], "--episodes = 0 is not allowed"),
    (["--rate", "0"], "--rate = 0 is not allowed"),
    (["--max-wait", "nan"], "--max-wait = NaN is not allowed"),
    (["--domain-id", "300"], "--domain-id = 300 is not allowed"),
    (["--out", "/nonexistent/dir/x.jsonl"], "the directory /nonexistent/dir does not exist"),
])
def test_bad_flags_exit_2_with_one_line(args, says):
    res = subprocess.run([uavnav_binary(), "ros2", "sim", "nh-center", *args], capture_output=True, text=True)
    assert res.returncode == 2 and says in res.stderr and len(res.stderr.strip().splitlines()) == 1, res.stderr


def test_an_existing_recording_or_episode_file_is_never_replaced(tmp_path):
    bag = tmp_path / "bag"
    bag.mkdir()
    (bag / "keep").write_text("mine")
    out = tmp_path / "episodes.jsonl"
    out.write_text("mine\n")
    for flag, path in [("--record", bag), ("--out", out)]:
        res = subprocess.run([uavnav_binary(), "ros2", "sim", "nh-center", flag, path], capture_output=True, text=True)
        assert res.returncode == 2 and "already exists" in res.stderr, res.stderr
    assert (bag / "keep").read_text() == "mine" and out.read_text() == "mine\n"
    assert not (tmp_path / "bag.partial").exists()
