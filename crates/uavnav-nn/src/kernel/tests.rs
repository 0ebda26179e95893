//! The kernel against the general GEMM and an f64 reference.

use super::*;
use crate::scalar::general_product;
use crate::simd::Level;
use rand::{RngExt, SeedableRng};

/// Skips what this CPU cannot run, visibly: prints `SKIPPED: what (why)`
/// and appends the line to `$UAVNAV_SKIP_LOG`, whose lines the test
/// command counts in its summary (so that on an AVX2 machine nobody is
/// told the AVX-512 path was checked).
fn skip(what: &str, why: &str) {
    let line = format!("SKIPPED: {what} ({why})");
    eprintln!("{line}");
    if let Some(log) = std::env::var_os("UAVNAV_SKIP_LOG") {
        use std::io::Write;
        if let Ok(mut f) = std::fs::OpenOptions::new().create(true).append(true).open(log) {
            let _ = writeln!(f, "{line}");
        }
    }
}

/// `init + A·B` in f64, element by element.
#[allow(clippy::too_many_arguments)]
fn reference(m: usize, k: usize, n: usize, a: &[f32], rsa: usize, csa: usize, b: &[f32], rsb: usize) -> Vec<f64> {
    let mut c = vec![0.0; m * n];
    for r in 0..m {
        for j in 0..n {
            c[r * n + j] = (0..k).map(|p| a[r * rsa + p * csa] as f64 * b[p * rsb + j] as f64).sum();
        }
    }
    c
}

/// Every vector unit this CPU has, on random shapes (edges included:
/// 1, just below and above a vector and a panel), strides (A read down
/// its columns as the weight gradient does) and all three starts,
/// against the general GEMM and an f64 reference.
#[test]
fn the_kernel_matches_the_general_gemm_and_f64() {
    let mut levels = vec![];
    if is_x86_feature_detected!("avx512f") && is_x86_feature_detected!("fma") {
        levels.push(Level::Avx512);
    } else {
        skip("avx512", "this CPU has no AVX-512F: the AVX-512 kernel against gemm and f64 is unchecked here");
    }
    if is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma") {
        levels.push(Level::Avx2);
    }
    let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(7);
    let dims = [1, 2, 3, 7, 8, 9, 15, 16, 17, 31, 33, 63, 64, 65, 100, 129];
    let pick = |rng: &mut rand_xoshiro::Xoshiro256PlusPlus| dims[rng.random_range(0..dims.len())];
    for level in levels {
        for case in 0..400 {
            let (m, k, n) = (pick(&mut rng), pick(&mut rng), pick(&mut rng));
            let transposed = case % 2 == 1;
            let (rsa, csa) = if transposed { (1, m + 3) } else { (k + 2, 1) };
            let pad = rng.random_range(0..4usize);
            let (rsb, rsc) = (n + pad, n + 1);
            let mut val = || rng.random_range(-1.0f32..1.0);
            let a: Vec<f32> = (0..(m - 1) * rsa + (k - 1) * csa + 1).map(|_| val()).collect();
            let b: Vec<f32> = (0..(k - 1) * rsb + n).map(|_| val()).collect();
            let bias: Vec<f32> = (0..n).map(|_| val()).collect();
            let c0: Vec<f32> = (0..(m - 1) * rsc + n).map(|_| val()).collect();
            let exact = reference(m, k, n, &a, rsa, csa, &b, rsb);
            for which in 0..3 {
                let init = [Init::Zero, Init::Bias(&bias), Init::Accumulate][which];
                let (mut ours, mut gemm) = (c0.clone(), c0.clone());
                let then = Epilogue::None;
                assert!(product_on(
                    level,
                    &mut Product { m, k, n, a: &a, rsa, csa, b: &b, rsb, init, then, c: &mut ours, rsc }
                ));
                general_product(Product { m, k, n, a: &a, rsa, csa, b: &b, rsb, init, then, c: &mut gemm, rsc });
                for r in 0..m {
                    for j in 0..n {
                        let start = match which {
                            0 => 0.0,
                            1 => bias[j] as f64,
                            _ => c0[r * rsc + j] as f64,
                        };
                        let want = start + exact[r * n + j];
                        let (x, y) = (ours[r * rsc + j] as f64, gemm[r * rsc + j] as f64);
                        // k products of values below 1 in f32: a few ulp of k.
                        let tol = 4e-7 * (k as f64 + 1.0);
                        assert!(
                            (x - want).abs() <= tol && (x - y).abs() <= 2.0 * tol,
                            "{level:?} {m}x{k}x{n} init {which} at ({r}, {j}): ours {x}, gemm {y}, f64 {want}"
                        );
                    }
                    // Padding between rows of C is not touched.
                    for j in n..rsc.min(ours.len() - r * rsc) {
                        assert_eq!(ours[r * rsc + j], c0[r * rsc + j], "{level:?} wrote past column {n}");
                    }
                }
            }
        }
    }
}

/// AVX-512 and AVX2 give the same bits (one FMA chain per element in
/// the same order; sixteen chains and one tree in the narrow form), so a
/// run does not depend on which one the CPU has.
#[test]
fn avx512_and_avx2_round_the_same() {
    if !(is_x86_feature_detected!("avx512f") && is_x86_feature_detected!("avx2")) {
        return skip("avx512", "this CPU lacks AVX-512F or AVX2: that both units round the same is unchecked here");
    }
    let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(3);
    // Register tiles; the dot form with one column and with three.
    for (m, k, n) in [(37, 29, 70), (37, 71, 1), (21, 40, 3), (5, 9, 1)] {
        let a: Vec<f32> = (0..m * k).map(|_| rng.random_range(-1.0f32..1.0)).collect();
        let b: Vec<f32> = (0..k * n).map(|_| rng.random_range(-1.0f32..1.0)).collect();
        let bias: Vec<f32> = (0..n).map(|_| rng.random_range(-1.0f32..1.0)).collect();
        let run = |level| {
            let mut c = vec![0.0f32; m * n];
            let (rsa, rsb, then, init) = (k, n, Epilogue::None, Init::Bias(&bias));
            let mut p = Product { m, k, n, a: &a, rsa, csa: 1, b: &b, rsb, init, then, c: &mut c, rsc: n };
            assert!(product_on(level, &mut p));
            c
        };
        let (x, y) = (run(Level::Avx512), run(Level::Avx2));
        assert!(x.iter().zip(&y).all(|(p, q)| p.to_bits() == q.to_bits()), "{m}x{k}x{n}");
    }
}

/// A fused activation stores what the product followed by the
/// separate pass stores, bit for bit, NaN included.
#[test]
fn fused_activations_equal_the_separate_passes() {
    use crate::fast_math::tanh_slice_f32;
    let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(11);
    // 29 × 41 elements: a partial last vector on both units.
    let (m, k, n) = (29, 17, 41);
    let mut a: Vec<f32> = (0..m * k).map(|_| rng.random_range(-3.0f32..3.0)).collect();
    a[5 * k] = f32::NAN;
    let b: Vec<f32> = (0..k * n).map(|_| rng.random_range(-1.0f32..1.0)).collect();
    for level in [Level::Avx512, Level::Avx2] {
        if level == Level::Avx512 && !is_x86_feature_detected!("avx512f") || !is_x86_feature_detected!("avx2") {
            skip(&format!("{level:?}").to_lowercase(), "this CPU lacks it: its fused activations are unchecked here");
            continue;
        }
        let run = |then| {
            let mut c = vec![0.0f32; m * n];
            let mut p =
                Product { m, k, n, a: &a, rsa: k, csa: 1, b: &b, rsb: n, init: Init::Zero, then, c: &mut c, rsc: n };
            assert!(product_on(level, &mut p));
            c
        };
        let plain = run(Epilogue::None);
        let mut tanh = plain.clone();
        tanh_slice_f32(&mut tanh);
        let relu: Vec<f32> = plain.iter().map(|v| v.max(0.0)).collect();
        let same = |x: &[f32], y: &[f32]| x.iter().zip(y).all(|(p, q)| p.to_bits() == q.to_bits());
        assert!(same(&run(Epilogue::Tanh), &tanh), "{level:?} tanh");
        assert!(same(&run(Epilogue::Relu), &relu), "{level:?} relu");
        assert!(tanh[5 * n].is_nan() && relu[5 * n] == 0.0);
    }
}
