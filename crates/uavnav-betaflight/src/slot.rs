//! One SITL per process at a time: its ports are fixed in the firmware, so
//! a second env flying Betaflight in the same process (a study's parallel
//! jobs) waits until the first is dropped. A thread that asks twice would
//! wait for itself: that is an error instead.

use std::sync::{Condvar, Mutex};
use std::thread::ThreadId;
use uavnav_sim::vehicle::pilot::PilotError;

static HOLDER: Mutex<Option<ThreadId>> = Mutex::new(None);
static FREED: Condvar = Condvar::new();

/// The right to run the process's SITL, given back on drop.
#[derive(Debug)]
pub struct Slot(());

impl Slot {
    /// Waits for the slot; an error if this thread holds it already.
    pub fn take() -> Result<Slot, PilotError> {
        let me = std::thread::current().id();
        let mut holder = HOLDER.lock().unwrap_or_else(|e| e.into_inner());
        loop {
            match *holder {
                None => break,
                Some(t) if t == me => {
                    return Err(PilotError(
                        "Betaflight: this thread already flies an env through the SITL (one per process: its ports are fixed)".into(),
                    ))
                }
                Some(_) => holder = FREED.wait(holder).unwrap_or_else(|e| e.into_inner()),
            }
        }
        *holder = Some(me);
        Ok(Slot(()))
    }
}

impl Drop for Slot {
    fn drop(&mut self) {
        *HOLDER.lock().unwrap_or_else(|e| e.into_inner()) = None;
        FREED.notify_one();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::{Duration, Instant};

    /// A second thread waits for the first's slot; the same thread asking
    /// twice is refused at once.
    #[test]
    fn one_at_a_time() {
        let first = Slot::take().unwrap();
        assert!(Slot::take().unwrap_err().0.contains("already flies"));
        let start = Instant::now();
        let other = std::thread::spawn(move || {
            let _second = Slot::take().unwrap();
            start.elapsed()
        });
        std::thread::sleep(Duration::from_millis(200));
        drop(first);
        assert!(other.join().unwrap() >= Duration::from_millis(200));
    }
}
