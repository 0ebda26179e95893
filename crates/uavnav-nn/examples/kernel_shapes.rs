//! Our small-shape kernel against the general GEMM (the `gemm` crate) on
//! the products of the default networks (batch 128), interleaved, medians
//! of 21 rounds of 200 calls: `cargo run --release -p uavnav-nn --example
//! kernel_shapes`. Pin it to one core (`taskset -c 0`) for steadier numbers.
//! `BATCH=n` changes the batch, `LAYER=10x64` keeps one layer. With
//! AVX-512 or AVX2 it also times a loop of nothing but independent FMAs
//! (this core's peak, which on this VM moves by ±25 % from minute to
//! minute), interleaved with the products, and gives each product's rate
//! of multiply-adds as a share of it.

// The peak loop is std::arch intrinsics on registers only.
#![allow(unsafe_code)]

use uavnav_nn::{general_product, product, Epilogue, Init, Product};

mod timing;
use timing::Call;

/// Median ns per call of each closure, rounds of 200 interleaved.
fn medians(calls: &mut [Call]) -> Vec<f64> {
    timing::medians(calls, 200).into_iter().map(|s| s * 1e9).collect()
}

fn main() {
    let b: usize = std::env::var("BATCH").ok().and_then(|v| v.parse().ok()).unwrap_or(128);
    // (in, out) of the nh-center actor and critics ([64, 32, 16], obs 10, act 3)
    // and of the RLtools comparison's [64, 64].
    let layers =
        [(10, 64), (13, 64), (64, 32), (32, 16), (16, 3), (16, 1), (3, 64), (64, 64), (64, 1), (64, 3), (32, 2)];
    println!("layer (in x out), ns per call: ours / gemm for the forward, weight gradient, input gradient; ours with tanh fused");
    // `LAYER=10x64` times that layer only (to profile one shape).
    let only = std::env::var("LAYER").ok();
    for (k, n) in layers {
        if only.as_ref().is_some_and(|l| *l != format!("{k}x{n}")) {
            continue;
        }
        let val = |len: usize, s: f32| (0..len).map(|i| (i as f32 * s).sin()).collect::<Vec<f32>>();
        let (x, w, wt, dy, bias) =
            (val(b * k, 0.37), val(n * k, 0.11), val(n * k, 0.13), val(b * n, 0.21), val(n, 0.5));
        let (mut y1, mut y2, mut y3) = (vec![0f32; b * n], vec![0f32; b * n], vec![0f32; b * n]);
        let (mut g1, mut g2) = (vec![0f32; n * k], vec![0f32; n * k]);
        let (mut d1, mut d2) = (vec![0f32; b * k], vec![0f32; b * k]);
        let t = medians(&mut [
            Box::new(|| {
                product(Product {
                    m: b,
                    k,
                    n,
                    a: &x,
                    rsa: k,
                    csa: 1,
                    b: &wt,
                    rsb: n,
                    init: Init::Bias(&bias),
                    then: Epilogue::None,
                    c: &mut y1,
                    rsc: n,
                })
            }),
            Box::new(|| {
                general_product(Product {
                    m: b,
                    k,
                    n,
                    a: &x,
                    rsa: k,
                    csa: 1,
                    b: &wt,
                    rsb: n,
                    init: Init::Bias(&bias),
                    then: Epilogue::None,
                    c: &mut y2,
                    rsc: n,
                })
            }),
            Box::new(|| {
                product(Product {
                    m: n,
                    k: b,
                    n: k,
                    a: &dy,
                    rsa: 1,
                    csa: n,
                    b: &x,
                    rsb: k,
                    init: Init::Accumulate,
                    then: Epilogue::None,
                    c: &mut g1,
                    rsc: k,
                })
            }),
            Box::new(|| {
                general_product(Product {
                    m: n,
                    k: b,
                    n: k,
                    a: &dy,
                    rsa: 1,
                    csa: n,
                    b: &x,
                    rsb: k,
                    init: Init::Accumulate,
                    then: Epilogue::None,
                    c: &mut g2,
                    rsc: k,
                })
            }),
            Box::new(|| {
                product(Product {
                    m: b,
                    k: n,
                    n: k,
                    a: &dy,
                    rsa: n,
                    csa: 1,
                    b: &w,
                    rsb: k,
                    init: Init::Zero,
                    then: Epilogue::None,
                    c: &mut d1,
                    rsc: k,
                })
            }),
            Box::new(|| {
                general_product(Product {
                    m: b,
                    k: n,
                    n: k,
                    a: &dy,
                    rsa: n,
                    csa: 1,
                    b: &w,
                    rsb: k,
                    init: Init::Zero,
                    then: Epilogue::None,
                    c: &mut d2,
                    rsc: k,
                })
            }),
            Box::new(|| {
                product(Product {
                    m: b,
                    k,
                    n,
                    a: &x,
                    rsa: k,
                    csa: 1,
                    b: &wt,
                    rsb: n,
                    init: Init::Bias(&bias),
                    then: Epilogue::Tanh,
                    c: &mut y3,
                    rsc: n,
                })
            }),
        ]);
        println!(
            "{k:3} x {n:3}: forward {:6.0} / {:6.0}  weight grad {:6.0} / {:6.0}  input grad {:6.0} / {:6.0}  forward+tanh {:6.0}",
            t[0], t[1], t[2], t[3], t[4], t[5], t[6]
        );
        if let Some((now, lanes)) = ns_per_fma() {
            // Multiply-adds per ns at the peak: one per lane of each FMA.
            let share = |ns: f64| (b * k * n) as f64 / ns / (lanes as f64 / now);
            println!(
                "           of the FMA peak now ({:.2} FMA/ns): forward {:4.0} %, weight grad {:4.0} %, input grad {:4.0} %",
                1.0 / now,
                100.0 * share(t[0]),
                100.0 * share(t[2]),
                100.0 * share(t[4])
            );
        }
    }
}

/// This core's peak now, as ns per FMA and the FMA's f32 lanes: the best
/// of five runs of 12 chains × 200 000 FMAs on registers (AVX-512, else
/// AVX2), timed each time it is asked so that it shares the minute with the
/// products it rates. `None` without either.
fn ns_per_fma() -> Option<(f64, usize)> {
    #[cfg(target_arch = "x86_64")]
    {
        let wide = is_x86_feature_detected!("avx512f");
        if wide || is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma") {
            let run = || {
                let start = std::time::Instant::now();
                // SAFETY: the CPU has the unit (checked above).
                std::hint::black_box(unsafe {
                    if wide {
                        chains512()
                    } else {
                        chains256()
                    }
                });
                start.elapsed().as_secs_f64() * 1e9 / (12.0 * 200_000.0)
            };
            return Some(((0..5).map(|_| run()).fold(f64::INFINITY, f64::min), if wide { 16 } else { 8 }));
        }
    }
    None
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
unsafe fn chains512() -> f32 {
    use std::arch::x86_64::*;
    let (x, y) = (_mm512_set1_ps(0.999), _mm512_set1_ps(1e-3));
    let mut acc = [_mm512_setzero_ps(); 12];
    for _ in 0..200_000 {
        for a in acc.iter_mut() {
            *a = _mm512_fmadd_ps(*a, x, y);
        }
    }
    acc.iter().map(|&a| _mm512_reduce_add_ps(a)).sum()
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn chains256() -> f32 {
    use std::arch::x86_64::*;
    let (x, y) = (_mm256_set1_ps(0.999), _mm256_set1_ps(1e-3));
    let mut acc = [_mm256_setzero_ps(); 12];
    for _ in 0..200_000 {
        for a in acc.iter_mut() {
            *a = _mm256_fmadd_ps(*a, x, y);
        }
    }
    let mut lanes = [0f32; 8];
    acc.iter()
        .map(|&a| {
            _mm256_storeu_ps(lanes.as_mut_ptr(), a);
            lanes.iter().sum::<f32>()
        })
        .sum()
}
