//! `uavnav scene show|save`: look at a map, or write it as a scene file to
//! edit and fly later.

use anyhow::Result;
use clap::{Args, Subcommand};
use std::path::PathBuf;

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
            if let Some(html) = &a.three_d {
                uavnav_app::scene::page(&a.scenario, a.seed, html)?;
                println!("wrote {}", html.display());
            }
            if let Some(out) = &a.out {
                uavnav_app::scene::draw(&a.scenario, a.seed, out)?;
                println!("wrote {}", out.display());
            }
            Ok(())
        }
        SceneCmd::Save(a) => {
            uavnav_app::scene::save(&a.scenario, a.seed, &a.out)?;
            println!("wrote {}", a.out.display());
            Ok(())
        }
    }
}
