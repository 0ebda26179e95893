//! Configuration text: run configs (as `--config` files and `--set`
//! values) and scenario files. Anything may be refused; nothing may panic.
#![no_main]

use libfuzzer_sys::fuzz_target;
use uavnav_rl::config::{merge, parse_set, RunConfig};
use uavnav_rl::method::base_table;
use uavnav_sim::ScenarioConfig;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    // A --config file over a method's defaults.
    if let Ok(over) = text.parse::<toml::Table>() {
        let mut base = base_table("dpca-arf-per-sac").expect("method");
        merge(&mut base, &over);
        if let Ok(cfg) = RunConfig::from_table(base, "fuzz.toml") {
            // A valid config round-trips through its own file format.
            let again: toml::Table = cfg.to_toml().parse().expect("written configs parse");
            assert_eq!(RunConfig::from_table(again, "again").expect("written configs validate"), cfg);
        }
    }
    // Each line as a --set value.
    for line in text.lines() {
        if let Ok(over) = parse_set(line) {
            let mut base = base_table("sac").expect("method");
            merge(&mut base, &over);
            let _ = RunConfig::from_table(base, "--set");
        }
    }
    // A scenario file.
    let _ = ScenarioConfig::from_toml_str(text, "fuzz-scenario.toml");
});
