//! `uavnav view RUN_DIR|STUDY_DIR --out replay.html`: a 3D replay of test
//! episodes as one self-contained HTML file (`uavnav_study::replay`).

use anyhow::Result;
use clap::Args;
use std::path::PathBuf;
use uavnav_study::replay::{Episodes, Replay};
use uavnav_study::replay_page;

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
    let episodes = Episodes::parse(a.episodes.as_deref())?;
    let replay = Replay::of_dir(&a.dir, &a.methods, &a.seeds, &episodes)?;
    replay_page::write(&replay, &a.out)?;
    println!("wrote {} ({} runs, {} episodes)", a.out.display(), replay.runs(), replay.episodes());
    Ok(())
}
