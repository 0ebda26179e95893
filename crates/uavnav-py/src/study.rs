//! Studies from Python, through `uavnav_app::study` as `uavnav experiment`
//! runs them: the built-in names, a whole study (its jobs J at a time on a
//! worker thread, `stop.rs`), one job (the Ray driver's tasks), its report,
//! and the replay page. A signal stops every job at a checkpoint and
//! raises its exception; calling `run_study` again continues the study.

use crate::to_py;
use pyo3::prelude::*;
use std::path::PathBuf;
use uavnav_app::study::{self, StudyRequest};
use uavnav_app::{Done, Silent};

/// The names of the built-in studies (`configs/experiments/`).
#[pyfunction]
pub fn studies() -> Vec<&'static str> {
    study::builtin()
}

fn request(
    study: &str,
    out: Option<PathBuf>,
    seeds: Option<u64>,
    steps: Option<u64>,
    set: Vec<String>,
) -> StudyRequest {
    StudyRequest { study: study.to_string(), seeds, steps, set, out }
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
    let request = request(study, out, seeds, steps, set);
    let done =
        crate::stop::stoppable(py, None, |stop, _| study::run_study(&request, jobs, stop, &Silent))?.map_err(to_py)?;
    let t = done.tally;
    let failed: Vec<(String, u64, String)> = t.failed.into_iter().map(|(j, e)| (j.arm.label, j.seed, e)).collect();
    let d = pyo3::types::PyDict::new(py);
    d.set_item("study", &done.name)?;
    d.set_item("dir", done.dir.display().to_string())?;
    d.set_item("finished", t.finished)?;
    d.set_item("skipped", t.skipped)?;
    d.set_item("interrupted", t.interrupted)?;
    d.set_item("failed", failed)?;
    d.set_item("report", done.report.map(|p| p.display().to_string()))?;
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
    let (_, listing) = study::list_jobs(&request(study, out, seeds, steps, set)).map_err(to_py)?;
    Ok(serde_json::to_string(&listing).expect("listings serialise"))
}

/// Makes `out` the study's directory (its record), as every job does first,
/// and flies the declared classical controllers there.
#[pyfunction]
#[pyo3(signature = (study, out, seeds=None, steps=None, set=Vec::new()))]
pub fn prepare_study(
    py: Python<'_>,
    study: &str,
    out: PathBuf,
    seeds: Option<u64>,
    steps: Option<u64>,
    set: Vec<String>,
) -> PyResult<()> {
    let request = request(study, Some(out), seeds, steps, set);
    let flown = crate::stop::stoppable(py, None, |stop, _| study::prepare(&request, stop))?.map_err(to_py)?;
    if !flown {
        return Err(pyo3::exceptions::PyKeyboardInterrupt::new_err("interrupted while flying the controllers"));
    }
    Ok(())
}

/// Runs job `index` of a study alone (as `--job I`) on a worker thread:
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
    let request = request(study, Some(out), seeds, steps, set);
    let done =
        crate::stop::stoppable(py, None, |stop, _| study::run_job(&request, index, stop, &Silent))?.map_err(to_py)?;
    Ok(match done {
        Done::Finished => "finished",
        Done::Skipped => "skipped",
        Done::Interrupted => "interrupted",
    })
}

/// Rebuilds a study directory's `report.md` and figures; returns the report's path.
#[pyfunction]
pub fn report(py: Python<'_>, dir: PathBuf) -> PyResult<PathBuf> {
    py.detach(|| study::report(&dir)).map_err(to_py)?;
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
    py.detach(|| uavnav_app::view::view(&dir, &out, episodes.as_deref(), &methods, &seeds)).map_err(to_py)
}
