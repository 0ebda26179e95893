//! The 3D replay page of a run or a study (`uavnav view`, `uavnav.view`):
//! one self-contained HTML file (`uavnav_study::replay_page`). Test
//! episodes a run does not keep are flown again, deterministically.

use crate::error::Result;
use std::path::Path;
use uavnav_study::replay::{Episodes, Replay};

/// Writes the page of `dir` to `out`; returns its numbers of runs and episodes.
pub fn view(
    dir: &Path,
    out: &Path,
    episodes: Option<&str>,
    methods: &[String],
    seeds: &[u64],
) -> Result<(usize, usize)> {
    let replay = Replay::of_dir(dir, methods, seeds, &Episodes::parse(episodes)?)?;
    uavnav_study::replay_page::write(&replay, out)?;
    Ok((replay.runs(), replay.episodes()))
}
