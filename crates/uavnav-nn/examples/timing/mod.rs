//! What the examples' timings share: closures timed in interleaved rounds.

use std::time::Instant;

pub type Call<'a> = Box<dyn FnMut() + 'a>;

/// Median seconds per call of each closure over 21 rounds of `reps`
/// calls, the closures' rounds interleaved (so that a slow minute of the
/// machine falls on all of them alike).
pub fn medians(calls: &mut [Call], reps: usize) -> Vec<f64> {
    let mut times = vec![Vec::new(); calls.len()];
    for _ in 0..21 {
        for (f, t) in calls.iter_mut().zip(&mut times) {
            let start = Instant::now();
            for _ in 0..reps {
                f();
            }
            t.push(start.elapsed().as_secs_f64() / reps as f64);
        }
    }
    times
        .into_iter()
        .map(|mut t| {
            t.sort_by(f64::total_cmp);
            t[t.len() / 2]
        })
        .collect()
}
