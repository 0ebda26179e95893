"""The values of tests/ros2/test_cdr.py's and crates/uavnav-ros2/tests/cdr.rs's
messages, one of each type the node speaks, as plain data: each field by
its `.msg` name, nested as the messages nest."""

import math

HEADER = {"stamp": {"sec": 12, "nanosec": 345678901}, "frame_id": "odom"}
NAN3 = [math.nan] * 3

VALUES = {
    "image": ("sensor_msgs/msg/Image", {
        "header": {"stamp": {"sec": 9, "nanosec": 1}, "frame_id": "cam"}, "height": 1, "width": 3,
        "encoding": "16UC1", "is_bigendian": 0, "step": 6, "data": bytes([1, 2, 3, 4, 5, 6])}),
    "camera_info": ("sensor_msgs/msg/CameraInfo", {
        "header": HEADER, "height": 480, "width": 848, "distortion_model": "plumb_bob", "d": [0.0, 0.5, 0.0],
        "k": [600.0, 0, 424.5, 0, 601.0, 239.5, 0, 0, 1], "r": [1.0, 0, 0, 0, 1, 0, 0, 0, 1],
        "p": [600.0, 0, 424.5, 0, 0, 601.0, 239.5, 0, 0, 0, 1, 0], "binning_x": 0, "binning_y": 1,
        "roi": {"x_offset": 1, "y_offset": 2, "height": 3, "width": 4, "do_rectify": True}}),
    "odometry": ("nav_msgs/msg/Odometry", {
        "header": HEADER, "child_frame_id": "base_link",
        "pose": {"pose": {"position": {"x": 1.5, "y": -2.25, "z": 5.0},
                          "orientation": {"x": 0.0, "y": 0.0, "z": 0.2, "w": math.sqrt(1 - 0.04)}},
                 "covariance": [float(i) for i in range(36)]},
        "twist": {"twist": {"linear": {"x": 0.5, "y": 0.0, "z": 0.1}, "angular": {"x": 0.0, "y": 0.0, "z": -0.3}},
                  "covariance": [0.5 * i for i in range(36)]}}),
    "pose_stamped": ("geometry_msgs/msg/PoseStamped", {
        "header": HEADER, "pose": {"position": {"x": 40.0, "y": 6.0, "z": 6.5},
                                   "orientation": {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}}}),
    "twist_stamped": ("geometry_msgs/msg/TwistStamped", {
        "header": {"stamp": {"sec": 100, "nanosec": 500}, "frame_id": "odom"},
        "twist": {"linear": {"x": 1.25, "y": -0.5, "z": 0.25}, "angular": {"x": 0.0, "y": 0.0, "z": 0.125}}}),
    "offboard_control_mode": ("px4_msgs/msg/OffboardControlMode", {
        "timestamp": 1234567890123, "position": False, "velocity": True, "acceleration": False, "attitude": False,
        "body_rate": False, "thrust_and_torque": False, "direct_actuator": False}),
    "trajectory_setpoint": ("px4_msgs/msg/TrajectorySetpoint", {
        "timestamp": 42, "position": NAN3, "velocity": [1.0, 2.0, -0.5], "acceleration": NAN3, "jerk": NAN3,
        "yaw": math.nan, "yawspeed": -0.25}),
    "empty": ("std_msgs/msg/Empty", {"structure_needs_at_least_one_member": 0}),
    "clock": ("rosgraph_msgs/msg/Clock", {"clock": {"sec": 7, "nanosec": 250000000}}),
}
