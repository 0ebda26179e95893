//! `uavnav-onnx`: ONNX export of a trained policy (`uavnav export RUN_DIR`):
//! the deterministic actor of any method as one graph from the observation
//! to the action (`actor.rs`), optionally in physical units (Eq. 36) and
//! optionally behind the observation front end (`front_end.rs`), with the
//! metadata a flight stack needs (`metadata.rs`); with the `tract` feature,
//! an exported policy read back and run (`runtime.rs`). The protobuf types are the
//! `onnx-protobuf` crate's; `graph.rs` is the one place that builds them.

#![deny(clippy::unwrap_used)]

mod actor;
mod encoder;
mod front_end;
mod graph;
pub mod metadata;
#[cfg(feature = "tract")]
pub mod runtime;

use graph::{Dim, Graph, OPSET};
use onnx_protobuf::{Message, ModelProto, OperatorSetIdProto, StringStringEntryProto};
use std::path::Path;
use uavnav_rl::agent::Agent;
use uavnav_rl::checkpoint::PolicySource;
use uavnav_rl::config::ResolvedRun;
use uavnav_rl::provenance::{Provenance, Session};
use uavnav_rl::trainer::{load_policy, TrainError};
use uavnav_sim::ScenarioConfig;

/// The ONNX IR version written (that of opset 17).
const IR_VERSION: i64 = 8;

/// What the exported graph contains besides the actor.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ExportOptions {
    /// The action as the physical command (m/s, m/s, rad/s; Eq. 36) instead
    /// of the network's [−1, 1].
    pub physical_units: bool,
    /// The observation front end: the graph reads the depth image and the
    /// state estimate instead of the observation.
    pub front_end: bool,
}

/// Where the policy comes from, for the metadata.
#[derive(Clone, Debug, Default)]
pub struct Origin {
    pub method: String,
    pub scenario: String,
    pub seed: u64,
    /// The commit that trained the run (its provenance's last session), if known.
    pub trained_commit: Option<String>,
    pub source: String,
}

#[derive(Debug, thiserror::Error)]
pub enum ExportError {
    #[error(transparent)]
    Load(#[from] TrainError),
    #[error("{0}")]
    Invalid(String),
}

/// An exported model: its bytes and the names of its inputs and outputs.
#[derive(Clone, Debug)]
pub struct Exported {
    pub bytes: Vec<u8>,
    pub inputs: Vec<String>,
    pub outputs: Vec<String>,
    pub source: PolicySource,
}

/// The policy of run directory `dir` as an ONNX model.
pub fn export_run(dir: &Path, opts: ExportOptions) -> Result<Exported, ExportError> {
    let (run, agent, source) = load_policy(dir)?;
    let scenario = scenario_of(&run, opts)?;
    let cfg = run.config();
    let trained_commit =
        Provenance::read(&dir.join("provenance.json")).ok().and_then(|p| p.sessions.last().map(|s| s.commit.clone()));
    let origin = Origin {
        method: cfg.method.clone(),
        scenario: cfg.scenario.clone(),
        seed: cfg.seed,
        trained_commit,
        source: source.to_string(),
    };
    let model = model(&agent, scenario.as_ref(), opts, &origin)?;
    let names = |v: &[onnx_protobuf::ValueInfoProto]| v.iter().map(|x| x.name.clone()).collect();
    let (inputs, outputs) = model.graph.as_ref().map_or_else(Default::default, |g| (names(&g.input), names(&g.output)));
    let bytes = model.write_to_bytes().map_err(|e| ExportError::Invalid(format!("cannot encode the model: {e}")))?;
    Ok(Exported { bytes, inputs, outputs, source })
}

/// The run's scenario with its env options, where the options need it.
fn scenario_of(run: &ResolvedRun, opts: ExportOptions) -> Result<Option<ScenarioConfig>, ExportError> {
    let uav = run.scenario().uav();
    if uav.is_none() && (opts.physical_units || opts.front_end) {
        return Err(ExportError::Invalid(format!(
            "--physical-units and --front-end are for the UAV scenarios; this run trained on {}",
            run.config().scenario
        )));
    }
    if opts.front_end && uav.is_some_and(|s| s.camera.observation != uavnav_sim::sensor::Observation::Bands) {
        return Err(ExportError::Invalid(
            "--front-end computes band risks; this run's policy sees cells (a grid or an image): export it without --front-end".into(),
        ));
    }
    Ok(uav.cloned())
}

/// The model of `agent`'s deterministic actor: inputs `observation`
/// (`[batch, obs_dim]`), or the front end's inputs; outputs `action`
/// (`[batch, act_dim]`) and, with the front end, `observation`.
pub fn model(
    agent: &Agent<f32>,
    scenario: Option<&ScenarioConfig>,
    opts: ExportOptions,
    origin: &Origin,
) -> Result<ModelProto, ExportError> {
    let uav = || scenario.ok_or_else(|| ExportError::Invalid("the options need a UAV scenario".into()));
    let obs_dim = agent_obs_dim(agent);
    let act_dim = agent.act_dim();
    let mut g = Graph::new("uavnav_policy");
    let obs = if opts.front_end {
        let s = uav()?;
        let obs = front_end::front_end(&mut g, &s.camera, &s.task);
        g.output("observation", &obs, &[Dim::Batch, Dim::Fixed(obs_dim)], "the normalised state the actor reads");
        obs
    } else {
        g.input("observation", &[Dim::Batch, Dim::Fixed(obs_dim)], "the normalised state (metadata uavnav.observation)")
    };
    let mut action = actor::actor(&mut g, agent, &obs);
    if opts.physical_units {
        let s = uav()?;
        // Eq. 36: lo + (a + 1)(hi − lo)/2 = a·(hi − lo)/2 + (hi + lo)/2.
        let bounds = metadata::action(&s.task);
        let half: Vec<f32> = bounds.iter().map(|b| (0.5 * (b.high - b.low)) as f32).collect();
        let mid: Vec<f32> = bounds.iter().map(|b| (0.5 * (b.high + b.low)) as f32).collect();
        let half = g.constant("action_half_range", &[act_dim], &half);
        let mid = g.constant("action_midpoint", &[act_dim], &mid);
        let y = g.node("Mul", &[&action, &half], vec![]);
        action = g.node("Add", &[&y, &mid], vec![]);
    }
    let doc = if opts.physical_units { "the command in physical units (Eq. 36)" } else { "the action in [-1, 1]" };
    g.output("action", &action, &[Dim::Batch, Dim::Fixed(act_dim)], doc);

    let mut m = ModelProto::new();
    m.ir_version = IR_VERSION;
    m.producer_name = "uavnav".into();
    m.producer_version = env!("CARGO_PKG_VERSION").into();
    m.doc_string = format!(
        "{} policy trained on {} (seed {}): the deterministic action",
        origin.method, origin.scenario, origin.seed
    );
    let mut opset = OperatorSetIdProto::new();
    opset.version = OPSET;
    m.opset_import.push(opset);
    m.graph = Some(g.into_proto()).into();
    m.metadata_props = properties(scenario, opts, origin)
        .into_iter()
        .map(|(k, v)| {
            let mut e = StringStringEntryProto::new();
            e.key = k;
            e.value = v;
            e
        })
        .collect();
    Ok(m)
}

/// The state's size: the encoder's input and the rest, or the MLP's input.
fn agent_obs_dim(agent: &Agent<f32>) -> usize {
    let (encoder, mlp_in) = match agent {
        Agent::Sac(s) => (s.actor().encoder(), s.actor().latent().n_in()),
        Agent::Td3(t) => (t.actor().encoder(), t.actor().net().0.n_in()),
    };
    encoder.map_or(mlp_in, |e| e.obs_dim())
}

/// The `uavnav.*` metadata properties.
fn properties(scenario: Option<&ScenarioConfig>, opts: ExportOptions, origin: &Origin) -> Vec<(String, String)> {
    fn json(v: &impl serde::Serialize) -> String {
        serde_json::to_string(v).unwrap_or_default()
    }
    let mut p = vec![
        ("uavnav.method", origin.method.clone()),
        ("uavnav.scenario", origin.scenario.clone()),
        ("uavnav.seed", origin.seed.to_string()),
        ("uavnav.policy_source", origin.source.clone()),
        ("uavnav.trained_commit", origin.trained_commit.clone().unwrap_or_else(|| "unknown".into())),
        ("uavnav.exporter_commit", Session::current(0).commit),
        ("uavnav.action_units", if opts.physical_units { "physical" } else { "normalized" }.to_string()),
        ("uavnav.front_end", opts.front_end.to_string()),
    ];
    if let Some(s) = scenario {
        p.push(("uavnav.observation", json(&metadata::observation(&s.camera, &s.task))));
        p.push(("uavnav.action", json(&metadata::action(&s.task))));
        p.push(("uavnav.camera", json(&s.camera)));
        let t = &s.task;
        let task = serde_json::json!({
            "mode": t.mode, "dz_scale": t.dz_scale, "v_xy_max": t.v_xy_max,
            "v_z_max": t.v_z_max, "yaw_rate_max_deg": t.yaw_rate_max_deg,
        });
        p.push(("uavnav.task", task.to_string()));
        // The whole task, for a reader that rebuilds it (`runtime.rs`).
        p.push(("uavnav.task_config", json(&s.task)));
        p.push(("uavnav.control_period_s", s.task.dt.to_string()));
        let interface = serde_json::json!({
            "setpoint": "velocity and yaw rate, for an autopilot's velocity controller (docs/vehicles.md)",
            "v_xy": "m/s, horizontal speed along the current heading",
            "v_z": "m/s, vertical speed, up positive",
            "omega": "rad/s, yaw rate about the vertical, counter-clockwise seen from above positive",
            "frame": "world ENU (x east, y north, z up), heading psi from x toward y; in PX4's NED: north = y, east = x, down = -z, heading pi/2 - psi, yaw rate negated",
            "trained_on": s.vehicle.kind,
            "airframe": s.vehicle.airframe.clone().filter(|_| !s.vehicle.is_kinematic()),
        });
        p.push(("uavnav.command_interface", interface.to_string()));
    }
    p.into_iter().map(|(k, v)| (k.to_string(), v)).collect()
}
