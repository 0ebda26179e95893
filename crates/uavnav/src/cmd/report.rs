//! `uavnav report DIR [--json]`: rebuilds a study directory's report, its
//! JSON and CSV tables, and its figures.

use anyhow::Result;
use clap::Args;
use std::path::PathBuf;

#[derive(Args)]
pub struct ReportArgs {
    /// A study directory (holds experiment.toml).
    pub dir: PathBuf,
    /// Print every number of the report as JSON (what report.json holds)
    /// instead of the paths written.
    #[arg(long)]
    pub json: bool,
}

pub fn run(a: ReportArgs) -> Result<()> {
    let summary = uavnav_app::study::report(&a.dir)?;
    if a.json {
        println!("{}", serde_json::to_string_pretty(&summary)?);
    } else {
        for f in ["report.md", "report.json", "tables/"] {
            println!("wrote {}", a.dir.join(f).display());
        }
    }
    Ok(())
}
