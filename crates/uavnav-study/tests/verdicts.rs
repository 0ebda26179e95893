//! The report's verdicts and sentences follow its numbers: a small study's
//! per-seed values are set by hand, the summary computed as `uavnav report`
//! computes it, and the values then perturbed — a difference whose interval
//! comes to cross 0 stops being "different", one whose 90 % interval leaves
//! the margin stops being "equivalent".

use uavnav_sim::rollout::Summary;
use uavnav_study::equivalence::Verdict;
use uavnav_study::metric::RunResult;
use uavnav_study::results::Results;
use uavnav_study::summary::StudySummary;
use uavnav_study::Study;

fn study(margin: Option<f64>) -> Study {
    let equivalence = margin.map_or(String::new(), |m| format!("[equivalence]\nmargins = {{ success_rate = {m} }}\n"));
    let text = format!(
        "name = \"v\"\nscenario = \"nh-center\"\nmethods = [\"sac\", \"dpca-arf-per-sac\"]\nproposed = \"dpca-arf-per-sac\"\nreference = \"sac\"\nseeds = 6\nsteps = 1000\nsecondary = []\n{equivalence}"
    );
    Study::parse(&text, "test").unwrap()
}

fn run(success: f64) -> Option<RunResult> {
    let test = Summary {
        episodes: 50,
        success_rate: success,
        collision_rate: 1.0 - success,
        out_of_bounds_rate: 0.0,
        timeout_rate: 0.0,
        avg_episode_length: 100.0,
        avg_return: 0.0,
        normalized_return: 0.0,
        success_length: None,
        spl: None,
    };
    Some(RunResult { test, late_success: None })
}

/// The primary comparison's verdict and sentence for these per-seed
/// success rates of sac and of the proposed method.
fn judged(sac: &[f64], proposed: &[f64], margin: Option<f64>) -> (Verdict, String, f64) {
    let s = study(margin);
    let results = Results {
        runs: vec![sac.iter().map(|&v| run(v)).collect(), proposed.iter().map(|&v| run(v)).collect()],
        missing: Vec::new(),
    };
    let summary = StudySummary::compute(&s, &results, Vec::new(), Vec::new(), Vec::new());
    let c = &summary.metrics[0].comparisons[0];
    assert_eq!((c.method.as_str(), c.against.as_str()), ("dpca-arf-per-sac", "sac"));
    let r = c.result.as_ref().unwrap();
    (c.verdict.unwrap(), c.sentence.clone().unwrap(), r.equivalent_within)
}

const SAC: [f64; 6] = [0.60, 0.62, 0.64, 0.58, 0.60, 0.62];

fn shifted(by: f64, spread: f64) -> Vec<f64> {
    SAC.iter().enumerate().map(|(i, v)| v + by + spread * (i as f64 - 2.5) / 2.5).collect()
}

#[test]
fn verdicts_follow_the_numbers() {
    // 6 against 6, fully separated by 0.30: p = 2/924, Holm (one comparison) the same.
    let (v, s, _) = judged(&SAC, &shifted(0.30, 0.0), Some(0.1));
    assert_eq!(v, Verdict::Different, "{s}");
    assert!(s.contains("**different**") && s.contains("`dpca-arf-per-sac` is better") && s.contains("+0.300"), "{s}");
    assert!(s.contains("Holm p 0.002"), "{s}");

    // Shifted by 0.02 with the same small spread: equivalent within ±0.1.
    let (v, s, within) = judged(&SAC, &shifted(0.02, 0.0), Some(0.1));
    assert_eq!(v, Verdict::Equivalent, "{s}");
    assert!(s.contains("**equivalent within ±0.100**") && within < 0.1, "{s}");
    // Just above the smallest margin shown, which the 90 % interval sets
    // (the 95 % one, 1.23 times as wide at these 10 degrees of freedom,
    // would not be inside): still equivalent.
    let (v, s, _) = judged(&SAC, &shifted(0.02, 0.0), Some(within * 1.05));
    assert_eq!(v, Verdict::Equivalent, "{s}");
    // The same numbers at a margin below the smallest one shown: neither.
    let (v, s, _) = judged(&SAC, &shifted(0.02, 0.0), Some(within * 0.99));
    assert_eq!(v, Verdict::Neither, "{s}");
    // And with no margin declared no equivalence is claimed.
    let (v, s, _) = judged(&SAC, &shifted(0.02, 0.0), None);
    assert_eq!(v, Verdict::Neither);
    assert!(s.contains("no margin declared, so no equivalence claim"), "{s}");

    // Separated by 0.06 (p = 2/924) but well inside ±0.2: different but within.
    let (v, s, _) = judged(&SAC, &shifted(0.06, 0.0), Some(0.2));
    assert_eq!(v, Verdict::DifferentButEquivalent, "{s}");

    // The difference of 0.30 perturbed: a wide spread makes its interval
    // cross 0 and the verdict "neither", and the sentence says so.
    let (v, s, _) = judged(&SAC, &shifted(0.05, 0.3), Some(0.1));
    assert_eq!(v, Verdict::Neither, "{s}");
    assert!(s.contains("**neither**") && !s.contains("is better"), "{s}");
}

/// The sentence's numbers are the summary's, at the report's precision.
#[test]
fn sentences_print_the_summary_numbers() {
    let s = study(Some(0.1));
    let p: Vec<f64> = shifted(0.02, 0.1);
    let results = Results {
        runs: vec![SAC.iter().map(|&v| run(v)).collect(), p.iter().map(|&v| run(v)).collect()],
        missing: Vec::new(),
    };
    let summary = StudySummary::compute(&s, &results, Vec::new(), Vec::new(), Vec::new());
    let c = &summary.metrics[0].comparisons[0];
    let r = c.result.as_ref().unwrap();
    let sentence = c.sentence.as_ref().unwrap();
    let signed = |x: f64| if x < 0.0 { format!("−{:.3}", -x) } else { format!("+{x:.3}") };
    for x in [r.difference, r.difference_ci.lo, r.difference_ci.hi, r.difference_ci90.lo, r.difference_ci90.hi] {
        assert!(sentence.contains(&signed(x)), "{} not in {sentence}", signed(x));
    }
    assert!(sentence.contains(&format!("TOST p {:.3}", r.tost_p.unwrap())), "{sentence}");
    assert!(sentence.contains(&format!("Holm p {:.3}", r.p_holm)), "{sentence}");
}
