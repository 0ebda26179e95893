//! Checkpoint loading: a valid small run's checkpoint with one of its files
//! replaced by the input (first byte picks which). The manifest is left
//! without checksums, so the input reaches the parsers. Loading may refuse;
//! it may not panic, and what it accepts must be usable.
#![no_main]

use libfuzzer_sys::fuzz_target;
use std::path::PathBuf;
use std::sync::OnceLock;
use uavnav_rl::config::RunRequest;
use uavnav_rl::trainer::Trainer;

const FILES: [&str; 3] = ["agent.safetensors", "replay.safetensors", "state.json"];
/// The run's settings; `scripts/fuzz-checkpoint-seeds` makes the seed corpus with the same ones.
const SETS: [&str; 6] = [
    "train.hidden=[8]",
    "train.buffer_size=64",
    "train.batch_size=16",
    "train.learning_starts=32",
    "eval.every=100",
    "eval.episodes=1",
];

/// A run stopped at step 300 of 400.
fn template() -> &'static PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = std::env::temp_dir().join(format!("uavnav-fuzz-ck-{}", std::process::id()));
        let request = RunRequest {
            method: "dpca-arf-per-sac".into(),
            scenario: "simple-avoid".into(),
            seed: 1,
            steps: Some(400),
            config: None,
            // Small networks and buffer keep the files (and so the corpus) a few KB.
            set: SETS.iter().map(|s| s.to_string()).collect(),
        };
        let cfg = request.resolve().expect("config");
        let mut t = Trainer::create(cfg, &dir, true).expect("trainer");
        while t.step() < 300 {
            t.collect_and_train().expect("train");
        }
        t.save_checkpoint().expect("checkpoint");
        dir
    })
}

fuzz_target!(|data: &[u8]| {
    let Some((&pick, content)) = data.split_first() else { return };
    let base = template();
    let run = base.with_extension("case");
    let _ = std::fs::remove_dir_all(&run);
    std::fs::create_dir_all(run.join("checkpoint")).unwrap();
    for f in ["config.toml", "episodes.jsonl", "evals.jsonl"] {
        std::fs::copy(base.join(f), run.join(f)).unwrap();
    }
    for f in FILES {
        std::fs::copy(base.join("checkpoint").join(f), run.join("checkpoint").join(f)).unwrap();
    }
    std::fs::write(run.join("checkpoint").join(FILES[pick as usize % 3]), content).unwrap();
    std::fs::write(run.join("checkpoint").join("COMPLETE"), "").unwrap();
    if let Ok(mut t) = Trainer::resume(&run) {
        // Accepted: it must train on (with the loaded buffer and weights),
        // evaluate and checkpoint again without a panic; errors are fine.
        for _ in 0..50 {
            if t.collect_and_train().is_err() {
                return;
            }
        }
        let _ = t.evaluate(1, 7, false);
        let _ = t.save_checkpoint();
    }
});
