//! The observation front end as ONNX nodes, for a flight stack that feeds
//! the camera's depth image and its state estimate directly: the five band
//! risks of Eq. 7 from the image (`sensor/pixel.rs`, `band_risks_of_image`),
//! then the normalised state of Eq. 9 (3D) or Eq. 13 (2D) as
//! `task/state.rs` writes it, each component clipped to [0, 1].
//!
//! ONNX has no `atan2`, so the heading error is taken in the body frame:
//! the goal direction rotated by −ψ, `(b_x, b_y)`, has angle
//! `Δψ = wrap(atan2(d_y, d_x) − ψ)` (Eq. 12), computed as
//! `2·atan(b_y / (r + b_x))` with `r = |b|`, and π where `r + b_x = 0`
//! (the goal straight behind). Both lie in (−π, π].

use super::graph::{int, ints, Dim, Graph};
use std::f32::consts::PI;
use uavnav_sim::sensor::DepthCamera;
use uavnav_sim::task::{Mode, TaskConfig};

/// The front end's inputs, in order, with their shapes and meaning.
pub fn inputs(camera: &DepthCamera) -> Vec<(&'static str, Vec<Dim>, &'static str)> {
    let (b, f) = (Dim::Batch, Dim::Fixed);
    vec![
        (
            "depth",
            vec![b, f(camera.height), f(camera.width)],
            "planar depth in metres, row 0 at the top, column 0 at the left; invalid pixels as NaN or >= range",
        ),
        ("position", vec![b, f(3)], "x, y, z in metres (world frame, z up)"),
        ("yaw", vec![b, f(1)], "heading psi in radians, counter-clockwise from +x"),
        ("goal", vec![b, f(3)], "goal x, y, z in metres"),
        ("start_distance", vec![b, f(1)], "d_0: horizontal distance from the start to the goal, metres"),
        ("velocity_command", vec![b, f(2)], "v_xy, v_z of the command in force (the previous action), m/s"),
    ]
}

/// Writes the front end's inputs and nodes; returns the observation `[batch, obs_dim]`.
pub fn front_end(g: &mut Graph, camera: &DepthCamera, task: &TaskConfig) -> String {
    let names: Vec<String> = inputs(camera).into_iter().map(|(n, d, doc)| g.input(n, &d, doc)).collect();
    let [depth, position, yaw, goal, d0, cmd] = [0, 1, 2, 3, 4, 5].map(|i| names[i].as_str());
    let mut parts = vec![band_risks(g, camera, depth)];

    let zero = g.scalar("zero", 0.0);
    let one = g.scalar("one", 1.0);
    let half = g.scalar("half", 0.5);
    // unit(x) = clip(x, 0, 1), as write_state.
    let unit = |g: &mut Graph, x: &str| g.node("Clip", &[x, &zero, &one], vec![]);
    // unit(x·scale + offset).
    let affine = |g: &mut Graph, x: &str, scale: f32, offset: bool| {
        let s = g.scalar("scale", scale);
        let y = g.node("Mul", &[x, &s], vec![]);
        let y = if offset { g.node("Add", &[&y, &half], vec![]) } else { y };
        unit(g, &y)
    };
    let column = |g: &mut Graph, x: &str, i: i64| {
        let (s, e, ax) = (g.ints("start", &[i]), g.ints("end", &[i + 1]), g.ints("axis", &[1]));
        g.node("Slice", &[x, &s, &e, &ax], vec![])
    };

    // Eq. 10–12 from the goal direction d = goal − position.
    let d = g.node("Sub", &[goal, position], vec![]);
    let (dx, dy) = (column(g, &d, 0), column(g, &d, 1));
    let (c, s) = (g.node("Cos", &[yaw], vec![]), g.node("Sin", &[yaw], vec![]));
    let bx = {
        let (a, b) = (g.node("Mul", &[&c, &dx], vec![]), g.node("Mul", &[&s, &dy], vec![]));
        g.node("Add", &[&a, &b], vec![])
    };
    let by = {
        let (a, b) = (g.node("Mul", &[&c, &dy], vec![]), g.node("Mul", &[&s, &dx], vec![]));
        g.node("Sub", &[&a, &b], vec![])
    };
    let r = {
        let (a, b) = (g.node("Mul", &[&bx, &bx], vec![]), g.node("Mul", &[&by, &by], vec![]));
        let sum = g.node("Add", &[&a, &b], vec![]);
        g.node("Sqrt", &[&sum], vec![])
    };
    let dpsi = {
        let den = g.node("Add", &[&r, &bx], vec![]);
        let ahead = g.node("Greater", &[&den, &zero], vec![]);
        let t = g.node("Div", &[&by, &den], vec![]);
        let t = g.node("Atan", &[&t], vec![]);
        let two = g.scalar("two", 2.0);
        let t = g.node("Mul", &[&t, &two], vec![]);
        let pi = g.scalar("pi", PI);
        g.node("Where", &[&ahead, &t, &pi], vec![])
    };
    let d_xy = g.node("Div", &[&r, d0], vec![]);
    parts.push(unit(g, &d_xy));
    let v_xy = column(g, cmd, 0);
    match task.mode {
        Mode::TwoD => {
            parts.push(affine(g, &dpsi, 1.0 / (2.0 * PI), true));
            parts.push(affine(g, &v_xy, (1.0 / task.v_xy_max) as f32, false));
        }
        Mode::ThreeD => {
            let (z, zg) = (column(g, position, 2), column(g, goal, 2));
            let dz = g.node("Sub", &[&z, &zg], vec![]);
            parts.push(affine(g, &dz, (1.0 / (2.0 * task.dz_scale)) as f32, true));
            parts.push(affine(g, &dpsi, 1.0 / (2.0 * PI), true));
            parts.push(affine(g, &v_xy, (1.0 / task.v_xy_max) as f32, false));
            let v_z = column(g, cmd, 1);
            parts.push(affine(g, &v_z, (1.0 / (2.0 * task.v_z_max)) as f32, true));
        }
    }
    let parts: Vec<&str> = parts.iter().map(String::as_str).collect();
    g.node("Concat", &parts, vec![int("axis", 1)])
}

/// Eq. 7 per band from the image: `p_b = 1 − min(d_min, range)/range` over
/// the band's columns and the rows read (`DepthCamera::rows_read`).
fn band_risks(g: &mut Graph, camera: &DepthCamera, depth: &str) -> String {
    let range = g.scalar("range", camera.range as f32);
    // An invalid pixel reads as the range (the driver's convention).
    let nan = g.node("IsNaN", &[depth], vec![]);
    let capped = g.node("Min", &[depth, &range], vec![]);
    let d = g.node("Where", &[&nan, &range, &capped], vec![]);
    let (s, e, ax) = (g.ints("start", &[0]), g.ints("end", &[camera.rows_read() as i64]), g.ints("axis", &[1]));
    let rows = g.node("Slice", &[&d, &s, &e, &ax], vec![]);
    let (r, b) = (camera.rows_read() as i64, camera.bands as i64);
    let shape = g.ints("shape", &[0, r, b, camera.width as i64 / b]);
    let banded = g.node("Reshape", &[&rows, &shape], vec![]);
    let d_min = g.node("ReduceMin", &[&banded], vec![ints("axes", &[1, 3]), int("keepdims", 0)]);
    let frac = g.node("Div", &[&d_min, &range], vec![]);
    let one = g.scalar("one", 1.0);
    let p = g.node("Sub", &[&one, &frac], vec![]);
    let zero = g.scalar("zero", 0.0);
    g.node("Clip", &[&p, &zero, &one], vec![])
}
