//! The `.msg` definitions of the messages a world records, as a rosbag2
//! file stores them (MCAP's `ros2msg` schema encoding): a type's fields,
//! then each type it uses, depth first, after a line of 80 `=` and
//! `MSG: package/Name`. A reader that lacks ROS's own definitions (a
//! viewer such as Foxglove, or `rosbags` without a type store) decodes the
//! bag from these. Type names are written in full (`std_msgs/Header`).

/// Each type's fields, in the `.msg` file's order (comments left out).
const FIELDS: &[(&str, &str)] = &[
    ("builtin_interfaces/Time", "int32 sec\nuint32 nanosec\n"),
    ("std_msgs/Header", "builtin_interfaces/Time stamp\nstring frame_id\n"),
    ("std_msgs/Empty", ""),
    ("rosgraph_msgs/Clock", "builtin_interfaces/Time clock\n"),
    ("geometry_msgs/Vector3", "float64 x\nfloat64 y\nfloat64 z\n"),
    ("geometry_msgs/Point", "float64 x\nfloat64 y\nfloat64 z\n"),
    ("geometry_msgs/Quaternion", "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n"),
    ("geometry_msgs/Pose", "geometry_msgs/Point position\ngeometry_msgs/Quaternion orientation\n"),
    ("geometry_msgs/Twist", "geometry_msgs/Vector3 linear\ngeometry_msgs/Vector3 angular\n"),
    ("geometry_msgs/PoseWithCovariance", "geometry_msgs/Pose pose\nfloat64[36] covariance\n"),
    ("geometry_msgs/TwistWithCovariance", "geometry_msgs/Twist twist\nfloat64[36] covariance\n"),
    ("geometry_msgs/PoseStamped", "std_msgs/Header header\ngeometry_msgs/Pose pose\n"),
    ("geometry_msgs/TwistStamped", "std_msgs/Header header\ngeometry_msgs/Twist twist\n"),
    (
        "nav_msgs/Odometry",
        "std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/PoseWithCovariance pose\n\
         geometry_msgs/TwistWithCovariance twist\n",
    ),
    (
        "sensor_msgs/Image",
        "std_msgs/Header header\nuint32 height\nuint32 width\nstring encoding\nuint8 is_bigendian\n\
         uint32 step\nuint8[] data\n",
    ),
    (
        "sensor_msgs/RegionOfInterest",
        "uint32 x_offset\nuint32 y_offset\nuint32 height\nuint32 width\nbool do_rectify\n",
    ),
    (
        "sensor_msgs/CameraInfo",
        "std_msgs/Header header\nuint32 height\nuint32 width\nstring distortion_model\nfloat64[] d\n\
         float64[9] k\nfloat64[9] r\nfloat64[12] p\nuint32 binning_x\nuint32 binning_y\n\
         sensor_msgs/RegionOfInterest roi\n",
    ),
];

fn fields(name: &str) -> Option<&'static str> {
    FIELDS.iter().find(|(n, _)| *n == name).map(|(_, f)| *f)
}

/// The types `text`'s fields use (`pkg/Name`, arrays' element types too).
fn uses(text: &str) -> impl Iterator<Item = &str> {
    text.lines()
        .filter_map(|l| l.split_whitespace().next())
        .map(|t| t.split('[').next().unwrap_or(t))
        .filter(|t| t.contains('/'))
}

/// The schema of `pkg/Name`: its definition and its dependencies'; `None`
/// for a type not listed here.
pub fn schema(name: &str) -> Option<String> {
    let mut out = fields(name)?.to_string();
    let mut done = vec![name.to_string()];
    let mut todo: Vec<&str> = uses(fields(name)?).collect();
    todo.reverse();
    while let Some(t) = todo.pop() {
        if done.iter().any(|d| d == t) {
            continue;
        }
        let f = fields(t)?;
        out.push_str(&format!("{}\nMSG: {t}\n{f}", "=".repeat(80)));
        done.push(t.to_string());
        let mut more: Vec<&str> = uses(f).collect();
        more.reverse();
        todo.extend(more);
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// By hand: a stamped twist is its own two fields, then the header,
    /// the time the header uses, the twist and the vector it uses, each once.
    #[test]
    fn a_schema_lists_each_dependency_once_depth_first() {
        let s = schema("geometry_msgs/TwistStamped").unwrap();
        let sections: Vec<&str> = s.split(&format!("{}\n", "=".repeat(80))).collect();
        let names: Vec<&str> = sections[1..].iter().map(|x| x.lines().next().unwrap()).collect();
        assert_eq!(sections[0], "std_msgs/Header header\ngeometry_msgs/Twist twist\n");
        assert_eq!(
            names,
            [
                "MSG: std_msgs/Header",
                "MSG: builtin_interfaces/Time",
                "MSG: geometry_msgs/Twist",
                "MSG: geometry_msgs/Vector3"
            ]
        );
        assert_eq!(schema("std_msgs/Empty").as_deref(), Some(""));
        assert_eq!(schema("px4_msgs/Unknown"), None);
    }
}
