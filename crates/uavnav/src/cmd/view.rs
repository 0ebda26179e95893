//! `uavnav view RUN_DIR|STUDY_DIR --out replay.html`: a 3D replay of test
//! episodes as one self-contained HTML file (`uavnav_study::replay`).

use anyhow::{bail, Context, Result};
use clap::Args;
use std::path::{Path, PathBuf};
use uavnav_study::replay::{Episodes, Replay, DEFAULT_EPISODES};

#[derive(Args)]
pub struct ViewArgs {
    /// A run directory, or a study directory (its experiment.toml).
    pub dir: PathBuf,
    /// The test episodes to show, by index in the test set (episode i has
    /// seed 1000000 + i): a list such as 1,5,9, or `all`. Default: the first ten.
    #[arg(long)]
    pub episodes: Option<String>,
    /// For a study: the methods to show (default: all of them).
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
    let episodes = parse_episodes(a.episodes.as_deref())?;
    let study = a.dir.join(uavnav_study::study::RECORD).exists();
    if !study && (!a.methods.is_empty() || a.seeds != [0]) {
        bail!("--methods and --seeds choose within a study directory; {} is a run directory", a.dir.display());
    }
    let replay = if study {
        Replay::of_study(&a.dir, &a.methods, &a.seeds, &episodes)?
    } else {
        Replay::of_run(&a.dir, &episodes)?
    };
    write(&replay, &a.out)?;
    println!("wrote {} ({} runs, {} episodes)", a.out.display(), replay.runs(), replay.episodes());
    Ok(())
}

/// Writes the page atomically (a failed write leaves no half file).
pub fn write(replay: &Replay, out: &Path) -> Result<()> {
    let page = uavnav_study::replay_page::html(replay);
    uavnav_sim::scene::file::write_atomic(out, page.as_bytes())
        .with_context(|| format!("cannot write {}", out.display()))
}

fn parse_episodes(s: Option<&str>) -> Result<Episodes> {
    let Some(s) = s else { return Ok(Episodes::First(DEFAULT_EPISODES)) };
    if s == "all" {
        return Ok(Episodes::All);
    }
    let list: Result<Vec<usize>, _> = s.split(',').map(|x| x.trim().parse::<usize>()).collect();
    match list {
        Ok(l) if !l.is_empty() => Ok(Episodes::List(l)),
        _ => bail!("--episodes {s}: expected test episode indices such as 1,5,9, or `all`"),
    }
}
