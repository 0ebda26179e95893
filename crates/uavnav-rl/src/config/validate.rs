//! Field-by-field checks of a run config: the first invalid field is named
//! with its value and what is allowed.

use super::error::ConfigError;
use super::run_config::RunConfig;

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
        if self.dpca.hidden == Some(0) {
            return bad("dpca.hidden", "0".into(), "a whole number > 0 (or leave it out for max(4, d/2))");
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
        if t.hidden.is_empty() || t.hidden.contains(&0) {
            return bad("train.hidden", format!("{:?}", t.hidden), "a non-empty list of layer widths > 0");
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
