//! Gymnasium's Pendulum-v1, ported exactly (dynamics, reward, 200-step limit,
//! observation and action bounds) so that the learners can be checked against
//! published Stable-Baselines3 results on it.
//!
//! State θ (0 = upright), θ̇; observation `[cos θ, sin θ, θ̇]` in
//! `[−1, 1] × [−1, 1] × [−8, 8]`. The torque `u ∈ [−2, 2]` is the policy's
//! `a ∈ [−1, 1]` times 2 (what SB3 does with the Box action space). Each step
//! costs `normalize(θ)² + 0.1 θ̇² + 0.001 u²`; the reward is its negative and
//! is reported as the unweighted reward term. Reset draws θ ~ U(−π, π),
//! θ̇ ~ U(−1, 1) (from our generator; Gymnasium's own PCG64 stream is not
//! reproduced).

use crate::env::{ActionError, Env, EnvSpec, Outcome, Step};
use crate::render::Image;
use crate::snapshot::{EnvSnapshot, PendulumSnapshot, SnapshotError};
use crate::task::reward::RewardTerms;
use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;
use std::f64::consts::PI;

pub const MAX_SPEED: f64 = 8.0;
pub const MAX_TORQUE: f64 = 2.0;
pub const DT: f64 = 0.05;
pub const G: f64 = 10.0;
pub const M: f64 = 1.0;
pub const L: f64 = 1.0;
pub const MAX_STEPS: usize = 200;

/// Python's `((x + π) % 2π) − π` (the modulo is non-negative).
pub fn angle_normalize(x: f64) -> f64 {
    (x + PI).rem_euclid(2.0 * PI) - PI
}

#[derive(Clone, Debug)]
pub struct Pendulum {
    spec: EnvSpec,
    s: PendulumSnapshot,
    obs: [f32; 3],
}

impl Default for Pendulum {
    fn default() -> Self {
        Self::new()
    }
}

impl Pendulum {
    pub fn new() -> Self {
        let spec = EnvSpec {
            name: "pendulum".into(),
            obs_dim: 3,
            act_dim: 1,
            obs_low: vec![-1.0, -1.0, -MAX_SPEED as f32],
            obs_high: vec![1.0, 1.0, MAX_SPEED as f32],
            act_low: vec![-1.0],
            act_high: vec![1.0],
            max_steps: MAX_STEPS,
            obs_names: vec!["cos_theta".into(), "sin_theta".into(), "theta_dot".into()],
            image: None,
            return_scale: None,
        };
        let s =
            PendulumSnapshot { rng: Xoshiro256PlusPlus::seed_from_u64(0), th: 0.0, thdot: 0.0, steps: 0, done: false };
        let mut p = Pendulum { spec, s, obs: [0.0; 3] };
        p.reset(Some(0));
        p
    }

    /// Sets the state directly (tests, and Gymnasium's `options`).
    pub fn set_state(&mut self, th: f64, thdot: f64) {
        self.s.th = th;
        self.s.thdot = thdot;
        self.observe();
    }

    pub fn state(&self) -> (f64, f64) {
        (self.s.th, self.s.thdot)
    }

    /// The tip of the rod, upright = +y (for drawing).
    fn tip(&self) -> (f64, f64) {
        (L * self.s.th.sin(), L * self.s.th.cos())
    }

    fn observe(&mut self) {
        self.obs = [self.s.th.cos() as f32, self.s.th.sin() as f32, self.s.thdot as f32];
    }
}

impl Env for Pendulum {
    fn spec(&self) -> &EnvSpec {
        &self.spec
    }

    fn reset(&mut self, seed: Option<u64>) -> &[f32] {
        if let Some(seed) = seed {
            self.s.rng = Xoshiro256PlusPlus::seed_from_u64(seed);
        }
        self.s.th = self.s.rng.random_range(-PI..=PI);
        self.s.thdot = self.s.rng.random_range(-1.0..=1.0);
        self.s.steps = 0;
        self.s.done = false;
        self.observe();
        &self.obs
    }

    fn step(&mut self, action: &[f32]) -> Result<Step, ActionError> {
        if self.s.done {
            return Err(ActionError::EpisodeOver("timeout"));
        }
        if action.len() != 1 {
            return Err(ActionError::WrongLength { got: action.len(), expected: 1 });
        }
        if !action[0].is_finite() {
            return Err(ActionError::NotFinite { index: 0, value: action[0] });
        }
        let u = (action[0] as f64 * MAX_TORQUE).clamp(-MAX_TORQUE, MAX_TORQUE);
        let (th, thdot) = (self.s.th, self.s.thdot);
        let cost = angle_normalize(th).powi(2) + 0.1 * thdot * thdot + 0.001 * u * u;
        let new_thdot =
            (thdot + (3.0 * G / (2.0 * L) * th.sin() + 3.0 / (M * L * L) * u) * DT).clamp(-MAX_SPEED, MAX_SPEED);
        self.s.th = th + new_thdot * DT;
        self.s.thdot = new_thdot;
        self.s.steps += 1;
        self.observe();
        let truncated = self.s.steps >= MAX_STEPS;
        self.s.done = truncated;
        let outcome = if truncated { Outcome::Timeout } else { Outcome::Running };
        Ok(Step { terms: RewardTerms { terminal: -cost, ..Default::default() }, terminated: false, truncated, outcome })
    }

    fn observation(&self) -> &[f32] {
        &self.obs
    }

    /// The rod seen from the front, upright = up, as Gymnasium draws it.
    fn render(&self, width: usize, height: usize) -> Image {
        let mut img = Image::new(width, height, [255, 255, 255]);
        let c = glam::DVec2::new(width as f64, height as f64) / 2.0;
        let r = 0.4 * width.min(height) as f64;
        let (x, y) = self.tip();
        img.line(c, c + glam::DVec2::new(x, -y) * r, (0.08 * r).max(2.0), [204, 77, 77]);
        img.disc(c, (0.05 * r).max(1.5), [0, 0, 0]);
        img
    }

    fn snapshot(&self) -> EnvSnapshot {
        EnvSnapshot::Pendulum(self.s.clone())
    }

    fn restore(&mut self, state: &EnvSnapshot) -> Result<(), SnapshotError> {
        let EnvSnapshot::Pendulum(s) = state else {
            return Err(SnapshotError { saved: state.kind(), env: "pendulum" });
        };
        self.s = s.clone();
        self.observe();
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_step_by_hand() {
        let mut p = Pendulum::new();
        p.set_state(0.5, -1.0);
        let s = p.step(&[0.25]).unwrap(); // u = 0.5
        let cost = 0.25 + 0.1 + 0.001 * 0.25;
        assert!((s.terms.terminal + cost).abs() < 1e-15);
        let thdot = -1.0 + (15.0 * 0.5f64.sin() + 3.0 * 0.5) * 0.05;
        let (th, td) = p.state();
        assert!((td - thdot).abs() < 1e-15 && (th - (0.5 + thdot * 0.05)).abs() < 1e-15);
        assert_eq!(p.observation(), &[(th.cos()) as f32, th.sin() as f32, td as f32]);
    }

    #[test]
    fn speed_is_clipped_and_angle_normalised_in_the_cost() {
        let mut p = Pendulum::new();
        p.set_state(3.0 * PI, 7.9);
        let s = p.step(&[1.0]).unwrap();
        // normalize(3π) = −π: the cost sees π², not 9π².
        assert!((s.terms.terminal + (PI * PI + 0.1 * 7.9 * 7.9 + 0.004)).abs() < 1e-12);
        assert_eq!(p.state().1, MAX_SPEED);
        assert!((angle_normalize(-PI) + PI).abs() < 1e-15);
    }

    #[test]
    fn truncates_after_200_steps() {
        let mut p = Pendulum::new();
        p.reset(Some(3));
        for k in 1..=200 {
            let s = p.step(&[0.0]).unwrap();
            assert!(!s.terminated);
            assert_eq!(s.truncated, k == 200);
        }
        assert!(p.step(&[0.0]).is_err());
    }
}
