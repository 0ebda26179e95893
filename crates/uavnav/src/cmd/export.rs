//! `uavnav export RUN_DIR --format onnx --out policy.onnx`: a trained policy
//! as a file other programs run (`uavnav_app::export`).

use anyhow::{Context, Result};
use clap::{Args, ValueEnum};
use std::path::PathBuf;
use uavnav_app::export::ExportOptions;

#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum Format {
    /// One ONNX graph from the observation to the deterministic action.
    Onnx,
}

#[derive(Args)]
pub struct ExportArgs {
    /// The run directory (its newest checkpoint, or its model.safetensors).
    pub run_dir: PathBuf,
    /// The file format (for Stable-Baselines3, `uavnav.export_sb3` in Python:
    /// SB3 writes its own files; docs/export.md).
    #[arg(long, value_enum, default_value = "onnx")]
    pub format: Format,
    /// Where to write the model.
    #[arg(long)]
    pub out: PathBuf,
    /// The action in physical units (m/s, m/s, rad/s; Eq. 36) instead of [-1, 1].
    #[arg(long)]
    pub physical_units: bool,
    /// Include the observation front end: the graph reads the depth image
    /// and the state estimate (position, yaw, goal, start distance, the
    /// velocity command in force) instead of the observation.
    #[arg(long)]
    pub front_end: bool,
}

pub fn run(a: ExportArgs) -> Result<()> {
    let Format::Onnx = a.format;
    let opts = ExportOptions { physical_units: a.physical_units, front_end: a.front_end };
    let e = uavnav_app::export::onnx(&a.run_dir, &a.out, opts)
        .with_context(|| format!("cannot export {}", a.run_dir.display()))?;
    println!("policy from {}", e.source);
    println!("wrote {} ({} bytes)", a.out.display(), e.bytes.len());
    println!("  inputs  {}", e.inputs.join(", "));
    println!("  outputs {}", e.outputs.join(", "));
    Ok(())
}
