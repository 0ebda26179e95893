//! Design variants: where the paper is silent we made a choice, and a
//! choice can decide a result. Each is a task option (scenario file
//! `[task]`, or a run's `[env]` section), the paper-as-written reading by
//! default; `variants-3d` trains under each one at a time
//! (docs/architecture.md, "Design variants"). The camera's variant, the
//! rows it reads, is `sensor::CameraRows`.

use serde::{Deserialize, Serialize};

/// Which reward the task pays.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RewardForm {
    /// Eq. 19–24 as the paper writes them (`reward::shaped_terms`).
    #[default]
    Paper,
    /// As the paper's public code base computes it (heleidsn's
    /// `compute_reward_final`, `reward::code_base_terms`).
    CodeBase,
}

/// The distance the goal test (Eq. 24, `d ≤ ε_g`) measures.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SuccessDistance {
    /// d_xy, as Eq. 24 writes it: the altitude error does not count.
    #[default]
    Horizontal,
    /// √(d_xy² + Δz²).
    #[serde(rename = "3d")]
    ThreeD,
}

/// The heading an episode starts with.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StartYaw {
    /// The scene's start yaw in every episode.
    #[default]
    Fixed,
    /// Uniform on [−π, π), drawn from the episode's stream after the goal,
    /// so that the goals of a seed set stay those of `fixed`.
    Uniform,
}

/// Serde helper: leave a default variant out of a written file.
pub(crate) fn is_default<T: Default + PartialEq>(x: &T) -> bool {
    *x == T::default()
}
