//! `UavEnv`, the paper's navigation task (Section 3): the kinematics of
//! Eq. 17 on a world, the state of Eq. 9/13, the reward terms of
//! Eq. 19–24 and the termination rules. Each of those, and the sensing,
//! the imperfections and the start and goal checks, lives in its own
//! module; this file is the one place that wires them into an episode's
//! reset and step (and its snapshot, and what it shows: telemetry, the
//! depth image, the scene), which is why it runs to about 450 lines.

use crate::dynamics::{self, Command};
use crate::env::{clip_action, ActionError, DepthImage, Env, EnvSpec, Outcome, Step, Telemetry};
use crate::geometry::sweep::Flight;
use crate::imperfection::perturber::{self, Perturber};
use crate::imperfection::{Imperfections, SensorModel};
use crate::render::{self, Image};
use crate::scenario::{ScenarioConfig, ScenarioError};
use crate::snapshot::{EnvSnapshot, Randomized, SnapshotError, UavSnapshot};
use crate::start_goal::{check_world, draw_goal};
use crate::task::score::{cross_track, score, Measured};
use crate::task::state::{state_names, write_state, Relative};
use crate::task::variant::StartYaw;
use crate::task::Mode;
use crate::world::{Scratch, View, World};
use glam::DVec3;
use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;
use std::sync::Arc;

/// The paper's navigation MDP on one world.
#[derive(Clone, Debug)]
pub struct UavEnv {
    cfg: ScenarioConfig,
    spec: EnvSpec,
    world: Arc<World>,
    rng: Xoshiro256PlusPlus,
    scratch: Scratch,
    // Episode state.
    pos: DVec3,
    yaw: f64,
    cmd: Command,
    goal: DVec3,
    d0: f64,
    d_prev: f64,
    steps: usize,
    /// Episode time, s: the sum of the control periods flown.
    time: f64,
    outcome: Outcome,
    risks: Vec<f64>,
    obs: Vec<f32>,
    /// The seed of the current map when maps are randomised.
    map_seed: Option<u64>,
    /// The imperfections, when any is on (`imperfection`).
    perturber: Option<Perturber>,
    /// The depth image, with the `pixel` sensor model (empty otherwise).
    image: Vec<f64>,
    /// With `randomize`: the draws' stream and this episode's settings.
    randomized: Option<Randomized>,
}

/// Environment errors at construction.
pub type EnvError = ScenarioError;

/// The spec of a scenario's env, from its config alone (no world is built).
pub fn uav_spec(cfg: &ScenarioConfig) -> EnvSpec {
    let bands = cfg.camera.bands;
    let obs_dim = cfg.task.obs_dim(bands);
    let act_dim = cfg.task.act_dim();
    EnvSpec {
        name: cfg.name.clone(),
        obs_dim,
        act_dim,
        obs_low: vec![0.0; obs_dim],
        obs_high: vec![1.0; obs_dim],
        act_low: vec![-1.0; act_dim],
        act_high: vec![1.0; act_dim],
        max_steps: cfg.task.max_steps,
        obs_names: state_names(cfg.task.mode, bands),
        return_scale: Some(cfg.task.reward.r_goal + cfg.task.reward.c_g_total),
    }
}

impl UavEnv {
    pub fn new(cfg: &ScenarioConfig) -> Result<Self, EnvError> {
        let scene = cfg.scene(cfg.map.seed)?;
        Self::with_world(cfg, Arc::new(World::new(scene)))
    }

    /// An env on a world built elsewhere (so that many envs share one).
    pub fn with_world(cfg: &ScenarioConfig, world: Arc<World>) -> Result<Self, EnvError> {
        check_world(cfg, &world)?;
        let spec = uav_spec(cfg);
        let (bands, obs_dim) = (cfg.camera.bands, spec.obs_dim);
        let mut env = UavEnv {
            cfg: cfg.clone(),
            spec,
            world,
            rng: Xoshiro256PlusPlus::seed_from_u64(0),
            scratch: Scratch::default(),
            pos: DVec3::ZERO,
            yaw: 0.0,
            cmd: Command::default(),
            goal: DVec3::ZERO,
            d0: 1.0,
            d_prev: 1.0,
            steps: 0,
            time: 0.0,
            outcome: Outcome::Running,
            risks: vec![0.0; bands],
            obs: vec![0.0; obs_dim],
            map_seed: None,
            perturber: Perturber::new(&cfg.imperfections),
            randomized: cfg.imperfections.randomize.as_ref().map(|_| Randomized {
                rng: perturber::stream(0, perturber::RANDOMIZE_STREAM),
                imperfections: Imperfections::default(),
            }),
            image: match cfg.imperfections.sensor_model {
                Some(SensorModel::Pixel) => vec![0.0; cfg.camera.width * cfg.camera.height],
                _ => Vec::new(),
            },
        };
        env.reset(Some(0));
        Ok(env)
    }

    pub fn config(&self) -> &ScenarioConfig {
        &self.cfg
    }
    pub fn world(&self) -> &Arc<World> {
        &self.world
    }
    pub fn pose(&self) -> (DVec3, f64) {
        (self.pos, self.yaw)
    }
    pub fn goal(&self) -> DVec3 {
        self.goal
    }
    pub fn outcome(&self) -> Outcome {
        self.outcome
    }
    pub fn steps(&self) -> usize {
        self.steps
    }
    /// Episode time, s (moving obstacles are where they are at this time).
    pub fn time(&self) -> f64 {
        self.time
    }
    pub fn snapshot(&self) -> UavSnapshot {
        UavSnapshot {
            rng: self.rng.clone(),
            map_seed: self.map_seed,
            pos: self.pos.to_array(),
            yaw: self.yaw,
            cmd: [self.cmd.v_xy, self.cmd.v_z, self.cmd.omega],
            goal: self.goal.to_array(),
            d0: self.d0,
            d_prev: self.d_prev,
            steps: self.steps,
            time: self.time,
            outcome: self.outcome,
            perturbations: self.perturber.as_ref().map(|p| Box::new(p.state().clone())),
            randomized: self.randomized.clone().map(Box::new),
        }
    }

    /// Continues from a snapshot taken on an env of the same scenario.
    pub fn restore(&mut self, s: &UavSnapshot) {
        if let Some(seed) = s.map_seed {
            if self.map_seed != Some(seed) {
                if let Some(scene) = self.cfg.map.generate(seed) {
                    self.world = Arc::new(World::new(scene));
                }
            }
        }
        self.rng = s.rng.clone();
        self.map_seed = s.map_seed;
        self.pos = DVec3::from_array(s.pos);
        self.yaw = s.yaw;
        self.cmd = Command { v_xy: s.cmd[0], v_z: s.cmd[1], omega: s.cmd[2] };
        self.goal = DVec3::from_array(s.goal);
        self.d0 = s.d0;
        self.d_prev = s.d_prev;
        self.steps = s.steps;
        self.time = s.time;
        self.outcome = s.outcome;
        if let Some(r) = &s.randomized {
            self.perturber = Perturber::new(&r.imperfections);
            self.randomized = Some((**r).clone());
        }
        if let (Some(p), Some(state)) = (&mut self.perturber, &s.perturbations) {
            p.restore(state);
        }
        self.observe(None);
    }

    /// Senses at the true pose and writes the observation from the pose
    /// the policy is told (the estimate, after `dt` more seconds of bias
    /// drift; `None`: the one last told, as after a restore). Returns the
    /// true geometry, which the reward and termination use.
    fn observe(&mut self, dt: Option<f64>) -> Relative {
        let rel = Relative::new(self.pos, self.yaw, self.goal);
        let cam = &self.cfg.camera;
        let view = View { pos: self.pos, yaw: self.yaw, t: self.time };
        // The true risks (the reward's and the telemetry's).
        if self.image.is_empty() {
            self.world.band_risks(cam, view, &mut self.scratch, &mut self.risks);
        } else {
            self.world.depth_image(cam, view, &mut self.scratch, &mut self.image);
            cam.band_risks_of_image(&self.image, &mut self.risks);
        }
        let Some(p) = &mut self.perturber else {
            write_state(&self.cfg.task, &self.risks, &rel, self.d0, self.cmd.v_xy, self.cmd.v_z, &mut self.obs);
            return rel;
        };
        // What the policy is told: the camera's errors, its latency, the estimate.
        let (told, risks) = match dt {
            Some(dt) => {
                let (pos, yaw) = p.estimate(self.pos, self.yaw, dt);
                let risks = if p.acts_per_pixel() {
                    p.corrupt(&mut self.image, cam.range);
                    let mut noisy = vec![0.0; cam.bands];
                    cam.band_risks_of_image(&self.image, &mut noisy);
                    p.delay(&noisy)
                } else if p.acts_on_bands() {
                    let mut noisy = self.risks.clone();
                    p.corrupt_bands(&mut noisy, cam);
                    p.delay(&noisy)
                } else {
                    p.delay(&self.risks)
                };
                (Relative::new(pos, yaw, self.goal), risks)
            }
            None => {
                let (pos, yaw) = p.told();
                (Relative::new(pos, yaw, self.goal), p.told_risks())
            }
        };
        write_state(&self.cfg.task, risks, &told, self.d0, self.cmd.v_xy, self.cmd.v_z, &mut self.obs);
        rel
    }
}

impl Env for UavEnv {
    fn spec(&self) -> &EnvSpec {
        &self.spec
    }

    fn reset(&mut self, seed: Option<u64>) -> &[f32] {
        if let Some(s) = seed {
            self.rng = Xoshiro256PlusPlus::seed_from_u64(s);
        }
        if self.cfg.map.randomize {
            let map_seed: u64 = match self.cfg.map.seeds {
                None => self.rng.random(),
                Some([first, last]) => self.rng.random_range(first..=last),
            };
            if let Some(scene) = self.cfg.map.generate(map_seed) {
                // Generated maps keep the start and goals clear by construction.
                self.world = Arc::new(World::new(scene));
                self.map_seed = Some(map_seed);
            }
        }
        let scene = &self.world.scene;
        self.pos = scene.start;
        self.yaw = scene.start_yaw;
        self.cmd = Command::default();
        self.goal = draw_goal(&self.world, &self.cfg, &mut self.rng, &mut self.scratch);
        if self.cfg.task.start_yaw == StartYaw::Uniform {
            self.yaw = self.rng.random_range(-std::f64::consts::PI..std::f64::consts::PI);
        }
        self.d0 = (self.goal - self.pos).truncate().length().max(1e-9);
        self.d_prev = self.d0;
        self.steps = 0;
        self.time = 0.0;
        self.outcome = Outcome::Running;
        match (&mut self.randomized, &self.cfg.imperfections.randomize) {
            (Some(r), Some(ranges)) => {
                // This episode's settings, and its perturbations' streams,
                // from the randomisation stream (the episode seed's, or on).
                if let Some(s) = seed {
                    r.rng = perturber::stream(s, perturber::RANDOMIZE_STREAM);
                }
                r.imperfections = ranges.draw(&self.cfg.imperfections, &mut r.rng);
                let streams: u64 = r.rng.random();
                self.perturber = Perturber::new(&r.imperfections);
                if let Some(p) = &mut self.perturber {
                    p.reset(Some(streams));
                }
            }
            _ => {
                if let Some(p) = &mut self.perturber {
                    p.reset(seed);
                }
            }
        }
        self.observe(Some(0.0));
        &self.obs
    }

    fn step(&mut self, action: &[f32]) -> Result<Step, ActionError> {
        if self.outcome != Outcome::Running {
            return Err(ActionError::EpisodeOver(self.outcome.as_str()));
        }
        let n = self.spec.act_dim;
        let a = clip_action(action, n)?;
        let task = &self.cfg.task;
        let command = dynamics::command(task, &a[..n]);
        // `cmd` holds the rates flown: the command itself, or, with the
        // imperfections, what the lagging autopilot makes of it in a
        // jittered period, drifted by the wind.
        let dt = match &mut self.perturber {
            None => {
                self.cmd = command;
                task.dt
            }
            Some(p) => {
                let dt = p.period(task.dt);
                self.cmd = p.fly(self.cmd, command, dt);
                dt
            }
        };
        let (mut pos, yaw) = dynamics::integrate(self.pos, self.yaw, self.cmd, dt);
        if let Some(p) = &mut self.perturber {
            pos += p.wind(dt) * dt;
        }
        let flight = Flight { p0: self.pos, p1: pos, t0: self.time, dt };
        self.pos = pos;
        self.yaw = yaw;
        self.steps += 1;
        self.time += dt;

        let rel = self.observe(Some(dt));
        let task = &self.cfg.task;
        let measured = Measured {
            rel,
            max_risk: self.risks.iter().copied().fold(0.0, f64::max),
            cross_track: cross_track(self.world.scene.start, self.goal, self.pos),
            v_z: self.cmd.v_z,
            omega: self.cmd.omega,
            clearance: self.world.clearance_during(&flight, task.crash_distance, &mut self.scratch),
            inside: self.world.scene.workspace.contains(self.pos, task.mode == Mode::ThreeD),
        };
        let (terms, outcome) = score(task, self.cfg.camera.range, self.d0, self.d_prev, &measured, self.steps);
        self.d_prev = rel.d_xy;
        self.outcome = outcome;
        Ok(Step { terms, terminated: outcome.terminated(), truncated: outcome.truncated(), outcome })
    }

    fn observation(&self) -> &[f32] {
        &self.obs
    }

    fn telemetry(&self) -> Option<Telemetry> {
        Some(Telemetry {
            position: self.pos.to_array(),
            yaw: self.yaw,
            risks: self.risks.clone(),
            start: self.world.scene.start.to_array(),
            goal: self.goal.to_array(),
            command: [self.cmd.v_xy, self.cmd.v_z, self.cmd.omega],
        })
    }

    fn depth_image(&self) -> Option<DepthImage> {
        let cam = &self.cfg.camera;
        let mut depth = vec![0.0; cam.width * cam.height];
        let view = View { pos: self.pos, yaw: self.yaw, t: self.time };
        self.world.depth_image(cam, view, &mut Scratch::default(), &mut depth);
        Some(DepthImage { width: cam.width, height: cam.height, depth })
    }

    fn scene(&self) -> Option<&crate::scene::Scene> {
        Some(&self.world.scene)
    }

    fn snapshot(&self) -> EnvSnapshot {
        EnvSnapshot::Uav(UavEnv::snapshot(self))
    }

    fn restore(&mut self, state: &EnvSnapshot) -> Result<(), SnapshotError> {
        let EnvSnapshot::Uav(s) = state else {
            return Err(SnapshotError { saved: state.kind(), env: "UAV" });
        };
        UavEnv::restore(self, s);
        Ok(())
    }

    fn render(&self, width: usize, height: usize) -> Image {
        render::top_view(
            &self.world,
            self.time,
            self.pos,
            self.yaw,
            self.goal,
            self.cfg.task.accept_radius,
            width,
            height,
        )
    }
}
