//! The TensorBoard step of the loop (`RUN_DIR/tb/`, `tensorboard.rs`): what
//! each record shows as scalars against env steps. Episodes and evaluations
//! as they are logged to the JSONL files (the same values, in f32); losses
//! and α of the update at every [`LOSS_EVERY`]-th env step, not every update.

use crate::algo::UpdateStats;
use crate::records::{EpisodeRecord, EvalRecord};
use uavnav_sim::Outcome;

/// Env steps between two logged updates.
pub const LOSS_EVERY: u64 = 1000;

type Scalars = Vec<(String, f64)>;

fn named(pairs: &[(&str, f64)]) -> Scalars {
    pairs.iter().map(|(k, v)| (k.to_string(), *v)).collect()
}

pub fn episode(r: &EpisodeRecord) -> Scalars {
    named(&[
        ("train/return", r.ret),
        ("train/reference_return", r.reference_return),
        ("train/normalized_return", r.normalized_return),
        ("train/length", r.length as f64),
        ("train/success", f64::from(u8::from(r.outcome == Outcome::Success))),
    ])
}

/// The evaluation's metrics, the learner's means since the last one, the
/// ARF weights λ in force, and the mean DPCA gate per state feature.
pub fn evaluation(r: &EvalRecord, feature_names: &[String]) -> Scalars {
    let l = &r.lambda;
    let mut s = named(&[
        ("eval/success_rate", r.success_rate),
        ("eval/collision_rate", r.collision_rate),
        ("eval/out_of_bounds_rate", r.out_of_bounds_rate),
        ("eval/timeout_rate", r.timeout_rate),
        ("eval/avg_episode_length", r.avg_episode_length),
        ("eval/reference_return", r.reference_return),
        ("eval/normalized_return", r.normalized_return),
        ("arf/lambda_goal", l.goal),
        ("arf/lambda_obstacle", l.obstacle),
        ("arf/lambda_altitude", l.altitude),
        ("arf/lambda_heading", l.heading),
        ("time/steps_per_sec", r.steps_per_sec),
    ]);
    for (tag, v) in
        [("eval/mean_alpha", r.alpha), ("eval/mean_critic_loss", r.critic_loss), ("eval/mean_actor_loss", r.actor_loss)]
    {
        s.extend(v.map(|v| (tag.to_string(), v)));
    }
    for (i, g) in r.gate.iter().flatten().enumerate() {
        let name = feature_names.get(i).cloned().unwrap_or_else(|| i.to_string());
        s.push((format!("gate/{name}"), *g));
    }
    s
}

pub fn update(u: &UpdateStats) -> Scalars {
    let mut s = named(&[("loss/critic", u.critic_loss)]);
    s.extend(u.actor_loss.map(|v| ("loss/actor".to_string(), v)));
    s.extend(u.alpha.map(|v| ("loss/alpha".to_string(), v)));
    s
}
