//! Replay buffers against brute force: tree sums, sampling frequencies
//! (chi-square), importance weights (Eq. 43) and stale priorities.

use proptest::prelude::*;
use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;
use uavnav_rl::replay::sum_tree::SumTree;
use uavnav_rl::replay::{Per, Transitions};

fn store_with(n: usize, cap: usize) -> Transitions<f64> {
    let mut s = Transitions::new(cap, 2, 1);
    for i in 0..n {
        let f = i as f64;
        s.push(&[f, -f], &[0.5], f, &[f + 1.0, 0.0], i % 7 == 0);
    }
    s
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn tree_sum_and_min_equal_brute_force(cap in 1usize..200, updates in prop::collection::vec((0usize..200, 0.0f64..10.0), 1..300)) {
        let mut t = SumTree::new(cap);
        let mut brute = vec![None; cap];
        for (i, v) in updates {
            let i = i % cap;
            t.set(i, v);
            brute[i] = Some(v);
        }
        let set: Vec<f64> = brute.iter().flatten().copied().collect();
        let sum: f64 = set.iter().sum();
        prop_assert!((t.total() - sum).abs() <= 1e-9 * (1.0 + sum));
        prop_assert_eq!(t.min(), set.iter().copied().fold(f64::INFINITY, f64::min));
        // find(u) returns the slot whose prefix range holds u.
        if sum > 0.0 {
            for k in 0..20 {
                let u = sum * (k as f64 + 0.5) / 20.0;
                let j = t.find(u);
                let before: f64 = (0..j).map(|i| brute[i].unwrap_or(0.0)).sum();
                prop_assert!(before <= u + 1e-9 && u < before + brute[j].unwrap_or(0.0) + 1e-9);
            }
        }
    }

    /// The batch operations are the one-at-a-time ones: the same tree
    /// (every node, bit for bit) and the same slots.
    #[test]
    fn batch_set_and_find_equal_one_at_a_time(
        cap in 1usize..300,
        rounds in prop::collection::vec(prop::collection::vec((0usize..300, 0.0f64..10.0), 1..130), 1..6),
        draws in prop::collection::vec(0.0f64..1.0, 1..130),
    ) {
        let (mut one, mut batch) = (SumTree::new(cap), SumTree::new(cap));
        for items in rounds {
            let items: Vec<(usize, f64)> = items.into_iter().map(|(i, v)| (i % cap, v)).collect();
            for &(i, v) in &items {
                one.set(i, v);
            }
            batch.set_all(&items);
            prop_assert_eq!(&one, &batch);
        }
        let us: Vec<f64> = draws.iter().map(|d| d * one.total()).collect();
        let each: Vec<usize> = us.iter().map(|&u| one.find(u)).collect();
        prop_assert_eq!(batch.find_all(&us), each);
    }

    #[test]
    fn weights_are_eq_43_by_brute_force(prios in prop::collection::vec(0.0f64..5.0, 4..60), beta in 0.0f64..1.0) {
        let n = prios.len();
        let store = store_with(n, n);
        let mut per = Per::new(n, 0.6, 1e-6);
        for i in 0..n {
            per.on_push(i);
        }
        // Set priorities through the update path: p = |δ| + ε.
        let all = store.gather((0..n).collect());
        per.update(&store, &all, &prios);
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(3);
        let b = per.sample(&store, 16, beta, &mut rng);
        let p: Vec<f64> = prios.iter().map(|d| (d.abs() + 1e-6f64).powf(0.6)).collect();
        let total: f64 = p.iter().sum();
        let w = |j: usize| (n as f64 * p[j] / total).powf(-beta);
        let w_max = (0..n).map(w).fold(0.0, f64::max);
        for (k, &j) in b.index.iter().enumerate() {
            prop_assert!((b.weights[k] - w(j) / w_max).abs() < 1e-9, "slot {} weight {} vs {}", j, b.weights[k], w(j) / w_max);
        }
    }
}

#[test]
fn sampling_frequencies_match_p_j_chi_square() {
    let n = 20;
    let store = store_with(n, n);
    let mut per = Per::new(n, 0.6, 1e-6);
    for i in 0..n {
        per.on_push(i);
    }
    let td: Vec<f64> = (0..n).map(|i| 0.1 + i as f64 * 0.3).collect();
    per.update(&store, &store.gather((0..n).collect()), &td);
    let p: Vec<f64> = td.iter().map(|d| (d + 1e-6f64).powf(0.6)).collect();
    let total: f64 = p.iter().sum();
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(11);
    let mut counts = vec![0u64; n];
    let draws = 4000;
    for _ in 0..draws {
        for j in per.sample(&store, 32, 0.4, &mut rng).index {
            counts[j] += 1;
        }
    }
    let total_draws = (draws * 32) as f64;
    let chi2: f64 = (0..n)
        .map(|j| {
            let e = total_draws * p[j] / total;
            (counts[j] as f64 - e).powi(2) / e
        })
        .sum();
    // 19 degrees of freedom: the 99.9% quantile is 43.8. Stratified sampling
    // is less variable than independent draws, so this is conservative.
    assert!(chi2 < 43.8, "chi-square {chi2}, counts {counts:?}");
}

#[test]
fn new_transitions_enter_at_the_max_priority_and_stale_updates_are_dropped() {
    let cap = 4;
    let mut store = store_with(cap, cap);
    let mut per = Per::new(cap, 1.0, 0.0);
    for i in 0..cap {
        per.on_push(i);
    }
    assert_eq!(per.total(), 4.0); // initial max priority 1
    let batch = store.gather(vec![0, 1]);
    per.update(&store, &batch, &[3.0, 0.5]);
    assert_eq!((per.priority(0), per.priority(1), per.max_priority()), (3.0, 0.5, 3.0));
    // Slot 0 is overwritten (the ring wraps); then a late update for the old
    // slot-0 sample arrives and must be ignored.
    let slot = store.push(&[9.0, 9.0], &[0.0], 1.0, &[0.0, 0.0], false);
    assert_eq!(slot, 0);
    per.on_push(slot);
    assert_eq!(per.priority(0), 3.0); // the new transition has the max priority
    per.update(&store, &batch, &[100.0, 2.0]);
    assert_eq!(per.priority(0), 3.0, "stale priority written into an overwritten slot");
    assert_eq!(per.priority(1), 2.0);
    assert_eq!(per.max_priority(), 3.0);
}

#[test]
fn the_ring_buffer_overwrites_the_oldest_and_samples_uniformly() {
    let mut s = store_with(10, 4);
    assert_eq!((s.len(), s.pos()), (4, 2));
    // Slots hold transitions 8, 9, 6, 7.
    assert_eq!(s.rewards(), [8.0, 9.0, 6.0, 7.0]);
    assert_eq!(s.dones(), [0.0, 0.0, 0.0, 1.0]);
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(5);
    let mut counts = [0u32; 4];
    for _ in 0..4000 {
        for &j in &s.sample_uniform(8, &mut rng).index {
            counts[j] += 1;
        }
    }
    let chi2: f64 = counts.iter().map(|&c| (c as f64 - 8000.0).powi(2) / 8000.0).sum();
    assert!(chi2 < 16.3, "{counts:?}"); // 3 dof, 99.9%
    s.push(&[0.0, 0.0], &[0.0], 42.0, &[0.0, 0.0], true);
    assert_eq!(s.rewards()[2], 42.0);
}

#[test]
fn a_saved_replay_loads_back_equal() {
    use uavnav_rl::config::PerSection;
    use uavnav_rl::replay::{Dims, Replay};
    use uavnav_rl::tensor_file::{Loaded, TensorFile};
    let per = PerSection { kappa: 0.6, beta0: 0.4, epsilon: 1e-6 };
    for prioritized in [false, true] {
        let cfg = prioritized.then_some(&per);
        let dims = Dims { obs: 2, pixels: 0, act: 1 };
        let mut r = Replay::new(5, dims, cfg);
        for i in 0..7 {
            let f = i as f32;
            r.push(&[f, 1.0], &[0.5], f, &[f + 1.0, 0.0], i == 3);
        }
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(1);
        let batch = r.sample(3, 0.5, &mut rng);
        r.update_priorities(&batch, &[0.3, 2.0, 0.1]);
        let mut f = TensorFile::default();
        r.save(&mut f);
        let d = tempfile::tempdir().unwrap();
        f.write(&d.path().join("r.safetensors")).unwrap();
        let back = Replay::load(
            &Loaded::open(&d.path().join("r.safetensors")).unwrap(),
            5,
            dims,
            cfg,
            r.cursor(),
            r.max_priority(),
        )
        .unwrap();
        assert_eq!(back, r, "prioritized = {prioritized}");
        // A cursor outside the buffer is refused, naming the file.
        let e = Replay::load(
            &Loaded::open(&d.path().join("r.safetensors")).unwrap(),
            5,
            dims,
            cfg,
            (5, 5),
            r.max_priority(),
        );
        assert!(e.unwrap_err().to_string().contains("r.safetensors: buffer position 5"));
    }
}

/// Transitions with an image: what a batch gives back is what was pushed
/// (the image's levels k/255 exactly, the rest as it was), an episode's
/// s' and the next s share one frame (so frames ≈ transitions +
/// episodes, never over 2·capacity + 1, and reused once overwritten), and
/// the store saved and loaded is equal and samples alike.
#[test]
fn images_are_stored_once_in_eight_bits() {
    use rand::RngExt;
    use uavnav_rl::replay::frames::level;
    use uavnav_rl::tensor_file::{Loaded, TensorFile};
    let (pixels, rest, cap) = (12, 3, 50);
    let d = pixels + rest;
    let mut r = Xoshiro256PlusPlus::seed_from_u64(5);
    let state = |r: &mut Xoshiro256PlusPlus| -> Vec<f32> {
        let mut s: Vec<f32> = (0..pixels).map(|_| level::<f32>(r.random_range(0..=255u8))).collect();
        s.extend((0..rest).map(|_| r.random_range(-1.0f32..1.0)));
        s
    };
    let mut store = Transitions::<f32>::with_image(cap, d, 2, pixels);
    let mut pushed: Vec<(Vec<f32>, Vec<f32>)> = Vec::new();
    let (mut s, mut episodes) = (state(&mut r), 1);
    for t in 0..400 {
        let next = state(&mut r);
        let end = t % 9 == 8;
        store.push(&s, &[0.1, 0.2], t as f32, &next, end);
        pushed.push((s.clone(), next.clone()));
        s = if end {
            episodes += 1;
            state(&mut r)
        } else {
            next
        };
        let frames = store.frames().unwrap().len();
        assert!(frames <= 2 * cap + 1, "step {t}: {frames} frames");
        if t + 1 == cap {
            // Before anything is overwritten: one frame per transition and one per episode start.
            assert_eq!(frames, cap + episodes, "a frame per s' and per first s");
        }
    }
    let live = &pushed[pushed.len() - cap..];
    let pos = store.pos();
    let check = |store: &Transitions<f32>| {
        let batch = store.gather((0..cap).collect());
        for slot in 0..cap {
            let (o, n) = &live[(slot + cap - pos) % cap];
            assert_eq!(&batch.obs[slot * d..(slot + 1) * d], &o[..], "slot {slot}: s");
            assert_eq!(&batch.next_obs[slot * d..(slot + 1) * d], &n[..], "slot {slot}: s'");
        }
    };
    check(&store);
    // Overwritten frames are written again: memory stays at about one frame per transition.
    assert!(store.frames().unwrap().len() < cap + cap / 4, "{} frames", store.frames().unwrap().len());
    let mut f = TensorFile::default();
    store.save(&mut f);
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("r.safetensors");
    f.write(&path).unwrap();
    let back =
        Transitions::<f32>::load(&Loaded::open(&path).unwrap(), cap, d, 2, pixels, store.pos(), store.len()).unwrap();
    assert_eq!(back, store);
    check(&back);
}
