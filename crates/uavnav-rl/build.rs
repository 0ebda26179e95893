//! Build facts a run records as its provenance (`provenance.json`): the
//! commit, the compiler, and the versions of the crates whose arithmetic or
//! random streams decide a run's numbers.

use std::process::Command;

/// Crates whose versions can change a run's bits.
const DEPENDENCIES: [&str; 6] = ["gemm", "rand", "rand_distr", "rand_xoshiro", "safetensors", "serde_json"];

fn run(cmd: &str, args: &[&str]) -> Option<String> {
    let out = Command::new(cmd).args(args).output().ok()?;
    out.status.success().then(|| String::from_utf8_lossy(&out.stdout).trim().to_string())
}

fn main() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let git = |args: &[&str]| {
        let mut a = vec!["-C", root.to_str().unwrap_or(".")];
        a.extend_from_slice(args);
        run("git", &a)
    };
    let commit = git(&["rev-parse", "HEAD"]).map_or_else(
        || "unknown".to_string(),
        |c| {
            let dirty = git(&["status", "--porcelain", "--untracked-files=no"]).is_some_and(|s| !s.is_empty());
            if dirty {
                format!("{c}-modified")
            } else {
                c
            }
        },
    );
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let rustc = run(&rustc, &["--version"]).unwrap_or_else(|| "unknown".into());
    let lock = std::fs::read_to_string(root.join("Cargo.lock")).unwrap_or_default();
    let mut deps = Vec::new();
    for d in DEPENDENCIES {
        let needle = format!("name = \"{d}\"\nversion = \"");
        let v = lock.find(&needle).map(|i| &lock[i + needle.len()..]).and_then(|r| r.split('"').next());
        deps.push(format!("{d}={}", v.unwrap_or("unknown")));
    }
    println!("cargo:rustc-env=UAVNAV_COMMIT={commit}");
    println!("cargo:rustc-env=UAVNAV_RUSTC={rustc}");
    println!("cargo:rustc-env=UAVNAV_DEPENDENCIES={}", deps.join(","));
    for f in [".git/HEAD", ".git/index", "Cargo.lock"] {
        println!("cargo:rerun-if-changed={}", root.join(f).display());
    }
}
