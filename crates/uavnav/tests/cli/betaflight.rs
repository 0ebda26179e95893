//! A published policy flown through Betaflight's firmware by the binary,
//! `uavnav eval RUN --set env.vehicle="betaflight"`, inside a network
//! namespace of its own (the SITL binds fixed ports on every address); and
//! what it refuses. Needs the SITL (`scripts/build-betaflight`, which
//! `scripts/test` runs first; `UAVNAV_BETAFLIGHT_SITL`).

use super::common::{one_line_exit_2, BIN};
use std::process::Command;

fn published_copy(tmp: &std::path::Path) -> std::path::PathBuf {
    let run = tmp.join("sac0");
    let published = concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/results/main-3d-40/sac/seed0");
    std::fs::create_dir(&run).unwrap();
    for f in ["config.toml", "model.safetensors", "test.json", "provenance.json"] {
        std::fs::copy(std::path::Path::new(published).join(f), run.join(f)).unwrap();
    }
    run
}

fn sitl() -> String {
    std::env::var("UAVNAV_BETAFLIGHT_SITL").unwrap_or_else(|_| {
        concat!(env!("CARGO_MANIFEST_DIR"), "/../../target/betaflight/betaflight_SITL.elf").to_string()
    })
}

/// One test episode through the firmware: it flies (no crash at arming,
/// more than 5 s of flight: a policy that cannot take off through it ends
/// at once), and the transfer records the vehicle.
#[test]
fn a_published_policy_flies_through_betaflight() {
    assert!(std::path::Path::new(&sitl()).is_file(), "no SITL at {}: run scripts/build-betaflight", sitl());
    let tmp = tempfile::tempdir().unwrap();
    let run = published_copy(tmp.path());
    let out = Command::new("unshare")
        .args(["-rn", "sh", "-c", "ip link set lo up && exec \"$0\" \"$@\""])
        .arg(BIN)
        .arg("eval")
        .arg(&run)
        .args(["--episodes", "1", "--set", "env.vehicle=\"betaflight\"", "--name", "bf", "--json"])
        .env("UAVNAV_BETAFLIGHT_SITL", sitl())
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let m: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(m["episodes"], 1);
    assert!(m["avg_episode_length"].as_f64().unwrap() > 50.0, "{m}");
    let t = std::fs::read_to_string(run.join("transfer/bf/transfer.json")).unwrap();
    assert!(t.contains("betaflight"), "{t}");
}

/// No SITL where it is looked for: one line naming the place, exit 2, and
/// nothing written into the run.
#[test]
fn a_missing_sitl_is_one_line() {
    let tmp = tempfile::tempdir().unwrap();
    let run = published_copy(tmp.path());
    let out = Command::new(BIN)
        .arg("eval")
        .arg(&run)
        .args(["--episodes", "1", "--set", "env.vehicle=\"betaflight\""])
        .env("UAVNAV_BETAFLIGHT_SITL", "/nowhere/betaflight_SITL.elf")
        .output()
        .unwrap();
    one_line_exit_2(
        &out,
        "a built Betaflight SITL: none at /nowhere/betaflight_SITL.elf (build it with scripts/build-betaflight",
    );
    assert!(!run.join("transfer").exists());
}
