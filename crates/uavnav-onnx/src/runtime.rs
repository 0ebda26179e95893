//! An exported policy read back and run by tract (feature `tract`, so the
//! default build does not carry an ONNX runtime): what `uavnav ros2 node
//! POLICY.onnx` flies. The model's `uavnav.*` metadata (`properties`) says
//! what it was trained on — the task (`uavnav.task_config`), the camera,
//! the action's units — so the node needs no run directory. Only a model
//! that reads the observation is taken (the node runs the front end itself).

use crate::metadata;
use onnx_protobuf::{Message, ModelProto};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use tract_onnx::prelude::*;
use uavnav_sim::rollout::Policy;
use uavnav_sim::sensor::DepthCamera;
use uavnav_sim::task::TaskConfig;

#[derive(Debug, thiserror::Error)]
#[error("{}: {why}", path.display())]
pub struct LoadError {
    pub path: PathBuf,
    pub why: String,
}

/// What an exported policy was trained on.
#[derive(Clone, Debug, PartialEq)]
pub struct Exported {
    pub task: TaskConfig,
    pub camera: DepthCamera,
    pub obs_dim: usize,
    pub act_dim: usize,
    /// The method and seed (`uavnav.method`, `uavnav.seed`).
    pub method: String,
    pub seed: String,
}

/// The exported actor as a `Policy`: the observation in, the action in
/// [−1, 1] out (a physical-units model's command mapped back by Eq. 36).
pub struct OnnxPolicy {
    plan: Arc<TypedRunnableModel>,
    obs_dim: usize,
    /// A physical-units model's bounds (lo, hi) per component.
    physical: Option<Vec<(f64, f64)>>,
}

/// Reads `path`: the policy and what it was trained on.
pub fn load(path: &Path) -> Result<(Exported, OnnxPolicy), LoadError> {
    let bad = |why: String| LoadError { path: path.to_path_buf(), why };
    let bytes = std::fs::read(path).map_err(|e| bad(format!("cannot read: {e}")))?;
    let proto = ModelProto::parse_from_bytes(&bytes).map_err(|e| bad(format!("not an ONNX model: {e}")))?;
    let meta = |key: &str| proto.metadata_props.iter().find(|p| p.key == key).map(|p| p.value.as_str());
    let need = |key: &str| {
        meta(key).ok_or_else(|| {
            bad(format!("no {key} in its metadata: expected a model `uavnav export` wrote (export it again)"))
        })
    };
    if need("uavnav.front_end")? != "false" {
        return Err(bad("exported with --front-end: the node runs the front end itself, so export without it".into()));
    }
    let task: TaskConfig =
        serde_json::from_str(need("uavnav.task_config")?).map_err(|e| bad(format!("uavnav.task_config: {e}")))?;
    let camera: DepthCamera =
        serde_json::from_str(need("uavnav.camera")?).map_err(|e| bad(format!("uavnav.camera: {e}")))?;
    let physical = match need("uavnav.action_units")? {
        "physical" => Some(metadata::action(&task).iter().map(|b| (b.low, b.high)).collect()),
        "normalized" => None,
        u => return Err(bad(format!("uavnav.action_units = {u:?}: expected physical or normalized"))),
    };
    let (obs_dim, act_dim) = (task.obs_dim(camera.features()), task.act_dim());
    let plan = tract_onnx::onnx()
        .model_for_read(&mut &bytes[..])
        .and_then(|m| m.with_input_fact(0, f32::fact([1, obs_dim]).into()))
        .and_then(|m| m.into_optimized())
        .and_then(|m| m.into_runnable())
        .map_err(|e| bad(format!("tract cannot run it on a {obs_dim}-component observation: {e}")))?;
    let exported = Exported {
        task,
        camera,
        obs_dim,
        act_dim,
        method: meta("uavnav.method").unwrap_or("?").to_string(),
        seed: meta("uavnav.seed").unwrap_or("?").to_string(),
    };
    Ok((exported, OnnxPolicy { plan, obs_dim, physical }))
}

impl Policy for OnnxPolicy {
    /// A failed run gives NaN, which the node does not fly (it hovers, saying why).
    fn act(&mut self, obs: &[f32], action: &mut [f32]) {
        let out = Tensor::from_shape(&[1, self.obs_dim], obs)
            .and_then(|t| self.plan.run(tvec!(t.into_tvalue())))
            .and_then(|o| o[0].to_plain_array_view::<f32>().map(|v| v.iter().copied().collect::<Vec<f32>>()));
        match out {
            Ok(a) if a.len() == action.len() => {
                for (i, (x, y)) in action.iter_mut().zip(a).enumerate() {
                    *x = match &self.physical {
                        Some(b) => (2.0 * (y as f64 - b[i].0) / (b[i].1 - b[i].0) - 1.0) as f32,
                        None => y,
                    };
                }
            }
            _ => action.fill(f32::NAN),
        }
    }
}
