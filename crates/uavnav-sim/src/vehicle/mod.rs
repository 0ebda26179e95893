//! What carries out the policy's command (Eq. 14–16, 18: a forward speed,
//! a vertical speed and a yaw rate): `kinematic`, the paper's Eq. 17,
//! which obeys it at once (`dynamics.rs`, optionally behind the
//! imperfections' lag); or `quadrotor`, a rigid body on four motors whose
//! flight controller tracks it as a velocity and yaw-rate setpoint
//! (`docs/vehicles.md`).

pub mod airframe;
pub mod controller;
pub mod mixer;
pub mod motors;
pub mod pilot;
pub mod quadrotor;
pub mod randomize;
pub mod rigid_body;

use airframe::{Airframe, AirframeError, DEFAULT_AIRFRAME};
use randomize::AirframeRanges;
use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum VehicleKind {
    /// Eq. 17 (the paper's, and the default).
    #[default]
    Kinematic,
    /// The rigid body behind our flight controller.
    Quadrotor,
    /// The rigid body behind Betaflight's firmware in its SITL, our
    /// velocity loop sending it RC sticks in ANGLE mode (evaluation only;
    /// `uavnav-betaflight`, built by `uavnav-envs`).
    Betaflight,
}

/// Where the depth camera is mounted on a quadrotor.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum CameraMount {
    /// On a gimbal that holds it level at the vehicle's heading: the bands
    /// mean what they mean on the kinematic vehicle (the default).
    #[default]
    Gimballed,
    /// Fixed to the body: it rolls and pitches with the vehicle
    /// (`sensor::mounted`).
    Body,
}

/// Physics rates allowed, Hz.
pub const PHYSICS_HZ: std::ops::RangeInclusive<f64> = 500.0..=10_000.0;
/// The default physics rate, Hz.
pub const DEFAULT_PHYSICS_HZ: f64 = 500.0;
/// Betaflight's: its PID loop at 1 kHz, one loop per physics step.
pub const BETAFLIGHT_PHYSICS_HZ: f64 = 1000.0;

/// The scenario's vehicle (`[vehicle]`, or the env options `vehicle`,
/// `airframe`, `physics_hz`, `velocity_noise`, `airframe_ranges`,
/// `camera_mount`).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleConfig {
    #[serde(default)]
    pub kind: VehicleKind,
    /// A built-in airframe's name (`configs/airframes/`) or a file's path;
    /// absent, `s500`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub airframe: Option<String>,
    /// Physics steps per second (default 500).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub physics_hz: Option<f64>,
    /// The standard deviation of the velocity the controller sees, m/s per
    /// axis (a GNSS receiver's velocity noise; default 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub velocity_noise: Option<f64>,
    /// Factors the airframe's mass, inertia, k_f, motor_tau and drag are
    /// scaled by, drawn at each episode's start (`randomize.rs`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub airframe_ranges: Option<AirframeRanges>,
    /// `gimballed` (default) or `body`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub camera_mount: Option<CameraMount>,
}

impl VehicleConfig {
    pub fn is_kinematic(&self) -> bool {
        self.kind == VehicleKind::Kinematic
    }

    /// The airframe flown (the named one, or the default).
    pub fn airframe(&self) -> Result<Airframe, AirframeError> {
        Airframe::resolve(self.airframe.as_deref().unwrap_or(DEFAULT_AIRFRAME))
    }

    /// Whether the camera rolls and pitches with the body.
    pub fn body_fixed_camera(&self) -> bool {
        self.camera_mount == Some(CameraMount::Body)
    }

    pub fn physics_hz(&self) -> f64 {
        match self.kind {
            VehicleKind::Betaflight => BETAFLIGHT_PHYSICS_HZ,
            _ => self.physics_hz.unwrap_or(DEFAULT_PHYSICS_HZ),
        }
    }

    /// The first setting that is not allowed: (field, value, what is allowed).
    pub fn invalid_field(&self) -> Option<(&'static str, String, String)> {
        if let Some(hz) = self.physics_hz.filter(|h| !PHYSICS_HZ.contains(h)) {
            return Some(("vehicle.physics_hz", hz.to_string(), "a rate in [500, 10000] Hz".into()));
        }
        if let Some(hz) =
            self.physics_hz.filter(|h| self.kind == VehicleKind::Betaflight && *h != BETAFLIGHT_PHYSICS_HZ)
        {
            return Some((
                "vehicle.physics_hz",
                hz.to_string(),
                "1000 Hz with betaflight (its PID loop's rate)".into(),
            ));
        }
        if let Some(s) = self.velocity_noise.filter(|s| !(s.is_finite() && *s >= 0.0 && *s <= 5.0)) {
            return Some(("vehicle.velocity_noise", s.to_string(), "a standard deviation in [0, 5] m/s".into()));
        }
        let quadrotor_only = self.airframe.is_some()
            || self.physics_hz.is_some()
            || self.velocity_noise.is_some()
            || self.camera_mount.is_some()
            || self.airframe_ranges.as_ref().is_some_and(|r| !r.0.is_empty());
        if self.is_kinematic() && quadrotor_only {
            return Some((
                "vehicle.kind",
                "kinematic".into(),
                "quadrotor with airframe, physics_hz, velocity_noise, airframe_ranges or camera_mount (the kinematic model has none)"
                    .into(),
            ));
        }
        None
    }
}
