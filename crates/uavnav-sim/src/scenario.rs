//! A scenario is a map source plus the task's constants and the camera:
//! everything an environment is built from. The built-in presets are the
//! TOML files under `configs/scenarios/`, compiled in, so the files users read
//! are the defaults the code runs.

use crate::imperfection::Imperfections;
use crate::remote::AirSimServer;
use crate::scene::difficulty::Difficulty;
use crate::scene::{file, nh_center, poles, simple_avoid, traffic, Scene, SceneError};
use crate::sensor::DepthCamera;
use crate::task::TaskConfig;
use crate::vehicle::VehicleConfig;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

const PRESETS: &[(&str, &str)] = &[
    ("simple-avoid", include_str!("../../../configs/scenarios/simple-avoid.toml")),
    ("nh-center", include_str!("../../../configs/scenarios/nh-center.toml")),
    ("simple-avoid-dynamic", include_str!("../../../configs/scenarios/simple-avoid-dynamic.toml")),
    ("nh-center-dynamic", include_str!("../../../configs/scenarios/nh-center-dynamic.toml")),
    ("nh-center-thin", include_str!("../../../configs/scenarios/nh-center-thin.toml")),
];

/// Names of the built-in scenarios.
pub fn builtin_names() -> Vec<&'static str> {
    PRESETS.iter().map(|(n, _)| *n).collect()
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioConfig {
    pub name: String,
    pub map: MapConfig,
    pub task: TaskConfig,
    pub camera: DepthCamera,
    /// Off (empty) in the paper's scenarios.
    #[serde(default, skip_serializing_if = "Imperfections::is_off")]
    pub imperfections: Imperfections,
    /// Flown in a running AirSim instead of our simulator (`remote`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub airsim: Option<AirSimServer>,
    /// What flies the command: Eq. 17 (the default) or a quadrotor (`vehicle`).
    #[serde(default, skip_serializing_if = "VehicleConfig::is_kinematic")]
    pub vehicle: VehicleConfig,
}

/// Where the map comes from: a generator and its seed, or a scene file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MapConfig {
    /// `simple-avoid` or `nh-center`; exclusive with `file`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub generator: Option<Generator>,
    /// A scene file (JSON, see `docs/scene-format.md`); exclusive with `generator`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub file: Option<PathBuf>,
    /// The map seed; the default map of each scenario is its preset's seed.
    #[serde(default)]
    pub seed: u64,
    /// Draw a fresh map from the episode seed at every reset (domain randomisation).
    #[serde(default)]
    pub randomize: bool,
    /// With `randomize`: the map seeds drawn from, `[first, last]`
    /// (uniformly); absent, any u64. Disjoint ranges make a training set of
    /// maps and a held-out one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seeds: Option<[u64; 2]>,
    /// The generator's level (`scene::difficulty`): `medium` is the paper's.
    #[serde(default, skip_serializing_if = "Difficulty::is_medium")]
    pub difficulty: Difficulty,
    /// Moving obstacles the generator adds (`scene::traffic`): 0 in the
    /// paper's scenarios, 20 in the `-dynamic` ones.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub movers: usize,
    /// Thin poles the generator adds (`scene::poles`, nh-center only): 0
    /// but in `nh-center-thin`.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub poles: usize,
}

fn is_zero(n: &usize) -> bool {
    *n == 0
}

/// The most moving obstacles a generated map may have.
pub const MAX_MOVERS: usize = 1000;

impl MapConfig {
    /// The generated map of `seed` with its movers (`None` for a file map).
    pub fn generate(&self, seed: u64) -> Option<Scene> {
        let g = self.generator?;
        let mut scene = g.generate(seed, self.difficulty);
        if self.poles > 0 && g == Generator::NhCenter {
            poles::nh_center(&mut scene, seed, self.poles);
        }
        if self.movers > 0 {
            match g {
                Generator::SimpleAvoid => traffic::simple_avoid(&mut scene, seed, self.movers),
                Generator::NhCenter => traffic::nh_center(&mut scene, seed, self.movers),
            }
        }
        Some(scene)
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Generator {
    SimpleAvoid,
    NhCenter,
}

impl Generator {
    pub fn generate(self, seed: u64, difficulty: Difficulty) -> Scene {
        match self {
            Generator::SimpleAvoid => simple_avoid::generate(seed, difficulty),
            Generator::NhCenter => nh_center::generate(seed, difficulty),
        }
    }
}

#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    #[error("unknown scenario `{name}`: allowed are {allowed}, or a path to a .toml scenario or .json scene file")]
    Unknown { name: String, allowed: String },
    #[error("{origin}: {message}")]
    Parse { origin: String, message: String },
    #[error("{origin}: {field} = {value} is not allowed: expected {allowed}")]
    Invalid { origin: String, field: String, value: String, allowed: String },
    #[error(transparent)]
    Scene(#[from] SceneError),
    #[error(transparent)]
    File(#[from] file::SceneFileError),
}

impl ScenarioConfig {
    /// A built-in preset by name.
    pub fn builtin(name: &str) -> Result<Self, ScenarioError> {
        let (_, text) = PRESETS
            .iter()
            .find(|(n, _)| *n == name)
            .ok_or_else(|| ScenarioError::Unknown { name: name.to_string(), allowed: builtin_names().join(", ") })?;
        Self::from_toml_str(text, &format!("built-in scenario {name}"))
    }

    /// A preset name, a scenario `.toml` file, or a scene `.json` file (which
    /// takes the task constants of the preset named in the scene, or of
    /// simple-avoid when it names none).
    pub fn resolve(spec: &str) -> Result<Self, ScenarioError> {
        if PRESETS.iter().any(|(n, _)| *n == spec) {
            return Self::builtin(spec);
        }
        let path = Path::new(spec);
        match path.extension().and_then(|e| e.to_str()) {
            Some("toml") => {
                let text = std::fs::read_to_string(path).map_err(|e| ScenarioError::Parse {
                    origin: path.display().to_string(),
                    message: format!("cannot read: {e}"),
                })?;
                let mut cfg = Self::from_toml_str(&text, &path.display().to_string())?;
                // A relative scene file is relative to the scenario file.
                if let (Some(f), Some(dir)) = (cfg.map.file.as_mut(), path.parent()) {
                    if f.is_relative() {
                        *f = dir.join(&*f);
                    }
                }
                Ok(cfg)
            }
            Some("json") => {
                let scene = file::load(path)?;
                let preset =
                    if PRESETS.iter().any(|(n, _)| *n == scene.name) { scene.name.as_str() } else { "simple-avoid" };
                let mut cfg = Self::builtin(preset)?;
                cfg.name = scene.name.clone();
                cfg.map = MapConfig {
                    generator: None,
                    file: Some(path.to_path_buf()),
                    seed: 0,
                    randomize: false,
                    seeds: None,
                    difficulty: Difficulty::Medium,
                    movers: 0,
                    poles: 0,
                };
                Ok(cfg)
            }
            _ => Err(ScenarioError::Unknown {
                name: spec.to_string(),
                allowed: builtin_names().join(", ") + ", pendulum",
            }),
        }
    }

    pub fn from_toml_str(text: &str, origin: &str) -> Result<Self, ScenarioError> {
        let cfg: ScenarioConfig = toml::from_str(text)
            .map_err(|e| ScenarioError::Parse { origin: origin.to_string(), message: one_line(&e.to_string()) })?;
        cfg.validate(origin)?;
        Ok(cfg)
    }

    /// Checks every field; the error names the first bad one.
    pub fn validate(&self, origin: &str) -> Result<(), ScenarioError> {
        let bad = |field: &str, value: String, allowed: &str| ScenarioError::Invalid {
            origin: origin.to_string(),
            field: field.to_string(),
            value,
            allowed: allowed.to_string(),
        };
        match (&self.map.generator, &self.map.file) {
            (Some(_), Some(_)) => {
                return Err(bad("map", "generator and file".into(), "exactly one of map.generator or map.file"))
            }
            (None, None) => {
                return Err(bad("map", "neither generator nor file".into(), "exactly one of map.generator or map.file"))
            }
            (None, Some(_)) if self.map.randomize => {
                return Err(bad(
                    "map.randomize",
                    "true".into(),
                    "false when the map is a file (only generators can draw new maps)",
                ))
            }
            _ => {}
        }
        if self.map.movers > 0 && self.map.file.is_some() {
            return Err(bad(
                "map.movers",
                self.map.movers.to_string(),
                "0 when the map is a file (a scene file lists its own movers)",
            ));
        }
        if self.map.movers > MAX_MOVERS {
            return Err(bad("map.movers", self.map.movers.to_string(), &format!("at most {MAX_MOVERS}")));
        }
        if self.map.poles > 0 && self.map.generator != Some(Generator::NhCenter) {
            let allowed = "0 unless map.generator = \"nh-center\" (the poles stand in its streets)";
            return Err(bad("map.poles", self.map.poles.to_string(), allowed));
        }
        if self.map.poles > poles::MAX_POLES {
            return Err(bad("map.poles", self.map.poles.to_string(), &format!("at most {}", poles::MAX_POLES)));
        }
        if self.map.file.is_some() && !self.map.difficulty.is_medium() {
            return Err(bad(
                "map.difficulty",
                format!("{:?}", self.map.difficulty).to_lowercase(),
                "medium when the map is a file (levels belong to the generators)",
            ));
        }
        match self.map.seeds {
            Some([a, b]) if a > b => {
                return Err(bad("map.seeds", format!("[{a}, {b}]"), "[first, last] with first <= last"))
            }
            Some(r) if !self.map.randomize => {
                return Err(bad(
                    "map.seeds",
                    format!("{r:?}"),
                    "map.randomize = true with it (seeds to draw maps from)",
                ))
            }
            _ => {}
        }
        if let Some((field, value, allowed)) = self.task.invalid_field() {
            return Err(bad(&field, value, allowed));
        }
        if let Some(why) = self.camera.invalid_reason() {
            return Err(bad("camera", format!("{:?}", self.camera), &why));
        }
        if let Some((key, value, allowed)) = self.imperfections.invalid_setting() {
            return Err(bad(&format!("imperfections.{key}"), value, &allowed));
        }
        if let Some(kind) = self.camera.observation.cells() {
            // The cells are a level camera's seen by our simulator, without the camera's errors (for now).
            if let Some(key) = self.imperfections.sensor_key() {
                let allowed = format!(
                    "unset with camera.observation = {kind} (the camera's errors act on bands and pixels, not on cells)"
                );
                return Err(bad(&format!("imperfections.{key}"), "set".into(), &allowed));
            }
            if self.vehicle.body_fixed_camera() {
                let allowed = format!("gimballed with camera.observation = {kind} (the cells are a level camera's)");
                return Err(bad("vehicle.camera_mount", "body".into(), &allowed));
            }
        }
        if let Some((field, value, allowed)) = self.vehicle.invalid_field() {
            return Err(bad(field, value, &allowed));
        }
        if !self.vehicle.is_kinematic() {
            let airframe = self
                .vehicle
                .airframe()
                .map_err(|e| ScenarioError::Parse { origin: origin.to_string(), message: e.to_string() })?;
            if let Some((field, value, allowed)) =
                self.vehicle.airframe_ranges.as_ref().and_then(|r| r.invalid_field(&airframe))
            {
                return Err(bad(&field, value, &allowed));
            }
            if let Some(key) = self.imperfections.actuation_key() {
                return Err(bad(
                    &format!("imperfections.{key}"),
                    "set".into(),
                    "unset with vehicle.kind = quadrotor (its controller and motors are its actuation)",
                ));
            }
            if self.airsim.is_some() {
                return Err(bad(
                    "vehicle.kind",
                    "quadrotor".into(),
                    "kinematic with [airsim] (a remote simulator flies its own vehicle)",
                ));
            }
        }
        if let Some(server) = &self.airsim {
            if let Some((field, value, allowed)) = server.invalid_field() {
                return Err(bad(field, value, allowed));
            }
            if !self.imperfections.is_off() {
                return Err(bad(
                    "imperfections",
                    "set".into(),
                    "none with [airsim] (a remote simulator has its own sensor and vehicle)",
                ));
            }
            if self.map.randomize || self.map.movers > 0 || self.map.poles > 0 {
                let (field, value) = match (self.map.randomize, self.map.movers) {
                    (true, _) => ("map.randomize", "true".to_string()),
                    (false, m) if m > 0 => ("map.movers", m.to_string()),
                    _ => ("map.poles", self.map.poles.to_string()),
                };
                return Err(bad(field, value, "off with [airsim] (the map is the server's)"));
            }
        }
        Ok(())
    }

    /// The map of this scenario for a map seed (generator) or its file.
    pub fn scene(&self, seed: u64) -> Result<Scene, ScenarioError> {
        let scene = match (self.map.generate(seed), &self.map.file) {
            (Some(scene), _) => scene,
            (None, Some(path)) => file::load(path)?,
            (None, None) => unreachable!("validated: a map has a generator or a file"),
        };
        scene.validate()?;
        Ok(scene)
    }
}

/// Parser messages can span lines; an error is one line.
pub(crate) fn one_line(s: &str) -> String {
    s.split('\n')
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.chars().all(|c| c == '|' || c == '^' || c == ' '))
        .collect::<Vec<_>>()
        .join(" ")
}
