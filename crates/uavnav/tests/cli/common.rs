//! What the CLI tests share: running the binary, reading what it printed,
//! the settings of a small run, and readiness — waiting for a line a
//! process prints or a file it writes, never for a length of time.

use std::io::{BufRead, BufReader};
use std::path::Path;
use std::process::{Child, ChildStderr, Command, Output, Stdio};
use std::sync::mpsc::{channel, Receiver};
use std::time::{Duration, Instant};

pub const BIN: &str = env!("CARGO_BIN_EXE_uavnav");

/// The longest a readiness wait may take before the test fails.
pub const PATIENCE: Duration = Duration::from_secs(120);

pub fn uavnav(args: &[&str]) -> Output {
    Command::new(BIN).args(args).output().expect("the binary runs")
}

pub fn uavnav_owned(args: &[String]) -> Output {
    Command::new(BIN).args(args).output().expect("the binary runs")
}

/// The JSON the command printed on stdout; it must have succeeded.
pub fn json(out: &Output) -> serde_json::Value {
    assert!(out.status.success(), "failed: {}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).expect("JSON on stdout")
}

/// Exit code 2 and one line on stderr that contains `needle`.
pub fn one_line_exit_2(o: &Output, needle: &str) {
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains(needle), "`{err}` lacks `{needle}`");
    assert_eq!(err.trim_end().lines().count(), 1, "not one line: {err}");
    assert!(!err.contains("panicked"), "{err}");
}

/// The settings of the small runs the tests train: learning from step 400,
/// an evaluation (and a checkpoint) every 500 steps on 2 episodes, 6 test
/// episodes, batches of 64.
pub const SMALL: [&str; 5] =
    ["train.learning_starts=400", "eval.every=500", "eval.episodes=2", "eval.test_episodes=6", "train.batch_size=64"];

/// `SMALL` as a study file's `set = [...]` line.
pub fn small_set_line() -> String {
    let quoted: Vec<String> = SMALL.iter().map(|s| format!("\"{s}\"")).collect();
    format!("set = [{}]\n", quoted.join(", "))
}

/// `uavnav train` of a small run: `method` on `scenario` for `steps`
/// steps with `seed` into `out`, then `extra` arguments.
pub fn small_train_args(
    method: &str,
    scenario: &str,
    steps: u64,
    seed: u64,
    out: &Path,
    extra: &[&str],
) -> Vec<String> {
    let mut v: Vec<String> =
        ["train", "--method", method, "--scenario", scenario].iter().map(|s| s.to_string()).collect();
    v.extend(["--steps".into(), steps.to_string(), "--seed".into(), seed.to_string()]);
    v.extend(["--out".into(), out.display().to_string()]);
    for s in SMALL {
        v.extend(["--set".to_string(), s.to_string()]);
    }
    v.extend(extra.iter().map(|s| s.to_string()));
    v
}

/// A process whose stderr lines arrive on a channel as it prints them.
pub struct Watched {
    pub child: Child,
    lines: Receiver<String>,
    /// Every line seen so far.
    pub seen: Vec<String>,
}

/// Starts `args` with stdout piped and stderr watched line by line.
pub fn watch(args: &[String], env: &[(&str, &str)]) -> Watched {
    let mut child = Command::new(BIN)
        .args(args)
        .envs(env.iter().copied())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary starts");
    let stderr: ChildStderr = child.stderr.take().expect("piped");
    let (tx, lines) = channel();
    std::thread::spawn(move || {
        for line in BufReader::new(stderr).lines().map_while(Result::ok) {
            if tx.send(line).is_err() {
                break;
            }
        }
    });
    Watched { child, lines, seen: Vec::new() }
}

impl Watched {
    /// Waits for a stderr line containing `needle`; the test fails if the
    /// process ends (or `PATIENCE` passes) first.
    pub fn wait_for(&mut self, needle: &str) -> String {
        let deadline = Instant::now() + PATIENCE;
        loop {
            let left = deadline.saturating_duration_since(Instant::now());
            match self.lines.recv_timeout(left) {
                Ok(line) => {
                    self.seen.push(line.clone());
                    if line.contains(needle) {
                        return line;
                    }
                }
                Err(_) => panic!("no line with `{needle}`; saw {:?}", self.seen),
            }
        }
    }

    /// Sends `SIG{signal}` and waits for the exit: its code and how long it
    /// took from the signal.
    pub fn signal_and_wait(mut self, signal: &str) -> (Option<i32>, Duration, Vec<String>) {
        let sent = Instant::now();
        send(self.child.id(), signal);
        let status = self.child.wait().expect("the child is ours");
        let took = sent.elapsed();
        self.seen.extend(self.lines.try_iter());
        // The reader thread may still be draining: take what is left.
        while let Ok(line) = self.lines.recv_timeout(Duration::from_millis(200)) {
            self.seen.push(line);
        }
        (status.code(), took, self.seen)
    }
}

/// `kill -SIGNAL pid`.
pub fn send(pid: u32, signal: &str) {
    let ok = Command::new("kill").args([&format!("-{signal}"), &pid.to_string()]).status().expect("kill runs");
    assert!(ok.success(), "kill -{signal} {pid} failed");
}

/// Waits until `path` exists.
pub fn wait_for_file(path: &Path) {
    let deadline = Instant::now() + PATIENCE;
    while !path.exists() {
        assert!(Instant::now() < deadline, "{} never appeared", path.display());
        std::thread::sleep(Duration::from_millis(5));
    }
}

/// Skips the rest of a test that this machine cannot run, visibly: prints
/// `SKIPPED: what (why)` and appends the line to `$UAVNAV_SKIP_LOG`, whose
/// lines the test command counts in its summary.
pub fn skip(what: &str, why: &str) {
    let line = format!("SKIPPED: {what} ({why})");
    eprintln!("{line}");
    if let Some(log) = std::env::var_os("UAVNAV_SKIP_LOG") {
        use std::io::Write;
        let file = std::fs::OpenOptions::new().create(true).append(true).open(log);
        if let Ok(mut f) = file {
            let _ = writeln!(f, "{line}");
        }
    }
}
