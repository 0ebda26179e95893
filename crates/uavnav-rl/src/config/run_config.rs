//! A run's config: the method's switches and one section per part of the
//! system, as `RUN_DIR/config.toml` holds it.

use crate::algo::AlgorithmKind;
use crate::policy::encoder::ImageInput;
use crate::policy::{BodyKind, NetSpec};
use crate::schedule::RewardSchedule;
use serde::{Deserialize, Serialize};
use uavnav_nn::{Activation, StageSpec};
use uavnav_sim::registry::EnvOptions;
use uavnav_sim::EnvSpec;
use uavnav_sim::RewardWeights;

use super::error::ConfigError;
use super::legacy;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ReplayKind {
    Uniform,
    Per,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RewardKind {
    Fixed,
    Arf,
    /// ARF's final weights λ⁰ + k (Eq. 38 at ρ = 1) from the first step.
    ArfFinal,
}

/// The loop and the settings every algorithm shares (Table 1).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrainConfig {
    pub steps: u64,
    pub lr: f64,
    pub batch_size: usize,
    pub gamma: f64,
    pub buffer_size: usize,
    pub learning_starts: u64,
    pub train_freq: u64,
    pub gradient_steps: usize,
    pub hidden: Vec<usize>,
    pub activation: Activation,
    pub tau: f64,
}

/// SAC's temperature (Eq. 53).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SacSection {
    /// H̄; left out, −dim(A) (SB3's "auto").
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub target_entropy: Option<f64>,
    pub initial_alpha: f64,
}

/// TD3's (and DDPG's) exploration and target smoothing.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Td3Section {
    /// Std of the Gaussian exploration noise.
    pub action_noise: f64,
    pub policy_delay: u64,
    pub target_noise: f64,
    pub target_noise_clip: f64,
}

/// Prioritized replay (Eq. 40–44).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PerSection {
    /// κ, the priority exponent.
    pub kappa: f64,
    /// β₀, the IS exponent at the start, annealed to 1 over training.
    pub beta0: f64,
    /// ε added to |δ|.
    pub epsilon: f64,
}

/// The DPCA gate (Eq. 26–30).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DpcaSection {
    /// Width of Φ's hidden layer; left out, max(4, d/2).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hidden: Option<usize>,
}

/// The image encoder E, read with `env.observation = "image"`
/// (docs/architecture.md, "Perception"); without an image it is unused.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EncoderSection {
    #[serde(default)]
    pub layout: EncoderLayout,
    /// Stages given one by one (`[[encoder.stages]]`), instead of the layout.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stages: Option<Vec<StageSpec>>,
    /// One encoder for the actor and the critics (SB3's
    /// `share_features_extractor = True`); otherwise each has its own.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub shared: bool,
}

impl EncoderSection {
    pub fn is_default(&self) -> bool {
        *self == EncoderSection::default()
    }

    /// The stages E is made of.
    pub fn stages(&self) -> Vec<StageSpec> {
        self.stages.clone().unwrap_or_else(|| self.layout.stages())
    }
}

/// The built-in encoders. Each convolution is 3×3 with padding 1 and a ReLU.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EncoderLayout {
    /// For a 12×16 image: 8 channels at stride 2, 16 at stride 2, 16 at
    /// stride 1, global average pooling: 16 features, 45 k multiply-adds.
    #[default]
    Small,
    /// heleidsn's CNN_GAP: 8, 16 and 25 channels at stride 1, each followed
    /// by 2×2 max pooling, then global average pooling: 25 features.
    CnnGap,
}

impl EncoderLayout {
    pub fn stages(self) -> Vec<StageSpec> {
        let conv = |channels, stride| StageSpec::Conv { channels, kernel: 3, stride, padding: 1 };
        let pool = StageSpec::MaxPool { k: 2 };
        match self {
            EncoderLayout::Small => vec![conv(8, 2), conv(16, 2), conv(16, 1), StageSpec::Gap],
            EncoderLayout::CnnGap => vec![conv(8, 1), pool, conv(16, 1), pool, conv(25, 1), pool, StageSpec::Gap],
        }
    }
}

/// Evaluation during training and the final test (fixed seed sets).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EvalSection {
    pub every: u64,
    pub episodes: usize,
    pub test_episodes: usize,
}

/// ARF (Eq. 37–39): λ_i(ρ) = λ⁰_i + k_i ρ.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ArfConfig {
    pub lambda0: RewardWeights,
    pub k: RewardWeights,
    /// s scales the schedule's deviation from 1 (the sensitivity study's
    /// factor): λ⁰ → 1 + s(λ⁰ − 1) and k → s·k, so every weight still
    /// averages what it did over training. Left out, 1: the schedule as given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scale: Option<f64>,
}

/// Everything a run is made from; written to `RUN_DIR/config.toml`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunConfig {
    pub method: String,
    /// A built-in scenario name or a path to a scenario `.toml` / scene `.json`.
    pub scenario: String,
    pub seed: u64,
    pub algorithm: AlgorithmKind,
    pub actor_body: BodyKind,
    pub replay: ReplayKind,
    pub reward: RewardKind,
    pub train: TrainConfig,
    pub sac: SacSection,
    pub td3: Td3Section,
    pub per: PerSection,
    #[serde(default)]
    pub dpca: DpcaSection,
    #[serde(default, skip_serializing_if = "EncoderSection::is_default")]
    pub encoder: EncoderSection,
    pub eval: EvalSection,
    pub arf: ArfConfig,
    #[serde(default)]
    pub env: EnvOptions,
}

impl RunConfig {
    /// Deserialises and validates a complete table (older layouts included).
    pub fn from_table(mut table: toml::Table, origin: &str) -> Result<Self, ConfigError> {
        legacy::upgrade(&mut table);
        let cfg: RunConfig = toml::Value::Table(table).try_into().map_err(|e: toml::de::Error| ConfigError::Parse {
            origin: origin.to_string(),
            message: e.to_string().replace('\n', " "),
        })?;
        cfg.validate()?;
        Ok(cfg)
    }

    /// `runs/SCENARIO/METHOD/seedN`, the directory a run gets by default.
    pub fn default_dir(&self) -> std::path::PathBuf {
        let path = std::path::Path::new(&self.scenario);
        let scen = path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_else(|| self.scenario.clone());
        std::path::PathBuf::from("runs").join(scen).join(&self.method).join(format!("seed{}", self.seed))
    }

    pub fn to_toml(&self) -> String {
        toml::to_string(self).expect("configs serialise")
    }

    /// The reward weights over training: ARF's schedule, its final
    /// weights throughout, or every λ = 1.
    pub fn schedule(&self) -> RewardSchedule {
        match self.reward {
            RewardKind::Fixed => RewardSchedule::Fixed,
            RewardKind::Arf => self.arf_schedule(),
            RewardKind::ArfFinal => RewardSchedule::Constant { weights: self.arf_schedule().weights(1.0) },
        }
    }

    pub(super) fn arf_schedule(&self) -> RewardSchedule {
        let s = self.arf.scale.unwrap_or(1.0);
        let (l, k) = (self.arf.lambda0, self.arf.k);
        let lambda0 = |x: f64| 1.0 + s * (x - 1.0);
        RewardSchedule::Arf {
            lambda0: RewardWeights {
                goal: lambda0(l.goal),
                obstacle: lambda0(l.obstacle),
                altitude: lambda0(l.altitude),
                heading: lambda0(l.heading),
            },
            k: RewardWeights {
                goal: s * k.goal,
                obstacle: s * k.obstacle,
                altitude: s * k.altitude,
                heading: s * k.heading,
            },
        }
    }

    /// Width of the DPCA gate's hidden layer for `dim` features.
    pub fn dpca_hidden(&self, dim: usize) -> usize {
        self.dpca.hidden.unwrap_or((dim / 2).max(4))
    }

    /// The networks' shape on an env of `spec`; with an image, refused if
    /// the encoder does not fit it.
    pub fn net_spec(&self, spec: &EnvSpec) -> Result<NetSpec, ConfigError> {
        self.net_spec_of(spec.obs_dim, spec.act_dim, spec.image)
    }

    /// `net_spec` from the dimensions alone (`image` as `EnvSpec::image`).
    pub fn net_spec_of(
        &self,
        obs_dim: usize,
        act_dim: usize,
        image: Option<[usize; 2]>,
    ) -> Result<NetSpec, ConfigError> {
        let image = image.map(|size| ImageInput { size, stages: self.encoder.stages(), shared: self.encoder.shared });
        if let Some(i) = &image {
            i.out_dim().map_err(|e| ConfigError::Invalid {
                field: "encoder".into(),
                value: format!("{:?}", self.encoder.stages()),
                allowed: format!("an encoder that fits the {}×{} image ({e})", i.size[0], i.size[1]),
            })?;
        }
        let mut net = NetSpec {
            obs_dim,
            act_dim,
            hidden: self.train.hidden.clone(),
            activation: self.train.activation,
            body: self.actor_body,
            dpca_hidden: 0,
            image,
        };
        net.dpca_hidden = self.dpca_hidden(net.feature_dim());
        Ok(net)
    }
}

impl RunConfig {
    /// The PER settings when this method replays by priority.
    pub fn per_section(&self) -> Option<&PerSection> {
        (self.replay == ReplayKind::Per).then_some(&self.per)
    }
}
