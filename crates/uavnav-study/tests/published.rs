//! The published studies in `docs/results/` say what their files say:
//! every `report.json` is what `uavnav report` computes now from the run
//! files beside it, and the generated block of `docs/results/README.md`
//! (each study's verdicts and shared runs) is what those reports give.
//! After a change to the statistics, rebuild the reports (`uavnav report
//! docs/results/STUDY`) and the block (`UAVNAV_BLESS=1 cargo test -p
//! uavnav-study --test published`).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use uavnav_study::report::{analyse, json};
use uavnav_study::summary::StudySummary;

const BEGIN: &str = "<!-- generated: verdicts and shared runs";
const END: &str = "<!-- end of generated -->";

fn results_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/results")
}

fn studies() -> Vec<(String, PathBuf)> {
    let mut out: Vec<(String, PathBuf)> = std::fs::read_dir(results_dir())
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.join("experiment.toml").is_file())
        .map(|p| (p.file_name().unwrap().to_string_lossy().into_owned(), p))
        .collect();
    out.sort();
    out
}

/// The README's block for these studies' summaries.
fn block(summaries: &[(String, StudySummary)]) -> String {
    let mut md = format!(
        "{BEGIN} from each study's report.json by `UAVNAV_BLESS=1 cargo test -p uavnav-study --test published`; do not edit -->\n"
    );
    for (name, s) in summaries {
        let primary = s.metrics.iter().find(|m| m.primary).expect("a primary metric");
        md += &format!("\n**{name}** ({} seeds; [report]({name}/report.md)):\n\n", s.seeds);
        for c in &primary.comparisons {
            if let Some(sentence) = &c.sentence {
                md += &format!("- {sentence}\n");
            }
        }
        if s.shared.is_empty() {
            md += "- Shared runs: none.\n";
        } else {
            let parts: Vec<String> = uavnav_study::shared::by_arm(&s.shared)
                .into_iter()
                .map(|(arm, n, w)| format!("`{arm}` {n} (also in {})", w.into_iter().collect::<Vec<_>>().join(", ")))
                .collect();
            md += &format!(
                "- Shared runs ({} of them, not independent of those studies'): {}.\n",
                s.shared.len(),
                parts.join("; ")
            );
        }
    }
    md + "\n" + END
}

#[test]
fn published_reports_are_what_their_files_give() {
    let mut summaries = Vec::new();
    for (name, dir) in studies() {
        let analysis = analyse(&dir).unwrap_or_else(|e| panic!("{name}: {e}"));
        let now = json(&analysis.summary);
        let published = std::fs::read_to_string(dir.join("report.json")).unwrap();
        assert!(now == published, "{name}: report.json is stale: run `uavnav report docs/results/{name}`");
        summaries.push((name, analysis.summary));
    }
    let readme_path = results_dir().join("README.md");
    let readme = std::fs::read_to_string(&readme_path).unwrap();
    let (Some(a), Some(b)) = (readme.find(BEGIN), readme.find(END)) else {
        panic!("docs/results/README.md has no generated block ({BEGIN} ... {END})")
    };
    let want = block(&summaries);
    if readme[a..b + END.len()] != want {
        if std::env::var_os("UAVNAV_BLESS").is_some() {
            let text = format!("{}{want}{}", &readme[..a], &readme[b + END.len()..]);
            std::fs::write(&readme_path, text).unwrap();
        } else {
            panic!("docs/results/README.md's generated block is stale: run UAVNAV_BLESS=1 cargo test -p uavnav-study --test published\nwant:\n{want}");
        }
    }
}

/// Every number of `report.json`, anywhere in it.
fn numbers(v: &serde_json::Value, out: &mut Vec<f64>) {
    match v {
        serde_json::Value::Number(n) => out.extend(n.as_f64()),
        serde_json::Value::Array(a) => a.iter().for_each(|x| numbers(x, out)),
        serde_json::Value::Object(o) => o.values().for_each(|x| numbers(x, out)),
        _ => {}
    }
}

/// Every interval of `report.json` as (lo, hi, the numbers beside it: the
/// mean, difference or change it belongs to).
fn intervals(v: &serde_json::Value, out: &mut Vec<(f64, f64, Vec<f64>)>) {
    match v {
        serde_json::Value::Array(a) => a.iter().for_each(|x| intervals(x, out)),
        serde_json::Value::Object(o) => {
            let beside: Vec<f64> = o.values().filter_map(|x| x.as_f64()).collect();
            for x in o.values() {
                if let (Some(lo), Some(hi)) =
                    (x.get("lo").and_then(|v| v.as_f64()), x.get("hi").and_then(|v| v.as_f64()))
                {
                    out.push((lo, hi, beside.clone()));
                }
                intervals(x, out);
            }
        }
        _ => {}
    }
}

/// A printed number (`−0.104`, `+0.13`, `0.5`) and its digits after the point.
fn parse_number(token: &str) -> Option<Printed> {
    let t = token.trim().replace('−', "-").replace('+', "");
    let digits = t.split_once('.').map_or(0, |(_, d)| d.len());
    t.parse().ok().filter(|_| digits > 0).map(|x| (x, digits))
}

/// `x` printed at `digits` decimals is `v`.
fn prints_as(x: f64, digits: usize, v: f64) -> bool {
    let scale = 10f64.powi(digits as i32);
    ((v * scale).round() - x * scale).abs() < 0.5 || (v.abs() < 0.5 / scale && x == 0.0)
}

/// A number as printed: its value and its digits after the point.
type Printed = (f64, usize);

/// The intervals `[a, b]` of `text`, each with the number printed just
/// before it, if any (`+0.005 [−0.084, 0.097]`), and as shown.
fn quoted_intervals(text: &str) -> Vec<(Option<Printed>, Printed, Printed, String)> {
    let mut out = Vec::new();
    for (i, _) in text.match_indices('[') {
        let Some(close) = text[i..].find(']') else { continue };
        let inner = &text[i + 1..i + close];
        let Some((a, b)) = inner.split_once(',') else { continue };
        let (Some(a), Some(b)) = (parse_number(a), parse_number(b)) else { continue };
        let before = text[..i].trim_end().rsplit(|c: char| c.is_whitespace() || c == '(').next().unwrap_or("");
        out.push((parse_number(before.trim_end_matches(',')), a, b, text[i..=i + close].to_string()));
    }
    out
}

/// The decimal numbers of `text` (`0.632`, `−0.104`, `+0.13`), each with
/// its digits after the point; those followed by a unit (a time, a speed,
/// a share in per cent) or by `†` (marked as from outside the reports)
/// are left out.
fn quoted_numbers(text: &str) -> Vec<(f64, usize, String)> {
    let chars: Vec<char> = text.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let starts = chars[i].is_ascii_digit() && (i == 0 || !(chars[i - 1].is_ascii_digit() || chars[i - 1] == '.'));
        if !starts {
            i += 1;
            continue;
        }
        let mut j = i;
        while j < chars.len() && chars[j].is_ascii_digit() {
            j += 1;
        }
        let decimal = j + 1 < chars.len() && chars[j] == '.' && chars[j + 1].is_ascii_digit();
        if !decimal {
            i = j;
            continue;
        }
        let mut k = j + 1;
        while k < chars.len() && chars[k].is_ascii_digit() {
            k += 1;
        }
        let token: String = chars[i..k].iter().collect();
        let rest: String = chars[k..chars.len().min(k + 6)].iter().collect();
        let unit = ["†", " s", " min", " h", " m/s", " m ", " m,", " m)", " %", " MiB", " GB", "×", " ×"]
            .iter()
            .any(|u| rest.starts_with(u));
        if !unit {
            out.push((token.parse().unwrap(), k - j - 1, token));
        }
        i = k;
    }
    out
}

/// Each published report.json, by study.
fn reports() -> BTreeMap<String, serde_json::Value> {
    studies()
        .into_iter()
        .map(|(name, dir)| {
            let text = std::fs::read_to_string(dir.join("report.json")).unwrap();
            (name, serde_json::from_str(&text).unwrap())
        })
        .collect()
}

/// Each study section's hand-written commentary ("What it says" to the
/// section's end), with the reports it may quote: its own and those of the
/// studies it names.
fn commentaries<'a, T>(readme: &'a str, of: &'a BTreeMap<String, T>) -> Vec<(&'a str, &'a str, Vec<&'a T>)> {
    let mut out = Vec::new();
    for section in readme.split("\n## ").skip(1) {
        let Some(name) = section.split_whitespace().next().filter(|n| of.contains_key(*n)) else { continue };
        let Some(start) = section.find("- What it says") else { continue };
        let text = &section[start..];
        let cited = of.iter().filter(|(n, _)| *n == name || text.contains(n.as_str())).map(|(_, v)| v).collect();
        out.push((name, text, cited));
    }
    out
}

/// The commentary quotes only numbers its reports have at the printed
/// precision.
#[test]
fn the_commentary_quotes_the_reports() {
    let readme = std::fs::read_to_string(results_dir().join("README.md")).unwrap();
    let all: BTreeMap<String, Vec<f64>> = reports()
        .into_iter()
        .map(|(name, v)| {
            let mut out = Vec::new();
            numbers(&v, &mut out);
            (name, out)
        })
        .collect();
    let (mut checked, mut missing) = (0, Vec::new());
    for (name, text, cited) in commentaries(&readme, &all) {
        for (x, digits, token) in quoted_numbers(text) {
            let scale = 10f64.powi(digits as i32);
            let found = cited.iter().any(|vs| vs.iter().any(|v| ((v.abs() * scale).round() - x * scale).abs() < 0.5));
            checked += 1;
            if !found {
                missing.push(format!("{name}: {token}"));
            }
        }
    }
    assert!(checked > 300, "only {checked} numbers found: did the sections' headings change?");
    assert!(missing.is_empty(), "numbers in docs/results/README.md that no report holds: {missing:?}");
}

/// Every interval the commentary prints is one interval of its reports:
/// both ends together, and with the mean or difference printed before it,
/// that number beside it. A number found anywhere (the test above) can be
/// a stale end that happens to equal some other number; a pair of ends
/// cannot, by chance, as easily.
#[test]
fn the_commentary_quotes_whole_intervals() {
    let readme = std::fs::read_to_string(results_dir().join("README.md")).unwrap();
    let all: BTreeMap<String, Vec<(f64, f64, Vec<f64>)>> = reports()
        .into_iter()
        .map(|(name, v)| {
            let mut out = Vec::new();
            intervals(&v, &mut out);
            (name, out)
        })
        .collect();
    let (mut checked, mut missing) = (0, Vec::new());
    for (name, text, cited) in commentaries(&readme, &all) {
        for (centre, (a, da), (b, db), shown) in quoted_intervals(text) {
            let found = cited.iter().flat_map(|v| v.iter()).any(|(lo, hi, beside)| {
                prints_as(a, da, *lo)
                    && prints_as(b, db, *hi)
                    && centre.is_none_or(|(x, dx)| beside.iter().any(|v| prints_as(x, dx, *v)))
            });
            checked += 1;
            if !found {
                let c = centre.map_or(String::new(), |(x, _)| format!("{x} "));
                missing.push(format!("{name}: {c}{shown}"));
            }
        }
    }
    assert!(checked > 60, "only {checked} intervals found: did the sections' headings change?");
    assert!(missing.is_empty(), "intervals in docs/results/README.md that no report holds: {missing:?}");
}
