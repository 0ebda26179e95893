//! Field-by-field checks of a run config: the first invalid field is named
//! with its value and what is allowed.

use super::error::ConfigError;
use super::run_config::RunConfig;

/// Upper bounds of the settings that size memory or work. Each is far
/// beyond any published setting, and low enough that a slip of the keyboard
/// fails here, in one line, instead of filling the machine; what they
/// allocate is then counted by `resources`.
pub mod limits {
    /// `train.steps` (a billion steps is days of training).
    pub const STEPS: u64 = 1_000_000_000;
    /// `train.gradient_steps` per env step.
    pub const GRADIENT_STEPS: usize = 1_000;
    /// `train.batch_size`.
    pub const BATCH: usize = 65_536;
    /// `train.buffer_size` (its memory is checked against the machine's too).
    pub const BUFFER: usize = 1_000_000_000;
    /// A hidden layer's width (`train.hidden`, `dpca.hidden`) and the layers.
    pub const WIDTH: usize = 4_096;
    pub const LAYERS: usize = 16;
    /// Episodes of an evaluation (`eval.episodes`, `eval.test_episodes`,
    /// `uavnav eval --episodes`): a recorded one keeps every step.
    pub const EPISODES: usize = 10_000;
}

impl RunConfig {
    pub fn validate(&self) -> Result<(), ConfigError> {
        let (t, sac, td3, per, ev) = (&self.train, &self.sac, &self.td3, &self.per, &self.eval);
        let bad = |field: &str, value: String, allowed: &str| {
            Err(ConfigError::Invalid { field: field.to_string(), value, allowed: allowed.to_string() })
        };
        let pos_f = [
            ("train.lr", t.lr),
            ("train.tau", t.tau),
            ("sac.initial_alpha", sac.initial_alpha),
            ("per.epsilon", per.epsilon),
        ];
        for (f, v) in pos_f {
            if !(v.is_finite() && v > 0.0) {
                return bad(f, v.to_string(), "a finite number > 0");
            }
        }
        if !(t.gamma.is_finite() && t.gamma > 0.0 && t.gamma <= 1.0) {
            return bad("train.gamma", t.gamma.to_string(), "a number in (0, 1]");
        }
        if t.tau > 1.0 {
            return bad("train.tau", t.tau.to_string(), "a number in (0, 1]");
        }
        for (f, v) in [
            ("td3.action_noise", td3.action_noise),
            ("td3.target_noise", td3.target_noise),
            ("td3.target_noise_clip", td3.target_noise_clip),
            ("per.kappa", per.kappa),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return bad(f, v.to_string(), "a finite number >= 0");
            }
        }
        if !(per.beta0.is_finite() && (0.0..=1.0).contains(&per.beta0)) {
            return bad("per.beta0", per.beta0.to_string(), "a number in [0, 1]");
        }
        if let Some(h) = sac.target_entropy {
            if !h.is_finite() {
                return bad("sac.target_entropy", h.to_string(), "a finite number (or leave it out for -dim(A))");
            }
        }
        if let Some(h) = self.dpca.hidden.filter(|h| !(1..=limits::WIDTH).contains(h)) {
            return bad("dpca.hidden", h.to_string(), "a whole number in [1, 4096] (or leave it out for max(4, d/2))");
        }
        let pos_u = [
            ("train.steps", t.steps),
            ("train.batch_size", t.batch_size as u64),
            ("train.buffer_size", t.buffer_size as u64),
            ("train.train_freq", t.train_freq),
            ("train.gradient_steps", t.gradient_steps as u64),
            ("td3.policy_delay", td3.policy_delay),
            ("eval.every", ev.every),
            ("eval.episodes", ev.episodes as u64),
            ("eval.test_episodes", ev.test_episodes as u64),
        ];
        for (f, v) in pos_u {
            if v == 0 {
                return bad(f, "0".into(), "a whole number > 0");
            }
        }
        let bounded = [
            ("train.steps", t.steps, limits::STEPS),
            ("train.batch_size", t.batch_size as u64, limits::BATCH as u64),
            ("train.buffer_size", t.buffer_size as u64, limits::BUFFER as u64),
            ("train.gradient_steps", t.gradient_steps as u64, limits::GRADIENT_STEPS as u64),
            ("eval.episodes", ev.episodes as u64, limits::EPISODES as u64),
            ("eval.test_episodes", ev.test_episodes as u64, limits::EPISODES as u64),
        ];
        for (f, v, most) in bounded {
            if v > most {
                return bad(f, v.to_string(), &format!("a whole number in [1, {most}]"));
            }
        }
        if t.batch_size > t.buffer_size {
            return bad(
                "train.batch_size",
                t.batch_size.to_string(),
                &format!("at most train.buffer_size ({})", t.buffer_size),
            );
        }
        if t.learning_starts >= t.steps {
            return bad(
                "train.learning_starts",
                t.learning_starts.to_string(),
                &format!("less than train.steps ({})", t.steps),
            );
        }
        if (t.learning_starts as usize) < t.batch_size {
            return bad(
                "train.learning_starts",
                t.learning_starts.to_string(),
                &format!("at least train.batch_size ({}), so the first batch can be drawn", t.batch_size),
            );
        }
        if t.hidden.is_empty()
            || t.hidden.len() > limits::LAYERS
            || t.hidden.iter().any(|w| !(1..=limits::WIDTH).contains(w))
        {
            return bad("train.hidden", format!("{:?}", t.hidden), "a list of 1 to 16 layer widths, each in [1, 4096]");
        }
        // Betaflight's SITL runs at wall-clock time, one process on fixed
        // ports: it flies evaluations of trained policies, never training.
        if self.env.vehicle.vehicle == Some(uavnav_sim::vehicle::VehicleKind::Betaflight) {
            return bad(
                "env.vehicle",
                "betaflight".into(),
                "kinematic or quadrotor to train (Betaflight flies evaluations only: uavnav eval RUN --set env.vehicle=\"betaflight\")",
            );
        }
        // Checked whether or not this method uses ARF: a bad value is bad input.
        if let Some(s) = self.arf.scale.filter(|s| !(s.is_finite() && *s > 0.0)) {
            return bad("arf.scale", s.to_string(), "a finite number > 0");
        }
        if let Some(why) = self.arf_schedule().invalid_reason() {
            return bad("arf", format!("{:?}", self.arf), &why);
        }
        Ok(())
    }
}
