//! Wind: a steady component plus horizontal gusts, each gust component a
//! first-order Gauss–Markov process (the discrete Dryden-type model):
//! g ← g·φ + σ·√(1 − φ²)·ξ, φ = e^(−dt/τ), ξ ~ N(0, 1), which keeps the
//! stationary variance σ² and the autocorrelation e^(−|t|/τ).

use glam::DVec3;
use rand::Rng;
use rand_distr::{Distribution, StandardNormal};

#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Wind {
    pub mean: DVec3,
    pub gust_sigma: f64,
    pub gust_tau: f64,
}

impl Wind {
    /// A gust drawn from the stationary distribution (an episode's start).
    pub fn initial_gust<R: Rng>(&self, rng: &mut R) -> [f64; 2] {
        let mut n = || -> f64 { StandardNormal.sample(rng) };
        [self.gust_sigma * n(), self.gust_sigma * n()]
    }

    /// The gust after `dt` more seconds.
    pub fn next_gust<R: Rng>(&self, g: [f64; 2], dt: f64, rng: &mut R) -> [f64; 2] {
        let phi = (-dt / self.gust_tau).exp();
        let s = self.gust_sigma * (1.0 - phi * phi).sqrt();
        let mut n = || -> f64 { StandardNormal.sample(rng) };
        [g[0] * phi + s * n(), g[1] * phi + s * n()]
    }

    /// The air's velocity over the ground with gust `g`, m/s.
    pub fn velocity(&self, g: [f64; 2]) -> DVec3 {
        self.mean + DVec3::new(g[0], g[1], 0.0)
    }
}
