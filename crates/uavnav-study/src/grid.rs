//! A study's grid: settings varied around the methods' defaults, declared in
//! the study file before any run. Each factor is one config key (`--set`
//! syntax) with its levels and the level the methods already have; the
//! design is one factor at a time (each factor's levels with every other
//! factor at its default) or full factorial. Every point of the grid is an
//! *arm*: a method with the settings of that point, trained on the study's
//! seeds in `OUT/LABEL/seedS`. The methods' own runs are the arms at the
//! defaults, so the study's comparisons stay default against default.
//!
//! ```toml
//! [grid]
//! design = "one_at_a_time"
//! [[grid.factor]]
//! name = "lr"
//! key = "train.lr"
//! levels = [1e-4, 3e-4, 1e-3]
//! default = 3e-4
//! methods = ["sac", "dpca-arf-per-sac"]   # left out: every method
//! ```

use serde::{Deserialize, Serialize};

/// How the factors combine.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Design {
    /// Each factor's levels with every other factor at its default.
    #[default]
    OneAtATime,
    /// Every combination of levels (of the factors a method has).
    Factorial,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Grid {
    #[serde(default)]
    pub design: Design,
    #[serde(rename = "factor")]
    pub factors: Vec<Factor>,
}

/// One setting varied: a config key, its levels, and which of them the
/// methods have by default.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Factor {
    /// Short name used in arm labels (`lr` in `sac@lr=0.001`).
    pub name: String,
    /// The config key, as `--set KEY=VALUE` takes it.
    pub key: String,
    pub levels: Vec<toml::Value>,
    /// The level the methods run with unless told otherwise; one of `levels`.
    pub default: toml::Value,
    /// The methods this factor applies to; left out, all of the study's.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub methods: Option<Vec<String>>,
    /// Names for the levels in labels and tables, one per level (for levels
    /// such as tables of ranges, whose text would not make a name).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub labels: Option<Vec<String>>,
}

impl Factor {
    pub fn applies_to(&self, method: &str) -> bool {
        self.methods.as_ref().is_none_or(|m| m.iter().any(|x| x == method))
    }

    /// A level's name: its label, or its text (strings without quotes).
    pub fn level_label(&self, v: &toml::Value) -> String {
        match (&self.labels, self.levels.iter().position(|l| l == v)) {
            (Some(labels), Some(i)) => labels[i].clone(),
            _ => level_text(v),
        }
    }

    /// The `--set` pair for one level.
    pub fn set(&self, level: &toml::Value) -> String {
        format!("{}={}", self.key, level)
    }
}

/// A level as labels and tables show it: strings without quotes.
pub fn level_text(v: &toml::Value) -> String {
    match v {
        toml::Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

/// One point of the grid for one method: its label (the run directory's
/// name), the method, the factors away from their default with their
/// levels, and the settings that make it.
#[derive(Clone, Debug, PartialEq)]
pub struct Arm {
    pub label: String,
    pub method: String,
    /// `(factor index, level)` for each factor not at its default.
    pub levels: Vec<(usize, toml::Value)>,
    pub set: Vec<String>,
}

impl Arm {
    /// A method at its defaults (its label is its name).
    pub fn default_of(method: &str) -> Self {
        Arm { label: method.to_string(), method: method.to_string(), levels: Vec::new(), set: Vec::new() }
    }

    pub fn is_default(&self) -> bool {
        self.levels.is_empty()
    }

    fn with(method: &str, grid: &Grid, levels: Vec<(usize, toml::Value)>) -> Self {
        let parts: Vec<String> = levels
            .iter()
            .map(|(f, v)| format!("{}={}", grid.factors[*f].name, grid.factors[*f].level_label(v)))
            .collect();
        let set = levels.iter().map(|(f, v)| grid.factors[*f].set(v)).collect();
        Arm { label: format!("{method}@{}", parts.join(",")), method: method.to_string(), levels, set }
    }
}

impl Grid {
    /// What is wrong with the grid for these methods, if anything.
    pub fn invalid_reason(&self, methods: &[String]) -> Option<String> {
        if self.factors.is_empty() {
            return Some("grid.factor is empty: expected at least one factor".into());
        }
        let mut names = std::collections::BTreeSet::new();
        for f in &self.factors {
            if !names.insert(&f.name) {
                return Some(format!("grid.factor name = {} appears twice: factor names must differ", f.name));
            }
            if f.name.is_empty() || !f.name.chars().all(|c| c.is_ascii_alphanumeric() || "_-.".contains(c)) {
                return Some(format!(
                    "grid.factor name = {:?} is not allowed: expected letters, digits, `_`, `-` or `.`",
                    f.name
                ));
            }
            if f.levels.len() < 2 {
                return Some(format!("grid factor {}: levels needs at least two values", f.name));
            }
            if !f.levels.contains(&f.default) {
                return Some(format!(
                    "grid factor {}: default = {} is not allowed: expected one of its levels",
                    f.name, f.default
                ));
            }
            if let Some(labels) = &f.labels {
                let ok =
                    |l: &String| !l.is_empty() && l.chars().all(|c| c.is_ascii_alphanumeric() || "_-.".contains(c));
                if labels.len() != f.levels.len() || !labels.iter().all(ok) {
                    return Some(format!(
                        "grid factor {}: labels = {labels:?} is not allowed: expected one name per level ({}), of letters, digits, `_`, `-` or `.`",
                        f.name,
                        f.levels.len()
                    ));
                }
            }
            if let Some(m) = f.methods.iter().flatten().find(|m| !methods.contains(m)) {
                return Some(format!(
                    "grid factor {}: method {m} is not allowed: expected one of the study's methods ({})",
                    f.name,
                    methods.join(", ")
                ));
            }
        }
        None
    }

    /// Every arm away from the defaults, method by method (the study's
    /// order), factor by factor, level by level (the file's order).
    pub fn arms(&self, methods: &[String]) -> Vec<Arm> {
        let mut out = Vec::new();
        for m in methods {
            let mine: Vec<usize> = (0..self.factors.len()).filter(|&f| self.factors[f].applies_to(m)).collect();
            match self.design {
                Design::OneAtATime => {
                    for &f in &mine {
                        let factor = &self.factors[f];
                        for level in factor.levels.iter().filter(|l| **l != factor.default) {
                            out.push(Arm::with(m, self, vec![(f, level.clone())]));
                        }
                    }
                }
                Design::Factorial => {
                    // Odometer over the factors' levels; the all-default cell is the method's own.
                    let mut pick = vec![0usize; mine.len()];
                    loop {
                        let levels: Vec<(usize, toml::Value)> = mine
                            .iter()
                            .zip(&pick)
                            .map(|(&f, &i)| (f, self.factors[f].levels[i].clone()))
                            .filter(|(f, v)| *v != self.factors[*f].default)
                            .collect();
                        if !levels.is_empty() {
                            out.push(Arm::with(m, self, levels));
                        }
                        let Some(k) = (0..mine.len()).rev().find(|&k| pick[k] + 1 < self.factors[mine[k]].levels.len())
                        else {
                            break;
                        };
                        pick[k] += 1;
                        pick[k + 1..].iter_mut().for_each(|p| *p = 0);
                    }
                }
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid(design: Design) -> Grid {
        let text = r#"
            [[factor]]
            name = "lr"
            key = "train.lr"
            levels = [1e-4, 3e-4, 1e-3]
            default = 3e-4
            [[factor]]
            name = "form"
            key = "env.reward_form"
            levels = ["paper", "code_base"]
            default = "paper"
            methods = ["b"]
        "#;
        let mut g: Grid = toml::from_str(text).unwrap();
        g.design = design;
        g
    }

    #[test]
    fn one_at_a_time_by_hand() {
        let g = grid(Design::OneAtATime);
        let labels: Vec<String> = g.arms(&["a".into(), "b".into()]).into_iter().map(|a| a.label).collect();
        assert_eq!(labels, ["a@lr=0.0001", "a@lr=0.001", "b@lr=0.0001", "b@lr=0.001", "b@form=code_base"]);
        let arm = &g.arms(&["b".into()])[2];
        assert_eq!(arm.set, ["env.reward_form=\"code_base\""]);
    }

    #[test]
    fn factorial_by_hand() {
        let g = grid(Design::Factorial);
        let labels: Vec<String> = g.arms(&["a".into(), "b".into()]).into_iter().map(|a| a.label).collect();
        // a: 3 levels − its default; b: 3 × 2 − the all-default cell.
        assert_eq!(
            labels,
            [
                "a@lr=0.0001",
                "a@lr=0.001",
                "b@lr=0.0001",
                "b@lr=0.0001,form=code_base",
                "b@form=code_base",
                "b@lr=0.001",
                "b@lr=0.001,form=code_base",
            ]
        );
    }

    #[test]
    fn bad_grids_are_named() {
        let methods = ["a".to_string(), "b".to_string()];
        let mut g = grid(Design::OneAtATime);
        g.factors[0].default = toml::Value::Float(5e-4);
        assert!(g.invalid_reason(&methods).unwrap().contains("default = 0.0005 is not allowed"));
        let mut g = grid(Design::OneAtATime);
        g.factors[1].methods = Some(vec!["c".into()]);
        assert!(g.invalid_reason(&methods).unwrap().contains("method c is not allowed"));
        let mut g = grid(Design::OneAtATime);
        g.factors[1].name = "lr".into();
        assert!(g.invalid_reason(&methods).unwrap().contains("appears twice"));
        assert_eq!(grid(Design::Factorial).invalid_reason(&methods), None);
    }
}
