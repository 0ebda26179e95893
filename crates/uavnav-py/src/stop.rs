//! Long calls (training, studies, evaluations) run on a worker thread with
//! the GIL released while the calling thread watches Python's signals: a
//! pending one (Ctrl-C; SIGTERM and SIGHUP through the handlers `uavnav`
//! sets in Python) requests the stop the call honours at its next unit of
//! work — within a second wherever it lands — and its exception is raised
//! once the call has checkpointed and returned. The calling thread also
//! hands the call's progress events to a Python callable, if one was given
//! (an exception it raises stops the call the same way).

use pyo3::prelude::*;
use std::sync::mpsc::{channel, Receiver, Sender};
use std::time::Duration;
use uavnav_app::{Progress, RunConfig, Stop, Summary};

/// How often the calling thread looks for a signal and for events.
const POLL: Duration = Duration::from_millis(50);

/// A run's progress as events for Python: `{"event": "begin" | "step" |
/// "evaluating" | "eval", ...}`.
pub struct Events(Sender<serde_json::Value>);

impl Progress for Events {
    fn begin(&mut self, run: &RunConfig, scenario: &str, step: u64) {
        let e = serde_json::json!({"event": "begin", "method": run.method, "scenario": scenario,
                                   "seed": run.seed, "step": step, "total": run.train.steps});
        let _ = self.0.send(e);
    }
    fn step(&mut self, step: u64, total: u64) {
        let _ = self.0.send(serde_json::json!({"event": "step", "step": step, "total": total}));
    }
    fn evaluating(&mut self, step: u64, episodes: usize, test: bool) {
        let e = serde_json::json!({"event": "evaluating", "step": step, "episodes": episodes, "test": test});
        let _ = self.0.send(e);
    }
    fn eval(&mut self, step: u64, s: &Summary) {
        let mut e = serde_json::to_value(s).unwrap_or_default();
        e["event"] = "eval".into();
        e["step"] = step.into();
        let _ = self.0.send(e);
    }
}

/// `f(stop, events)` on a worker thread, `on_event` called with each event
/// on this one; a signal's (or the callable's) exception, if one came,
/// after `f` returns.
pub fn stoppable<T: Send>(
    py: Python<'_>,
    on_event: Option<&Bound<'_, PyAny>>,
    f: impl FnOnce(&Stop, &mut Events) -> T + Send,
) -> PyResult<T> {
    let stop = Stop::new();
    let (tx, rx) = channel();
    let mut raised = None;
    let out = std::thread::scope(|scope| {
        let worker = scope.spawn(|| f(&stop, &mut Events(tx)));
        loop {
            let finished = worker.is_finished();
            if raised.is_none() {
                let checked = py.check_signals().and_then(|()| deliver(py, on_event, &rx));
                if let Err(e) = checked {
                    raised = Some(e);
                    stop.request();
                }
            }
            if finished {
                break;
            }
            py.detach(|| std::thread::sleep(POLL));
        }
        worker.join()
    });
    if let Some(e) = raised {
        return Err(e);
    }
    out.map_err(|_| pyo3::exceptions::PyRuntimeError::new_err("the uavnav worker thread panicked"))
}

/// Every event waiting, to `on_event` (dropped without one).
fn deliver(py: Python<'_>, on_event: Option<&Bound<'_, PyAny>>, rx: &Receiver<serde_json::Value>) -> PyResult<()> {
    for e in rx.try_iter() {
        if let Some(f) = on_event {
            f.call1((crate::json_to_py(py, &e)?,))?;
        }
    }
    Ok(())
}
