//! Long calls (training, studies, evaluations) run on a worker thread with
//! the GIL released while the calling thread watches Python's signals: a
//! pending one (Ctrl-C; SIGTERM and SIGHUP through the handlers `uavnav`
//! sets in Python) requests the stop the call honours at its next unit of
//! work — within a second wherever it lands — and its exception is raised
//! once the call has checkpointed and returned.

use pyo3::prelude::*;
use std::time::Duration;
use uavnav_app::Stop;

/// How often the calling thread looks for a signal.
const POLL: Duration = Duration::from_millis(50);

/// `f(stop)` on a worker thread; a signal's exception, if one came, after it.
pub fn stoppable<T: Send>(py: Python<'_>, f: impl FnOnce(&Stop) -> T + Send) -> PyResult<T> {
    let stop = Stop::new();
    let mut raised = None;
    let out = std::thread::scope(|scope| {
        let worker = scope.spawn(|| f(&stop));
        while !worker.is_finished() {
            py.detach(|| std::thread::sleep(POLL));
            if raised.is_none() {
                if let Err(e) = py.check_signals() {
                    raised = Some(e);
                    stop.request();
                }
            }
        }
        worker.join()
    });
    if let Some(e) = raised {
        return Err(e);
    }
    out.map_err(|_| pyo3::exceptions::PyRuntimeError::new_err("the uavnav worker thread panicked"))
}
