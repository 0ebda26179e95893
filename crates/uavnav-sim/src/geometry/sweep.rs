//! The continuous crash test against a mover: the smallest distance between
//! the UAV's centre and a moving solid over a whole control period, not only
//! at its ends, so that a fast vehicle cannot pass through the UAV between
//! two samples.
//!
//! Within a period the UAV moves in a straight line (Eq. 17 holds the command
//! and heading) and the mover along its path. Seen from the mover, which only
//! translates, the UAV's relative position `r(τ) = p(τ) − s(τ)` runs
//! against the solid at rest. Between a shuttle's turns `r` is linear in
//! `τ`; a signed distance to a convex solid is a convex function of position,
//! so along a straight piece it has one minimum, found by golden-section
//! search. An orbit's relative path is cut into chords whose sagitta is at
//! most [`CHORD_TOLERANCE`]: the result is exact to that.

use super::motion::Mover;
use super::query::signed_distance;
use glam::DVec3;

/// The largest gap, m, between an orbit's arc and the chords it is cut into.
pub const CHORD_TOLERANCE: f64 = 1e-4;
/// Golden-section steps per straight piece: the bracket shrinks to 0.618^60
/// ≈ 3e-13 of the piece.
const GOLDEN_STEPS: usize = 60;

/// The UAV's straight flight over one period: from `p0` at episode time `t0`
/// to `p1` at `t0 + dt`.
#[derive(Clone, Copy, Debug)]
pub struct Flight {
    pub p0: DVec3,
    pub p1: DVec3,
    pub t0: f64,
    pub dt: f64,
}

impl Flight {
    fn at(&self, t: f64) -> DVec3 {
        let s = if self.dt > 0.0 { (t - self.t0) / self.dt } else { 0.0 };
        self.p0 + (self.p1 - self.p0) * s
    }
}

/// The smallest signed distance from the UAV's centre to `mover` during
/// `flight`, exact (to [`CHORD_TOLERANCE`] on orbits) when it is below
/// `cutoff`; otherwise some value `>= cutoff`. `turns` is scratch.
pub fn closest_approach(mover: &Mover, flight: &Flight, cutoff: f64, turns: &mut Vec<f64>) -> f64 {
    let (t0, t1) = (flight.t0, flight.t0 + flight.dt);
    // A signed distance is 1-Lipschitz: the relative motion over the period
    // is at most the UAV's travel plus the mover's, so a mover farther than
    // that beyond the cutoff cannot come within it.
    let d0 = signed_distance(flight.p0, &mover.at(t0));
    let travel = (flight.p1 - flight.p0).length() + mover.path.speed() * flight.dt;
    if d0 - travel >= cutoff {
        return d0 - travel;
    }
    let rest = mover.shape;
    let relative = |t: f64| flight.at(t) - mover.displacement(t);
    mover.path.turns_between(t0, t1, turns);
    let pieces = orbit_pieces(mover, flight.dt);
    let mut best = d0;
    let mut from = t0;
    for &to in turns.iter().chain(std::iter::once(&t1)) {
        for k in 0..pieces {
            let a = from + (to - from) * k as f64 / pieces as f64;
            let b = from + (to - from) * (k + 1) as f64 / pieces as f64;
            best = best.min(min_along(relative(a), relative(b), |q| signed_distance(q, &rest)));
        }
        from = to;
    }
    best
}

/// Chords per period for an orbit (one for a shuttle): the sagitta of an arc
/// of angle θ on radius R is R(1 − cos(θ/2)) ≤ Rθ²/8.
fn orbit_pieces(mover: &Mover, dt: f64) -> usize {
    match mover.orbit_radius() {
        Some(r) => {
            let theta = mover.path.speed() * dt / r;
            let max_theta = (8.0 * CHORD_TOLERANCE / r).sqrt();
            ((theta / max_theta).ceil() as usize).max(1)
        }
        None => 1,
    }
}

/// The minimum of a convex `f` on the segment `a..b`, by golden section.
fn min_along(a: DVec3, b: DVec3, f: impl Fn(DVec3) -> f64) -> f64 {
    const INV_PHI: f64 = 0.618_033_988_749_894_9;
    let at = |s: f64| a + (b - a) * s;
    let (mut lo, mut hi) = (0.0, 1.0);
    let mut x1 = hi - INV_PHI * (hi - lo);
    let mut x2 = lo + INV_PHI * (hi - lo);
    let (mut f1, mut f2) = (f(at(x1)), f(at(x2)));
    for _ in 0..GOLDEN_STEPS {
        if f1 <= f2 {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = hi - INV_PHI * (hi - lo);
            f1 = f(at(x1));
        } else {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = lo + INV_PHI * (hi - lo);
            f2 = f(at(x2));
        }
    }
    f1.min(f2).min(f(a)).min(f(b))
}
