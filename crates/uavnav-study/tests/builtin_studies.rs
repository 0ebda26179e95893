//! The built-in studies: each parses, every arm's config resolves and every
//! grid default is the methods' own value (`Study::plan`, then `Plan::prepare` into a scratch
//! directory), and the grids have the points counted here by hand.

use uavnav_study::study::{builtin_names, Study};

#[test]
fn every_builtin_study_prepares_with_the_arms_counted_by_hand() {
    // sensitivity-3d: 2 defaults + arf_scale 2 + kappa 2 + beta0 1 + width 2
    // (dpca-arf-per-sac only) + lr 2 × 2 + batch 1 × 2 methods = 15.
    // variants-3d: 2 defaults + 4 variants × 1 other level × 2 methods = 10.
    // robustness-3d: 3 methods × {nominal, randomized} = 6.
    // generalization-3d: 3 methods × 2 map sets × 3 difficulties (factorial) = 18.
    // dynamic-3d: 3 methods.
    // flight-3d: 2 defaults (quadrotor) + vehicle 1 other level + airframe
    // 1 other level, × 2 methods = 6.
    // perception-3d: 2 methods × 3 observations × 2 maps (factorial) = 12.
    let want = [
        ("ablation-2d", 5),
        ("main-3d", 5),
        ("ablation-3d", 9),
        ("sensitivity-3d", 15),
        ("variants-3d", 10),
        ("robustness-3d", 6),
        ("generalization-3d", 18),
        ("dynamic-3d", 3),
        ("flight-3d", 6),
        ("perception-3d", 12),
    ];
    assert_eq!(builtin_names(), want.map(|(n, _)| n));
    for (name, arms) in want {
        let study = Study::resolve(name).unwrap();
        assert_eq!(study.arms().len(), arms, "{name}");
        assert_eq!(study.jobs(std::path::Path::new("x")).len() as u64, arms as u64 * study.seeds);
        let dir = tempfile::tempdir().unwrap();
        let plan = study.plan().unwrap_or_else(|e| panic!("{name}: {e}"));
        plan.prepare(dir.path()).unwrap_or_else(|e| panic!("{name}: {e}"));
    }
    let s = Study::resolve("sensitivity-3d").unwrap();
    let labels: Vec<String> = s.arms().into_iter().map(|a| a.label).collect();
    assert!(
        labels.contains(&"sac@lr=0.001".to_string()) && labels.contains(&"dpca-arf-per-sac@dpca_width=10".to_string())
    );
    assert!(!labels.iter().any(|l| l.starts_with("sac@kappa")), "kappa is the proposed method's only");
    // Labelled levels name the arms; the test conditions are declared.
    let r = Study::resolve("robustness-3d").unwrap();
    assert!(r.arms().iter().any(|a| a.label == "td3@training=randomized"));
    assert_eq!(r.tests.len(), 12);
    assert_eq!(r.controllers, ["straight", "apf"]);
    let f = Study::resolve("flight-3d").unwrap();
    assert!(f.confirmatory && f.seeds >= 20 && f.tests.len() == 9);
    // Betaflight on seeds 0-2 and 5 episodes, against our controller on the same.
    let bf = f.tests.iter().find(|t| t.name == "betaflight-first-5").unwrap();
    assert_eq!((bf.seeds, bf.episodes, bf.against.as_deref()), (Some([0, 2]), Some(5), Some("quadrotor-first-5")));
    assert!(f.arms().iter().any(|a| a.label == "sac@vehicle=kinematic"));
    let g = Study::resolve("generalization-3d").unwrap();
    assert!(g.arms().iter().any(|a| a.label == "sac@maps=random,difficulty=hard"));
}
