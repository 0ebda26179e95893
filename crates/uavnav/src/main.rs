//! The `uavnav` command line.
mod cmd;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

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
    let result = match cli.command {
        Command::Scene(c) => cmd::scene::run(c),
        Command::Train(a) => cmd::train::run(a),
        Command::Resume(a) => cmd::train::resume(a),
        Command::Eval(a) => cmd::eval::run(a),
        Command::Experiment(a) => cmd::experiment::run(a),
        Command::Export(a) => cmd::export::run(a),
        Command::View(a) => cmd::view::run(a),
        Command::AirsimServer(a) => cmd::airsim_server::run(a),
        Command::Report(a) => cmd::report::run(a),
        Command::Bench(c) => cmd::bench::run(c),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {}", cmd::one_line(&e));
            ExitCode::from(2)
        }
    }
}
