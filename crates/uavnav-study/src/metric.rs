//! The metrics a study reports, by the names a study file declares them
//! with: each read from a run's test summary (the 50 fixed test episodes).

use uavnav_sim::rollout::Summary;

/// One reported metric.
#[derive(Clone, Copy, Debug)]
pub struct Metric {
    /// The name in a study file (`primary = "success_rate"`).
    pub key: &'static str,
    pub title: &'static str,
    pub read: fn(&Summary) -> f64,
    pub higher_is_better: bool,
    /// A rate in [0, 1]: intervals are cut to it.
    pub rate: bool,
}

/// Every metric, in the report's order.
pub const METRICS: [Metric; 4] = [
    Metric { key: "success_rate", title: "Success rate", read: |s| s.success_rate, higher_is_better: true, rate: true },
    Metric {
        key: "collision_rate",
        title: "Collision rate",
        read: |s| s.collision_rate,
        higher_is_better: false,
        rate: true,
    },
    Metric {
        key: "avg_episode_length",
        title: "Average episode length",
        read: |s| s.avg_episode_length,
        higher_is_better: false,
        rate: false,
    },
    Metric {
        key: "normalized_return",
        title: "Normalized return",
        read: |s| s.normalized_return,
        higher_is_better: true,
        rate: false,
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
    /// A value as the report prints it: lengths to 0.1, the rest to 0.001.
    pub fn fmt(&self, x: f64) -> String {
        if self.key == "avg_episode_length" {
            format!("{x:.1}")
        } else {
            format!("{x:.3}")
        }
    }
}
