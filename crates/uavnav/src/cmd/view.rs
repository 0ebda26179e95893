//! `uavnav view RUN_DIR|STUDY_DIR --out replay.html`: a 3D replay of test
//! episodes as one self-contained HTML file (`uavnav_app::view`).

use anyhow::Result;
use clap::Args;
use std::path::PathBuf;

#[derive(Args)]
pub struct ViewArgs {
    /// A run directory, or a study directory (its experiment.toml).
    pub dir: PathBuf,
    /// The test episodes to show, by index in the test set (episode i has
    /// seed 1000000 + i): a list such as 1,5,9, or `all`. Default: the first ten.
    #[arg(long)]
    pub episodes: Option<String>,
    /// For a study: the methods to show (default: all of them at their
    /// defaults), or any of its arms (`td3@maps=random`).
    #[arg(long, value_delimiter = ',')]
    pub methods: Vec<String>,
    /// For a study: the seeds to show (default: 0).
    #[arg(long, value_delimiter = ',', default_values_t = [0u64])]
    pub seeds: Vec<u64>,
    /// The page to write (.html).
    #[arg(long)]
    pub out: PathBuf,
}

pub fn run(a: ViewArgs) -> Result<()> {
    let (runs, episodes) = uavnav_app::view::view(&a.dir, &a.out, a.episodes.as_deref(), &a.methods, &a.seeds)?;
    println!("wrote {} ({runs} runs, {episodes} episodes)", a.out.display());
    Ok(())
}
