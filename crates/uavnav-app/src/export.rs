//! A trained policy as a file other programs run (`uavnav export`): one
//! ONNX graph (`uavnav_onnx`), written whole or not at all.

use crate::error::{AppError, Result};
use std::path::Path;
pub use uavnav_onnx::{ExportOptions, Exported};

/// Exports the policy of run directory `dir` to `out`.
pub fn onnx(dir: &Path, out: &Path, opts: ExportOptions) -> Result<Exported> {
    let exported = uavnav_onnx::export_run(dir, opts)?;
    uavnav_sim::scene::file::write_atomic(out, &exported.bytes)
        .map_err(|e| AppError::File(format!("{}: cannot write: {e}", out.display())))?;
    Ok(exported)
}
