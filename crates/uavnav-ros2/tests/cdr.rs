//! Our messages' bytes against independent CDR encoders: each vector in
//! `cdr_vectors.json` is what Eclipse Cyclone DDS's Python binding writes
//! for the values built here (tests/ros2/cdr_values.py has them as data),
//! and tests/ros2/test_cdr.py checks that Cyclone and the `rosbags`
//! serializer still write it. Ours must write the same bytes and read them
//! back as the same values.

use uavnav_ros2::msgs::builtin::{Header, Time};
use uavnav_ros2::msgs::geometry::*;
use uavnav_ros2::msgs::nav::Odometry;
use uavnav_ros2::msgs::px4::{OffboardControlMode, TrajectorySetpoint};
use uavnav_ros2::msgs::sensor::{CameraInfo, Image, RegionOfInterest};
use uavnav_ros2::msgs::{from_cdr, to_cdr, Message};

/// The bytes of vector `name`, checked to be of `M`'s type.
fn vector<M: Message>(name: &str) -> Vec<u8> {
    let all: serde_json::Value = serde_json::from_str(include_str!("cdr_vectors.json")).unwrap();
    let v = &all["vectors"][name];
    assert_eq!(v["type"].as_str().unwrap(), format!("{}/msg/{}", M::PACKAGE, M::NAME));
    let s = v["hex"].as_str().unwrap();
    (0..s.len()).step_by(2).map(|i| u8::from_str_radix(&s[i..i + 2], 16).unwrap()).collect()
}

fn same<M: Message + PartialEq + std::fmt::Debug>(m: &M, name: &str) {
    let bytes = vector::<M>(name);
    assert_eq!(to_cdr(m), bytes, "{}/{}: our bytes", M::PACKAGE, M::NAME);
    assert_eq!(&from_cdr::<M>(&bytes).unwrap(), m, "{}/{}: read back", M::PACKAGE, M::NAME);
}

fn header() -> Header {
    Header { stamp: Time { sec: 12, nanosec: 345_678_901 }, frame_id: "odom".into() }
}

#[test]
fn sensor_messages_are_cyclones_bytes() {
    let image = Image {
        header: Header { stamp: Time { sec: 9, nanosec: 1 }, frame_id: "cam".into() },
        height: 1,
        width: 3,
        encoding: "16UC1".into(),
        is_bigendian: 0,
        step: 6,
        data: vec![1, 2, 3, 4, 5, 6],
    };
    same(&image, "image");
    let info = CameraInfo {
        header: header(),
        height: 480,
        width: 848,
        distortion_model: "plumb_bob".into(),
        d: vec![0.0, 0.5, 0.0],
        k: [600.0, 0.0, 424.5, 0.0, 601.0, 239.5, 0.0, 0.0, 1.0],
        r: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0],
        p: [600.0, 0.0, 424.5, 0.0, 0.0, 601.0, 239.5, 0.0, 0.0, 0.0, 1.0, 0.0],
        binning_x: 0,
        binning_y: 1,
        roi: RegionOfInterest { x_offset: 1, y_offset: 2, height: 3, width: 4, do_rectify: true },
    };
    same(&info, "camera_info");
}

#[test]
fn geometry_and_odometry_are_cyclones_bytes() {
    let mut pose_cov = Covariance([0.0; 36]);
    let mut twist_cov = Covariance([0.0; 36]);
    for i in 0..36 {
        pose_cov.0[i] = i as f64;
        twist_cov.0[i] = 0.5 * i as f64;
    }
    let odom = Odometry {
        header: header(),
        child_frame_id: "base_link".into(),
        pose: PoseWithCovariance {
            pose: Pose {
                position: Point { x: 1.5, y: -2.25, z: 5.0 },
                orientation: Quaternion { x: 0.0, y: 0.0, z: 0.2, w: (1.0f64 - 0.04).sqrt() },
            },
            covariance: pose_cov,
        },
        twist: TwistWithCovariance {
            twist: Twist { linear: Vector3 { x: 0.5, y: 0.0, z: 0.1 }, angular: Vector3 { x: 0.0, y: 0.0, z: -0.3 } },
            covariance: twist_cov,
        },
    };
    same(&odom, "odometry");
    let goal = PoseStamped {
        header: header(),
        pose: Pose { position: Point { x: 40.0, y: 6.0, z: 6.5 }, orientation: Quaternion::default() },
    };
    same(&goal, "pose_stamped");
    let sp = TwistStamped {
        header: Header { stamp: Time { sec: 100, nanosec: 500 }, frame_id: "odom".into() },
        twist: Twist { linear: Vector3 { x: 1.25, y: -0.5, z: 0.25 }, angular: Vector3 { x: 0.0, y: 0.0, z: 0.125 } },
    };
    same(&sp, "twist_stamped");
}

#[test]
fn px4_messages_are_cyclones_bytes() {
    let mode = OffboardControlMode { timestamp: 1_234_567_890_123, velocity: true, ..OffboardControlMode::default() };
    same(&mode, "offboard_control_mode");
    let nan = [f32::NAN; 3];
    let sp = TrajectorySetpoint {
        timestamp: 42,
        position: nan,
        velocity: [1.0, 2.0, -0.5],
        acceleration: nan,
        jerk: nan,
        yaw: f32::NAN,
        yawspeed: -0.25,
    };
    // NaN is not equal to itself: the bytes, and the fields that are numbers.
    let bytes = vector::<TrajectorySetpoint>("trajectory_setpoint");
    assert_eq!(to_cdr(&sp), bytes);
    let back: TrajectorySetpoint = from_cdr(&bytes).unwrap();
    assert_eq!((back.timestamp, back.velocity, back.yawspeed), (42, [1.0, 2.0, -0.5], -0.25));
    assert!(back.position.iter().chain(&back.jerk).all(|x| x.is_nan()) && back.yaw.is_nan());
}

#[test]
fn the_worlds_clock_and_reset_are_cyclones_bytes() {
    use uavnav_ros2::msgs::builtin::{Clock, Empty};
    same(&Empty::default(), "empty");
    same(&Clock { clock: Time { sec: 7, nanosec: 250_000_000 } }, "clock");
}
