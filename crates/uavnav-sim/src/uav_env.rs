//! `UavEnv`, the paper's navigation task (Section 3): the kinematics of
//! Eq. 17 on a world, the state of Eq. 9/13, the reward terms of
//! Eq. 19–24 and the termination rules. Each of those, and the sensing,
//! the imperfections and the start and goal checks, lives in its own
//! module (the episode's own state in `episode`); this file is the one
//! place that wires them into an episode's reset and step (and its
//! snapshot, and what it shows: telemetry, the depth image, the scene).
//! Its length (about 470 lines) is that wiring for three vehicles (the
//! kinematic one, the quadrotor behind our controller, the quadrotor
//! behind an external pilot), two camera mounts, three observations (the
//! band risks, a grid's cells or an image's) and the imperfections; every model it
//! calls (the quadrotor, the pilot, the level, body-fixed and cell
//! sensors) lives in its own module.

use crate::dynamics;
use crate::env::{clip_action, ActionError, DepthImage, Env, EnvSpec, Outcome, Step, Telemetry};
use crate::episode::Episode;
use crate::geometry::sweep::Flight;
use crate::imperfection::perturber::{self, Perturber};
use crate::imperfection::{Imperfections, SensorModel};
use crate::render::Image;
use crate::scenario::{ScenarioConfig, ScenarioError};
use crate::sensor::Observation;
use crate::snapshot::{EnvSnapshot, Randomized, SnapshotError, UavSnapshot};
use crate::start_goal::check_world;
use crate::task::score::{cross_track, score, Measured};
use crate::task::state::wrap_angle;
use crate::task::state::{state_names, write_state, Relative};
use crate::task::Mode;
use crate::vehicle::pilot::{Pilot, PilotError};
use crate::vehicle::quadrotor::Quadrotor;
use crate::vehicle::VehicleKind;
use crate::world::{Scratch, View, World};
use glam::DVec3;
use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;
use std::sync::Arc;

/// The paper's navigation MDP on one world.
#[derive(Debug)]
pub struct UavEnv {
    cfg: ScenarioConfig,
    spec: EnvSpec,
    world: Arc<World>,
    rng: Xoshiro256PlusPlus,
    scratch: Scratch,
    ep: Episode,
    risks: Vec<f64>,
    /// With `camera.observation = grid`: its cells' nearest depths, and
    /// what the policy sees of them (`DepthCamera::grid_features`).
    cells: Vec<f64>,
    features: Vec<f64>,
    obs: Vec<f32>,
    /// The seed of the current map when maps are randomised.
    map_seed: Option<u64>,
    /// The imperfections, when any is on (`imperfection`).
    perturber: Option<Perturber>,
    /// The depth image, with the `pixel` sensor model or a body-fixed
    /// camera (empty otherwise).
    image: Vec<f64>,
    /// With `randomize`: the draws' stream and this episode's settings.
    randomized: Option<Randomized>,
    /// With `vehicle.kind = quadrotor` or `betaflight`: the vehicle.
    quadrotor: Option<Quadrotor>,
    /// With `betaflight`: the flight controller in its process, and what
    /// went wrong with it at the last reset (the next step reports it).
    pilot: Option<Box<dyn Pilot>>,
    pilot_error: Option<PilotError>,
    /// The positions after each physics substep of the last step.
    path: Vec<DVec3>,
}

/// Environment errors at construction.
pub type EnvError = ScenarioError;

/// The spec of a scenario's env, from its config alone (no world is built).
pub fn uav_spec(cfg: &ScenarioConfig) -> EnvSpec {
    let obs_dim = cfg.task.obs_dim(cfg.camera.features());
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
        obs_names: state_names(cfg.task.mode, cfg.camera.feature_names()),
        image: cfg.camera.image(),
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
        Self::build(cfg, world, None)
    }

    /// An env whose quadrotor `pilot` flies (`vehicle.kind = betaflight`).
    pub fn with_pilot(cfg: &ScenarioConfig, pilot: Box<dyn Pilot>) -> Result<Self, EnvError> {
        Self::build(cfg, Arc::new(World::new(cfg.scene(cfg.map.seed)?)), Some(pilot))
    }

    fn build(cfg: &ScenarioConfig, world: Arc<World>, pilot: Option<Box<dyn Pilot>>) -> Result<Self, EnvError> {
        check_world(cfg, &world)?;
        if (cfg.vehicle.kind == VehicleKind::Betaflight) != pilot.is_some() {
            return Err(ScenarioError::Invalid {
                origin: cfg.name.clone(),
                field: "vehicle.kind".into(),
                value: format!("{:?}", cfg.vehicle.kind).to_lowercase(),
                allowed: "betaflight exactly when a pilot flies it (uavnav-envs starts Betaflight's SITL)".into(),
            });
        }
        let spec = uav_spec(cfg);
        let quadrotor = match cfg.vehicle.kind {
            VehicleKind::Kinematic => None,
            VehicleKind::Quadrotor | VehicleKind::Betaflight => {
                let airframe = cfg
                    .vehicle
                    .airframe()
                    .map_err(|e| ScenarioError::Parse { origin: cfg.name.clone(), message: e.to_string() })?;
                let (hz, sigma) = (cfg.vehicle.physics_hz(), cfg.vehicle.velocity_noise.unwrap_or(0.0));
                Some(Quadrotor::new(airframe, hz, sigma, perturber::stream(0, perturber::VEHICLE_STREAM)))
            }
        };
        let (bands, obs_dim) = (cfg.camera.bands, spec.obs_dim);
        let cells = match cfg.camera.observation {
            Observation::Grid | Observation::Image => cfg.camera.grid().0 * cfg.camera.grid().1,
            Observation::Bands => 0,
        };
        let mut env = UavEnv {
            cfg: cfg.clone(),
            spec,
            world,
            rng: Xoshiro256PlusPlus::seed_from_u64(0),
            scratch: Scratch::default(),
            ep: Episode::default(),
            risks: vec![0.0; bands],
            cells: vec![0.0; cells],
            features: vec![0.0; cells],
            obs: vec![0.0; obs_dim],
            map_seed: None,
            perturber: Perturber::new(&cfg.imperfections),
            randomized: cfg.imperfections.randomize.as_ref().map(|_| Randomized {
                rng: perturber::stream(0, perturber::RANDOMIZE_STREAM),
                imperfections: Imperfections::default(),
            }),
            image: match cfg.imperfections.sensor_model == Some(SensorModel::Pixel) || cfg.vehicle.body_fixed_camera() {
                true => vec![0.0; cfg.camera.width * cfg.camera.height],
                false => Vec::new(),
            },
            quadrotor,
            pilot,
            pilot_error: None,
            path: Vec::new(),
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
        (self.ep.pos, self.ep.yaw)
    }
    pub fn goal(&self) -> DVec3 {
        self.ep.goal
    }
    pub fn outcome(&self) -> Outcome {
        self.ep.outcome
    }
    pub fn steps(&self) -> usize {
        self.ep.steps
    }
    /// Episode time, s (moving obstacles are where they are at this time).
    pub fn time(&self) -> f64 {
        self.ep.time
    }
    pub fn snapshot(&self) -> UavSnapshot {
        UavSnapshot {
            map_seed: self.map_seed,
            perturbations: self.perturber.as_ref().map(|p| Box::new(p.state().clone())),
            randomized: self.randomized.clone().map(Box::new),
            quadrotor: self.quadrotor.as_ref().map(|q| Box::new(q.state().clone())),
            ..self.ep.snapshot(self.rng.clone())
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
        self.ep = Episode::of_snapshot(s);
        if let Some(r) = &s.randomized {
            self.perturber = Perturber::new(&r.imperfections);
            self.randomized = Some((**r).clone());
        }
        if let (Some(p), Some(state)) = (&mut self.perturber, &s.perturbations) {
            p.restore(state);
        }
        if let (Some(q), Some(saved)) = (&mut self.quadrotor, &s.quadrotor) {
            q.restore(saved);
        }
        self.observe(None);
    }

    /// Flies the quadrotor for one period: its controller tracks `command`
    /// in the wind of the imperfections (a force through the drag), on the
    /// estimate's heading (the compass offset last told, held over the
    /// period) and velocity (the declared noise). Returns the crash test's
    /// clearance over every substep (`World::clearance_along`) and whether
    /// every substep stayed inside the workspace.
    fn fly_quadrotor(&mut self, command: dynamics::Command, dt: f64) -> Result<(f64, bool), PilotError> {
        let task = &self.cfg.task;
        let (wind, yaw_offset) = match &mut self.perturber {
            Some(p) => (p.wind(dt), wrap_angle(p.told().1 - self.ep.yaw)),
            None => (DVec3::ZERO, 0.0),
        };
        let Some(q) = &mut self.quadrotor else { unreachable!("called with a quadrotor") };
        self.path.clear();
        let path = &mut self.path;
        match &mut self.pilot {
            Some(pilot) => q.fly_piloted(pilot.as_mut(), command, wind, dt, |p| path.push(p))?,
            None => q.fly(command, wind, yaw_offset, dt, |p| path.push(p)),
        }
        let (p0, t0) = (self.ep.pos, self.ep.time);
        let p1 = *self.path.last().expect("at least one substep");
        self.ep.pos = p1;
        self.ep.yaw = q.state().body.yaw();
        self.ep.cmd = q.rates();
        let three_d = task.mode == Mode::ThreeD;
        let inside = self.path.iter().all(|p| self.world.scene.workspace.contains(*p, three_d));
        let clearance = self.world.clearance_along(p0, &self.path, t0, dt, task.crash_distance, &mut self.scratch);
        Ok((clearance, inside))
    }

    /// The camera's attitude when it is fixed to the quadrotor's body
    /// (`None`: gimballed level at the heading).
    fn body_fixed_camera(&self) -> Option<glam::DQuat> {
        let q = self.quadrotor.as_ref().filter(|_| self.cfg.vehicle.body_fixed_camera());
        q.map(|q| q.state().body.q)
    }

    /// Senses at the true pose and writes the observation from the pose
    /// the policy is told (the estimate, after `dt` more seconds of bias
    /// drift; `None`: the one last told, as after a restore). Returns the
    /// true geometry, which the reward and termination use.
    fn observe(&mut self, dt: Option<f64>) -> Relative {
        let rel = Relative::new(self.ep.pos, self.ep.yaw, self.ep.goal);
        let cam = &self.cfg.camera;
        let view = View { pos: self.ep.pos, yaw: self.ep.yaw, t: self.ep.time };
        // The true risks (the reward's and the telemetry's).
        if let Some(q) = self.body_fixed_camera() {
            self.world.mounted_depth_image(cam, view, q, &mut self.scratch, &mut self.image);
            cam.band_risks_of_image(&self.image, &mut self.risks);
        } else if self.image.is_empty() {
            self.world.band_risks(cam, view, &mut self.scratch, &mut self.risks);
        } else {
            self.world.depth_image(cam, view, &mut self.scratch, &mut self.image);
            cam.band_risks_of_image(&self.image, &mut self.risks);
        }
        let grid = cam.observation != Observation::Bands;
        if grid {
            self.world.cell_minima(cam, view, cam.grid(), &mut self.scratch, &mut self.cells);
            cam.grid_features(&self.cells, &mut self.features);
        }
        let Some(p) = &mut self.perturber else {
            let visual = if grid { &self.features } else { &self.risks };
            write_state(&self.cfg.task, visual, &rel, self.ep.d0, self.ep.cmd.v_xy, self.ep.cmd.v_z, &mut self.obs);
            return rel;
        };
        // What the policy is told: the camera's errors, its latency, the estimate.
        let (told, risks) = match dt {
            Some(dt) => {
                let (pos, yaw) = p.estimate(self.ep.pos, self.ep.yaw, dt);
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
                (Relative::new(pos, yaw, self.ep.goal), risks)
            }
            None => {
                let (pos, yaw) = p.told();
                (Relative::new(pos, yaw, self.ep.goal), p.told_risks())
            }
        };
        // A grid sees the truth (the camera's errors are refused with it, `ScenarioConfig::validate`).
        let visual = if grid { &self.features } else { risks };
        write_state(&self.cfg.task, visual, &told, self.ep.d0, self.ep.cmd.v_xy, self.ep.cmd.v_z, &mut self.obs);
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
        self.ep = Episode::begin(&self.world, &self.cfg, &mut self.rng, &mut self.scratch);
        if let Some(q) = &mut self.quadrotor {
            if let Some(s) = seed {
                q.reseed(perturber::stream(s, perturber::VEHICLE_STREAM));
            }
            let factors = q.draw_factors(self.cfg.vehicle.airframe_ranges.as_ref());
            q.reset(self.ep.pos, self.ep.yaw, factors);
            if let Some(pilot) = &mut self.pilot {
                self.pilot_error = pilot.begin(&q.state().body, q.airframe()).err();
            }
        }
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
        if self.ep.outcome != Outcome::Running {
            return Err(ActionError::EpisodeOver(self.ep.outcome.as_str()));
        }
        if let Some(e) = self.pilot_error.take() {
            return Err(ActionError::Simulator(e.to_string()));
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
                self.ep.cmd = command;
                task.dt
            }
            Some(p) => {
                let dt = p.period(task.dt);
                if self.quadrotor.is_none() {
                    self.ep.cmd = p.fly(self.ep.cmd, command, dt);
                }
                dt
            }
        };
        let (p0, t0) = (self.ep.pos, self.ep.time);
        let (clearance, inside) = if self.quadrotor.is_some() {
            self.fly_quadrotor(command, dt).map_err(|e| ActionError::Simulator(e.to_string()))?
        } else {
            let (mut pos, yaw) = dynamics::integrate(self.ep.pos, self.ep.yaw, self.ep.cmd, dt);
            if let Some(p) = &mut self.perturber {
                pos += p.wind(dt) * dt;
            }
            let flight = Flight { p0, p1: pos, t0, dt };
            self.ep.pos = pos;
            self.ep.yaw = yaw;
            let clearance = self.world.clearance_during(&flight, task.crash_distance, &mut self.scratch);
            (clearance, self.world.scene.workspace.contains(pos, task.mode == Mode::ThreeD))
        };
        self.ep.steps += 1;
        self.ep.time += dt;

        let rel = self.observe(Some(dt));
        let task = &self.cfg.task;
        let measured = Measured {
            rel,
            max_risk: self.risks.iter().copied().fold(0.0, f64::max),
            cross_track: cross_track(self.world.scene.start, self.ep.goal, self.ep.pos),
            v_z: self.ep.cmd.v_z,
            omega: self.ep.cmd.omega,
            clearance,
            inside,
        };
        let (terms, outcome) = score(task, self.cfg.camera.range, self.ep.d0, self.ep.d_prev, &measured, self.ep.steps);
        self.ep.d_prev = rel.d_xy;
        self.ep.outcome = outcome;
        Ok(Step { terms, terminated: outcome.terminated(), truncated: outcome.truncated(), outcome })
    }

    fn observation(&self) -> &[f32] {
        &self.obs
    }

    fn telemetry(&self) -> Option<Telemetry> {
        let body = self.quadrotor.as_ref().map(Quadrotor::telemetry);
        Some(Telemetry { body, ..self.ep.telemetry(&self.risks, self.world.scene.start) })
    }

    fn depth_image(&self) -> Option<DepthImage> {
        let cam = &self.cfg.camera;
        let mut depth = vec![0.0; cam.width * cam.height];
        let view = View { pos: self.ep.pos, yaw: self.ep.yaw, t: self.ep.time };
        match self.body_fixed_camera() {
            Some(q) => self.world.mounted_depth_image(cam, view, q, &mut Scratch::default(), &mut depth),
            None => self.world.depth_image(cam, view, &mut Scratch::default(), &mut depth),
        }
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
        self.ep.top_view(&self.world, self.cfg.task.accept_radius, width, height)
    }
}
