//! Betaflight's SITL as a child process: started in a working directory
//! of its own (its `eeprom.bin` lives there), configured once through its
//! CLI on UART1 (TCP 5761), then flown in lockstep — one state packet per
//! physics step, then its one motor packet (with SIMULATOR_GYROPID_SYNC its
//! PID loop runs once per state packet). Its ports are fixed in the
//! firmware, so one SITL runs per network namespace.

use crate::msp::{self, Status};
use crate::packets::{self, CHANNELS, CLI_PORT, RC_PORT, SERVO_PORT, STATE_PORT};
use std::io::{Read, Write};
use std::net::{Ipv4Addr, SocketAddr, TcpStream, UdpSocket};
use std::os::unix::process::CommandExt;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};
use uavnav_sim::vehicle::pilot::PilotError;
use uavnav_sim::vehicle::rigid_body::Body;

/// How long a state packet may wait for its motor packet.
pub const ANSWER_TIMEOUT: Duration = Duration::from_secs(2);
/// The timestamp step between state packets, s. The SITL's clock runs at
/// wall time × `simRate`, which it re-derives at each packet from the sim
/// time since the last one over the wall time since it — but only when
/// that step is under 20 ms. Stamped at 1 ms, its PID slot (every 1 ms of
/// its clock) drifts behind each packet by the scheduler's lateness until
/// answers time out; stamped at 25 ms, `simRate` stays 1: its clock is the
/// wall clock, its PID loop runs at 1 kHz of wall time as on a flight
/// controller, once per packet (one physics step), and a flight runs at
/// real time.
const STAMP_STEP: f64 = 0.025;
/// How long a started SITL may take to answer its first packets, wall
/// time (a healthy one answers a hundred within a second).
const RUNNING_WITHIN: Duration = Duration::from_secs(5);
/// How long booting may take, wall time.
const BOOT_TIMEOUT: Duration = Duration::from_secs(20);

/// The environment variable that names the SITL binary, and where
/// `scripts/build-betaflight` puts it.
pub const SITL_VAR: &str = "UAVNAV_BETAFLIGHT_SITL";
pub const SITL_BUILT: &str = "target/betaflight/betaflight_SITL.elf";

/// The binary: `$UAVNAV_BETAFLIGHT_SITL`, or the build script's output.
pub fn binary() -> Result<PathBuf, PilotError> {
    let path = std::env::var_os(SITL_VAR).map(PathBuf::from).unwrap_or_else(|| PathBuf::from(SITL_BUILT));
    if path.is_file() {
        Ok(path)
    } else {
        Err(PilotError(format!(
            "none at {} (build it with scripts/build-betaflight, or set {SITL_VAR})",
            path.display()
        )))
    }
}

/// A running SITL and our ends of its links.
#[derive(Debug)]
pub struct Sitl {
    child: Child,
    state: UdpSocket,
    servo: UdpSocket,
    /// UART1: its CLI, then MSP.
    uart: TcpStream,
    log: PathBuf,
    /// Packets sent; their timestamps count them (`STAMP_STEP`).
    sent: u64,
    /// Packets on the motor port that were not motor outputs, dropped.
    dropped: u64,
}

fn err(what: &str, e: impl std::fmt::Display) -> PilotError {
    PilotError(format!("Betaflight SITL: {what}: {e}"))
}

fn to(port: u16) -> SocketAddr {
    SocketAddr::from((Ipv4Addr::LOCALHOST, port))
}

impl Sitl {
    /// Starts `binary` in `dir` and waits for it to listen on UART1: a
    /// state packet that arrives before its sensors exist crashes it (its
    /// UDP thread writes to the virtual gyro before init made one), and
    /// the listener opens after them. The child is killed when this
    /// thread ends, so a killed evaluation leaves no SITL behind (the one
    /// `unsafe`: a `prctl` between fork and exec, which std cannot do).
    #[allow(unsafe_code)]
    pub fn start(binary: &Path, dir: &Path) -> Result<Sitl, PilotError> {
        let servo = UdpSocket::bind(to(SERVO_PORT))
            .map_err(|e| err(&format!("cannot listen on UDP {SERVO_PORT} (is another SITL bridge running?)"), e))?;
        let state = UdpSocket::bind(to(0)).map_err(|e| err("socket", e))?;
        let log = std::fs::File::create(dir.join("sitl.log")).map_err(|e| err("log", e))?;
        // Line-buffered, so that its log survives a kill.
        let mut command = Command::new("stdbuf");
        command.arg("-oL").arg(binary).current_dir(dir).stdin(Stdio::null());
        command.stdout(log.try_clone().map_err(|e| err("log", e))?).stderr(log);
        // SAFETY: prctl is async-signal-safe and touches no memory of ours.
        unsafe {
            command.pre_exec(|| {
                if libc::prctl(libc::PR_SET_PDEATHSIG, libc::SIGKILL) != 0
                    || libc::prctl(libc::PR_SET_TIMERSLACK, 1) != 0
                {
                    return Err(std::io::Error::last_os_error());
                }
                Ok(())
            });
        }
        let mut child =
            command.spawn().map_err(|e| err(&format!("cannot start {} (with stdbuf)", binary.display()), e))?;
        let started = Instant::now();
        let uart = loop {
            if let Ok(s) = TcpStream::connect(to(CLI_PORT)) {
                break s;
            }
            if let Ok(Some(status)) = child.try_wait() {
                return Err(err(
                    &format!("exited while booting ({status})"),
                    format!("see {}", dir.join("sitl.log").display()),
                ));
            }
            if started.elapsed() > BOOT_TIMEOUT {
                let _ = child.kill();
                return Err(err("boot", format!("no listener on TCP {CLI_PORT} within {BOOT_TIMEOUT:?}")));
            }
            std::thread::sleep(Duration::from_millis(5));
        };
        uart.set_read_timeout(Some(Duration::from_millis(1))).map_err(|e| err("UART1", e))?;
        Ok(Sitl { child, state, servo, uart, log: dir.join("sitl.log"), sent: 0, dropped: 0 })
    }

    /// One lockstep exchange: the state of `body` (its
    /// accelerometer reading `specific_force`) and the sticks `channels`
    /// in; the motor outputs in [0, 1] out, waited for up to `wait`
    /// (`None` when none came: a timeout is the caller's to judge).
    pub fn exchange(
        &mut self,
        body: &Body,
        specific_force: glam::DVec3,
        channels: &[u16; CHANNELS],
        wait: Duration,
    ) -> Result<Option<[f64; 4]>, PilotError> {
        self.drain();
        self.servo.set_read_timeout(Some(wait)).map_err(|e| err("socket", e))?;
        self.sent += 1;
        let stamp = self.sent as f64 * STAMP_STEP;
        self.state.send_to(&packets::rc(stamp, channels), to(RC_PORT)).map_err(|e| err("RC packet", e))?;
        self.state
            .send_to(&packets::state(stamp, body, specific_force), to(STATE_PORT))
            .map_err(|e| err("state packet", e))?;
        let mut buf = [0u8; 64];
        let start = Instant::now();
        while start.elapsed() < wait {
            match self.servo.recv_from(&mut buf) {
                Ok((n, from)) => match packets::servo(&buf[..n]) {
                    Some(u) => return Ok(Some(u)),
                    None => self.drop_packet(n, from),
                },
                Err(_) => break,
            }
        }
        if let Ok(Some(status)) = self.child.try_wait() {
            return Err(err(
                &format!("has exited ({status}) at state packet {}", self.sent),
                format!("see {}", self.log.display()),
            ));
        }
        Ok(None)
    }

    /// A packet on the motor port that is not four finite floats (from
    /// anyone: the port is UDP): dropped, never flown, with a line on
    /// stderr at the 1st, 2nd, 4th, 8th... so that a flood cannot fill a log.
    fn drop_packet(&mut self, n: usize, from: SocketAddr) {
        self.dropped += 1;
        if self.dropped.is_power_of_two() {
            eprintln!(
                "Betaflight SITL: dropped a packet of {n} bytes from {from} on the motor port \
                 (expected 16: four finite floats); {} so far",
                self.dropped
            );
        }
    }

    /// As `exchange`, a missing answer within `ANSWER_TIMEOUT` an error.
    pub fn lockstep(
        &mut self,
        body: &Body,
        specific_force: glam::DVec3,
        channels: &[u16; CHANNELS],
    ) -> Result<[f64; 4], PilotError> {
        self.exchange(body, specific_force, channels, ANSWER_TIMEOUT)?.ok_or_else(|| {
            err(&format!("no motor packet for state packet {}", self.sent), format!("none within {ANSWER_TIMEOUT:?}"))
        })
    }

    /// Streams `body` at rest until the main loop has answered `n` packets:
    /// its init is over and its serial tasks run. A request on UART1 before
    /// that can be lost (seen on a loaded machine: the first MSP request
    /// after boot went unanswered), so nothing is said to it before.
    pub fn until_running(
        &mut self,
        body: &Body,
        specific_force: glam::DVec3,
        channels: &[u16; CHANNELS],
        n: usize,
    ) -> Result<(), PilotError> {
        let (start, mut answered) = (Instant::now(), 0);
        while answered < n {
            if self.exchange(body, specific_force, channels, Duration::from_millis(2))?.is_some() {
                answered += 1;
            }
            if start.elapsed() > RUNNING_WITHIN {
                // What it printed, but its eeprom writes.
                let log = std::fs::read_to_string(&self.log).unwrap_or_default();
                let said: Vec<&str> = log.lines().filter(|l| !l.starts_with("[FLASH")).collect();
                return Err(err(
                    "boot",
                    format!(
                        "{answered} of its first {n} state packets answered within {RUNNING_WITHIN:?} (it said: {})",
                        said.join(" | ")
                    ),
                ));
            }
        }
        Ok(())
    }

    /// Motor packets that came after their step (a late answer): dropped.
    fn drain(&mut self) {
        let mut buf = [0u8; 64];
        if self.servo.set_nonblocking(true).is_ok() {
            while self.servo.recv_from(&mut buf).is_ok() {}
            let _ = self.servo.set_nonblocking(false);
        }
    }

    /// Asks `MSP_STATUS_EX` while `idle` keeps the main loop turning (MSP
    /// is served by it).
    pub fn status(&mut self, mut idle: impl FnMut(&mut Sitl) -> Result<(), PilotError>) -> Result<Status, PilotError> {
        let request = msp::request(msp::STATUS_EX);
        self.ask(&request, "MSP_STATUS_EX", Some(Duration::from_secs(1)), &mut idle, |got| {
            msp::parse_status(got).map(|(status, _)| status)
        })
    }

    /// Runs CLI `commands` on UART1 while `idle` keeps the main loop
    /// turning, then `save`, after which the firmware writes `eeprom.bin`
    /// and exits. An answer that reports an error is the error.
    pub fn configure(
        mut self,
        commands: &[String],
        mut idle: impl FnMut(&mut Sitl) -> Result<(), PilotError>,
    ) -> Result<(), PilotError> {
        // '#' alone enters the CLI (bytes after it would cancel the request).
        self.say("#", "Entering CLI Mode", &mut idle)?;
        for c in commands {
            let answer = self.say(&format!("{c}\r\n"), "\r\n# ", &mut idle)?;
            if answer.contains("###ERROR") || answer.contains("Invalid") {
                return Err(err(&format!("CLI command `{c}`"), answer.trim().replace("\r\n", " ")));
            }
        }
        self.uart.write_all(b"save\r\n").map_err(|e| err("CLI", e))?;
        let start = Instant::now();
        while start.elapsed() < Duration::from_secs(20) {
            if let Ok(Some(_)) = self.child.try_wait() {
                return Ok(());
            }
            let _ = idle(&mut self);
        }
        Err(err("save", "the firmware did not restart within 20 s"))
    }

    /// Sends `text` to the CLI and reads until `until` appears, turning the loop.
    fn say(
        &mut self,
        text: &str,
        until: &str,
        idle: &mut impl FnMut(&mut Sitl) -> Result<(), PilotError>,
    ) -> Result<String, PilotError> {
        let what = format!("CLI `{}`", text.trim());
        self.ask(text.as_bytes(), &what, None, idle, |got| {
            let s = String::from_utf8_lossy(got);
            s.contains(until).then(|| s.into_owned())
        })
    }

    /// Writes `request` to UART1 and reads, turning the loop with `idle`,
    /// until `answer` finds what it waits for in all that came back, for up
    /// to 10 s; an idempotent request (MSP's) is written again each `resend`.
    fn ask<T>(
        &mut self,
        request: &[u8],
        what: &str,
        resend: Option<Duration>,
        idle: &mut impl FnMut(&mut Sitl) -> Result<(), PilotError>,
        answer: impl Fn(&[u8]) -> Option<T>,
    ) -> Result<T, PilotError> {
        const WAIT: Duration = Duration::from_secs(10);
        let (start, mut sent, mut got) = (Instant::now(), None::<Instant>, Vec::new());
        let mut buf = [0u8; 4096];
        while start.elapsed() < WAIT {
            if sent.is_none() || resend.is_some_and(|r| sent.is_some_and(|t| t.elapsed() > r)) {
                self.uart.write_all(request).map_err(|e| err(what, e))?;
                sent = Some(Instant::now());
            }
            idle(self)?;
            if let Ok(n) = self.uart.read(&mut buf) {
                got.extend_from_slice(&buf[..n]);
                if let Some(t) = answer(&got) {
                    return Ok(t);
                }
            }
        }
        Err(err(what, format!("no answer within {WAIT:?}")))
    }
}

impl Drop for Sitl {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}
