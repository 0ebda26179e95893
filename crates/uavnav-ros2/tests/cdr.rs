//! Our messages' bytes against an independent CDR encoder: each vector
//! below is what Eclipse Cyclone DDS's Python binding (`cyclonedds`
//! 11.0.1, `IdlStruct.serialize`) writes for the same values, with ROS 2's
//! type layouts (tests/ros2/ros_types.py). Ours must write the same bytes
//! and read them back as the same values.

use uavnav_ros2::msgs::builtin::{Header, Time};
use uavnav_ros2::msgs::geometry::*;
use uavnav_ros2::msgs::nav::Odometry;
use uavnav_ros2::msgs::px4::{OffboardControlMode, TrajectorySetpoint};
use uavnav_ros2::msgs::sensor::{CameraInfo, Image, RegionOfInterest};
use uavnav_ros2::msgs::{from_cdr, to_cdr, Message};

fn hex(s: &str) -> Vec<u8> {
    (0..s.len()).step_by(2).map(|i| u8::from_str_radix(&s[i..i + 2], 16).unwrap()).collect()
}

fn same<M: Message + PartialEq + std::fmt::Debug>(m: &M, cyclone: &str) {
    let bytes = hex(cyclone);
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
    same(
        &image,
        "0001000009000000010000000400000063616d0001000000030000000600000031365543310000000600000006000000010203040506",
    );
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
    same(
        &info,
        concat!(
            "000100000c00000035a49a14050000006f646f6d00000000e0010000500300000a000000706c756d625f626f6200000003000000",
            "0000000000000000000000000000e03f00000000000000000000000000c0824000000000000000000000000000887a40000000",
            "00000000000000000000c882400000000000f06d4000000000000000000000000000000000000000000000f03f000000000000",
            "f03f000000000000000000000000000000000000000000000000000000000000f03f0000000000000000000000000000000000",
            "00000000000000000000000000f03f0000000000c0824000000000000000000000000000887a400000000000000000000000",
            "00000000000000000000c882400000000000f06d400000000000000000000000000000000000000000000000000000000000",
            "00f03f000000000000000000000000010000000100000002000000030000000400000001"
        ),
    );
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
    let want = concat!(
        "000100000c00000035a49a14050000006f646f6d000000000a000000626173655f6c696e6b00000000000000000000000000",
        "f83f00000000000002c00000000000001440000000000000000000000000000000009a9999999999c93f4a68dbec7c5aef3f",
        "0000000000000000000000000000f03f00000000000000400000000000000840000000000000104000000000000014400000",
        "0000000018400000000000001c40000000000000204000000000000022400000000000002440000000000000264000000000",
        "000028400000000000002a400000000000002c400000000000002e4000000000000030400000000000003140000000000000",
        "3240000000000000334000000000000034400000000000003540000000000000364000000000000037400000000000003840",
        "00000000000039400000000000003a400000000000003b400000000000003c400000000000003d400000000000003e400000",
        "000000003f400000000000004040000000000080404000000000000041400000000000804140000000000000e03f00000000",
        "000000009a9999999999b93f00000000000000000000000000000000333333333333d3bf0000000000000000000000000000",
        "e03f000000000000f03f000000000000f83f0000000000000040000000000000044000000000000008400000000000000c40",
        "000000000000104000000000000012400000000000001440000000000000164000000000000018400000000000001a400000",
        "000000001c400000000000001e40000000000000204000000000000021400000000000002240000000000000234000000000",
        "0000244000000000000025400000000000002640000000000000274000000000000028400000000000002940000000000000",
        "2a400000000000002b400000000000002c400000000000002d400000000000002e400000000000002f400000000000003040",
        "000000000080304000000000000031400000000000803140",
    );
    same(&odom, want);
    let goal = PoseStamped {
        header: header(),
        pose: Pose { position: Point { x: 40.0, y: 6.0, z: 6.5 }, orientation: Quaternion::default() },
    };
    same(&goal, "000100000c00000035a49a14050000006f646f6d0000000000000000000000000000444000000000000018400000000000001a40000000000000000000000000000000000000000000000000000000000000f03f");
    let sp = TwistStamped {
        header: Header { stamp: Time { sec: 100, nanosec: 500 }, frame_id: "odom".into() },
        twist: Twist { linear: Vector3 { x: 1.25, y: -0.5, z: 0.25 }, angular: Vector3 { x: 0.0, y: 0.0, z: 0.125 } },
    };
    same(&sp, "0001000064000000f4010000050000006f646f6d0000000000000000000000000000f43f000000000000e0bf000000000000d03f00000000000000000000000000000000000000000000c03f");
}

#[test]
fn px4_messages_are_cyclones_bytes() {
    let mode = OffboardControlMode { timestamp: 1_234_567_890_123, velocity: true, ..OffboardControlMode::default() };
    same(&mode, "00010000cb04fb711f01000000010000000000");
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
    let bytes = hex("000100002a000000000000000000c07f0000c07f0000c07f0000803f00000040000000bf0000c07f0000c07f0000c07f0000c07f0000c07f0000c07f0000c07f000080be");
    assert_eq!(to_cdr(&sp), bytes);
    let back: TrajectorySetpoint = from_cdr(&bytes).unwrap();
    assert_eq!((back.timestamp, back.velocity, back.yawspeed), (42, [1.0, 2.0, -0.5], -0.25));
    assert!(back.position.iter().chain(&back.jerk).all(|x| x.is_nan()) && back.yaw.is_nan());
}
