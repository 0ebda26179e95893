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
}

impl TestCondition {
    pub fn target(&self, episodes: usize) -> Target {
        Target { scenario: self.scenario.clone(), set: self.set.clone(), name: Some(self.name.clone()), episodes }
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
        }
        None
    }
}
