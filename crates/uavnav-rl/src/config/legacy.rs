//! Run configs written before the config had sections kept everything in
//! one `[train]` table (`train.per_kappa`, `train.eval_every`, ...). Their
//! keys move to the sections they belong to, so old run directories resume
//! and old `--set` pairs and config files keep working.

/// `(old key in [train], new section, new key)`.
const MOVED: [(&str, &str, &str); 12] = [
    ("target_entropy", "sac", "target_entropy"),
    ("initial_alpha", "sac", "initial_alpha"),
    ("action_noise", "td3", "action_noise"),
    ("policy_delay", "td3", "policy_delay"),
    ("target_noise", "td3", "target_noise"),
    ("target_noise_clip", "td3", "target_noise_clip"),
    ("per_kappa", "per", "kappa"),
    ("per_beta0", "per", "beta0"),
    ("per_epsilon", "per", "epsilon"),
    ("eval_every", "eval", "every"),
    ("eval_episodes", "eval", "episodes"),
    ("test_episodes", "eval", "test_episodes"),
];

/// Moves old `[train]` keys in place; `train.dpca_hidden = 0` (the old
/// sentinel for "the default") becomes an absent `dpca.hidden`.
pub fn upgrade(table: &mut toml::Table) {
    let Some(toml::Value::Table(train)) = table.get_mut("train") else { return };
    let mut moved: Vec<(&str, &str, toml::Value)> = Vec::new();
    for (old, section, key) in MOVED {
        if let Some(v) = train.remove(old) {
            moved.push((section, key, v));
        }
    }
    if let Some(v) = train.remove("dpca_hidden") {
        if v.as_integer() != Some(0) {
            moved.push(("dpca", "hidden", v));
        }
    }
    for (section, key, v) in moved {
        let s = table.entry(section).or_insert_with(|| toml::Value::Table(toml::Table::new()));
        if let toml::Value::Table(s) = s {
            s.insert(key.to_string(), v);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn old_train_keys_move_to_their_sections() {
        let mut t: toml::Table =
            "[train]\nlr = 1e-3\nper_kappa = 0.5\neval_every = 7\ndpca_hidden = 0\n[per]\nbeta0 = 0.3\n"
                .parse()
                .unwrap();
        upgrade(&mut t);
        let want: toml::Table =
            "[train]\nlr = 1e-3\n[per]\nbeta0 = 0.3\nkappa = 0.5\n[eval]\nevery = 7\n".parse().unwrap();
        assert_eq!(t, want);
        let mut t: toml::Table = "[train]\ndpca_hidden = 6\n".parse().unwrap();
        upgrade(&mut t);
        assert_eq!(t["dpca"]["hidden"].as_integer(), Some(6));
    }
}
