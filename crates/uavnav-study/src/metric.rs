//! The metrics a study reports, by the names a study file declares them
//! with: each read from one run's results — its test summary (the 50 fixed
//! test episodes) or its last evaluations.

use crate::interval::{mean_interval, Interval};
use uavnav_sim::rollout::Summary;

/// How many of a run's last evaluations `late_success` averages.
pub const LATE_EVALUATIONS: usize = 5;

/// What one finished run gives the metrics.
#[derive(Clone, Debug)]
pub struct RunResult {
    pub test: Summary,
    /// The mean success rate of the last `LATE_EVALUATIONS` evaluations
    /// (fewer if the run had fewer; absent without any).
    pub late_success: Option<f64>,
}

/// One reported metric.
#[derive(Clone, Copy, Debug)]
pub struct Metric {
    /// The name in a study file (`primary = "success_rate"`).
    pub key: &'static str,
    pub title: &'static str,
    /// `None` where a run has no value (no success to measure, or a run
    /// made before the metric was recorded): that seed is left out.
    pub read: fn(&RunResult) -> Option<f64>,
    pub higher_is_better: bool,
    /// A rate in [0, 1]: intervals are cut to it.
    pub rate: bool,
    /// A share of the test episodes (a count over them): permutation
    /// tests compare the integer counts.
    pub counted: bool,
}

/// Every metric, in the report's order.
pub const METRICS: [Metric; 7] = [
    Metric {
        key: "success_rate",
        title: "Success rate",
        read: |r| Some(r.test.success_rate),
        higher_is_better: true,
        rate: true,
        counted: true,
    },
    Metric {
        key: "collision_rate",
        title: "Collision rate",
        read: |r| Some(r.test.collision_rate),
        higher_is_better: false,
        rate: true,
        counted: true,
    },
    Metric {
        key: "avg_episode_length",
        title: "Average episode length",
        read: |r| Some(r.test.avg_episode_length),
        higher_is_better: false,
        rate: false,
        counted: false,
    },
    Metric {
        key: "normalized_return",
        title: "Normalized return",
        read: |r| Some(r.test.normalized_return),
        higher_is_better: true,
        rate: false,
        counted: false,
    },
    Metric {
        key: "success_length",
        title: "Episode length of successes",
        read: |r| r.test.success_length,
        higher_is_better: false,
        rate: false,
        counted: false,
    },
    Metric {
        key: "spl",
        title: "SPL (success weighted by path length)",
        read: |r| r.test.spl,
        higher_is_better: true,
        rate: true,
        counted: false,
    },
    Metric {
        key: "late_success",
        title: "Success over the last 5 evaluations",
        read: |r| r.late_success,
        higher_is_better: true,
        rate: true,
        counted: false,
    },
];

/// The primary metric when a study file names none: final test success.
pub const DEFAULT_PRIMARY: &str = "success_rate";

pub fn by_key(key: &str) -> Option<Metric> {
    METRICS.iter().copied().find(|m| m.key == key)
}

/// The names a study file may use, for error messages.
pub fn keys() -> String {
    METRICS.iter().map(|m| m.key).collect::<Vec<_>>().join(", ")
}

impl Metric {
    /// The 95 % interval of this metric's mean over seeds, cut to [0, 1] for rates.
    pub fn interval(&self, v: &[f64]) -> Interval {
        let i = mean_interval(v);
        if self.rate {
            i.within(0.0, 1.0)
        } else {
            i
        }
    }

    /// A value as the report prints it: lengths to 0.1, the rest to 0.001.
    pub fn fmt(&self, x: f64) -> String {
        if matches!(self.key, "avg_episode_length" | "success_length") {
            format!("{x:.1}")
        } else {
            format!("{x:.3}")
        }
    }
}
