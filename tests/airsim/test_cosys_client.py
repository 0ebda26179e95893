"""The same server driven by Cosys-AirSim's client (`cosysairsim` 3.5.0 on
PyPI, the maintained AirSim fork's; Colosseum publishes none): the calls it
shares with AirSim 1.8.1 answer alike. Runs in a virtualenv of its own
(`scripts/test-airsim`: its rpc-msgpack / msgpack 1 / tornado 6 conflict with
the official client's); skipped where `cosysairsim` is absent."""

import math

import numpy as np
import pytest

cosys = pytest.importorskip("cosysairsim")

START = np.array([0.0, 0.0, -5.0])  # nh-center's start, NED


def ned(p):
    return np.array([p.x_val, p.y_val, p.z_val])


def test_a_cosys_airsim_session(server):
    from uavnav.envs import UavNavEnv

    c = cosys.MultirotorClient(port=server)
    c.confirmConnection()
    c.enableApiControl(True)
    assert c.isApiControlEnabled() is True and c.armDisarm(True) is True
    np.testing.assert_allclose(ned(c.simGetVehiclePose().position), START, atol=1e-12)
    # Velocity for a duration, in simulated time: v·T.
    c.moveByVelocityAsync(1.5, -2.0, 0.5, 2.0).join()
    np.testing.assert_allclose(ned(c.getMultirotorState().kinematics_estimated.position), START + [3, -4, 1], atol=1e-9)
    # Teleport, then the pose and the band risks of a DepthPlanar image
    # against our env's observation at the same pose.
    env = UavNavEnv("nh-center")
    obs, _ = env.reset(seed=1_000_001)
    for _ in range(15):
        obs, *_ = env.step(np.array([0.6, 0.0, 0.3], dtype=np.float32))
    t = env.unwrapped.telemetry()
    x, y, z = t["position"]
    q = cosys.euler_to_quaternion(0, 0, -t["yaw"])
    c.simSetVehiclePose(cosys.Pose(cosys.Vector3r(x, -y, -z), q), True)
    pose = c.simGetVehiclePose()
    np.testing.assert_allclose(ned(pose.position), [x, -y, -z], atol=1e-9)
    assert math.isclose(cosys.quaternion_to_euler_angles(pose.orientation)[2], -t["yaw"], abs_tol=1e-9)
    (r,) = c.simGetImages([cosys.ImageRequest("front_center", cosys.ImageType.DepthPlanar, True, False)])
    planar = np.array(r.image_data_float, dtype=np.float64).reshape(r.height, r.width)
    risks = 1.0 - np.minimum(planar, 15.0).reshape(60, 5, 18).min(axis=(0, 2)) / 15.0
    np.testing.assert_allclose(np.clip(risks, 0, 1), obs[:5], atol=1e-4)
    # A teleport into a house is a collision; reset clears it.
    box = c.simGetObjectPose("obstacle_0").position
    c.simSetVehiclePose(cosys.Pose(box, cosys.Quaternionr()), False)
    assert c.simGetCollisionInfo().has_collided is True
    c.reset()
    assert c.simGetCollisionInfo().has_collided is False
