//! Runs one study shares with the studies beside it. A published study may
//! reuse another's runs (robustness-3d's nominal arms are main-3d-40's
//! seeds 0–9); they are then not independent replications, and a claim
//! that cites both studies must not count those runs twice. A run is shared
//! when a study in the same parent directory holds a finished run of the
//! same method and seed whose settings (`config.toml`) and trained model
//! (`model.safetensors`) are byte for byte the same.

use crate::error::{io, Result};
use crate::study::{Study, RECORD};
use serde::Serialize;
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use uavnav_rl::run_dir::{CONFIG, MODEL};

/// One run of this study and where else it is published.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SharedRun {
    /// `LABEL/seedS` in this study.
    pub run: String,
    /// `STUDY_DIR/LABEL/seedS` of the same run in the studies beside it.
    pub with: Vec<String>,
}

/// The shared runs arm by arm, in the order they come: each arm's label,
/// how many of its runs are shared, and the studies they are also in.
pub fn by_arm(shared: &[SharedRun]) -> Vec<(String, usize, BTreeSet<String>)> {
    let mut out: Vec<(String, usize, BTreeSet<String>)> = Vec::new();
    for s in shared {
        let arm = s.run.rsplit_once('/').map_or(s.run.as_str(), |(a, _)| a);
        let studies = s.with.iter().filter_map(|w| w.split('/').next()).map(str::to_string);
        match out.iter_mut().find(|(a, _, _)| a == arm) {
            Some((_, n, set)) => {
                *n += 1;
                set.extend(studies);
            }
            None => out.push((arm.to_string(), 1, studies.collect())),
        }
    }
    out
}

fn read(path: &Path) -> Result<Option<Vec<u8>>> {
    match std::fs::read(path) {
        Ok(b) => Ok(Some(b)),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
        Err(e) => Err(io(path, format!("cannot read: {e}"))),
    }
}

/// A finished run's settings and model, `None` for a run without a model.
fn identity(run: &Path) -> Result<Option<(Vec<u8>, Vec<u8>)>> {
    let Some(model) = read(&run.join(MODEL))? else { return Ok(None) };
    Ok(read(&run.join(CONFIG))?.map(|config| (config, model)))
}

/// The studies in the directory that holds `dir`, other than `dir` itself.
fn neighbours(dir: &Path) -> Result<Vec<(String, PathBuf, Study)>> {
    let me = std::fs::canonicalize(dir).map_err(|e| io(dir, format!("cannot resolve: {e}")))?;
    let Some(parent) = me.parent() else { return Ok(Vec::new()) };
    let entries = std::fs::read_dir(parent).map_err(|e| io(parent, format!("cannot list: {e}")))?;
    let mut out = Vec::new();
    for path in entries.flatten().map(|e| e.path()) {
        if path == me || !path.join(RECORD).is_file() {
            continue;
        }
        // A directory whose record does not read is not a study of ours.
        if let Ok(study) = Study::read(&path) {
            let name = path.file_name().map_or(String::new(), |n| n.to_string_lossy().into_owned());
            out.push((name, path, study));
        }
    }
    out.sort_by(|a, b| a.0.cmp(&b.0));
    Ok(out)
}

/// Every finished run of `study` (in `dir`) that a study beside it holds too.
pub fn find(dir: &Path, study: &Study) -> Result<Vec<SharedRun>> {
    let others = neighbours(dir)?;
    let mut out = Vec::new();
    for job in study.jobs(dir) {
        let Some(mine) = identity(&job.dir)? else { continue };
        let mut with = Vec::new();
        for (name, path, other) in &others {
            for theirs in other.jobs(path).into_iter().filter(|j| j.arm.method == job.arm.method && j.seed == job.seed)
            {
                if identity(&theirs.dir)?.is_some_and(|t| t == mine) {
                    with.push(format!("{name}/{}/seed{}", theirs.arm.label, theirs.seed));
                }
            }
        }
        if !with.is_empty() {
            out.push(SharedRun { run: format!("{}/seed{}", job.arm.label, job.seed), with });
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn study_dir(root: &Path, name: &str, methods: &[&str], seeds: u64) -> PathBuf {
        let dir = root.join(name);
        std::fs::create_dir_all(&dir).unwrap();
        let list: Vec<String> = methods.iter().map(|m| format!("{m:?}")).collect();
        let text = format!(
            "name = \"{name}\"\nscenario = \"nh-center\"\nmethods = [{}]\nproposed = {:?}\nseeds = {seeds}\nsteps = 10\n",
            list.join(", "),
            methods[0]
        );
        std::fs::write(dir.join(RECORD), text).unwrap();
        dir
    }

    fn run(dir: &Path, label: &str, seed: u64, config: &str, model: &[u8]) {
        let run = dir.join(label).join(format!("seed{seed}"));
        std::fs::create_dir_all(&run).unwrap();
        std::fs::write(run.join(CONFIG), config).unwrap();
        std::fs::write(run.join(MODEL), model).unwrap();
    }

    /// Of three candidate runs beside `a`'s sac/seed0, only the one with
    /// the same settings and model bytes is shared; another seed, another
    /// model and a run without a model are not.
    #[test]
    fn shared_runs_are_the_same_bytes() {
        let tmp = tempfile::tempdir().unwrap();
        let a = study_dir(tmp.path(), "a", &["sac", "td3"], 2);
        let b = study_dir(tmp.path(), "b", &["sac"], 2);
        let c = study_dir(tmp.path(), "c", &["sac", "td3"], 1);
        std::fs::create_dir_all(tmp.path().join("not-a-study")).unwrap();
        run(&a, "sac", 0, "seed = 0", b"weights");
        run(&a, "sac", 1, "seed = 1", b"weights1");
        run(&a, "td3", 0, "seed = 0", b"td3");
        run(&b, "sac", 0, "seed = 0", b"weights");
        run(&b, "sac", 1, "seed = 1", b"other weights");
        run(&c, "sac", 0, "seed = 0\nlr = 1", b"weights");
        run(&c, "td3", 0, "seed = 0", b"td3");
        let found = find(&a, &Study::read(&a).unwrap()).unwrap();
        assert_eq!(
            found,
            vec![
                SharedRun { run: "sac/seed0".into(), with: vec!["b/sac/seed0".into()] },
                SharedRun { run: "td3/seed0".into(), with: vec!["c/td3/seed0".into()] },
            ]
        );
        // The same study seen from b: its sac/seed0 is a's.
        let from_b = find(&b, &Study::read(&b).unwrap()).unwrap();
        assert_eq!(from_b, vec![SharedRun { run: "sac/seed0".into(), with: vec!["a/sac/seed0".into()] }]);
    }
}
