//! `uavnav report DIR`: rebuilds a study directory's report and figures.

use anyhow::Result;
use clap::Args;
use std::path::PathBuf;

#[derive(Args)]
pub struct ReportArgs {
    /// A study directory (holds experiment.toml).
    pub dir: PathBuf,
}

pub fn run(a: ReportArgs) -> Result<()> {
    uavnav_study::report::build(&a.dir)?;
    println!("wrote {}", a.dir.join("report.md").display());
    Ok(())
}
