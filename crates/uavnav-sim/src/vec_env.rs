//! N environments stepped together with automatic reset, the layout the
//! learners and the Python vector API want: flat observation and action
//! arrays, one row per env.

use crate::env::{ActionError, Env, Outcome};
use crate::task::reward::RewardTerms;

pub struct VecEnv<E: Env> {
    envs: Vec<E>,
    obs: Vec<f32>,
    /// The last observation of each env's finished episode (before its reset),
    /// needed to bootstrap a truncated episode correctly.
    final_obs: Vec<f32>,
    pub terms: Vec<RewardTerms>,
    pub terminated: Vec<bool>,
    pub truncated: Vec<bool>,
    pub outcomes: Vec<Outcome>,
}

impl<E: Env> VecEnv<E> {
    /// Envs reset with seeds `seed, seed + 1, ...`; later episodes of each
    /// env continue that env's own random stream.
    pub fn new(envs: Vec<E>, seed: u64) -> Self {
        assert!(!envs.is_empty(), "a VecEnv needs at least one env");
        let n = envs.len();
        let d = envs[0].spec().obs_dim;
        let mut v = VecEnv {
            envs,
            obs: vec![0.0; n * d],
            final_obs: vec![0.0; n * d],
            terms: vec![RewardTerms::default(); n],
            terminated: vec![false; n],
            truncated: vec![false; n],
            outcomes: vec![Outcome::Running; n],
        };
        v.reset(Some(seed));
        v
    }

    /// Starts a new episode in every env: with seeds `seed, seed + 1, ...`,
    /// or, for `None`, from each env's own random stream.
    pub fn reset(&mut self, seed: Option<u64>) {
        let d = self.envs[0].spec().obs_dim;
        for (i, e) in self.envs.iter_mut().enumerate() {
            self.obs[i * d..(i + 1) * d].copy_from_slice(e.reset(seed.map(|s| s.wrapping_add(i as u64))));
        }
        self.final_obs.copy_from_slice(&self.obs);
        self.terms.fill(RewardTerms::default());
        self.terminated.fill(false);
        self.truncated.fill(false);
        self.outcomes.fill(Outcome::Running);
    }

    pub fn len(&self) -> usize {
        self.envs.len()
    }
    pub fn is_empty(&self) -> bool {
        self.envs.is_empty()
    }
    pub fn envs(&self) -> &[E] {
        &self.envs
    }
    pub fn observations(&self) -> &[f32] {
        &self.obs
    }
    pub fn final_observations(&self) -> &[f32] {
        &self.final_obs
    }

    /// Steps every env with its row of `actions`; an env whose episode ended
    /// is reset at once, its last observation kept in `final_observations`.
    pub fn step(&mut self, actions: &[f32]) -> Result<(), ActionError> {
        let spec = self.envs[0].spec();
        let (d, k, n) = (spec.obs_dim, spec.act_dim, self.envs.len());
        if actions.len() != n * k {
            return Err(ActionError::WrongLength { got: actions.len(), expected: n * k });
        }
        for (i, env) in self.envs.iter_mut().enumerate() {
            let s = env.step(&actions[i * k..(i + 1) * k])?;
            self.terms[i] = s.terms;
            self.terminated[i] = s.terminated;
            self.truncated[i] = s.truncated;
            self.outcomes[i] = s.outcome;
            let row = i * d..(i + 1) * d;
            self.final_obs[row.clone()].copy_from_slice(env.observation());
            if s.terminated || s.truncated {
                self.obs[row].copy_from_slice(env.reset(None));
            } else {
                self.obs[row].copy_from_slice(env.observation());
            }
        }
        Ok(())
    }
}
