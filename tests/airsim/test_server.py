"""`uavnav airsim-server` driven by the official `airsim` client (1.8.1):
the calls answer in AirSim's forms, motion follows the commanded velocity,
frame and yaw mode in simulated time, paused time advances only when
continued, images are the camera's, and the band risks computed here from a
served image equal the fast sensor's (our env at the same pose)."""

import math

import airsim
import msgpackrpc
import numpy as np
import pytest
from conftest import client, ned

START = np.array([0.0, 0.0, -5.0])  # nh-center's start, NED




def ned_yaw(q):
    return airsim.to_eularian_angles(q)[2]


def test_the_handshake_and_switches(server):
    c = client(server)
    assert c.ping() is True
    assert c.getServerVersion() == 1 and c.getMinRequiredClientVersion() == 1
    assert c.isApiControlEnabled() is False
    c.enableApiControl(True)
    assert c.isApiControlEnabled() is True
    assert c.armDisarm(True) is True
    assert c.simIsPause() is False
    c.simPause(True)
    assert c.simIsPause() is True
    c.simPrintLogMessage("hello ", "world")
    with pytest.raises(msgpackrpc.error.RPCError, match="nonexistent function 'noSuchCall'"):
        c.client.call("noSuchCall", 1)
    assert c.ping() is True  # the connection survives


def test_velocity_commands_move_by_v_times_duration_in_simulated_time(server):
    c = client(server)
    np.testing.assert_allclose(ned(c.simGetVehiclePose().position), START, atol=1e-12)
    c.moveByVelocityAsync(1.5, -2.0, 0.5, 2.0).join()
    s = c.getMultirotorState()
    np.testing.assert_allclose(ned(s.kinematics_estimated.position), START + [3.0, -4.0, 1.0], atol=1e-9)
    assert s.timestamp == 2_000_000_000 and s.landed_state == airsim.LandedState.Flying
    # Body frame: forward, right, down of a vehicle turned to NED yaw 90° (east).
    c.simSetVehiclePose(airsim.Pose(airsim.Vector3r(0, 0, -5), airsim.to_quaternion(0, 0, math.pi / 2)), True)
    c.moveByVelocityBodyFrameAsync(2.0, 1.0, 0.0, 1.0).join()
    np.testing.assert_allclose(ned(c.simGetVehiclePose().position), [-1.0, 2.0, -5.0], atol=1e-9)
    # Holding an altitude: z is reached, the horizontal velocity kept.
    c.moveByVelocityZAsync(1.0, 0.0, -6.0, 3.0).join()
    np.testing.assert_allclose(ned(c.simGetVehiclePose().position), [2.0, 2.0, -6.0], atol=1e-6)


def test_yaw_modes_and_drivetrains(server):
    c = client(server)
    c.moveByVelocityAsync(0, 0, 0, 1.5, yaw_mode=airsim.YawMode(True, 20.0)).join()  # 20 deg/s clockwise
    assert math.degrees(ned_yaw(c.simGetVehiclePose().orientation)) == pytest.approx(30.0, abs=1e-6)
    c.moveByVelocityAsync(0, 0, 0, 5.0, yaw_mode=airsim.YawMode(False, -45.0)).join()
    assert math.degrees(ned_yaw(c.simGetVehiclePose().orientation)) == pytest.approx(-45.0, abs=1e-6)
    c.moveByVelocityAsync(0, 1.0, 0, 5.0, drivetrain=airsim.DrivetrainType.ForwardOnly).join()  # face east
    assert math.degrees(ned_yaw(c.simGetVehiclePose().orientation)) == pytest.approx(90.0, abs=1e-6)


def test_position_commands_take_distance_over_speed(server):
    c = client(server)
    c.moveToPositionAsync(0.0, 10.0, -5.0, 2.0).join()  # 10 m at 2 m/s along the street
    s = c.getMultirotorState()
    assert s.collision.has_collided is False
    np.testing.assert_allclose(ned(s.kinematics_estimated.position), [0.0, 10.0, -5.0], atol=0.011)
    assert s.timestamp / 1e9 == pytest.approx(5.0, abs=0.011)
    c.moveToZAsync(-7.0, 1.0).join()
    assert c.simGetVehiclePose().position.z_val == pytest.approx(-7.0, abs=0.011)
    c.landAsync().join()
    s = c.getMultirotorState()
    assert s.kinematics_estimated.position.z_val == pytest.approx(0.0, abs=1e-9) and s.landed_state == 0
    c.takeoffAsync().join()
    assert c.simGetVehiclePose().position.z_val == pytest.approx(-5.0, abs=0.011)


def test_paused_time_advances_only_when_continued(server):
    c = client(server)
    c.simPause(True)
    job = c.moveByVelocityAsync(2.0, 0.0, 0.0, 1.0)
    np.testing.assert_allclose(ned(c.simGetVehiclePose().position), START, atol=1e-12)
    c.simContinueForTime(0.25)
    np.testing.assert_allclose(ned(c.simGetVehiclePose().position), START + [0.5, 0, 0], atol=1e-9)
    c.simContinueForTime(1.0)
    job.join()
    np.testing.assert_allclose(ned(c.simGetVehiclePose().position), START + [2.0, 0, 0], atol=1e-9)
    assert c.getMultirotorState().timestamp == 1_250_000_000


def test_collisions_stop_the_vehicle_and_are_reported(server):
    c = client(server)
    box = c.simGetObjectPose("obstacle_0").position  # a house's centre
    assert c.simGetCollisionInfo().has_collided is False
    c.simSetVehiclePose(airsim.Pose(box, airsim.to_quaternion(0, 0, 0)), True)
    assert c.simGetCollisionInfo().has_collided is False  # ignore_collision
    c.simSetVehiclePose(airsim.Pose(box, airsim.to_quaternion(0, 0, 0)), False)
    info = c.simGetCollisionInfo()
    assert info.has_collided is True and info.object_name == "obstacle"
    c.reset()
    assert c.simGetCollisionInfo().has_collided is False
    np.testing.assert_allclose(ned(c.simGetVehiclePose().position), START, atol=1e-12)
    # Fly at the house's centre: the flight stops within the crash distance
    # (1 m) of its surface, short of the target, and stays stopped.
    c.moveToPositionAsync(box.x_val, box.y_val, box.z_val, 5.0).join()
    info = c.simGetCollisionInfo()
    assert info.has_collided is True
    stopped = ned(c.simGetVehiclePose().position)
    assert np.linalg.norm(stopped - ned(box)) > 0.5
    c.moveByVelocityAsync(5.0, 0.0, 0.0, 1.0).join()
    np.testing.assert_allclose(ned(c.simGetVehiclePose().position), stopped)


def test_unknown_objects_have_a_nan_pose(server):
    c = client(server)
    names = c.simListSceneObjects()
    assert names[0] == "obstacle_0" and len(names) > 1000
    assert math.isnan(c.simGetObjectPose("no such object").position.x_val)


def depth(c, kind):
    (r,) = c.simGetImages([airsim.ImageRequest("front_center", kind, True, False)])
    return np.array(r.image_data_float, dtype=np.float64).reshape(r.height, r.width), r


def test_images_and_the_band_risks_of_eq_7(server):
    """The risks 1 − min(d)/range per band of a served DepthPlanar image equal
    the fast closed-form sensor's (our env's telemetry) at the same poses."""
    import uavnav  # noqa: F401 (the wheel, for the env)
    from uavnav.envs import UavNavEnv

    c = client(server)
    env = UavNavEnv("nh-center")
    obs, _ = env.reset(seed=1_000_003)
    assert c.simGetCameraInfo("0").fov == 90.0
    rng = np.random.default_rng(0)
    checked = 0
    for _ in range(120):
        t = env.unwrapped.telemetry()
        x, y, z = t["position"]
        c.simSetVehiclePose(airsim.Pose(airsim.Vector3r(x, -y, -z), airsim.to_quaternion(0, 0, -t["yaw"])), True)
        planar, r = depth(c, airsim.ImageType.DepthPlanar)
        assert (r.width, r.height) == (90, 60)
        np.testing.assert_allclose(ned(r.camera_position), [x, -y, -z], atol=1e-12)
        risks = 1.0 - np.minimum(planar, 15.0).reshape(60, 5, 18).min(axis=(0, 2)) / 15.0
        np.testing.assert_allclose(np.clip(risks, 0, 1), obs[:5], atol=1e-4)  # p1..p5 of the observation
        checked += 1
        obs, _, term, trunc, _ = env.step(rng.uniform(-1, 1, 3).astype(np.float32))
        if term or trunc:
            break
    assert checked > 20
    # Perspective depth is the planar depth along each pixel's ray: × √(1 + u² + v²).
    persp, _ = depth(c, airsim.ImageType.DepthPerspective)
    planar, _ = depth(c, airsim.ImageType.DepthPlanar)
    u = math.tan(math.radians(45.0)) * (2 * (np.arange(90) + 0.5) / 90 - 1)
    v = math.tan(math.radians(45.0)) * 60 / 90 * (1 - 2 * (np.arange(60) + 0.5) / 60)
    np.testing.assert_allclose(persp, planar * np.sqrt(1 + u[None, :] ** 2 + v[:, None] ** 2), rtol=1e-6)
    (vis,) = c.simGetImages([airsim.ImageRequest("0", airsim.ImageType.DepthVis, False, False)])
    img = np.frombuffer(vis.image_data_uint8, dtype=np.uint8).reshape(60, 90, 3)
    np.testing.assert_array_equal(img[:, :, 0], np.round(255 * np.clip(planar / 15.0, 0, 1)).astype(np.uint8))
    with pytest.raises(msgpackrpc.error.RPCError, match="camera name `nose`"):
        c.simGetImages([airsim.ImageRequest("nose", airsim.ImageType.DepthPlanar, True, False)])


def test_scene_images_and_png_compression(server):
    """The Scene image: three channels (B, G, R uncompressed, as AirSim), the
    sky exactly where nothing is within the range, the ground and obstacles
    elsewhere; compressed images are PNG files that decode (Pillow) to the
    uncompressed ones."""
    import io

    from PIL import Image

    c = client(server)
    c.simSetVehiclePose(airsim.Pose(airsim.Vector3r(0, 0, -5), airsim.to_quaternion(0, 0, 0.3)), True)
    planar, _ = depth(c, airsim.ImageType.DepthPlanar)
    scene, scene_png, vis, vis_png = c.simGetImages([
        airsim.ImageRequest("0", airsim.ImageType.Scene, False, False),
        airsim.ImageRequest("0", airsim.ImageType.Scene, False, True),
        airsim.ImageRequest("0", airsim.ImageType.DepthVis, False, False),
        airsim.ImageRequest("0", airsim.ImageType.DepthVis, False, True),
    ])
    bgr = np.frombuffer(scene.image_data_uint8, dtype=np.uint8).reshape(60, 90, 3)
    sky = planar >= 15.0
    assert 0 < sky.sum() < sky.size  # this pose sees both
    assert (bgr[sky] == [235, 200, 170]).all()  # the sky colour, B G R
    near = planar < 0.9 * 15.0  # farther points fade into the sky colour
    assert near.any() and not (bgr[near] == [235, 200, 170]).all(axis=1).any()
    rgb = np.asarray(Image.open(io.BytesIO(bytes(scene_png.image_data_uint8))))
    assert scene_png.image_data_uint8[:8] == b"\x89PNG\r\n\x1a\n"
    np.testing.assert_array_equal(rgb, bgr[:, :, ::-1])
    vis_img = np.asarray(Image.open(io.BytesIO(bytes(vis_png.image_data_uint8))))
    np.testing.assert_array_equal(vis_img, np.frombuffer(vis.image_data_uint8, dtype=np.uint8).reshape(60, 90, 3))
    # Every depth kind as floats and as 8-bit PNG: metres (DepthVis: 0 to 1
    # at the range), and bytes of 255 at the range.
    persp, _ = depth(c, airsim.ImageType.DepthPerspective)
    for kind, metres in [(airsim.ImageType.DepthPlanar, planar), (airsim.ImageType.DepthPerspective, persp),
                         (airsim.ImageType.DepthVis, planar)]:
        as_float, as_png = c.simGetImages([airsim.ImageRequest("0", kind, True, False),
                                           airsim.ImageRequest("0", kind, False, True)])
        want = metres / 15.0 if kind == airsim.ImageType.DepthVis else metres
        np.testing.assert_allclose(np.array(as_float.image_data_float).reshape(60, 90),
                                   np.minimum(want, 1.0) if kind == airsim.ImageType.DepthVis else want, rtol=1e-6)
        img = np.asarray(Image.open(io.BytesIO(bytes(as_png.image_data_uint8))))[:, :, 0]
        np.testing.assert_array_equal(img, np.round(255 * np.clip(metres / 15.0, 0, 1)).astype(np.uint8))
