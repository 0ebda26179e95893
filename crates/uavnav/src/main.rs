//! The `uavnav` command line.
mod cmd;

use clap::{Parser, Subcommand};
use std::process::ExitCode;
use uavnav_app::Stop;

#[derive(Parser)]
#[command(
    name = "uavnav",
    version,
    about = "Train, evaluate and compare UAV navigation policies (DPCA-ARF-PER-SAC and baselines)"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Look at scenes: draw a map.
    #[command(subcommand)]
    Scene(cmd::scene::SceneCmd),
    /// Train one method on one scenario and seed.
    Train(cmd::train::TrainArgs),
    /// Continue an interrupted run exactly where it stopped.
    Resume(cmd::train::ResumeArgs),
    /// Evaluate a run (or a classical controller) on the fixed test set.
    Eval(cmd::eval::EvalArgs),
    /// Run a whole study: every (method, seed) pair, J at a time, then its report.
    Experiment(cmd::experiment::ExperimentArgs),
    /// Write a trained policy for other programs (ONNX).
    Export(cmd::export::ExportArgs),
    /// Replay test episodes in 3D: one HTML file to open in a browser.
    View(cmd::view::ViewArgs),
    /// Serve AirSim's RPC protocol over our simulator (port 41451).
    AirsimServer(cmd::airsim_server::AirSimArgs),
    /// Fly a trained policy as a ROS 2 node (no ROS installation needed).
    #[command(subcommand)]
    Ros2(cmd::ros2::Ros2Cmd),
    /// Build the statistical report of an experiment directory.
    Report(cmd::report::ReportArgs),
    /// Measure speed.
    #[command(subcommand)]
    Bench(cmd::bench::BenchCmd),
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            // Help and version are successes; a usage error exits 2 with clap's message.
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    let done = |r: anyhow::Result<()>| r.map(|()| ExitCode::SUCCESS);
    let result = match cli.command {
        Command::Scene(c) => done(cmd::scene::run(c)),
        Command::Train(a) => stop_on_signals().and_then(|stop| cmd::train::run(a, &stop)),
        Command::Resume(a) => stop_on_signals().and_then(|stop| cmd::train::resume(a, &stop)),
        Command::Eval(a) => stop_on_signals().and_then(|stop| cmd::eval::run(a, &stop)),
        Command::Experiment(a) => stop_on_signals().and_then(|stop| cmd::experiment::run(a, &stop)),
        Command::Export(a) => done(cmd::export::run(a)),
        Command::View(a) => done(cmd::view::run(a)),
        Command::AirsimServer(a) => done(cmd::airsim_server::run(a)),
        Command::Ros2(c) => done(stop_on_signals().and_then(|stop| cmd::ros2::run(c, &stop))),
        Command::Report(a) => done(cmd::report::run(a)),
        Command::Bench(c) => done(cmd::bench::run(c)),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {}", cmd::one_line(&e));
            ExitCode::from(2)
        }
    }
}

/// The stop request of a command that trains or flies: Ctrl-C, SIGTERM (a
/// scheduler preempting) and SIGHUP (a closed terminal) raise it, and every
/// loop honours it at its next unit of work (a checkpoint, then exit 130).
/// Other commands keep the signals' default: they end at once, having
/// written nothing half.
fn stop_on_signals() -> anyhow::Result<Stop> {
    let stop = Stop::new();
    let raised = stop.clone();
    ctrlc::set_handler(move || raised.request()).map_err(|e| anyhow::anyhow!("cannot handle stop signals: {e}"))?;
    Ok(stop)
}
