//! One file per subcommand.
pub mod airsim_server;
pub mod bench;
pub mod eval;
pub mod experiment;
pub mod export;
pub mod report;
pub mod ros2;
pub mod scene;
pub mod train;
pub mod view;

/// An error and its causes on one line: `what: because: because`.
pub fn one_line(e: &anyhow::Error) -> String {
    e.chain().map(|c| c.to_string()).collect::<Vec<_>>().join(": ")
}
