//! A study's test condition (`[[test]]` in a study file): where else every
//! finished run's policy is flown (`conditions.rs` flies and reports them).

use serde::{Deserialize, Serialize};
use uavnav_rl::transfer::Target;

/// One `[[test]]` of a study file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TestCondition {
    /// The results' name (`RUN/transfer/NAME/`) and the report's label.
    pub name: String,
    /// Where to fly instead of the study's scenario.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scenario: Option<String>,
    /// `env.KEY=VALUE` settings over the run's own env options.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub set: Vec<String>,
    /// Only the runs of these seeds, first and last (a condition too slow
    /// for every seed: Betaflight's SITL flies at wall-clock time).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seeds: Option<[u64; 2]>,
    /// Only the first this many of a run's test episodes.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub episodes: Option<usize>,
    /// The condition the change is measured against, flown on the same
    /// seeds and episodes (without it: the run's own test). A condition on
    /// a subset of the episodes is paired with one on that subset, never
    /// with the whole test.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub against: Option<String>,
}

impl TestCondition {
    /// Where and how a run whose own test had `episodes` episodes is flown:
    /// on the first `self.episodes` of them, when given.
    pub fn target(&self, episodes: usize) -> Target {
        let episodes = self.episodes.map_or(episodes, |n| n.min(episodes));
        Target { scenario: self.scenario.clone(), set: self.set.clone(), name: Some(self.name.clone()), episodes }
    }

    /// Whether the run of `seed` is flown under it.
    pub fn flies_seed(&self, seed: u64) -> bool {
        self.seeds.is_none_or(|[first, last]| (first..=last).contains(&seed))
    }

    /// What is wrong with the declared conditions, if anything.
    pub fn invalid_reason(conditions: &[TestCondition]) -> Option<String> {
        for (i, c) in conditions.iter().enumerate() {
            if conditions[..i].iter().any(|d| d.name == c.name) {
                return Some(format!("[[test]] name = {:?} is given twice: expected each condition once", c.name));
            }
            if c.scenario.is_none() && c.set.is_empty() {
                return Some(format!(
                    "[[test]] {:?} changes nothing: give a scenario or env.KEY=VALUE settings",
                    c.name
                ));
            }
            if let Err(e) = uavnav_rl::config::env_options_with(&Default::default(), &c.set) {
                return Some(format!("[[test]] {:?}: {e}", c.name));
            }
            if let Some([first, last]) = c.seeds.filter(|[f, l]| f > l) {
                return Some(format!("[[test]] {:?}: seeds = [{first}, {last}] is not allowed: expected [first, last] with first <= last", c.name));
            }
            let most = uavnav_rl::config::limits::EPISODES;
            if let Some(n) = c.episodes.filter(|n| !(1..=most).contains(n)) {
                return Some(format!(
                    "[[test]] {:?}: episodes = {n} is not allowed: expected a whole number in [1, {most}]",
                    c.name
                ));
            }
            if let Some(other) = &c.against {
                let Some(d) = conditions.iter().find(|d| &d.name == other && d.name != c.name) else {
                    return Some(format!(
                        "[[test]] {:?}: against = {other:?} is not allowed: expected the name of another [[test]]",
                        c.name
                    ));
                };
                if (d.seeds, d.episodes) != (c.seeds, c.episodes) {
                    return Some(format!(
                        "[[test]] {:?}: against = {other:?} is not allowed: expected a condition on the same seeds and episodes (it has seeds {:?}, episodes {:?}; this one {:?}, {:?})",
                        c.name, d.seeds, d.episodes, c.seeds, c.episodes
                    ));
                }
            }
        }
        None
    }
}
