//! What a 3D replay page shows (`uavnav view`, `replay_page`): the scenes,
//! and for each run the chosen test episodes with their per-step records.
//! One type, serialised as the page's JSON (format `FORMAT`, read by
//! `viewer/src/`).
//!
//! Each episode's scene, start and goal are rebuilt from the run's own
//! config by resetting its env with the episode's seed, as the test did;
//! the trajectory and the per-step records are the run's
//! `test_episodes.jsonl`, unchanged but for rounding (millimetres; 1e-4 for
//! angles, risks, actions, reward terms and motor commands), which keeps a page with many
//! episodes a few megabytes. A test episode whose trajectory or per-step
//! records the run does not keep (published runs keep a few trajectories)
//! is flown again: the run's policy on the same seed in our simulator,
//! deterministic, so it is the episode the test flew (`tests/replay.rs`
//! checks it field by field, on a fresh run and on published ones). With
//! a grid or image observation the page also holds, for each shown
//! episode with per-step records, the cells the policy saw at each step
//! (8 bits a cell, `cells_seen`).

use crate::error::{io, Result, StudyError};
use crate::precision::{mm, r4};
use crate::study::Study;
use serde::Serialize;
use std::path::Path;
use uavnav_rl::run_dir::RunDir;
use uavnav_sim::rollout::{Episode, StepLog, TEST_SEED_BASE};
use uavnav_sim::scene::Scene;
use uavnav_sim::sensor::DepthCamera;
use uavnav_sim::uav_env::UavEnv;
use uavnav_sim::world::{Scratch, View, World};
use uavnav_sim::{Env, Outcome, ScenarioConfig, Stop};

/// The page data's format version: the viewer refuses another.
pub const FORMAT: u32 = 1;

/// The test episodes shown when none are named: the first ten.
pub const DEFAULT_EPISODES: usize = 10;

/// Which test episodes (by index in the test set: episode `i` has seed
/// `TEST_SEED_BASE + i`).
#[derive(Clone, Debug, PartialEq)]
pub enum Episodes {
    First(usize),
    List(Vec<usize>),
    All,
}

impl Episodes {
    /// `--episodes`: indices such as `1,5,9`, or `all`; absent, the first ten.
    pub fn parse(s: Option<&str>) -> Result<Self> {
        let Some(s) = s else { return Ok(Episodes::First(DEFAULT_EPISODES)) };
        if s == "all" {
            return Ok(Episodes::All);
        }
        match s.split(',').map(|x| x.trim().parse::<usize>()).collect::<Result<Vec<_>, _>>() {
            Ok(l) if !l.is_empty() => Ok(Episodes::List(l)),
            _ => Err(StudyError::Invalid(format!(
                "--episodes {s}: expected test episode indices such as 1,5,9, or `all`"
            ))),
        }
    }
}

#[derive(Clone, Debug, Serialize)]
pub struct Replay {
    format: u32,
    title: String,
    scenes: Vec<SceneView>,
    runs: Vec<RunView>,
}

/// A map with what drawing it needs beyond the scene file: the camera (for
/// the frustum) and whether it is fixed to the body (else gimballed level),
/// the goal's acceptance radius, and whether altitude counts.
#[derive(Clone, Debug, PartialEq, Serialize)]
struct SceneView {
    scene: Scene,
    camera: DepthCamera,
    camera_on_body: bool,
    accept_radius: f64,
    three_d: bool,
    dt: f64,
}

#[derive(Clone, Debug, Serialize)]
struct RunView {
    label: String,
    method: String,
    seed: u64,
    dir: String,
    episodes: Vec<EpisodeView>,
}

#[derive(Clone, Debug, Serialize)]
struct EpisodeView {
    index: u64,
    seed: u64,
    outcome: Outcome,
    length: usize,
    normalized_return: f64,
    /// Into `Replay::scenes`.
    scene: usize,
    start: [f64; 3],
    goal: [f64; 3],
    trajectory: Vec<[f64; 3]>,
    /// Absent for runs recorded before the per-step log existed.
    steps: Option<StepLog>,
    /// Each mover's displacement from its scene position at every step's
    /// time `k·Δt` (`[step][mover]`); empty without movers.
    movers: Vec<Vec<[f64; 3]>>,
    /// With a grid or image observation (and per-step records): what the
    /// policy saw at each step.
    #[serde(skip_serializing_if = "Option::is_none")]
    cells: Option<CellsView>,
}

/// A grid's or an image's cells at every step, as the policy saw them:
/// each step's `rows × cols` levels k (the value k/255 of d/range, row by
/// row from the top left) as hex, two digits a cell.
#[derive(Clone, Debug, Serialize)]
struct CellsView {
    kind: &'static str,
    rows: usize,
    cols: usize,
    levels: Vec<String>,
}

/// The cells of a grid or image observation along episode `e`, from its
/// recorded poses: the env's observation is the true pose's exact cell
/// minima, quantised (the camera's errors are refused with cells), so they
/// are computed again here rather than stored with every run.
fn cells_seen(world: &World, scenario: &ScenarioConfig, e: &Episode) -> Option<CellsView> {
    let kind = scenario.camera.observation.cells()?;
    let yaw = &e.steps.as_ref()?.yaw;
    let cam = &scenario.camera;
    let (rows, cols) = cam.grid();
    let (mut scratch, mut depths, mut seen) = (Scratch::default(), vec![0.0; rows * cols], vec![0.0; rows * cols]);
    let levels = e
        .trajectory
        .iter()
        .zip(yaw)
        .enumerate()
        .map(|(k, (p, &yaw))| {
            let view = View { pos: glam::DVec3::from_array(*p), yaw, t: k as f64 * scenario.task.dt };
            world.cell_minima(cam, view, (rows, cols), &mut scratch, &mut depths);
            cam.grid_features(&depths, &mut seen);
            seen.iter().map(|v| format!("{:02x}", (v * 255.0).round() as u8)).collect()
        })
        .collect();
    Some(CellsView { kind, rows, cols, levels })
}

impl Replay {
    /// The page's JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string(self).expect("plain data serialises")
    }

    pub fn title(&self) -> &str {
        &self.title
    }

    pub fn runs(&self) -> usize {
        self.runs.len()
    }

    pub fn episodes(&self) -> usize {
        self.runs.iter().map(|r| r.episodes.len()).sum()
    }

    /// A scene with no run: `uavnav scene show --3d`.
    pub fn of_scene(title: String, scene: Scene, scenario: &uavnav_sim::ScenarioConfig) -> Self {
        let view = scene_view(scene, scenario);
        Replay { format: FORMAT, title, scenes: vec![view], runs: Vec::new() }
    }

    /// One run directory's chosen test episodes.
    pub fn of_run(dir: &Path, episodes: &Episodes) -> Result<Self> {
        let mut r = Replay { format: FORMAT, title: dir.display().to_string(), scenes: Vec::new(), runs: Vec::new() };
        r.add_run(dir, None, episodes)?;
        Ok(r)
    }

    /// A run or a study directory (told apart by the study's record), as
    /// `uavnav view` takes either; `methods` and `seeds` choose within a study.
    pub fn of_dir(dir: &Path, methods: &[String], seeds: &[u64], episodes: &Episodes) -> Result<Self> {
        if dir.join(crate::study::RECORD).exists() {
            return Self::of_study(dir, methods, seeds, episodes);
        }
        if !methods.is_empty() || seeds != [0] {
            return Err(StudyError::Invalid(format!(
                "--methods and --seeds choose within a study directory; {} is a run directory",
                dir.display()
            )));
        }
        Self::of_run(dir, episodes)
    }

    /// A study directory: the chosen episodes of the chosen seeds of each
    /// chosen arm — by default the methods at their defaults; `methods` may
    /// name any arm, grid points included (`td3@maps=random`). Runs that
    /// have not finished are left out; at least one must have.
    pub fn of_study(dir: &Path, methods: &[String], seeds: &[u64], episodes: &Episodes) -> Result<Self> {
        let study = Study::read(dir)?;
        let labels: Vec<String> = study.arms().into_iter().map(|a| a.label).collect();
        if let Some(m) = methods.iter().find(|m| !labels.contains(m)) {
            return Err(StudyError::Invalid(format!(
                "--methods {m}: the study has no such method or arm; it has {}",
                labels.join(", ")
            )));
        }
        let chosen: &[String] = if methods.is_empty() { &study.methods } else { methods };
        let mut r = Replay { format: FORMAT, title: study.name.clone(), scenes: Vec::new(), runs: Vec::new() };
        for m in chosen {
            for &seed in seeds {
                let run = study.run_dir(dir, m, seed);
                if run.join(uavnav_rl::run_dir::TEST).exists() {
                    r.add_run(&run, Some(format!("{m} seed {seed}")), episodes)?;
                }
            }
        }
        if r.runs.is_empty() {
            return Err(StudyError::Invalid(format!(
                "{}: no finished run of the chosen methods at seeds {seeds:?}",
                dir.display()
            )));
        }
        Ok(r)
    }

    fn add_run(&mut self, dir: &Path, label: Option<String>, which: &Episodes) -> Result<()> {
        let run = RunDir::new(dir);
        let trained = uavnav_rl::trainer::read_run(dir)?;
        let Some(test) = run.read_test()? else {
            return Err(io(dir, "the run has not finished (no test.json): nothing to replay"));
        };
        let cfg = trained.config();
        let Some(scenario) = trained.scenario().uav() else {
            return Err(io(dir, format!("scenario {} has no vehicle to replay", cfg.scenario)));
        };
        let recorded =
            if run.file(uavnav_rl::run_dir::TEST_EPISODES).exists() { run.read_test_episodes()? } else { Vec::new() };
        let indices = which.indices((test.seeds[1] - test.seeds[0] + 1) as usize, dir)?;
        // A stored episode is shown as stored when it has its trajectory and
        // per-step records; otherwise it is flown again, which gives both
        // (a run flown in AirSim shows what it stored).
        let kept =
            |i: usize| recorded.get(i).filter(|e| e.seed == test.seeds[0] + i as u64 && !e.trajectory.is_empty());
        let remote = scenario.airsim.is_some();
        let stored = |i: usize| kept(i).filter(|e| remote || e.steps.is_some());
        // The episodes' maps, starts and goals from our simulator: for a run
        // flown in AirSim, its declared map, without connecting to the server.
        let local = ScenarioConfig { airsim: None, ..scenario.clone() };
        let env = &mut UavEnv::new(&local).map_err(|e| io(dir, e.to_string()))?;
        let missing: Vec<usize> = indices.iter().copied().filter(|&i| stored(i).is_none()).collect();
        if let (Some(&i), true) = (missing.first(), remote) {
            return Err(io(
                dir,
                format!("test episode {i} is not stored, and the run flew in AirSim: it cannot be flown again here"),
            ));
        }
        let mut flown = fly(dir, env, test.seeds[0], &missing)?.into_iter();
        let chosen: Vec<Episode> =
            indices.iter().filter_map(|&i| stored(i).cloned().or_else(|| flown.next())).collect();
        let mut episodes = Vec::with_capacity(chosen.len());
        for e in &chosen {
            env.reset(Some(e.seed));
            let (Some(t), Some(scene)) = (env.telemetry(), env.scene()) else {
                return Err(io(dir, format!("scenario {} has no vehicle to replay", cfg.scenario)));
            };
            let movers = mover_offsets(scene, scenario.task.dt, e.length);
            let cells = cells_seen(&World::new(scene.clone()), scenario, e);
            let view = scene_view(scene.clone(), scenario);
            let scene = match self.scenes.iter().position(|s| *s == view) {
                Some(i) => i,
                None => {
                    self.scenes.push(view);
                    self.scenes.len() - 1
                }
            };
            episodes.push(EpisodeView {
                index: e.seed.wrapping_sub(TEST_SEED_BASE),
                seed: e.seed,
                outcome: e.outcome,
                length: e.length,
                normalized_return: e.normalized_return,
                scene,
                start: t.start,
                goal: t.goal,
                trajectory: e.trajectory.iter().map(|p| p.map(mm)).collect(),
                steps: e.steps.as_ref().map(rounded),
                movers,
                cells,
            });
        }
        self.runs.push(RunView {
            label: label.unwrap_or_else(|| format!("{} seed {}", cfg.method, cfg.seed)),
            method: cfg.method.clone(),
            seed: cfg.seed,
            dir: dir.display().to_string(),
            episodes,
        });
        Ok(())
    }
}

/// The run's test episodes `indices` (0 is the first of its test set) flown
/// again in our simulator with its policy, recorded with trajectories and
/// per-step logs: deterministic, so each equals the episode the run's test
/// flew (what a published run no longer stores, `uavnav view` shows this way).
pub fn fly_test_episodes(dir: &Path, indices: &[usize]) -> Result<Vec<Episode>> {
    let run = RunDir::new(dir);
    let trained = uavnav_rl::trainer::read_run(dir)?;
    let Some(test) = run.read_test()? else {
        return Err(io(dir, "the run has not finished (no test.json): it has no test episodes"));
    };
    let Some(scenario) = trained.scenario().uav() else {
        return Err(io(dir, format!("scenario {} has no vehicle to fly", trained.config().scenario)));
    };
    let local = ScenarioConfig { airsim: None, ..scenario.clone() };
    let env = &mut UavEnv::new(&local).map_err(|e| io(dir, e.to_string()))?;
    fly(dir, env, test.seeds[0], indices)
}

fn fly(dir: &Path, env: &mut UavEnv, first_seed: u64, indices: &[usize]) -> Result<Vec<Episode>> {
    if indices.is_empty() {
        return Ok(Vec::new());
    }
    let mut agent = uavnav_rl::trainer::load_policy(dir)?.1;
    let seeds = indices.iter().map(|&i| first_seed + i as u64);
    let flown = uavnav_rl::evaluate::evaluate(&mut agent, env, seeds, true, &Stop::new())
        .map_err(|e| io(dir, format!("flying test episodes {indices:?} again: {e}")))?;
    Ok(flown.map(|f| f.episodes).unwrap_or_default())
}

fn scene_view(scene: Scene, scenario: &uavnav_sim::ScenarioConfig) -> SceneView {
    SceneView {
        scene,
        camera: scenario.camera,
        camera_on_body: scenario.vehicle.body_fixed_camera(),
        accept_radius: scenario.task.accept_radius,
        three_d: scenario.task.mode == uavnav_sim::task::Mode::ThreeD,
        dt: scenario.task.dt,
    }
}

impl Episodes {
    /// The indices named, in the order named, of a test set of `n` episodes.
    fn indices(&self, n: usize, dir: &Path) -> Result<Vec<usize>> {
        Ok(match self {
            Episodes::All => (0..n).collect(),
            Episodes::First(k) => (0..n.min(*k)).collect(),
            Episodes::List(list) => {
                if let Some(&i) = list.iter().find(|&&i| i >= n) {
                    return Err(StudyError::Invalid(format!(
                        "--episodes {i}: {} has {n} test episodes (0 to {})",
                        dir.display(),
                        n.saturating_sub(1)
                    )));
                }
                list.clone()
            }
        })
    }
}

fn mover_offsets(scene: &Scene, dt: f64, length: usize) -> Vec<Vec<[f64; 3]>> {
    if scene.movers.is_empty() {
        return Vec::new();
    }
    (0..=length)
        .map(|k| scene.movers.iter().map(|m| m.displacement(k as f64 * dt).to_array().map(mm)).collect())
        .collect()
}

fn rounded(s: &StepLog) -> StepLog {
    let r4f = |x: &f32| ((*x as f64 * 1e4).round() / 1e4) as f32;
    StepLog {
        yaw: s.yaw.iter().map(|&y| r4(y)).collect(),
        risks: s.risks.iter().map(|v| v.iter().map(r4f).collect()).collect(),
        action: s.action.iter().map(|v| v.iter().map(r4f).collect()).collect(),
        terms: s.terms.iter().map(|t| t.map(r4)).collect(),
        roll: s.roll.iter().map(r4f).collect(),
        pitch: s.pitch.iter().map(r4f).collect(),
        motors: s.motors.iter().map(|m| m.each_ref().map(r4f)).collect(),
    }
}
