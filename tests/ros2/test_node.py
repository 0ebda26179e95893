"""`uavnav ros2 node` against an independent DDS implementation: Eclipse
Cyclone DDS publishes a depth camera (848x480 16UC1, fragmented on the
wire), its camera info, odometry and a goal under ROS 2's type names and
`rt/` topics; the node's setpoints are checked against the exported ONNX
model fed by a NumPy resampling and the NumPy front end on the same
inputs; the watchdog hovers when inputs stop; goals in another frame and
values that are not finite are dropped, never flown; a camera narrower
than the trained one is refused at start."""

import json
import math
import subprocess
import time

import numpy as np
import onnxruntime as ort
import pytest
from conftest import RUN, uavnav_binary
from cyclonedds.core import Policy, Qos
from cyclonedds.domain import DomainParticipant
from cyclonedds.pub import DataWriter
from cyclonedds.sub import DataReader
from cyclonedds.topic import Topic

import ros_types as ros
from uavnav.front_end import FrontEnd

W, H = 848, 480
# A wide camera (110° across, 2·atan(tan 55° · 480/848) = 77.9° down),
# its principal point off the middle: it covers the trained 90° x 67.4°.
FX = W / (2 * math.tan(math.radians(55)))
CX, CY = W / 2 - 0.5 + 3.0, H / 2 - 0.5 - 2.0
BEST_EFFORT = Qos(Policy.Reliability.BestEffort, Policy.History.KeepLast(5))
RELIABLE = Qos(Policy.Reliability.Reliable(1_000_000_000), Policy.History.KeepLast(10))


@pytest.fixture(scope="module")
def onnx_file(tmp_path_factory):
    out = tmp_path_factory.mktemp("onnx") / "policy.onnx"
    res = subprocess.run([uavnav_binary(), "export", RUN, "--out", out, "--physical-units"],
                         capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    return out


@pytest.fixture(scope="module")
def model(onnx_file):
    session = ort.InferenceSession(str(onnx_file))
    meta = session.get_modelmeta().custom_metadata_map
    return session, FrontEnd.from_metadata(meta), json.loads(meta["uavnav.camera"])


class World:
    """Cyclone's side: writers of the node's inputs, a reader of its setpoints."""

    def __init__(self):
        self.dp = DomainParticipant(0)
        w = lambda name, t, q=BEST_EFFORT: DataWriter(self.dp, Topic(self.dp, name, t), qos=q)
        self.image = w("rt/camera/depth/image_rect_raw", ros.Image)
        self.info = w("rt/camera/depth/camera_info", ros.CameraInfo)
        self.odom = w("rt/odom", ros.Odometry)
        self.goal = w("rt/goal_pose", ros.PoseStamped, RELIABLE)
        self.setpoints = DataReader(self.dp, Topic(self.dp, "rt/uavnav/setpoint", ros.TwistStamped), qos=BEST_EFFORT)
        self.px4_mode = DataReader(self.dp, Topic(self.dp, "rt/fmu/in/offboard_control_mode", ros.OffboardControlMode), qos=BEST_EFFORT)
        self.px4_sp = DataReader(self.dp, Topic(self.dp, "rt/fmu/in/trajectory_setpoint", ros.TrajectorySetpoint), qos=BEST_EFFORT)

    def wait_matched(self, timeout=20.0):
        deadline = time.time() + timeout
        while time.time() < deadline:
            writers = [self.image, self.info, self.odom, self.goal]
            if all(len(x.get_matched_subscriptions()) for x in writers) and len(self.setpoints.get_matched_publications()):
                return
            time.sleep(0.1)
        raise AssertionError("the node's readers and writer were never matched")

    def setpoint(self, stamp: tuple[int, int] | None, timeout=5.0) -> ros.TwistStamped:
        """The next setpoint (with `stamp`, if given)."""
        deadline = time.time() + timeout
        while time.time() < deadline:
            for s in self.setpoints.take(N=100):
                if stamp is None or (s.header.stamp.sec, s.header.stamp.nanosec) == stamp:
                    return s
            time.sleep(0.005)
        raise AssertionError(f"no setpoint stamped {stamp}")


def camera_info(fx=FX) -> ros.CameraInfo:
    return ros.CameraInfo(header=ros.Header(frame_id="camera_depth_optical_frame"), height=H, width=W,
                          distortion_model="plumb_bob", d=[0.0] * 5,
                          k=[fx, 0, CX, 0, fx, CY, 0, 0, 1], r=[1, 0, 0, 0, 1, 0, 0, 0, 1],
                          p=[fx, 0, CX, 0, 0, fx, CY, 0, 0, 0, 1, 0])


def odometry(p, yaw, frame="odom") -> ros.Odometry:
    q = ros.Quaternion(0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))
    return ros.Odometry(header=ros.Header(frame_id=frame), child_frame_id="base_link",
                        pose=ros.PoseWithCovariance(pose=ros.Pose(position=ros.Point(*p), orientation=q)))


def goal(p, frame="odom") -> ros.PoseStamped:
    return ros.PoseStamped(header=ros.Header(frame_id=frame), pose=ros.Pose(position=ros.Point(*p)))


def depth_mm(seed: int) -> np.ndarray:
    """A depth image in millimetres: a slanted floor-like ramp, a few near
    boxes, and holes (0: no measurement)."""
    rng = np.random.default_rng(seed)
    d = np.tile(np.linspace(4000, 20000, W), (H, 1)) + np.linspace(0, 3000, H)[:, None]
    for _ in range(4):
        x, y = rng.integers(0, W - 120), rng.integers(0, H - 80)
        d[y:y + 80, x:x + 120] = rng.uniform(1500, 9000)
    d[rng.random((H, W)) < 0.02] = 0
    return d.astype(np.uint16)


def image(mm: np.ndarray, sec: int) -> ros.Image:
    return ros.Image(header=ros.Header(stamp=ros.Time(sec, 500), frame_id="camera_depth_optical_frame"),
                     height=H, width=W, encoding="16UC1", is_bigendian=0, step=2 * W, data=mm.tobytes())


def resample(mm: np.ndarray, camera: dict) -> np.ndarray:
    """The camera's image on the trained pinhole, by NumPy: each trained
    pixel the minimum of the depths whose pixel centre's ray falls into it
    (NaN where nothing was measured)."""
    w, h = camera["width"], camera["height"]
    th = math.tan(math.radians(camera["hfov_deg"]) / 2)
    tv = th * h / w
    j, i = np.mgrid[0:H, 0:W]
    c = np.floor(((i - CX) / FX / th + 1) * w / 2).astype(int)
    r = np.floor(((j - CY) / FX / tv + 1) * h / 2).astype(int)
    inside = (c >= 0) & (c < w) & (r >= 0) & (r < h)
    m = mm.astype(np.float64) / 1000.0
    m[m <= 0] = np.inf
    out = np.full(h * w, np.inf)
    np.minimum.at(out, (r * w + c)[inside], m[inside])
    assert np.isfinite(out).sum() > 0.9 * out.size  # every trained pixel has camera pixels (finer camera)
    return np.where(np.isinf(out), np.nan, out).reshape(h, w)


def expected(model, mm, pos, yaw, goal_p, d0, command):
    session, front, camera = model
    obs = front.observation(resample(mm, camera), pos, yaw, goal_p, d0, command)
    v_xy, v_z, w = session.run(None, {"observation": obs[None]})[0][0]
    return np.array([v_xy * math.cos(yaw), v_xy * math.sin(yaw), v_z, w]), (v_xy, v_z)


def twist(s: ros.TwistStamped) -> np.ndarray:
    return np.array([s.twist.linear.x, s.twist.linear.y, s.twist.linear.z, s.twist.angular.z])


def start_flying(node, world, pos, yaw, goal_p, needle):
    """The camera info and odometry a few times (best effort), then the goal, until the node has it."""
    for _ in range(3):
        world.info.write(camera_info())
        world.odom.write(odometry(pos, yaw))
        time.sleep(0.1)
    world.goal.write(goal(goal_p))
    node.wait_for(needle)


def fly_and_compare(node, model, seeds, first_sec):
    """Starts a flight from (1, -2, 5), heading 0.3, to the goal (40, 6, 6.5)
    and sends one image per seed, each after its odometry, stamped
    `first_sec + k`: every setpoint must be the model's on the same inputs.
    Returns the world, for the caller's further checks."""
    node.wait_for("ros2 node: listening")
    world = World()
    world.wait_matched()
    pos, yaw, goal_p = (1.0, -2.0, 5.0), 0.3, (40.0, 6.0, 6.5)
    start_flying(node, world, pos, yaw, goal_p, "ros2 node: goal (40.00, 6.00, 6.50)")
    d0 = math.hypot(goal_p[0] - pos[0], goal_p[1] - pos[1])
    command = (0.0, 0.0)
    for k, seed in enumerate(seeds):
        mm = depth_mm(seed)
        world.odom.write(odometry(pos, yaw))
        world.image.write(image(mm, first_sec + k))
        try:
            got = twist(world.setpoint((first_sec + k, 500)))
        except AssertionError as e:
            raise AssertionError(f"{e}: {node.text()}")
        want, command = expected(model, mm, pos, yaw, goal_p, d0, command)
        np.testing.assert_allclose(got, want, atol=1e-5, err_msg=f"image {k}: {node.text()}")
    return world


@pytest.mark.parametrize("source", ["run", "onnx"])
def test_setpoints_are_the_onnx_models_on_the_same_inputs(model, onnx_file, node_factory, source):
    """The node flying the run's policy, or the exported file itself (run by tract)."""
    node = node_factory(RUN if source == "run" else onnx_file, "--period", "0", "--max-age", "5", "--px4")
    world = fly_and_compare(node, model, range(4), 100)
    assert world.setpoint(None).header.frame_id == "odom"
    # PX4's pair: velocity only, NED, the yaw rate clockwise.
    mode = world.px4_mode.take(N=100)[-1]
    sp = world.px4_sp.take(N=100)[-1]
    assert mode.velocity and not (mode.position or mode.attitude or mode.body_rate)
    assert all(math.isnan(x) for x in [*sp.position, *sp.acceleration, sp.yaw])
    assert node.stop() == 0
    assert "stopped after" in node.text()
    assert ("run by tract" in node.text()) == (source == "onnx")


def test_a_model_exported_with_its_front_end_is_refused_in_one_line(tmp_path):
    out = tmp_path / "front.onnx"
    res = subprocess.run([uavnav_binary(), "export", RUN, "--out", out, "--front-end"], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    res = subprocess.run([uavnav_binary(), "ros2", "node", out], capture_output=True, text=True, timeout=60)
    assert res.returncode == 2 and "exported with --front-end" in res.stderr, res.stderr
    assert len(res.stderr.strip().splitlines()) == 1, res.stderr


def test_the_watchdog_hovers_when_inputs_stop_and_bad_messages_are_dropped(model, node_factory):
    node = node_factory(RUN, "--period", "0.1", "--max-age", "0.3")
    node.wait_for("ros2 node: listening")
    world = World()
    world.wait_matched()
    pos, yaw = (0.0, 0.0, 5.0), 0.0
    world.info.write(camera_info())
    world.odom.write(odometry(pos, yaw))
    time.sleep(0.3)
    node.wait_for("hover: no image yet")
    # A goal in another frame, then one with a NaN: dropped, never flown to.
    world.goal.write(goal((30.0, 0.0, 5.0), frame="map"))
    node.wait_for('frame_id "map" is not the odometry\'s "odom"')
    world.goal.write(goal((math.nan, 0.0, 5.0)))
    node.wait_for("goal dropped: position holds NaN")
    world.goal.write(goal((30.0, 0.0, 5.0)))
    node.wait_for("ros2 node: goal (30.00, 0.00, 5.00)")
    # Odometry with a NaN is dropped; the last good one is kept.
    world.odom.write(odometry((math.nan, 0.0, 5.0), yaw))
    node.wait_for("odometry dropped: pose holds NaN")
    # Fresh inputs: it flies (a non-zero setpoint with the image's stamp).
    t0 = time.time()
    flying = None
    while time.time() - t0 < 3 and flying is None:
        world.odom.write(odometry(pos, yaw))
        world.image.write(image(depth_mm(1), 7))
        time.sleep(0.05)
        for s in world.setpoints.take(N=100):
            if s.header.stamp.sec == 7:
                flying = s
    assert flying is not None and np.abs(twist(flying)).max() > 0
    # Inputs stop: within the limit plus a period, zero-velocity setpoints and a warning.
    world.setpoints.take(N=1000)
    time.sleep(0.6)
    hovers = [twist(s) for s in world.setpoints.take(N=1000)]
    assert hovers and np.all(np.array(hovers[-3:]) == 0.0), hovers[-3:]
    node.wait_for("s old (limit 0.30 s)")
    # An image whose size disagrees with its header is dropped.
    bad = image(depth_mm(2), 8)
    bad.data = bad.data[: len(bad.data) // 2]
    world.image.write(bad)
    node.wait_for("image dropped: 407040 bytes of data with step 1696 disagree")
    node.stop()


def test_a_camera_narrower_than_the_trained_one_is_refused_at_start(node_factory):
    node = node_factory(RUN)
    node.wait_for("ros2 node: listening")
    world = World()
    world.wait_matched()
    # 848 px at fx = 600: 2·atan(424/600) = 70.5° across, narrower than 90°.
    world.info.write(camera_info(fx=600.0))
    assert node.proc.wait(timeout=20) == 2
    lines = [l for l in node.text().splitlines() if l.startswith("error:")]
    assert len(lines) == 1 and "narrower than the policy's camera" in lines[0], node.text()


def rss_kib(pid: int) -> int:
    with open(f"/proc/{pid}/status") as f:
        return next(int(line.split()[1]) for line in f if line.startswith("VmRSS:"))


def test_ten_thousand_hostile_messages_are_dropped_with_bounded_memory(model, node_factory):
    node = node_factory(RUN, "--period", "0", "--max-age", "5")
    node.wait_for("ros2 node: listening")
    world = World()
    world.wait_matched()
    pos, yaw = (0.0, 0.0, 5.0), 0.0
    start_flying(node, world, pos, yaw, (30.0, 0.0, 5.0), "ros2 node: goal (30.00, 0.00, 5.00)")
    world.image.write(image(depth_mm(0), 1))
    world.setpoint((1, 500))
    before = rss_kib(node.proc.pid)
    bad_image = image(depth_mm(1), 2)
    bad_image.data = bad_image.data[:1000]  # says 848x480, carries 1000 bytes
    liar = ros.Image(header=ros.Header(), height=480, width=848, encoding="16UC1", step=1696, data=b"")
    odd = ros.Image(header=ros.Header(), height=480, width=848, encoding="rgb8", step=2544, data=b"\0" * 16)
    nan_odom = odometry((math.nan, 0.0, 5.0), yaw)
    bad_quat = odometry(pos, yaw)
    bad_quat.pose.pose.orientation = ros.Quaternion(0.0, 0.0, 0.0, 0.0)
    narrow = camera_info(fx=600.0)
    hostile = [
        (world.image, bad_image), (world.image, liar), (world.image, odd),
        (world.odom, nan_odom), (world.odom, bad_quat),
        (world.goal, goal((math.inf, 0.0, 5.0))), (world.goal, goal((1.0, 2.0, 3.0), frame="elsewhere")),
        (world.info, narrow),
    ]
    # Each kind once, apart, so each is the latest of its topic when taken: its line.
    for w, m in hostile:
        w.write(m)
        time.sleep(0.15)
    for needle in ["image dropped: 1000 bytes of data", "image dropped: 0 bytes of data",
                   'encoding "rgb8" is not a depth image', "odometry dropped: pose holds NaN",
                   "is not a unit quaternion", "goal dropped: position holds inf",
                   'frame_id "elsewhere"', "camera info dropped (the camera in use stays)"]:
        node.wait_for(needle, timeout=5)
    # Then a flood of them.
    for k in range(10_000):
        w, m = hostile[k % len(hostile)]
        w.write(m)
        if k % 200 == 0:
            time.sleep(0.02)  # let best-effort readers keep up
    time.sleep(1.0)
    grown = (rss_kib(node.proc.pid) - before) / 1024
    assert grown <= 50, f"the node grew by {grown:.1f} MiB over 10 000 hostile messages"
    # It still flies, with the camera and the goal it had.
    world.odom.write(odometry(pos, yaw))
    world.image.write(image(depth_mm(2), 3))
    s = world.setpoint((3, 500))
    assert np.abs(twist(s)).max() > 0
    assert node.stop() == 0
    text = node.text()
    # A flood is said in a few lines a second, not one a message.
    assert len(text.splitlines()) < 400, len(text.splitlines())
    assert "more messages dropped in the last second" in text


@pytest.fixture(scope="module")
def image_run(tmp_path_factory):
    """A policy that sees the 12 x 16 depth image (issue 36), briefly trained, and its ONNX file."""
    base = tmp_path_factory.mktemp("image")
    sets = ['env.observation="image"', "train.learning_starts=200", "eval.every=400", "eval.test_episodes=1",
            "eval.episodes=1"]
    cmd = [uavnav_binary(), "train", "--method", "sac", "--scenario", "nh-center", "--steps", "500", "--seed", "4",
           "--out", base / "run"]
    for s in sets:
        cmd += ["--set", s]
    res = subprocess.run(cmd, capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    onnx = base / "image.onnx"
    res = subprocess.run([uavnav_binary(), "export", base / "run", "--out", onnx, "--physical-units"],
                         capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    session = ort.InferenceSession(str(onnx))
    meta = session.get_modelmeta().custom_metadata_map
    return base / "run", (session, FrontEnd.from_metadata(meta), json.loads(meta["uavnav.camera"]))


def test_an_image_policy_flies_on_the_images_cells(image_run, node_factory):
    """The node computes an image policy's cells from the camera's image (each
    cell the least depth of the trained pixels it holds, 8 bits): its
    setpoints are the exported model's on the cells NumPy computes."""
    run, model = image_run
    assert model[1].seen == "image" and model[1].cells_shape == (12, 16)
    node = node_factory(run, "--period", "0", "--max-age", "5")
    fly_and_compare(node, model, range(10, 13), 200)
    assert node.stop() == 0
