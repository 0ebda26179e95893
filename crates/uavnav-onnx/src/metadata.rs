//! What a flight stack needs to know about an exported policy, written into
//! the model's metadata properties as `uavnav.*` keys: the observation's
//! layout (each component's meaning, unit and normalisation), the action's
//! components with their bounds, and where the policy came from.

use serde::Serialize;
use uavnav_sim::sensor::{DepthCamera, Observation};
use uavnav_sim::task::{Mode, TaskConfig};

/// One component of the observation or the action.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Component {
    pub name: String,
    /// What it is, with the formula that maps it to the network's input.
    pub meaning: String,
    /// The physical quantity's unit before normalisation.
    pub unit: String,
}

/// One action component: the network's output in [−1, 1] and the physical
/// command it maps to by Eq. 36, `lo + (a + 1)(hi − lo)/2`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ActionComponent {
    pub name: String,
    pub unit: String,
    pub low: f64,
    pub high: f64,
}

/// The observation of a UAV scenario, component by component (`task/state.rs`).
pub fn observation(camera: &DepthCamera, task: &TaskConfig) -> Vec<Component> {
    let c = |name: &str, meaning: String, unit: &str| Component { name: name.into(), meaning, unit: unit.into() };
    let rows = if camera.rows_read() == camera.height {
        "all rows".to_string()
    } else {
        format!("rows 0..{}", camera.rows_read())
    };
    let mut v: Vec<Component> = match camera.observation {
        Observation::Bands => (1..=camera.bands)
            .map(|b| {
                let meaning = format!(
                    "band risk (Eq. 7): 1 - min(d, {r})/{r} over the planar depths d of band {b}'s columns ({w} of {W}, left to right), {rows}; clip to [0, 1]",
                    r = camera.range,
                    w = camera.width / camera.bands,
                    W = camera.width,
                );
                c(&format!("p{b}"), meaning, "1")
            })
            .collect(),
        Observation::Grid | Observation::Image => {
            let (n_rows, n_cols) = camera.grid();
            let what = if camera.observation == Observation::Image { "pixel" } else { "cell" };
            camera
                .feature_names()
                .into_iter()
                .enumerate()
                .map(|(k, name)| {
                    let meaning = format!(
                        "{what} (row {}, column {}) of a {n_rows} x {n_cols} grid over the image ({rows}, equal slopes, row 0 at the top): its nearest planar depth d over the cell's solid angle, min(d, {r})/{r}, quantised to round(255 x)/255",
                        k / n_cols,
                        k % n_cols,
                        r = camera.range,
                    );
                    c(&name, meaning, "1")
                })
                .collect()
        }
    };
    v.push(c("d_xy", "horizontal distance to the goal over d_0 (Eq. 10), clip to [0, 1]".into(), "m"));
    if task.mode == Mode::ThreeD {
        v.push(c("dz", format!("(z - z_goal)/(2*{}) + 0.5 (Eq. 11), clip to [0, 1]", task.dz_scale), "m"));
    }
    v.push(c(
        "dpsi",
        "heading error wrap(atan2(y_g - y, x_g - x) - psi) in (-pi, pi] (Eq. 12), /(2*pi) + 0.5, clip to [0, 1]".into(),
        "rad",
    ));
    v.push(c("v_xy", format!("horizontal speed of the command in force / {}, clip to [0, 1]", task.v_xy_max), "m/s"));
    if task.mode == Mode::ThreeD {
        v.push(c(
            "v_z",
            format!("vertical speed of the command in force /(2*{}) + 0.5, clip to [0, 1]", task.v_z_max),
            "m/s",
        ));
    }
    v
}

/// The action's components with their physical bounds (Eq. 16, 36).
pub fn action(task: &TaskConfig) -> Vec<ActionComponent> {
    let w = task.yaw_rate_max();
    let a = |name: &str, unit: &str, low: f64, high: f64| ActionComponent {
        name: name.into(),
        unit: unit.into(),
        low,
        high,
    };
    let mut v = vec![a("v_xy", "m/s", 0.0, task.v_xy_max)];
    if task.mode == Mode::ThreeD {
        v.push(a("v_z", "m/s", -task.v_z_max, task.v_z_max));
    }
    v.push(a("omega", "rad/s", -w, w));
    v
}
