//! `uavnav scene show|save`: look at a map, or write it as a scene file to
//! edit and fly later.

use anyhow::{Context, Result};
use clap::{Args, Subcommand};
use std::path::PathBuf;
use uavnav_sim::scene::file;
use uavnav_sim::ScenarioConfig;
use uavnav_study::figures;

#[derive(Subcommand)]
pub enum SceneCmd {
    /// Draw a map: the top view (obstacles shaded by height, start, goal region), or in 3D (--3d).
    Show(ShowArgs),
    /// Write a map as a scene file (JSON, docs/scene-format.md).
    Save(SaveArgs),
}

#[derive(Args)]
pub struct ShowArgs {
    /// A built-in scenario, a scenario .toml, or a scene .json.
    pub scenario: String,
    /// Map seed for generated scenarios (default: the scenario's own map).
    #[arg(long)]
    pub seed: Option<u64>,
    /// Output figure: .svg or .png.
    #[arg(long, required_unless_present = "three_d")]
    pub out: Option<PathBuf>,
    /// Also (or instead) write the map in 3D as one HTML page to open in a browser.
    #[arg(long = "3d", value_name = "HTML")]
    pub three_d: Option<PathBuf>,
}

#[derive(Args)]
pub struct SaveArgs {
    pub scenario: String,
    #[arg(long)]
    pub seed: Option<u64>,
    /// Output scene file (.json).
    #[arg(long)]
    pub out: PathBuf,
}

pub fn run(c: SceneCmd) -> Result<()> {
    match c {
        SceneCmd::Show(a) => {
            let cfg = ScenarioConfig::resolve(&a.scenario)?;
            let seed = a.seed.unwrap_or(cfg.map.seed);
            let scene = cfg.scene(seed)?;
            let title = match cfg.map.generator {
                Some(_) => format!("{} (map seed {seed}, {})", cfg.name, counts(&scene)),
                None => format!("{} ({})", cfg.name, counts(&scene)),
            };
            if let Some(html) = &a.three_d {
                let replay = uavnav_study::replay::Replay::of_scene(title.clone(), scene.clone(), &cfg);
                uavnav_study::replay_page::write(&replay, html)?;
                println!("wrote {}", html.display());
            }
            if let Some(out) = &a.out {
                figures::top_view(&scene, &[], &title, out)?;
                println!("wrote {}", out.display());
            }
            Ok(())
        }
        SceneCmd::Save(a) => {
            let cfg = ScenarioConfig::resolve(&a.scenario)?;
            let scene = cfg.scene(a.seed.unwrap_or(cfg.map.seed))?;
            file::save(&scene, &a.out).context("--out")?;
            println!("wrote {}", a.out.display());
            Ok(())
        }
    }
}

/// "1483 obstacles", or "1483 obstacles, 20 moving" with movers.
fn counts(scene: &uavnav_sim::scene::Scene) -> String {
    match scene.movers.len() {
        0 => format!("{} obstacles", scene.obstacles.len()),
        m => format!("{} obstacles, {m} moving", scene.obstacles.len()),
    }
}
