//! The state estimate the policy sees: the true position and heading plus
//! a bias that drifts as a random walk within an episode (starting at 0)
//! and white noise at each step (GNSS and compass error).

use glam::DVec3;
use rand::Rng;
use rand_distr::{Distribution, StandardNormal};

#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Estimate {
    /// m per axis.
    pub gnss_sigma: f64,
    /// m/√s per axis.
    pub gnss_bias_walk: f64,
    /// rad.
    pub compass_sigma: f64,
    /// rad/√s.
    pub compass_bias_walk: f64,
}

/// The biases, which persist from step to step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Bias {
    pub position: DVec3,
    pub heading: f64,
}

fn normal<R: Rng>(rng: &mut R) -> f64 {
    StandardNormal.sample(rng)
}

impl Estimate {
    /// The biases after `dt` more seconds: each grows by σ_walk·√dt·ξ.
    pub fn drift<R: Rng>(&self, b: Bias, dt: f64, pos_rng: &mut R, yaw_rng: &mut R) -> Bias {
        let s = self.gnss_bias_walk * dt.sqrt();
        let position = if s > 0.0 {
            b.position + s * DVec3::new(normal(pos_rng), normal(pos_rng), normal(pos_rng))
        } else {
            b.position
        };
        let s = self.compass_bias_walk * dt.sqrt();
        let heading = if s > 0.0 { b.heading + s * normal(yaw_rng) } else { b.heading };
        Bias { position, heading }
    }

    /// The estimated pose: truth + bias + white noise.
    pub fn of<R: Rng>(&self, pos: DVec3, yaw: f64, b: Bias, pos_rng: &mut R, yaw_rng: &mut R) -> (DVec3, f64) {
        let s = self.gnss_sigma;
        let p = if s > 0.0 { DVec3::new(normal(pos_rng), normal(pos_rng), normal(pos_rng)) * s } else { DVec3::ZERO };
        let y = if self.compass_sigma > 0.0 { self.compass_sigma * normal(yaw_rng) } else { 0.0 };
        (pos + b.position + p, yaw + b.heading + y)
    }
}
