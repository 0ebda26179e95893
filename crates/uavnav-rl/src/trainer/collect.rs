//! The core of the loop: one env step with the exploration action, stored
//! with the reward under the weights in force, and one gradient step on a
//! replay batch, with the checks that stop a diverged run.

use super::{TrainError, Trainer};
use crate::agent::random_action;
use crate::algo::UpdateStats;
use crate::records::EpisodeRecord;
use uavnav_sim::RewardWeights;

impl Trainer {
    /// Acts (uniformly at random before learning starts, as SB3), steps the
    /// env, stores the transition with r = Σ λ_i(ρ) r_i (Eq. 19, 38), and
    /// ends and logs the episode when it is over.
    pub(super) fn collect(&mut self, rho: f64) -> Result<(), TrainError> {
        let t = &self.cfg.train;
        let action: Vec<f32> = if self.st.step < t.learning_starts {
            random_action(self.agent.act_dim(), &mut self.st.policy_rng)
        } else {
            self.agent.explore(&self.st.obs, self.cfg.td3.action_noise, &mut self.st.policy_rng)
        };
        let s = match self.env.step(&action) {
            Ok(s) => s,
            Err(e) => return Err(self.diverged(format!("the action ({e})"), f64::NAN)),
        };
        let r = s.terms.total(&self.schedule.weights(rho));
        self.replay.push(&self.st.obs, &action, r as f32, self.env.observation(), s.terminated);
        self.st.ep_return += r;
        self.st.ep_reference += s.terms.total(&RewardWeights::REFERENCE);
        self.st.ep_len += 1;
        self.st.step += 1;
        self.st.obs.clear();
        if s.terminated || s.truncated {
            self.st.episodes += 1;
            let record = EpisodeRecord {
                step: self.st.step,
                episode: self.st.episodes,
                outcome: s.outcome,
                length: self.st.ep_len,
                ret: self.st.ep_return,
                reference_return: self.st.ep_reference,
                normalized_return: self.env.spec().normalize(self.st.ep_reference),
            };
            self.dir.append_episode(&record)?;
            self.tb.scalars(record.step, &super::board::episode(&record))?;
            self.st.ep_return = 0.0;
            self.st.ep_reference = 0.0;
            self.st.ep_len = 0;
            self.st.obs.extend_from_slice(self.env.reset(None));
        } else {
            self.st.obs.extend_from_slice(self.env.observation());
        }
        Ok(())
    }

    /// One gradient step on a batch drawn at progress ρ (PER's β(ρ)), then
    /// PER's priority update; any non-finite loss, α or weight stops the run.
    pub(super) fn update(&mut self, rho: f64) -> Result<UpdateStats, TrainError> {
        let batch = self.replay.sample(self.cfg.train.batch_size, rho, &mut self.st.replay_rng);
        let stats = self.agent.update(&batch, self.replay.is_prioritized(), &mut self.st.replay_rng);
        let checks = [
            ("the critic loss".to_string(), Some(stats.critic_loss)),
            ("the actor loss".to_string(), stats.actor_loss),
            ("alpha".to_string(), stats.alpha),
            stats.non_finite.as_ref().map(|(t, v)| (format!("weight tensor {t}"), Some(*v))).unwrap_or_default(),
        ];
        for (quantity, v) in checks {
            if let Some(value) = v.filter(|v| !v.is_finite()) {
                return Err(self.diverged(quantity, value));
            }
        }
        self.replay.update_priorities(&batch, &stats.td_error);

        let a = &mut self.st.acc;
        a.updates += 1;
        a.critic_loss += stats.critic_loss;
        if let Some(l) = stats.actor_loss {
            a.actor_updates += 1;
            a.actor_loss += l;
        }
        a.alpha += stats.alpha.unwrap_or(0.0);
        Ok(stats)
    }
}
