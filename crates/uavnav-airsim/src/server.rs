//! The AirSim calls over our simulator, and the TCP server that answers
//! them (one thread per connection, one shared simulation).
//!
//! Time: unpaused, the clock runs as fast as the client asks: a `move*`
//! call runs its command to its end in simulated time, then answers (so
//! `.join()` returns once the duration has passed in simulated time, at
//! once in wall time). Paused (`simPause(True)`), the world advances only
//! through `simContinueForTime`; a `move*` call is accepted and answers when
//! the continued time has run it out (or a newer command replaced it).

use crate::args::{arg, arg_or, duration, finite, positive, record};
use crate::frames::{from_ned, to_ned, yaw_of, yaw_quaternion};
use crate::images;
use crate::limits::{self, Limits};
use crate::rpc::{self, Incoming};
use crate::types::*;
use crate::vehicle::{nanos, Heading, Motion, Vehicle, TAKEOFF_ALTITUDE, TAKEOFF_SPEED};
use glam::{DVec2, DVec3};
use rmpv::Value;
use std::io::{BufReader, BufWriter};
use std::net::{TcpListener, TcpStream};
use std::sync::{Arc, Mutex};
use uavnav_sim::sensor::DepthCamera;
use uavnav_sim::{ScenarioConfig, ScenarioError};

/// The AirSim API version the server reports (`getServerVersion`) and
/// requires of clients: 1, as AirSim 1.8.1's.
pub const API_VERSION: i64 = 1;

/// The camera names AirSim multirotors have; all are our one forward camera.
pub const CAMERAS: [&str; 6] = ["0", "front_center", "1", "front_right", "2", "front_left"];

type Writer = Arc<Mutex<BufWriter<TcpStream>>>;

/// A `move*` call waiting for its command to end (paused mode).
struct Pending {
    out: Writer,
    msgid: u32,
    command: u64,
}

pub struct Sim {
    pub vehicle: Vehicle,
    pub camera: DepthCamera,
    paused: bool,
    api_control: bool,
    armed: bool,
    pending: Vec<Pending>,
    depth: Vec<f64>,
    limits: Limits,
}

/// What a call gives back: an answer now, or later when a command ends.
enum Answer {
    Now(Value),
    When(u64),
}

impl Sim {
    pub fn new(vehicle: Vehicle, camera: DepthCamera) -> Self {
        let (pending, depth, limits) = (Vec::new(), Vec::new(), Limits::default());
        Sim { vehicle, camera, paused: false, api_control: false, armed: false, pending, depth, limits }
    }

    /// The same, answering within `limits` (`limits.rs`).
    pub fn with_limits(self, limits: Limits) -> Self {
        Sim { limits, ..self }
    }

    /// The vehicle at the start of a scenario's map (of `seed`, or its own).
    pub fn of_scenario(cfg: &ScenarioConfig, seed: Option<u64>) -> Result<Self, ScenarioError> {
        let scene = cfg.scene(seed.unwrap_or(cfg.map.seed))?;
        let (start, yaw) = (scene.start, scene.start_yaw);
        let world = uavnav_sim::World::new(scene);
        let vehicle = Vehicle::new(world, start, yaw, cfg.task.crash_distance, cfg.task.yaw_rate_max_deg.to_radians());
        Ok(Sim::new(vehicle, cfg.camera))
    }

    /// One call by name with its msgpack arguments; one with a number that
    /// is not finite anywhere in them is refused before it is looked at.
    fn call(&mut self, method: &str, p: &[Value]) -> Result<Answer, String> {
        if let Some((at, x)) = limits::non_finite(p) {
            return Err(format!("{method}: {at} = {x} is not allowed: every number must be finite"));
        }
        let now = |v: Value| Ok(Answer::Now(v));
        let v = &mut self.vehicle;
        match method {
            "ping" => now(true.into()),
            "getServerVersion" | "getMinRequiredClientVersion" => now(API_VERSION.into()),
            "enableApiControl" => {
                self.api_control = arg(p, 0)?;
                now(Value::Nil)
            }
            "isApiControlEnabled" => now(self.api_control.into()),
            "armDisarm" => {
                self.armed = arg(p, 0)?;
                now(true.into())
            }
            "reset" => {
                v.reset();
                self.armed = false;
                self.api_control = false;
                now(Value::Nil)
            }
            "simPause" => {
                self.paused = arg(p, 0)?;
                now(Value::Nil)
            }
            "simIsPaused" => now(self.paused.into()),
            "simContinueForTime" => {
                let dt: f64 = arg(p, 0)?;
                if finite("seconds", dt)? > limits::MAX_SECONDS {
                    return Err(format!(
                        "simContinueForTime: seconds = {dt} is not allowed: one call runs at most {} s",
                        limits::MAX_SECONDS
                    ));
                }
                v.advance(dt);
                now(Value::Nil)
            }
            "simGetVehiclePose" => value(&pose(v.pos, v.yaw)),
            "simSetVehiclePose" => {
                let target: Pose = arg(p, 0)?;
                let ignore: bool = arg(p, 1)?;
                v.set_pose(from_ned(target.position), yaw_of(target.orientation), ignore);
                now(Value::Nil)
            }
            "simGetCollisionInfo" => value(&v.collision),
            "simGetGroundTruthKinematics" => value(&kinematics(v)),
            "getMultirotorState" => value(&MultirotorState {
                collision: v.collision.clone(),
                kinematics_estimated: kinematics(v),
                timestamp: nanos(v.t),
                landed_state: if v.landed { LANDED } else { FLYING },
                ready: true,
                can_arm: true,
                ..MultirotorState::default()
            }),
            "moveByVelocity" | "moveByVelocityBodyFrame" => {
                let (vx, vy, vz, dur): (f64, f64, f64, f64) = (arg(p, 0)?, arg(p, 1)?, arg(p, 2)?, arg(p, 3)?);
                let heading =
                    Heading::of_airsim(arg_or(p, 4, 0)?, arg_or(p, 5, YawMode { is_rate: true, yaw_or_rate: 0.0 })?);
                let until = v.t + duration(dur)?;
                // NED (north, east, down) world or AirSim body (forward, right, down) → ours.
                let vel = DVec3::new(vx, -vy, -vz);
                Ok(Answer::When(v.command(if method == "moveByVelocity" {
                    Motion::Velocity { v: vel, heading, until }
                } else {
                    Motion::BodyVelocity { v: vel, heading, until }
                })))
            }
            "moveByVelocityZ" => {
                let (vx, vy, z, dur): (f64, f64, f64, f64) = (arg(p, 0)?, arg(p, 1)?, arg(p, 2)?, arg(p, 3)?);
                let heading =
                    Heading::of_airsim(arg_or(p, 4, 0)?, arg_or(p, 5, YawMode { is_rate: true, yaw_or_rate: 0.0 })?);
                let until = v.t + duration(dur)?;
                Ok(Answer::When(v.command(Motion::VelocityZ { v: DVec2::new(vx, -vy), z: -z, heading, until })))
            }
            "moveToZ" => {
                let (z, speed): (f64, f64) = (arg(p, 0)?, arg(p, 1)?);
                let timeout = duration(arg_or(p, 2, 3e38)?)?;
                let target = DVec3::new(v.pos.x, v.pos.y, -z);
                let heading = Heading::Rate(0.0);
                Ok(Answer::When(v.command(Motion::ToPosition {
                    target,
                    speed: positive("velocity", speed)?,
                    heading,
                    until: v.t + timeout,
                })))
            }
            "moveToPosition" => {
                let (x, y, z, speed): (f64, f64, f64, f64) = (arg(p, 0)?, arg(p, 1)?, arg(p, 2)?, arg(p, 3)?);
                let timeout = duration(arg_or(p, 4, 3e38)?)?;
                let heading =
                    Heading::of_airsim(arg_or(p, 5, 0)?, arg_or(p, 6, YawMode { is_rate: true, yaw_or_rate: 0.0 })?);
                let target = from_ned(Vector3r { x_val: x, y_val: y, z_val: z });
                Ok(Answer::When(v.command(Motion::ToPosition {
                    target,
                    speed: positive("velocity", speed)?,
                    heading,
                    until: v.t + timeout,
                })))
            }
            "takeoff" | "land" => {
                let timeout = duration(arg_or(p, 0, 20.0)?)?;
                let z = if method == "takeoff" { TAKEOFF_ALTITUDE } else { 0.0 };
                let target = DVec3::new(v.pos.x, v.pos.y, z);
                let m = Motion::ToPosition {
                    target,
                    speed: TAKEOFF_SPEED,
                    heading: Heading::Rate(0.0),
                    until: v.t + timeout,
                };
                Ok(Answer::When(v.command(m)))
            }
            "hover" => {
                v.command(Motion::Hover);
                now(true.into())
            }
            "simGetImages" => {
                let asked = p.first().and_then(Value::as_array).map_or(0, Vec::len);
                if asked > self.limits.max_images {
                    return Err(format!(
                        "simGetImages: {asked} images in one call is more than the limit, {} (--max-images)",
                        self.limits.max_images
                    ));
                }
                let requests: Vec<ImageRequest> = arg(p, 0)?;
                let responses: Result<Vec<Value>, String> =
                    requests.iter().map(|r| self.image(r).and_then(ImageResponse::into_value)).collect();
                now(Value::Array(responses?))
            }
            "simGetCameraInfo" => {
                camera_name(&arg::<String>(p, 0)?)?;
                value(&CameraInfo {
                    pose: pose(v.pos, v.yaw),
                    fov: self.camera.hfov_deg,
                    proj_mat: ProjectionMatrix::default(),
                })
            }
            "simSetCameraFov" => {
                camera_name(&arg::<String>(p, 0)?)?;
                let fov: f64 = arg(p, 1)?;
                if !(fov > 0.0 && fov < 180.0) {
                    return Err(format!(
                        "simSetCameraFov: fov_degrees = {fov} is not allowed: expected a number in (0, 180)"
                    ));
                }
                self.camera.hfov_deg = fov;
                now(Value::Nil)
            }
            "simPrintLogMessage" => {
                let (msg, param): (String, String) = (arg(p, 0)?, arg_or(p, 1, String::new())?);
                let line: String = format!("{msg}{param}").chars().take(500).collect();
                eprintln!("airsim log: {line}");
                now(Value::Nil)
            }
            "simListSceneObjects" => {
                let names: Vec<Value> = (0..v.world().scene.obstacles.len()).map(|i| object_name(i).into()).collect();
                now(Value::Array(names))
            }
            "simGetObjectPose" => {
                let name: String = arg(p, 0)?;
                let at = name.strip_prefix("obstacle_").and_then(|i| i.parse::<usize>().ok());
                match at.and_then(|i| v.world().scene.obstacles.get(i)) {
                    Some(o) => value(&pose(centre(o), 0.0)),
                    // AirSim answers an unknown object with a NaN pose.
                    None => value(&Pose {
                        position: Vector3r { x_val: f64::NAN, y_val: f64::NAN, z_val: f64::NAN },
                        orientation: Quaternionr { w_val: f64::NAN, x_val: f64::NAN, y_val: f64::NAN, z_val: f64::NAN },
                    }),
                }
            }
            _ => Err(format!("rpc::server: client attempted to call nonexistent function '{method}'")),
        }
    }

    fn image(&mut self, r: &ImageRequest) -> Result<ImageResponse, String> {
        camera_name(&r.camera_name)?;
        images::render(&mut self.vehicle, &self.camera, r, &mut self.depth)
    }

    /// Answers the `move*` calls whose commands have ended.
    fn flush(&mut self) {
        let vehicle = &self.vehicle;
        self.pending.retain(|p| {
            if !vehicle.is_finished(p.command) {
                return true;
            }
            let mut out = p.out.lock().unwrap_or_else(|e| e.into_inner());
            let _ = rpc::respond(&mut *out, p.msgid, Ok(true.into()));
            false
        });
    }
}

fn pose(pos: DVec3, yaw: f64) -> Pose {
    Pose { position: to_ned(pos), orientation: yaw_quaternion(yaw) }
}

fn kinematics(v: &Vehicle) -> KinematicsState {
    KinematicsState {
        position: to_ned(v.pos),
        orientation: yaw_quaternion(v.yaw),
        linear_velocity: to_ned(v.vel),
        angular_velocity: Vector3r { x_val: 0.0, y_val: 0.0, z_val: -v.yaw_rate },
        ..KinematicsState::default()
    }
}

fn centre(o: &uavnav_sim::geometry::Primitive) -> DVec3 {
    use uavnav_sim::geometry::Primitive;
    match o {
        Primitive::Box(b) => b.center,
        Primitive::Cylinder(c) => c.center.extend(0.5 * (c.z_min + c.z_max)),
        Primitive::Sphere(s) => s.center,
    }
}

/// The names `simListSceneObjects` lists: `obstacle_I`, I the scene file's index.
pub fn object_name(i: usize) -> String {
    format!("obstacle_{i}")
}

fn camera_name(name: &str) -> Result<(), String> {
    if name.is_empty() || CAMERAS.contains(&name) {
        Ok(())
    } else {
        Err(format!("camera name `{name}` is not allowed: expected one of {}", CAMERAS.join(", ")))
    }
}

fn value<T: serde::Serialize>(x: &T) -> Result<Answer, String> {
    record(x).map(Answer::Now)
}

/// Serves one connection until it closes (or sends what is not a message,
/// or one past the size limit: that ends this connection only).
fn serve(sim: &Mutex<Sim>, stream: TcpStream) -> Result<(), rpc::RpcError> {
    let _ = stream.set_nodelay(true);
    let max_bytes = sim.lock().unwrap_or_else(|e| e.into_inner()).limits.max_request_bytes;
    let mut input = BufReader::new(stream.try_clone()?);
    let out: Writer = Arc::new(Mutex::new(BufWriter::new(stream)));
    loop {
        let (msgid, method, params) = match rpc::read_at_most(&mut input, max_bytes)? {
            Incoming::Request { msgid, method, params } => (Some(msgid), method, params),
            Incoming::Notification { method, params } => (None, method, params),
            // A client does not answer the server; nothing to do with it.
            Incoming::Response { .. } => continue,
        };
        let mut s = sim.lock().unwrap_or_else(|e| e.into_inner());
        let answer = s.call(&method, &params);
        let reply = match (answer, msgid) {
            (Ok(Answer::When(id)), Some(msgid)) if s.paused => {
                s.pending.push(Pending { out: out.clone(), msgid, command: id });
                None
            }
            (Ok(Answer::When(id)), m) => {
                s.vehicle.run_command(id);
                m.map(|m| (m, Ok(true.into())))
            }
            (Ok(Answer::Now(v)), m) => m.map(|m| (m, Ok(v))),
            (Err(e), m) => m.map(|m| (m, Err(e))),
        };
        s.flush();
        drop(s);
        if let Some((msgid, outcome)) = reply {
            rpc::respond(&mut *out.lock().unwrap_or_else(|e| e.into_inner()), msgid, outcome)?;
        }
    }
}

/// Accepts connections on `listener` forever, each on its own thread.
pub fn run(listener: TcpListener, sim: Sim) -> std::io::Result<()> {
    let sim = Arc::new(Mutex::new(sim));
    for stream in listener.incoming() {
        let stream = stream?;
        let sim = sim.clone();
        std::thread::spawn(move || match serve(&sim, stream) {
            Ok(()) | Err(rpc::RpcError::Closed) => {}
            Err(e) => eprintln!("airsim-server: connection ended: {e}"),
        });
    }
    Ok(())
}
