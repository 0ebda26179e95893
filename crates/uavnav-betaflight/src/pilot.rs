//! Betaflight as the flight controller (`vehicle = "betaflight"`): our
//! velocity loop (`controller.rs`, stages 1–2, at its 100 Hz, v_xy along
//! the heading the body has) turns the policy's command into a thrust
//! vector, and that into RC sticks for
//! Betaflight's ANGLE mode — roll and pitch angles, a yaw rate, a throttle;
//! its firmware does the rest (gyro filtering, angle and rate PIDs, mixer,
//! motor outputs), and our motors turn its outputs into rotor speeds.
//!
//! The sticks, as the CLI below configures them: roll and pitch
//! ±`angle_limit` (the airframe's tilt limit) at full deflection, yaw
//! ±200 °/s linear (ACTUAL rates, no expo) carrying the policy's ω,
//! throttle linear from `min_check` (the motors at idle) to full. The ESC
//! model: output u ∈ [0, 1] commands ω = u·ω_max. (docs/vehicles.md,
//! "Betaflight in the loop".)

use crate::msp::Status;
use crate::packets::CHANNELS;
use crate::sitl::Sitl;
use crate::slot::Slot;
use glam::DVec3;
use std::path::PathBuf;
use std::time::Duration;
use uavnav_sim::dynamics::Command;
use uavnav_sim::vehicle::airframe::Airframe;
use uavnav_sim::vehicle::controller::{Controller, Schedule};
use uavnav_sim::vehicle::pilot::{Pilot, PilotError, Sensed};
use uavnav_sim::vehicle::rigid_body::Body;

/// Betaflight's PID loop: its virtual gyro samples at 8 kHz and
/// `pid_process_denom = 8` runs the PID at 1 kHz, one loop per state
/// packet, so the physics runs at 1 kHz.
pub const PHYSICS_HZ: f64 = uavnav_sim::vehicle::BETAFLIGHT_PHYSICS_HZ;
/// Full yaw stick, rad/s.
const YAW_RATE_MAX: f64 = 200.0 * std::f64::consts::PI / 180.0;
/// Betaflight's default `min_check`, µs: its throttle is 0 up to it and
/// linear from it to 2000 (`fc/rc.c`).
const MINCHECK: f64 = 1050.0;
/// Betaflight's default `motor_idle` (5.5 %): the output at zero throttle.
const IDLE: f64 = 0.055;
/// How long arming may take once the switch is on, sim time.
const ARMED_WITHIN: Duration = Duration::from_secs(2);
/// How long after boot arming may stay held off, sim time (see `boot`).
const READY_WITHIN: Duration = Duration::from_secs(30);
/// How long the throttle rests at hover after arming, sim time.
const HOVER_SETTLE: Duration = Duration::from_millis(500);
/// Answered state packets after boot before anything is said on UART1.
const RUNNING: usize = 100;
/// Boots tried before a SITL that never answers is an error.
const BOOT_TRIES: usize = 3;
/// How long a state packet at rest waits for its answer.
const RESTING: Duration = Duration::from_millis(2);
/// The accelerometer at rest: +g up.
const G_UP: DVec3 = DVec3::new(0.0, 0.0, 9.81);

/// The CLI that sets Betaflight up for us: ARM on AUX1 and ANGLE on AUX2
/// (1700–2100 µs), the PID at 1 kHz, the stick ranges above, arming at
/// any attitude and with no grace time after power-on.
fn setup(a: &Airframe) -> Vec<String> {
    vec![
        "aux 0 0 0 1700 2100 0 0".into(),
        "aux 1 1 1 1700 2100 0 0".into(),
        "set pid_process_denom = 8".into(),
        format!("set angle_limit = {}", a.gains.tilt_max_deg.round() as i64),
        // ANGLE mode reads its angle through the acro rate curve (angle =
        // angle_limit × rate(stick) / rate(1), `pidLevel`): ACTUAL rates
        // with the centre sensitivity equal to the maximum make it linear
        // (the defaults, 70 and 670 °/s, give a tenth of the angle for a
        // small stick).
        "set roll_rc_rate = 67".into(),
        "set pitch_rc_rate = 67".into(),
        "set roll_expo = 0".into(),
        "set pitch_expo = 0".into(),
        "set yaw_rc_rate = 20".into(),
        "set yaw_srate = 20".into(),
        "set yaw_expo = 0".into(),
        "set small_angle = 180".into(),
        "set pwr_on_arm_grace = 0".into(),
    ]
}

/// Channel value of a stick deflection in [−1, 1].
fn stick(x: f64) -> u16 {
    (1500.0 + 500.0 * x.clamp(-1.0, 1.0)).round() as u16
}

#[derive(Debug)]
pub struct Betaflight {
    binary: PathBuf,
    /// The SITL's working directory: its eeprom.bin, its log.
    dir: tempfile::TempDir,
    sitl: Option<Sitl>,
    /// Our velocity loop; the model airframe.
    controller: Controller,
    model: Option<Airframe>,
    /// Held while this pilot lives (dropped last, after the SITL).
    _slot: Slot,
}

impl Betaflight {
    pub fn new(binary: PathBuf) -> Result<Betaflight, PilotError> {
        let dir = tempfile::tempdir().map_err(|e| PilotError(format!("Betaflight SITL: working directory: {e}")))?;
        let slot = Slot::take()?;
        Ok(Betaflight { binary, dir, sitl: None, controller: Controller::default(), model: None, _slot: slot })
    }

    /// `steps` state packets of `body` at rest with `channels` (answered
    /// or not: at rest the motors do not matter), then its status, asked
    /// while the rest goes on.
    fn rest(&mut self, body: &Body, channels: &[u16; CHANNELS], steps: usize) -> Result<Status, PilotError> {
        let sitl = self.sitl.as_mut().ok_or_else(|| PilotError("Betaflight: not started".into()))?;
        let mut idle = |s: &mut Sitl| s.exchange(body, G_UP, channels, RESTING).map(|_| ());
        for _ in 0..steps {
            idle(sitl)?;
        }
        sitl.status(&mut idle)
    }

    /// The sticks that fly thrust vector `f` from `body` at yaw rate
    /// `omega`. Yaw is a rate in ANGLE mode, the policy's command (Eq. 16)
    /// as it stands: closing a heading loop of ours around Betaflight's
    /// slow yaw on the s500 oscillates (±0.1 rad, tried), and the policy
    /// corrects its heading itself, as it does in AirSim.
    fn sticks(a: &Airframe, body: &Body, f: DVec3, omega: f64) -> [u16; CHANNELS] {
        let psi = body.yaw();
        let (x_h, y_h) = (DVec3::new(psi.cos(), psi.sin(), 0.0), DVec3::new(-psi.sin(), psi.cos(), 0.0));
        let z = f.normalize();
        let limit = a.gains.tilt_max_deg.to_radians();
        // Pitch forward (nose down) accelerates along x_h; roll right along −y_h.
        let pitch = z.dot(x_h).atan2(z.z);
        let roll = (-z.dot(y_h)).atan2(z.z);
        let thrust = f.dot(body.q * DVec3::Z).max(0.0);
        let u = (thrust / (4.0 * a.motor.k_f)).sqrt() / a.motor.omega_max;
        let throttle = ((u - IDLE) / (1.0 - IDLE)).clamp(0.0, 1.0);
        let mut ch = [1500u16; CHANNELS];
        ch[0] = stick(roll / limit);
        ch[1] = stick(pitch / limit);
        ch[2] = (MINCHECK + (2000.0 - MINCHECK) * throttle).round() as u16;
        // Right yaw stick turns clockwise from above: −ω in ENU.
        ch[3] = stick(-omega / YAW_RATE_MAX);
        (ch[4], ch[5]) = (2000, 2000);
        ch
    }
}

impl Betaflight {
    /// Starts the SITL, configures it (`save` makes it exit), boots it on
    /// that configuration and streams the vehicle at rest, switch off,
    /// until nothing holds arming off: after boot its receiver's failsafe
    /// recovery, the power-on grace and the gyro calibration do, for about
    /// 8 s of sim time.
    fn boot(&mut self, rest: &Body, a: &Airframe, ch: &[u16; CHANNELS]) -> Result<(), PilotError> {
        let first = self.start_running(rest, ch)?;
        first.configure(&setup(a), |s| s.exchange(rest, G_UP, ch, RESTING).map(|_| ()))?;
        self.sitl = Some(self.start_running(rest, ch)?);
        let poll = (0.1 * PHYSICS_HZ) as usize;
        let mut status = self.rest(rest, ch, poll)?;
        for _ in 0..(READY_WITHIN.as_secs_f64() / 0.1) as usize {
            if status.may_arm() {
                return Ok(());
            }
            status = self.rest(rest, ch, poll)?;
        }
        Err(PilotError(format!(
            "Betaflight SITL: arming still held off after {READY_WITHIN:?} of sim time at rest: {}",
            status.reasons()
        )))
    }
}

impl Betaflight {
    /// A SITL whose main loop answers. On a loaded machine one boot in a
    /// few dozen never answers its state packets (seen in CI and beside a
    /// study; its log shows nothing wrong): it is killed and started again,
    /// up to `BOOT_TRIES` times.
    fn start_running(&self, rest: &Body, ch: &[u16; CHANNELS]) -> Result<Sitl, PilotError> {
        let mut last = None;
        for _ in 0..BOOT_TRIES {
            let mut sitl = Sitl::start(&self.binary, self.dir.path())?;
            match sitl.until_running(rest, G_UP, ch, RUNNING) {
                Ok(()) => return Ok(sitl),
                Err(e) => last = Some(e),
            }
        }
        Err(last.unwrap_or_else(|| PilotError("Betaflight SITL: no boot tried".into())))
    }
}

impl Betaflight {
    /// One try of `begin`.
    fn arm(&mut self, body: &Body, a: &Airframe) -> Result<(), PilotError> {
        let rest = Body { v: DVec3::ZERO, w: DVec3::ZERO, ..*body };
        let mut ch = [1000u16; CHANNELS];
        (ch[0], ch[1], ch[3], ch[5]) = (1500, 1500, 1500, 2000);
        if self.sitl.is_none() {
            self.boot(&rest, a, &ch)?;
        }
        self.rest(&rest, &ch, (0.2 * PHYSICS_HZ) as usize)?;
        // Throttle low, then the ARM switch.
        ch[4] = 2000;
        let poll = (0.05 * PHYSICS_HZ) as usize;
        let mut status = self.rest(&rest, &ch, poll)?;
        for _ in 0..(ARMED_WITHIN.as_secs_f64() / 0.05) as usize {
            if status.armed() && status.angle_mode() {
                // The throttle raised to hover, still held at rest, for
                // its RC smoothing to settle: a take-off, as a pilot would
                // before handing over.
                ch[2] = Self::sticks(a, &rest, DVec3::Z * a.mass * G_UP.z, 0.0)[2];
                self.rest(&rest, &ch, (HOVER_SETTLE.as_secs_f64() * PHYSICS_HZ) as usize)?;
                self.controller = Controller::new(body.yaw());
                self.model = Some(a.clone());
                return Ok(());
            }
            status = self.rest(&rest, &ch, poll)?;
        }
        Err(PilotError(format!(
            "Betaflight SITL did not arm in ANGLE mode within {ARMED_WITHIN:?} of sim time (armed {}, angle {}, held off by: {}; its log: {})",
            status.armed(),
            status.angle_mode(),
            status.reasons(),
            self.dir.path().join("sitl.log").display()
        )))
    }
}

impl Pilot for Betaflight {
    /// Disarmed (the switch off: Betaflight resets its PID state), then
    /// armed again at rest at the flight's start, checked over MSP (armed
    /// and in ANGLE mode); the first flight boots the SITL. A SITL that
    /// will not arm (once in 18 boots beside a study it said BOOTGRACE
    /// after its flags had cleared) is booted again, once.
    fn begin(&mut self, body: &Body, a: &Airframe) -> Result<(), PilotError> {
        self.arm(body, a).or_else(|_| {
            self.sitl = None;
            self.arm(body, a)
        })
    }

    fn step(&mut self, s: Sensed) -> Result<[f64; 4], PilotError> {
        let a = self.model.as_ref().ok_or_else(|| PilotError("Betaflight: step before begin".into()))?;
        let schedule = Schedule::at(PHYSICS_HZ);
        let c: Command = s.command;
        let tan_tilt = a.gains.tilt_max_deg.to_radians().tan();
        let psi = s.body.yaw();
        let f = self.controller.velocity(a, schedule, || s.body.v, c, [psi.cos(), psi.sin()], tan_tilt, s.h);
        let ch = Self::sticks(a, s.body, f, c.omega);
        let sitl = self.sitl.as_mut().ok_or_else(|| PilotError("Betaflight: not started".into()))?;
        let u = sitl.lockstep(s.body, s.specific_force, &ch)?;
        Ok(u.map(|u| u.clamp(0.0, 1.0) * a.motor.omega_max))
    }
}
