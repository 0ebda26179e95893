//! Scene files: JSON, `{"version": 1, "scene": {...}}` with the fields of
//! [`Scene`] (documented in `docs/scene-format.md`). Writes are atomic: a
//! temporary file in the same folder, then a rename, so a crash never leaves
//! half a map behind.

use super::Scene;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

pub const VERSION: u32 = 1;

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct SceneFile {
    version: u32,
    scene: Scene,
}

#[derive(Debug, thiserror::Error, PartialEq)]
#[error("scene file {path}: {message}")]
pub struct SceneFileError {
    pub path: PathBuf,
    pub message: String,
}

fn err(path: &Path, message: impl Into<String>) -> SceneFileError {
    SceneFileError { path: path.to_path_buf(), message: message.into() }
}

/// Parses scene JSON; `origin` names the source in errors.
pub fn parse(text: &str, path: &Path) -> Result<Scene, SceneFileError> {
    let file: SceneFile = serde_json::from_str(text).map_err(|e| err(path, e.to_string()))?;
    if file.version != VERSION {
        return Err(err(path, format!("version = {} is not supported: expected {VERSION}", file.version)));
    }
    file.scene.validate().map_err(|e| err(path, e.to_string()))?;
    Ok(file.scene)
}

pub fn load(path: &Path) -> Result<Scene, SceneFileError> {
    let text = std::fs::read_to_string(path).map_err(|e| err(path, format!("cannot read: {e}")))?;
    parse(&text, path)
}

pub fn to_json(scene: &Scene) -> String {
    serde_json::to_string_pretty(&SceneFile { version: VERSION, scene: scene.clone() }).expect("scenes serialise")
}

pub fn save(scene: &Scene, path: &Path) -> Result<(), SceneFileError> {
    write_atomic(path, to_json(scene).as_bytes()).map_err(|e| err(path, format!("cannot write: {e}")))
}

/// Writes `bytes` to `path` through a temporary file and a rename.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    use std::io::Write;
    let dir = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let tmp = dir.join(format!(".{name}.tmp{}", std::process::id()));
    let result = (|| {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}
