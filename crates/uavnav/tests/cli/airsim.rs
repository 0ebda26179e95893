//! A scenario flown in AirSim is connected to only by the envs that fly
//! it: resolving and validating a run or a study opens no connection. A
//! counting proxy in front of `uavnav airsim-server` sees one connection
//! for a short `uavnav train` (its training and evaluation envs share one)
//! and one per job of a short study.

use super::common::{small_set_line, small_train_args, uavnav, uavnav_owned, watch};
use std::io::Write;
use std::net::{TcpListener, TcpStream};
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

/// A proxy on a free port that forwards every connection to `target` and
/// counts them.
fn counting_proxy(target: u16) -> (u16, Arc<AtomicUsize>) {
    let listener = TcpListener::bind("127.0.0.1:0").unwrap();
    let port = listener.local_addr().unwrap().port();
    let count = Arc::new(AtomicUsize::new(0));
    let seen = count.clone();
    std::thread::spawn(move || {
        for client in listener.incoming().map_while(Result::ok) {
            seen.fetch_add(1, Ordering::SeqCst);
            let server = TcpStream::connect(("127.0.0.1", target)).unwrap();
            let (mut c2, mut s2) = (client.try_clone().unwrap(), server.try_clone().unwrap());
            let (mut c, mut s) = (client, server);
            std::thread::spawn(move || {
                let _ = std::io::copy(&mut c2, &mut s2);
                let _ = s2.shutdown(std::net::Shutdown::Write);
            });
            std::thread::spawn(move || {
                let _ = std::io::copy(&mut s, &mut c);
                let _ = c.shutdown(std::net::Shutdown::Write);
            });
        }
    });
    (port, count)
}

/// simple-avoid's preset with an `[airsim]` table naming `port`.
fn airsim_scenario(dir: &Path, port: u16) -> String {
    let preset =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../configs/scenarios/simple-avoid.toml"))
            .unwrap();
    let path = dir.join("airsim-simple-avoid.toml");
    let mut f = std::fs::File::create(&path).unwrap();
    write!(f, "{preset}\n[airsim]\nport = {port}\n").unwrap();
    path.display().to_string()
}

#[test]
fn only_the_envs_flown_connect_to_the_server() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    let args: Vec<String> =
        ["airsim-server", "--scenario", "simple-avoid", "--port", "0"].iter().map(|s| s.to_string()).collect();
    let mut server = watch(&args, &[]);
    let line = server.wait_for("airsim-server: ");
    let port: u16 = line.rsplit(':').next().unwrap().split(' ').next().unwrap().parse().unwrap();
    let (proxy, count) = counting_proxy(port);
    let scenario = airsim_scenario(d, proxy);

    // Bad input with the scenario is refused before any connection.
    let bad = uavnav_owned(&small_train_args("sac", &scenario, 600, 0, &d.join("bad"), &["--set", "train.lr=0"]));
    assert_eq!(bad.status.code(), Some(2));
    assert_eq!(count.load(Ordering::SeqCst), 0, "validation connected");

    let run = uavnav_owned(&small_train_args("sac", &scenario, 600, 0, &d.join("run"), &[]));
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    assert_eq!(count.load(Ordering::SeqCst), 1, "a run's two envs share one connection");

    let study = d.join("s.toml");
    let text = format!(
        "name = \"s\"\nscenario = \"{scenario}\"\nmethods = [\"sac\"]\nproposed = \"sac\"\nseeds = 2\nsteps = 600\n{}",
        small_set_line()
    );
    std::fs::write(&study, text).unwrap();
    let listed =
        uavnav(&["experiment", study.to_str().unwrap(), "--out", d.join("exp").to_str().unwrap(), "--list-jobs"]);
    assert!(listed.status.success(), "{}", String::from_utf8_lossy(&listed.stderr));
    assert_eq!(count.load(Ordering::SeqCst), 1, "listing a study's jobs connected");
    let exp = uavnav(&["experiment", study.to_str().unwrap(), "--out", d.join("exp").to_str().unwrap(), "--jobs", "1"]);
    assert!(exp.status.success(), "{}", String::from_utf8_lossy(&exp.stderr));
    assert_eq!(count.load(Ordering::SeqCst), 3, "a study of two jobs connects once per job");
    let _ = server.child.kill();
}
