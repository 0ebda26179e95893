//! Studies from Python: the built-in names, running a whole study (its jobs
//! J at a time, with the GIL released, as `uavnav experiment` does), and its
//! report. Ctrl-C stops every job at a checkpoint and raises
//! `KeyboardInterrupt`; calling `run_study` again continues the study.

use crate::value_error;
use pyo3::prelude::*;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Mutex;
use uavnav_study::runner::{default_threads, run_one, run_study as run, Done, StudyProgress};
use uavnav_study::{Study, StudyError};

fn to_py(e: StudyError) -> PyErr {
    match e {
        StudyError::Io { .. } | StudyError::File(_) => pyo3::exceptions::PyOSError::new_err(e.to_string()),
        StudyError::Train(t) => crate::train::to_py(t),
        StudyError::Figure(_) => pyo3::exceptions::PyRuntimeError::new_err(e.to_string()),
        _ => value_error(e),
    }
}

/// The names of the built-in studies (`configs/experiments/`).
#[pyfunction]
pub fn studies() -> Vec<&'static str> {
    uavnav_study::study::builtin_names()
}

/// Stops the jobs when Python has a pending signal (Ctrl-C); checked as
/// progress comes in, from the worker threads.
struct Signals<'a> {
    stop: &'a AtomicBool,
    raised: Mutex<Option<PyErr>>,
}

impl StudyProgress for Signals<'_> {
    fn advance(&self, _steps: u64) {
        if let Err(e) = Python::attach(|py| py.check_signals()) {
            self.stop.store(true, Ordering::SeqCst);
            self.raised.lock().unwrap_or_else(|p| p.into_inner()).get_or_insert(e);
        }
    }
}

/// Runs (or continues) a study and builds its report; returns the counts
/// of finished, skipped, interrupted and failed runs and the paths.
#[pyfunction]
#[pyo3(signature = (study, out=None, seeds=None, steps=None, jobs=None, set=Vec::new()))]
pub fn run_study(
    py: Python<'_>,
    study: &str,
    out: Option<PathBuf>,
    seeds: Option<u64>,
    steps: Option<u64>,
    jobs: Option<usize>,
    set: Vec<String>,
) -> PyResult<Py<PyAny>> {
    let study = Study::resolve(study).and_then(|s| s.with(seeds, steps, &set)).map_err(to_py)?;
    let out = out.unwrap_or_else(|| study.default_dir());
    let jobs = jobs.unwrap_or_else(default_threads);
    let stop = AtomicBool::new(false);
    let signals = Signals { stop: &stop, raised: Mutex::new(None) };
    let tally = py.detach(|| run(&study, &out, jobs, &stop, &signals)).map_err(to_py)?;
    if let Some(e) = signals.raised.into_inner().unwrap_or_else(|p| p.into_inner()) {
        return Err(e);
    }
    let report = if tally.interrupted == 0 {
        py.detach(|| uavnav_study::report::build(&out)).map_err(to_py)?;
        Some(out.join("report.md").display().to_string())
    } else {
        None
    };
    let failed: Vec<(String, u64, String)> = tally.failed.into_iter().map(|(j, e)| (j.arm.label, j.seed, e)).collect();
    let d = pyo3::types::PyDict::new(py);
    d.set_item("study", &study.name)?;
    d.set_item("dir", out.display().to_string())?;
    d.set_item("finished", tally.finished)?;
    d.set_item("skipped", tally.skipped)?;
    d.set_item("interrupted", tally.interrupted)?;
    d.set_item("failed", failed)?;
    d.set_item("report", report)?;
    Ok(d.into_any().unbind())
}

/// The study's jobs as `uavnav experiment ... --list-jobs --json` prints them.
#[pyfunction]
#[pyo3(signature = (study, out=None, seeds=None, steps=None, set=Vec::new()))]
pub fn list_jobs(
    study: &str,
    out: Option<PathBuf>,
    seeds: Option<u64>,
    steps: Option<u64>,
    set: Vec<String>,
) -> PyResult<String> {
    let study = Study::resolve(study).and_then(|s| s.with(seeds, steps, &set)).map_err(to_py)?;
    let out = out.unwrap_or_else(|| study.default_dir());
    Ok(serde_json::to_string(&study.listing(&out)).expect("listings serialise"))
}

/// Makes `out` the study's directory (its record), as every job does first,
/// and flies the declared classical controllers there.
#[pyfunction]
#[pyo3(signature = (study, out, seeds=None, steps=None, set=Vec::new()))]
pub fn prepare_study(
    study: &str,
    out: PathBuf,
    seeds: Option<u64>,
    steps: Option<u64>,
    set: Vec<String>,
) -> PyResult<()> {
    let study = Study::resolve(study).and_then(|s| s.with(seeds, steps, &set)).map_err(to_py)?;
    study.prepare(&out).map_err(to_py)?;
    // The declared classical controllers fly where the study is kept.
    uavnav_study::controllers::fly(&study, &out).map_err(to_py)
}

/// Runs job `index` of a study alone (as `--job I`), with the GIL released:
/// `"finished"`, `"skipped"` (it had finished) or `"interrupted"`.
#[pyfunction]
#[pyo3(signature = (study, out, index, seeds=None, steps=None, set=Vec::new()))]
pub fn run_job(
    py: Python<'_>,
    study: &str,
    out: PathBuf,
    index: usize,
    seeds: Option<u64>,
    steps: Option<u64>,
    set: Vec<String>,
) -> PyResult<&'static str> {
    let study = Study::resolve(study).and_then(|s| s.with(seeds, steps, &set)).map_err(to_py)?;
    let stop = AtomicBool::new(false);
    let signals = Signals { stop: &stop, raised: Mutex::new(None) };
    let done = py.detach(|| run_one(&study, &out, index, &stop, &signals)).map_err(to_py)?;
    if let Some(e) = signals.raised.into_inner().unwrap_or_else(|p| p.into_inner()) {
        return Err(e);
    }
    Ok(match done {
        Done::Finished => "finished",
        Done::Skipped => "skipped",
        Done::Interrupted => "interrupted",
    })
}

/// Rebuilds a study directory's `report.md` and figures; returns the report's path.
#[pyfunction]
pub fn report(py: Python<'_>, dir: PathBuf) -> PyResult<PathBuf> {
    py.detach(|| uavnav_study::report::build(&dir)).map_err(to_py)?;
    Ok(dir.join("report.md"))
}

/// Writes the 3D replay page of a run or study directory (`uavnav view`);
/// returns the numbers of runs and episodes on it.
#[pyfunction]
#[pyo3(signature = (dir, out, episodes=None, methods=Vec::new(), seeds=vec![0]))]
pub fn view(
    py: Python<'_>,
    dir: PathBuf,
    out: PathBuf,
    episodes: Option<String>,
    methods: Vec<String>,
    seeds: Vec<u64>,
) -> PyResult<(usize, usize)> {
    use uavnav_study::replay::{Episodes, Replay};
    py.detach(|| {
        let replay = Replay::of_dir(&dir, &methods, &seeds, &Episodes::parse(episodes.as_deref())?)?;
        uavnav_study::replay_page::write(&replay, &out)?;
        Ok((replay.runs(), replay.episodes()))
    })
    .map_err(to_py)
}
