//! The evaluation step of the loop and the final test: the greedy policy
//! on fixed episodes, logged with the learner's state and the speed.

use super::{Progress, TrainError, Trainer};
use crate::evaluate::{evaluate, Evaluation};
use crate::records::{EvalRecord, TestResult};
use crate::tensor_file::TensorFile;
use uavnav_sim::rollout::{Summary, EVAL_SEED_BASE, TEST_SEED_BASE};
use uavnav_sim::Stop;

impl Trainer {
    /// The deterministic policy on `episodes` episodes from `seed_base`;
    /// `None` if `stop` was requested before the last one ended.
    fn evaluate(
        &mut self,
        episodes: usize,
        seed_base: u64,
        record: bool,
        stop: &Stop,
    ) -> Result<Option<Evaluation>, TrainError> {
        let seeds = (0..episodes as u64).map(|i| seed_base + i);
        evaluate(&mut self.agent, self.eval_env.as_mut(), seeds, record, stop).map_err(|e| TrainError::Diverged {
            step: self.st.step,
            quantity: format!("the greedy action in evaluation ({e})"),
            value: f64::NAN,
            dir: self.dir.file("checkpoint"),
        })
    }

    /// Evaluates on the fixed evaluation episodes and logs an [`EvalRecord`];
    /// `false` (nothing logged) if `stop` was requested first.
    pub(super) fn evaluate_and_log(&mut self, stop: &Stop, progress_cb: &mut dyn Progress) -> Result<bool, TrainError> {
        progress_cb.evaluating(self.st.step, self.cfg.eval.episodes, false);
        let Some(ev) = self.evaluate(self.cfg.eval.episodes, EVAL_SEED_BASE, false, stop)? else { return Ok(false) };
        let s = Summary::of(&ev.episodes);
        let a = std::mem::take(&mut self.st.acc);
        let wall = self.wall();
        let mean = |sum: f64, n: u64| (n > 0).then(|| sum / n as f64);
        let record = EvalRecord {
            step: self.st.step,
            success_rate: s.success_rate,
            collision_rate: s.collision_rate,
            out_of_bounds_rate: s.out_of_bounds_rate,
            timeout_rate: s.timeout_rate,
            avg_episode_length: s.avg_episode_length,
            reference_return: s.avg_return,
            normalized_return: s.normalized_return,
            lambda: self.weights(),
            alpha: mean(a.alpha, a.updates).filter(|_| a.alpha > 0.0),
            critic_loss: mean(a.critic_loss, a.updates),
            actor_loss: mean(a.actor_loss, a.actor_updates),
            steps_per_sec: (self.st.step - self.st.steps_at_last_eval) as f64
                / (wall - self.st.wall_at_last_eval).max(1e-9),
            wall_seconds: wall,
            gate: ev.mean_gate,
        };
        self.st.steps_at_last_eval = self.st.step;
        self.st.wall_at_last_eval = wall;
        self.dir.append_eval(&record)?;
        let names = &self.env.spec().obs_names;
        self.tb.scalars(record.step, &super::board::evaluation(&record, names))?;
        progress_cb.eval(self.st.step, &s);
        Ok(true)
    }

    /// The test episodes shared by all methods, with trajectories; writes
    /// the run's final outputs. `None` (nothing written) if `stop` was
    /// requested before the last episode ended.
    pub(super) fn final_test(&mut self, stop: &Stop) -> Result<Option<Summary>, TrainError> {
        let Some(ev) = self.evaluate(self.cfg.eval.test_episodes, TEST_SEED_BASE, true, stop)? else {
            return Ok(None);
        };
        let summary = Summary::of(&ev.episodes);
        let mut model = TensorFile::default();
        self.agent.visit_model(&mut |n, v| model.put::<f32>(n, vec![v.len()], v));
        let last = TEST_SEED_BASE + ev.episodes.len() as u64 - 1;
        let result = TestResult { step: self.st.step, summary: summary.clone(), seeds: [TEST_SEED_BASE, last] };
        self.dir.finish(&ev.episodes, &model, &result)?;
        Ok(Some(summary))
    }
}
