//! A flight controller outside this process — Betaflight's firmware in
//! its SITL (`uavnav-betaflight`) — flying our rigid body and motors in
//! place of `controller.rs`. The env asks it, at every physics step, for
//! the four motor commands; what it runs, and where, is its own business.

use super::airframe::Airframe;
use super::rigid_body::Body;
use crate::dynamics::Command;
use glam::DVec3;

/// What a pilot is told at one physics step: the body as its sensors read
/// it (the truth: the SITL filters its own), the specific force its
/// accelerometer measures (world frame, m/s²: `Body::specific_force`), the
/// policy's command, and the physics step `h` (s).
#[derive(Clone, Copy, Debug)]
pub struct Sensed<'a> {
    pub body: &'a Body,
    pub specific_force: DVec3,
    pub command: Command,
    pub h: f64,
}

/// A flight controller in another process.
pub trait Pilot: std::fmt::Debug + Send {
    /// A new flight from `body`, at rest and hovering, on airframe `a`
    /// (the controller's model: its throttle mapping and limits).
    fn begin(&mut self, body: &Body, a: &Airframe) -> Result<(), PilotError>;
    /// One physics step: the rotor speed commands, rad/s.
    fn step(&mut self, sensed: Sensed) -> Result<[f64; 4], PilotError>;
}

/// A pilot that failed (its process died, did not answer in time, or
/// would not arm): what happened, in one line.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct PilotError(pub String);
