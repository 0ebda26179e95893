//! Options of the environment, a run config's `[env]` section (and the
//! Python envs' keyword arguments): each one overrides the scenario's own
//! setting of the same name, and each left out keeps the scenario as it is
//! (the paper's reading). Flat in the file: the design variants
//! (`task::variant`, `sensor::CameraRows`), the maps, the imperfections
//! (`imperfection`), each of those off by default, and the vehicle
//! (`vehicle`; Eq. 17's kinematics by default).

use crate::imperfection::Imperfections;
use crate::scenario::ScenarioConfig;
use crate::scene::difficulty::Difficulty;
use crate::sensor::{CameraRows, Observation};
use crate::task::variant::{RewardForm, StartYaw, SuccessDistance};
use crate::vehicle::randomize::AirframeRanges;
use crate::vehicle::{CameraMount, VehicleKind};
use serde::de::IgnoredAny;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "Checked")]
pub struct EnvOptions {
    #[serde(flatten)]
    pub variants: Variants,
    #[serde(flatten)]
    pub maps: Maps,
    #[serde(flatten)]
    pub imperfections: Imperfections,
    #[serde(flatten)]
    pub vehicle: VehicleOptions,
}

/// What flies the command (`vehicle`): each overrides the scenario's
/// `[vehicle]` field of the same name (`vehicle` is its `kind`).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct VehicleOptions {
    /// `kinematic` (Eq. 17) or `quadrotor`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub vehicle: Option<VehicleKind>,
    /// A built-in airframe (`s500`, `crazyflie`, `fpv5`) or a file.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub airframe: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub physics_hz: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub velocity_noise: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub airframe_ranges: Option<AirframeRanges>,
    /// `gimballed` (default) or `body`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub camera_mount: Option<CameraMount>,
}

/// Which maps the episodes fly in.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Maps {
    /// A fresh map per episode, its seed drawn uniformly from `[first,
    /// last]` (the scenario's generator): a training range, or a held-out one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub map_seeds: Option<[u64; 2]>,
    /// `easy`, `medium` (the paper's maps) or `hard` (generated maps only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub difficulty: Option<Difficulty>,
    /// Moving obstacles on a generated map (`scene::traffic`; the
    /// `-dynamic` scenarios have 20, the paper's none).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub movers: Option<usize>,
    /// Thin poles on a generated nh-center map (`scene::poles`;
    /// `nh-center-thin` has 100, the paper's maps none).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub poles: Option<usize>,
}

/// The design choices the paper leaves open, each either way.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Variants {
    /// `paper` (Eq. 19–24) or `code_base` (the public code's reward).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reward_form: Option<RewardForm>,
    /// `horizontal` (Eq. 24's d_xy) or `3d`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub success: Option<SuccessDistance>,
    /// `fixed` (the scene's) or `uniform`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub start_yaw: Option<StartYaw>,
    /// `all` (the ground is seen) or `above_horizon`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub camera_rows: Option<CameraRows>,
    /// What the policy sees of the image: `bands` (Eq. 7), `grid` or `image`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub observation: Option<Observation>,
    /// The grid's cells or the image's pixels, `[rows, columns]` (5 × 5
    /// for a grid by default, 12 × 16 for an image).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cells: Option<[usize; 2]>,
}

/// What the file holds, before unknown keys are refused: serde's `flatten`
/// does not refuse them itself, so they are gathered here and named.
#[derive(Deserialize)]
struct Checked {
    #[serde(flatten)]
    variants: Variants,
    #[serde(flatten)]
    maps: Maps,
    #[serde(flatten)]
    imperfections: Imperfections,
    #[serde(flatten)]
    vehicle: VehicleOptions,
    #[serde(flatten)]
    unknown: BTreeMap<String, IgnoredAny>,
}

/// Every key of `[env]`, for the message that refuses another.
const KEYS: &[&str] = &[
    "reward_form",
    "success",
    "start_yaw",
    "camera_rows",
    "observation",
    "cells",
    "map_seeds",
    "difficulty",
    "movers",
    "poles",
    "tau_velocity",
    "tau_yaw_rate",
    "accel_max_xy",
    "accel_max_z",
    "wind_mean",
    "gust_sigma",
    "gust_tau",
    "gnss_sigma",
    "gnss_bias_walk",
    "compass_sigma_deg",
    "compass_bias_walk_deg",
    "dt_jitter",
    "sensor_model",
    "depth_noise_a",
    "depth_noise_b",
    "depth_dropout",
    "depth_uint8",
    "obs_latency",
    "randomize",
    "vehicle",
    "airframe",
    "physics_hz",
    "velocity_noise",
    "airframe_ranges",
    "camera_mount",
];

impl TryFrom<Checked> for EnvOptions {
    type Error = UnknownKey;
    fn try_from(c: Checked) -> Result<Self, UnknownKey> {
        match c.unknown.into_keys().next() {
            Some(key) => Err(UnknownKey(key)),
            None => Ok(EnvOptions {
                variants: c.variants,
                maps: c.maps,
                imperfections: c.imperfections,
                vehicle: c.vehicle,
            }),
        }
    }
}

#[derive(Debug)]
pub struct UnknownKey(String);

impl std::fmt::Display for UnknownKey {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let keys: Vec<String> = KEYS.iter().map(|k| format!("`{k}`")).collect();
        write!(f, "unknown field `{}`, expected one of {}", self.0, keys.join(", "))
    }
}

impl EnvOptions {
    /// The scenario with these options in force.
    pub fn apply(&self, mut cfg: ScenarioConfig) -> ScenarioConfig {
        let (v, task) = (&self.variants, &mut cfg.task);
        task.reward_form = v.reward_form.unwrap_or(task.reward_form);
        task.success = v.success.unwrap_or(task.success);
        task.start_yaw = v.start_yaw.unwrap_or(task.start_yaw);
        cfg.camera.rows = v.camera_rows.unwrap_or(cfg.camera.rows);
        cfg.camera.observation = v.observation.unwrap_or(cfg.camera.observation);
        cfg.camera.cells = v.cells.or(cfg.camera.cells);
        cfg.map.difficulty = self.maps.difficulty.unwrap_or(cfg.map.difficulty);
        cfg.map.movers = self.maps.movers.unwrap_or(cfg.map.movers);
        cfg.map.poles = self.maps.poles.unwrap_or(cfg.map.poles);
        if let Some(r) = self.maps.map_seeds {
            cfg.map.randomize = true;
            cfg.map.seeds = Some(r);
        }
        cfg.imperfections = cfg.imperfections.overridden_by(&self.imperfections);
        let (o, v) = (&self.vehicle, &mut cfg.vehicle);
        v.kind = o.vehicle.unwrap_or(v.kind);
        v.airframe = o.airframe.clone().or(v.airframe.take());
        v.physics_hz = o.physics_hz.or(v.physics_hz);
        v.velocity_noise = o.velocity_noise.or(v.velocity_noise);
        v.airframe_ranges = o.airframe_ranges.clone().or(v.airframe_ranges.take());
        v.camera_mount = o.camera_mount.or(v.camera_mount);
        cfg
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// KEYS, which the refusal lists, are exactly the keys the options have.
    #[test]
    fn the_refusal_lists_every_key() {
        let all = EnvOptions {
            variants: Variants {
                reward_form: Some(RewardForm::Paper),
                success: Some(SuccessDistance::Horizontal),
                start_yaw: Some(StartYaw::Fixed),
                camera_rows: Some(CameraRows::All),
                observation: Some(Observation::Grid),
                cells: Some([5, 5]),
            },
            maps: Maps {
                map_seeds: Some([0, 9]),
                difficulty: Some(Difficulty::Hard),
                movers: Some(20),
                poles: Some(100),
            },
            imperfections: Imperfections {
                tau_velocity: Some(1.0),
                tau_yaw_rate: Some(1.0),
                accel_max_xy: Some(1.0),
                accel_max_z: Some(1.0),
                wind_mean: Some([0.0; 3]),
                gust_sigma: Some(1.0),
                gust_tau: Some(1.0),
                gnss_sigma: Some(1.0),
                gnss_bias_walk: Some(1.0),
                compass_sigma_deg: Some(1.0),
                compass_bias_walk_deg: Some(1.0),
                dt_jitter: Some(0.1),
                sensor_model: Some(crate::imperfection::SensorModel::Pixel),
                depth_noise_a: Some(0.1),
                depth_noise_b: Some(0.01),
                depth_dropout: Some(0.01),
                depth_uint8: Some(true),
                obs_latency: Some(2),
                randomize: Some(crate::imperfection::randomize::Ranges(
                    [("gust_sigma".to_string(), [0.0, 2.0])].into_iter().collect(),
                )),
            },
            vehicle: VehicleOptions {
                vehicle: Some(VehicleKind::Quadrotor),
                airframe: Some("s500".into()),
                physics_hz: Some(1000.0),
                velocity_noise: Some(0.05),
                airframe_ranges: Some(AirframeRanges([("mass".to_string(), [0.8, 1.2])].into_iter().collect())),
                camera_mount: Some(CameraMount::Body),
            },
        };
        let table: toml::Table = toml::from_str(&toml::to_string(&all).unwrap()).unwrap();
        let mut keys: Vec<&str> = table.keys().map(String::as_str).collect();
        let mut expected = KEYS.to_vec();
        keys.sort();
        expected.sort();
        assert_eq!(keys, expected);
        let back: EnvOptions = toml::from_str(&toml::to_string(&all).unwrap()).unwrap();
        assert_eq!(back, all);
    }
}
