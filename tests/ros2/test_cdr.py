"""Our messages' bytes, against two independent CDR encoders: the vectors
in crates/uavnav-ros2/tests/cdr_vectors.json are what our encoder writes
(crates/uavnav-ros2/tests/cdr.rs checks it); here Cyclone DDS's encoder
and the `rosbags` serializer (ROS 2 Humble's message definitions, and
px4_msgs release/1.15's from their .msg text) write the same bytes for
the same values (tests/ros2/cdr_values.py)."""

import json
from pathlib import Path

import numpy as np
import pytest
from rosbags.interfaces import Nodetype
from rosbags.typesys import Stores, get_typestore, get_types_from_msg

import ros_types as ros
from cdr_values import VALUES

VECTORS = json.loads((Path(__file__).resolve().parents[2] / "crates" / "uavnav-ros2" / "tests" /
                      "cdr_vectors.json").read_text())["vectors"]

PX4 = {
    "px4_msgs/msg/OffboardControlMode": "uint64 timestamp\nbool position\nbool velocity\nbool acceleration\n"
                                        "bool attitude\nbool body_rate\nbool thrust_and_torque\nbool direct_actuator\n",
    "px4_msgs/msg/TrajectorySetpoint": "uint64 timestamp\nfloat32[3] position\nfloat32[3] velocity\n"
                                       "float32[3] acceleration\nfloat32[3] jerk\nfloat32 yaw\nfloat32 yawspeed\n",
}


@pytest.fixture(scope="module")
def store():
    ts = get_typestore(Stores.ROS2_HUMBLE)
    for name, text in PX4.items():
        ts.register(get_types_from_msg(text, name))
    return ts


def rosbags_message(ts, typename: str, value):
    """A rosbags message of `typename` from plain data, by its field definitions."""
    fields = {}
    for name, (kind, detail) in ts.fielddefs[typename][1]:
        v = value[name]
        if kind == Nodetype.NAME:
            fields[name] = rosbags_message(ts, detail, v)
        elif kind in (Nodetype.ARRAY, Nodetype.SEQUENCE):
            (_, (base, _)), *_ = detail
            fields[name] = np.frombuffer(v, np.uint8).copy() if isinstance(v, bytes) else np.array(v, np.dtype(base))
        else:
            fields[name] = v
    return ts.types[typename](**fields)


def cyclone_message(typename: str, value):
    cls = {"sensor_msgs/msg/Image": ros.Image, "sensor_msgs/msg/CameraInfo": ros.CameraInfo,
           "nav_msgs/msg/Odometry": ros.Odometry, "geometry_msgs/msg/PoseStamped": ros.PoseStamped,
           "geometry_msgs/msg/TwistStamped": ros.TwistStamped,
           "px4_msgs/msg/OffboardControlMode": ros.OffboardControlMode,
           "px4_msgs/msg/TrajectorySetpoint": ros.TrajectorySetpoint,
           "std_msgs/msg/Empty": ros.Empty, "rosgraph_msgs/msg/Clock": ros.Clock}[typename]
    return build(cls, value)


def build(cls, value):
    kwargs = {}
    for name, f in cls.__dataclass_fields__.items():
        v = value[name]
        kwargs[name] = build(type(f.default_factory()), v) if isinstance(v, dict) else v
    return cls(**kwargs)


@pytest.mark.parametrize("name", sorted(VALUES))
def test_rosbags_and_cyclone_write_our_bytes(store, name):
    typename, value = VALUES[name]
    want = bytes.fromhex(VECTORS[name]["hex"])
    assert VECTORS[name]["type"] == typename
    assert bytes(store.serialize_cdr(rosbags_message(store, typename, value), typename)) == want, "rosbags"
    assert cyclone_message(typename, value).serialize() == want, "cyclone"
