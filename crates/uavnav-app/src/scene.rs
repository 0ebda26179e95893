//! Looking at maps (`uavnav scene show|save`): a scenario's map drawn from
//! above (.svg or .png), as a 3D page, or written as an editable scene file.

use crate::error::Result;
use std::path::Path;
use uavnav_sim::scene::{file, Scene};
use uavnav_sim::ScenarioConfig;

/// A scenario's map at `seed` (default: its own), with a title that says
/// what it holds.
pub fn map(scenario: &str, seed: Option<u64>) -> Result<(ScenarioConfig, Scene, String)> {
    let cfg = ScenarioConfig::resolve(scenario)?;
    let seed = seed.unwrap_or(cfg.map.seed);
    let scene = cfg.scene(seed)?;
    let counts = match scene.movers.len() {
        0 => format!("{} obstacles", scene.obstacles.len()),
        m => format!("{} obstacles, {m} moving", scene.obstacles.len()),
    };
    let title = match cfg.map.generator {
        Some(_) => format!("{} (map seed {seed}, {counts})", cfg.name),
        None => format!("{} ({counts})", cfg.name),
    };
    Ok((cfg, scene, title))
}

/// The map from above, as .svg or .png.
pub fn draw(scenario: &str, seed: Option<u64>, out: &Path) -> Result<()> {
    let (_, scene, title) = map(scenario, seed)?;
    Ok(uavnav_study::map_figures::top_view(&scene, &[], &title, out)?)
}

/// The map as a 3D page (the replay page without runs).
pub fn page(scenario: &str, seed: Option<u64>, out: &Path) -> Result<()> {
    let (cfg, scene, title) = map(scenario, seed)?;
    let replay = uavnav_study::replay::Replay::of_scene(title, scene, &cfg);
    Ok(uavnav_study::replay_page::write(&replay, out)?)
}

/// The map as a scene file (JSON, `docs/scene-format.md`).
pub fn save(scenario: &str, seed: Option<u64>, out: &Path) -> Result<()> {
    let (_, scene, _) = map(scenario, seed)?;
    file::save(&scene, out).map_err(|e| crate::error::AppError::File(format!("--out: {e}")))
}
