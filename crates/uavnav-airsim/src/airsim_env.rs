//! The paper's navigation task (Section 3) flown in a running AirSim
//! server: the `airsim` env backend. A scenario with an `[airsim]` table
//! (`uavnav_sim::remote`) builds these instead of `UavEnv`. The task is the
//! same code — the command of Eq. 36, the state of Eq. 9/13, the reward and
//! termination (`task::score`), the goal draw — and the world is the
//! server's: the vehicle's pose, the depth image (band risks of Eq. 7) and
//! collisions come over AirSim's RPC.
//!
//! The envs of one scenario share one vehicle in turn (a run's training and
//! evaluation envs): an env that finds the vehicle last flown by another
//! puts it back at its own pose first. A snapshot restores the episode's
//! state and teleports the vehicle there; exact resume is not promised, as
//! the remote simulator's own state is not ours to save.

use crate::client::{Client, ClientError};
use crate::frames::{from_ned, to_ned, yaw_of, yaw_quaternion};
use crate::types::{image_type, CollisionInfo, ImageRequest, Pose, YawMode};
use glam::DVec3;
use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;
use rmpv::Value;
use std::sync::{Arc, Mutex};
use std::time::Duration;
use uavnav_sim::dynamics::{self, Command};
use uavnav_sim::env::{clip_action, ActionError, DepthImage, Env, EnvSnapshot, EnvSpec, Outcome, Step, Telemetry};
use uavnav_sim::episode::Episode;
use uavnav_sim::geometry::query::ground_distance;
use uavnav_sim::remote::{AirSimServer, DepthEncoding, RemoteMotion};
use uavnav_sim::render::Image;
use uavnav_sim::scenario::{ScenarioConfig, ScenarioError};
use uavnav_sim::snapshot::SnapshotError;
use uavnav_sim::start_goal::check_world;
use uavnav_sim::task::score::{cross_track, score, Measured};
use uavnav_sim::task::state::{write_state, Relative};
use uavnav_sim::task::Mode;
use uavnav_sim::uav_env::uav_spec;
use uavnav_sim::world::{Scratch, World};

/// AirSim's `DrivetrainType.MaxDegreeOfFreedom`: yaw as commanded.
const MAX_DEGREE_OF_FREEDOM: i64 = 0;

/// The connection and which env flew the vehicle last.
struct Link {
    client: Client,
    holder: Option<usize>,
}

pub struct AirSimEnv {
    cfg: ScenarioConfig,
    server: AirSimServer,
    spec: EnvSpec,
    /// The declared map: start, goal region, workspace (obstacles if known).
    world: Arc<World>,
    link: Arc<Mutex<Link>>,
    id: usize,
    rng: Xoshiro256PlusPlus,
    scratch: Scratch,
    ep: Episode,
    risks: Vec<f64>,
    /// With a grid or image observation: the image's cell minima (over its
    /// pixels: the server's image is all there is) and their 8-bit levels.
    cells: Vec<f64>,
    features: Vec<f64>,
    obs: Vec<f32>,
    /// The last depth image, planar metres, row-major.
    image: Vec<f64>,
    /// The collision record as the episode (or this env's turn) found it:
    /// AirSim keeps reporting a past collision, which is not a new one.
    stale: Option<CollisionInfo>,
    /// A failure of the server in `reset`/`restore` (which cannot return
    /// one), reported by the next `step`.
    failure: Option<String>,
}

/// `n` envs of a scenario with an `[airsim]` table, on one connection.
pub fn make_envs(cfg: &ScenarioConfig, n: usize) -> Result<Vec<AirSimEnv>, ScenarioError> {
    let Some(server) = cfg.airsim.clone() else {
        return Err(ScenarioError::Invalid {
            origin: cfg.name.clone(),
            field: "airsim".into(),
            value: "absent".into(),
            allowed: "an [airsim] table naming the server".into(),
        });
    };
    let unreachable =
        |e: ClientError| ScenarioError::Parse { origin: format!("[airsim] of {}", cfg.name), message: e.to_string() };
    let mut client =
        Client::connect(&server.host, server.port, Duration::from_secs_f64(server.timeout)).map_err(unreachable)?;
    client.call::<Value>("ping", vec![]).map_err(unreachable)?;
    let world = Arc::new(World::new(cfg.scene(cfg.map.seed)?));
    check_world(cfg, &world)?;
    let link = Arc::new(Mutex::new(Link { client, holder: None }));
    let (w, h) = (cfg.camera.width, cfg.camera.height);
    let cells = if cfg.camera.observation.is_bands() { 0 } else { cfg.camera.grid().0 * cfg.camera.grid().1 };
    let mut envs = Vec::with_capacity(n);
    for id in 0..n {
        let spec = uav_spec(cfg);
        let mut env = AirSimEnv {
            cfg: cfg.clone(),
            server: server.clone(),
            obs: vec![0.0; spec.obs_dim],
            spec,
            world: world.clone(),
            link: link.clone(),
            id,
            rng: Xoshiro256PlusPlus::seed_from_u64(0),
            scratch: Scratch::default(),
            ep: Episode::default(),
            risks: vec![0.0; cfg.camera.bands],
            cells: vec![0.0; cells],
            features: vec![0.0; cells],
            image: vec![0.0; w * h],
            stale: None,
            failure: None,
        };
        env.reset(Some(0));
        if let Some(e) = env.failure.take() {
            return Err(ScenarioError::Parse { origin: format!("[airsim] of {}", cfg.name), message: e });
        }
        envs.push(env);
    }
    Ok(envs)
}

fn call(link: &mut Link, method: &str, params: Vec<Value>) -> Result<Value, ClientError> {
    link.client.call::<Value>(method, params)
}

fn pose_value(pos: DVec3, yaw: f64) -> Value {
    crate::args::record(&Pose { position: to_ned(pos), orientation: yaw_quaternion(yaw) }).unwrap_or(Value::Nil)
}

impl AirSimEnv {
    fn vehicle(&self) -> Value {
        Value::from(self.server.vehicle.as_str())
    }

    /// Places the vehicle at `pos`, `yaw` (`simSetVehiclePose`).
    fn teleport(&self, link: &mut Link, pos: DVec3, yaw: f64, ignore_collision: bool) -> Result<(), ClientError> {
        call(link, "simSetVehiclePose", vec![pose_value(pos, yaw), ignore_collision.into(), self.vehicle()])?;
        Ok(())
    }

    /// The server's collision record now.
    fn collision(&self, link: &mut Link) -> Result<CollisionInfo, ClientError> {
        link.client.call("simGetCollisionInfo", vec![self.vehicle()])
    }

    /// Takes the vehicle from another env: to this env's pose, its
    /// collision record as found.
    fn take_vehicle(&mut self, link: &mut Link) -> Result<(), ClientError> {
        if link.holder != Some(self.id) {
            if self.server.motion == RemoteMotion::Velocity {
                self.teleport(link, self.ep.pos, self.ep.yaw, true)?;
            }
            self.stale = Some(self.collision(link)?);
            link.holder = Some(self.id);
        }
        Ok(())
    }

    /// Reads the vehicle's pose and depth image; writes risks (or cells) and state.
    fn sense(&mut self, link: &mut Link) -> Result<Relative, ClientError> {
        let pose: Pose = link.client.call("simGetVehiclePose", vec![self.vehicle()])?;
        self.ep.pos = from_ned(pose.position);
        self.ep.yaw = yaw_of(pose.orientation);
        self.read_image(link)?;
        let cam = &self.cfg.camera;
        cam.band_risks_of_image(&self.image, &mut self.risks);
        let visual = if cam.observation.is_bands() {
            &self.risks
        } else {
            let (rows, cols) = cam.grid();
            cam.cells_of_image(&self.image, rows, cols, &mut self.cells);
            cam.grid_features(&self.cells, &mut self.features);
            &self.features
        };
        let rel = Relative::new(self.ep.pos, self.ep.yaw, self.ep.goal);
        write_state(&self.cfg.task, visual, &rel, self.ep.d0, self.ep.cmd.v_xy, self.ep.cmd.v_z, &mut self.obs);
        Ok(rel)
    }

    fn read_image(&mut self, link: &mut Link) -> Result<(), ClientError> {
        let cam = &self.cfg.camera;
        let (kind, as_float) = match self.server.image {
            DepthEncoding::Float => (image_type::DEPTH_PLANAR, true),
            DepthEncoding::Vis8 => (image_type::DEPTH_VIS, false),
        };
        let request = ImageRequest {
            camera_name: self.server.camera.clone(),
            image_type: kind,
            pixels_as_float: as_float,
            compress: false,
        };
        let params = vec![Value::Array(vec![crate::args::record(&request).unwrap_or(Value::Nil)]), self.vehicle()];
        let answer: Vec<ImageAnswer> = link.client.call("simGetImages", params)?;
        let bad = |message: String| ClientError::Answer {
            method: "simGetImages".into(),
            answer: format!("{} image(s)", answer.len()),
            message,
        };
        let a = answer.first().ok_or_else(|| bad("no image".into()))?;
        let n = cam.width * cam.height;
        if (a.width, a.height) != (cam.width as i64, cam.height as i64) {
            return Err(bad(format!(
                "the image is {}×{}, the scenario's camera {}×{} (set the server's capture size or [camera])",
                a.width, a.height, cam.width, cam.height
            )));
        }
        if as_float {
            if a.image_data_float.len() != n {
                return Err(bad(format!("{} floats for {n} pixels", a.image_data_float.len())));
            }
            for (d, &x) in self.image.iter_mut().zip(&a.image_data_float) {
                *d = x as f64;
            }
        } else {
            let bytes = &a.image_data_uint8;
            if bytes.is_empty() || bytes.len() % n != 0 {
                return Err(bad(format!("{} bytes for {n} pixels", bytes.len())));
            }
            // DepthVis: 255 at the camera's range; the first channel of each pixel.
            let channels = bytes.len() / n;
            for (i, d) in self.image.iter_mut().enumerate() {
                *d = cam.range * bytes[i * channels] as f64 / 255.0;
            }
        }
        Ok(())
    }

    fn try_reset(&mut self) -> Result<(), ClientError> {
        let shared = self.link.clone();
        let link = &mut *shared.lock().unwrap_or_else(|e| e.into_inner());
        if self.server.motion == RemoteMotion::Velocity {
            call(link, "simPause", vec![true.into()])?;
        }
        call(link, "enableApiControl", vec![true.into(), self.vehicle()])?;
        call(link, "armDisarm", vec![true.into(), self.vehicle()])?;
        self.place(link)
    }

    /// Puts the vehicle at the episode's pose and takes it: the collision
    /// record as found, the observation there.
    fn place(&mut self, link: &mut Link) -> Result<(), ClientError> {
        self.teleport(link, self.ep.pos, self.ep.yaw, true)?;
        self.stale = Some(self.collision(link)?);
        link.holder = Some(self.id);
        self.sense(link).map(|_| ())
    }

    fn try_step(&mut self, command: Command) -> Result<Step, ClientError> {
        let shared = self.link.clone();
        let link = &mut *shared.lock().unwrap_or_else(|e| e.into_inner());
        self.take_vehicle(link)?;
        let task = &self.cfg.task;
        let dt = task.dt;
        self.ep.cmd = command;
        match self.server.motion {
            RemoteMotion::Teleport => {
                let (pos, yaw) = dynamics::integrate(self.ep.pos, self.ep.yaw, command, dt);
                self.teleport(link, pos, yaw, false)?;
            }
            RemoteMotion::Velocity => {
                // Body frame (forward, right, down); AirSim's yaw rate is clockwise, deg/s.
                let yaw_mode = YawMode { is_rate: true, yaw_or_rate: -command.omega.to_degrees() };
                let mv = link.client.send(
                    "moveByVelocityBodyFrame",
                    vec![
                        command.v_xy.into(),
                        0.0.into(),
                        (-command.v_z).into(),
                        dt.into(),
                        MAX_DEGREE_OF_FREEDOM.into(),
                        crate::args::record(&yaw_mode).unwrap_or(Value::Nil),
                        self.vehicle(),
                    ],
                )?;
                call(link, "simContinueForTime", vec![dt.into()])?;
                link.client.wait(mv)?;
                // AirSim continues in the background: wait until it has paused
                // again, no longer than an answer may take.
                let deadline = std::time::Instant::now() + Duration::from_secs_f64(self.server.timeout);
                while !link.client.call::<bool>("simIsPaused", vec![])? {
                    if std::time::Instant::now() > deadline {
                        return Err(ClientError::Call {
                            method: "simContinueForTime".into(),
                            message: format!("the server had not paused again after {} s", self.server.timeout),
                        });
                    }
                    std::thread::sleep(Duration::from_millis(1));
                }
            }
        }
        self.ep.steps += 1;
        self.ep.time += dt;
        let info = self.collision(link)?;
        let collided = info.has_collided && self.stale.as_ref() != Some(&info);
        let rel = self.sense(link)?;
        let task = &self.cfg.task;
        let measured = Measured {
            rel,
            max_risk: self.risks.iter().copied().fold(0.0, f64::max),
            cross_track: cross_track(self.world.scene.start, self.ep.goal, self.ep.pos),
            v_z: self.ep.cmd.v_z,
            omega: self.ep.cmd.omega,
            // The server's collisions; the ground is our declared plane z = 0.
            clearance: if collided { 0.0 } else { ground_distance(self.ep.pos) },
            inside: self.world.scene.workspace.contains(self.ep.pos, task.mode == Mode::ThreeD),
        };
        let (terms, outcome) = score(task, self.cfg.camera.range, self.ep.d0, self.ep.d_prev, &measured, self.ep.steps);
        self.ep.d_prev = rel.d_xy;
        self.ep.outcome = outcome;
        Ok(Step { terms, terminated: outcome.terminated(), truncated: outcome.truncated(), outcome })
    }
}

/// The fields of AirSim's `ImageResponse` this env reads.
#[derive(serde::Deserialize)]
struct ImageAnswer {
    #[serde(default, with = "serde_bytes")]
    image_data_uint8: Vec<u8>,
    #[serde(default)]
    image_data_float: Vec<f32>,
    width: i64,
    height: i64,
}

impl Env for AirSimEnv {
    fn spec(&self) -> &EnvSpec {
        &self.spec
    }

    fn reset(&mut self, seed: Option<u64>) -> &[f32] {
        if let Some(s) = seed {
            self.rng = Xoshiro256PlusPlus::seed_from_u64(s);
        }
        self.ep = Episode::begin(&self.world, &self.cfg, &mut self.rng, &mut self.scratch);
        self.failure = self.try_reset().err().map(|e| e.to_string());
        &self.obs
    }

    fn step(&mut self, action: &[f32]) -> Result<Step, ActionError> {
        if let Some(e) = self.failure.take() {
            return Err(ActionError::Simulator(e));
        }
        if self.ep.outcome != Outcome::Running {
            return Err(ActionError::EpisodeOver(self.ep.outcome.as_str()));
        }
        let n = self.spec.act_dim;
        let a = clip_action(action, n)?;
        let command = dynamics::command(&self.cfg.task, &a[..n]);
        self.try_step(command).map_err(|e| ActionError::Simulator(e.to_string()))
    }

    fn observation(&self) -> &[f32] {
        &self.obs
    }

    fn telemetry(&self) -> Option<Telemetry> {
        Some(self.ep.telemetry(&self.risks, self.world.scene.start))
    }

    fn depth_image(&self) -> Option<DepthImage> {
        let cam = &self.cfg.camera;
        Some(DepthImage { width: cam.width, height: cam.height, depth: self.image.clone() })
    }

    fn scene(&self) -> Option<&uavnav_sim::scene::Scene> {
        Some(&self.world.scene)
    }

    fn snapshot(&self) -> EnvSnapshot {
        EnvSnapshot::Uav(self.ep.snapshot(self.rng.clone()))
    }

    fn restore(&mut self, state: &EnvSnapshot) -> Result<(), SnapshotError> {
        let EnvSnapshot::Uav(s) = state else {
            return Err(SnapshotError { saved: state.kind(), env: "UAV" });
        };
        self.rng = s.rng.clone();
        self.ep = Episode::of_snapshot(s);
        let shared = self.link.clone();
        let link = &mut *shared.lock().unwrap_or_else(|e| e.into_inner());
        self.failure = self.place(link).err().map(|e| e.to_string());
        Ok(())
    }

    fn render(&self, width: usize, height: usize) -> Image {
        self.ep.top_view(&self.world, self.cfg.task.accept_radius, width, height)
    }
}
