//! The small-shape f32 matrix product every linear layer runs on:
//! `C[m×n] = init + A[m×k]·B[k×n]`, with `A` read one element at a time
//! (broadcast, so any strides do) and `B`, `C` row-major.
//!
//! Why our own: at these sizes (k and n from 1 to 64, m a batch of ~128 or
//! one observation) a general GEMM spends its time packing operands and in
//! edge tiles; here nothing is packed. A register tile holds `MR` rows of
//! `C` times `NV` vectors of columns; for each `p` it loads `NV` vectors of
//! row `p` of `B` and adds `A[r, p]·B[p, ·]` to every row `r` with one FMA
//! each. Columns beyond `n` are masked, so a narrow layer (n = 1..16) is one
//! partly filled vector, not a scalar edge loop. The three products of a
//! layer are all of this shape (`linear.rs`): the forward with the packed
//! `Wᵀ` as `B`, the input gradient with `W`, and the weight gradient with
//! `dyᵀ` (a strided `A`) and `x`.
//!
//! Each element of `C` is one chain of FMAs in `p` order, so a product is
//! deterministic and rounds the same on AVX-512 and AVX2. Other CPUs take
//! the general GEMM (`scalar::general_product`).

// std::arch intrinsics; every pointer offset is inside the operands the
// caller checked with `scalar::fits`.
#![allow(unsafe_code)]
// The generic kernel is instantiated only for x86's vector units.
#![cfg_attr(not(target_arch = "x86_64"), allow(dead_code))]

#[cfg(target_arch = "x86_64")]
use super::simd::{level, Level};

/// What `C` starts from before `A·B` is added.
#[derive(Clone, Copy, Debug)]
pub enum Init<'a, T> {
    /// `C = A·B`.
    Zero,
    /// `C = 1·biasᵀ + A·B`: every row starts from `bias` (length `n`).
    Bias(&'a [T]),
    /// `C += A·B`.
    Accumulate,
}

/// What is applied to each element of `C` before it is stored: the
/// layer's activation, fused so that the output is written once. The
/// same operations in the same order as `fast_math::tanh_f32` and
/// `Activation::forward`, so the bits equal the unfused passes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Epilogue {
    None,
    Tanh,
    Relu,
}

/// The operands of one product, checked by the caller.
pub(crate) struct Product<'a> {
    pub m: usize,
    pub k: usize,
    pub n: usize,
    pub a: &'a [f32],
    pub rsa: usize,
    pub csa: usize,
    pub b: &'a [f32],
    pub rsb: usize,
    pub init: Init<'a, f32>,
    pub then: Epilogue,
    pub c: &'a mut [f32],
    pub rsc: usize,
}

/// Runs `p` on the widest kernel this CPU has; `false` if it has none
/// (neither AVX-512F nor AVX2 + FMA), and `p` is left untouched.
pub(crate) fn product_f32(p: Product) -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        return product_on(level(), p);
    }
    #[allow(unreachable_code)]
    {
        let _ = p;
        false
    }
}

/// `product_f32` on a given vector unit (the tests run both).
#[cfg(target_arch = "x86_64")]
pub(crate) fn product_on(level: Level, mut p: Product) -> bool {
    let g = Geometry::of(&mut p);
    match level {
        // SAFETY: the CPU has the features (`level` checked them), and the
        // caller checked that every strided access of `p` is in bounds.
        Level::Avx512 => unsafe { product_avx512(&g) },
        Level::Avx2 => unsafe { product_avx2(&g) },
        Level::Base => return false,
    }
    true
}

/// The product as raw pointers and strides.
#[derive(Clone, Copy)]
struct Geometry {
    m: usize,
    k: usize,
    n: usize,
    a: *const f32,
    rsa: usize,
    csa: usize,
    b: *const f32,
    rsb: usize,
    /// Null unless the rows start from a bias.
    bias: *const f32,
    accumulate: bool,
    then: Epilogue,
    c: *mut f32,
    rsc: usize,
}

impl Geometry {
    fn of(p: &mut Product) -> Self {
        let (bias, accumulate) = match p.init {
            Init::Zero => (std::ptr::null(), false),
            Init::Bias(b) => (b.as_ptr(), false),
            Init::Accumulate => (std::ptr::null(), true),
        };
        Geometry {
            m: p.m,
            k: p.k,
            n: p.n,
            a: p.a.as_ptr(),
            rsa: p.rsa,
            csa: p.csa,
            b: p.b.as_ptr(),
            rsb: p.rsb,
            bias,
            accumulate,
            then: p.then,
            c: p.c.as_mut_ptr(),
            rsc: p.rsc,
        }
    }
}

/// One vector unit's registers and the five operations the kernel needs.
trait Lanes {
    /// f32 lanes per vector.
    const N: usize;
    /// Vectors of columns per register tile (the widest panel).
    const PANEL: usize;
    type V: Copy;
    type M: Copy;
    /// The first `valid` lanes (all when `valid ≥ N`).
    unsafe fn mask(valid: usize) -> Self::M;
    unsafe fn zero() -> Self::V;
    unsafe fn splat(p: *const f32) -> Self::V;
    unsafe fn load(p: *const f32, m: Self::M) -> Self::V;
    unsafe fn store(p: *mut f32, v: Self::V, m: Self::M);
    /// `a·b + c`, rounded once.
    unsafe fn fma(a: Self::V, b: Self::V, c: Self::V) -> Self::V;
    unsafe fn set(x: f32) -> Self::V;
    unsafe fn mul(a: Self::V, b: Self::V) -> Self::V;
    unsafe fn div(a: Self::V, b: Self::V) -> Self::V;
    /// Asks for the cache line holding `*p` (never faults).
    unsafe fn prefetch(p: *const f32);
    /// x86's `min`/`max`: `b` when either is NaN.
    unsafe fn min(a: Self::V, b: Self::V) -> Self::V;
    unsafe fn max(a: Self::V, b: Self::V) -> Self::V;
}

/// `fast_math::tanh_f32` on a vector, operation for operation. `clamp`
/// keeps a NaN, so the constant goes first (x86 returns the second
/// operand of min/max when either is NaN).
#[inline(always)]
unsafe fn tanh_v<L: Lanes>(x: L::V) -> L::V {
    use super::fast_math::{TANH_LIMIT, TANH_P as P, TANH_Q as Q};
    // SAFETY: register arithmetic only.
    unsafe {
        let x = L::max(L::set(-TANH_LIMIT), L::min(L::set(TANH_LIMIT), x));
        let x2 = L::mul(x, x);
        let horner = |c: [f32; 5]| {
            let mut v = L::fma(x2, L::set(c[4]), L::set(c[3]));
            for &ci in c[..3].iter().rev() {
                v = L::fma(x2, v, L::set(ci));
            }
            v
        };
        let (p, q) = (horner(P), horner(Q));
        let t = L::div(L::mul(x, p), q);
        L::max(L::set(-1.0), L::min(L::set(1.0), t))
    }
}

/// `v.max(0)` as `Activation::Relu` computes it (a NaN becomes 0).
#[inline(always)]
unsafe fn relu_v<L: Lanes>(x: L::V) -> L::V {
    // SAFETY: register arithmetic only.
    unsafe { L::max(x, L::zero()) }
}

#[cfg(target_arch = "x86_64")]
mod x86 {
    use super::Lanes;
    use std::arch::x86_64::*;

    pub struct Avx512;
    pub struct Avx2;

    impl Lanes for Avx512 {
        const N: usize = 16;
        const PANEL: usize = 4;
        type V = __m512;
        type M = __mmask16;
        #[inline(always)]
        unsafe fn mask(valid: usize) -> __mmask16 {
            if valid >= 16 {
                0xffff
            } else {
                (1u16 << valid) - 1
            }
        }
        #[inline(always)]
        unsafe fn zero() -> __m512 {
            _mm512_setzero_ps()
        }
        #[inline(always)]
        unsafe fn splat(p: *const f32) -> __m512 {
            // SAFETY (all methods): the caller passes in-bounds pointers; masked
            // lanes are neither read nor written.
            unsafe { _mm512_set1_ps(*p) }
        }
        #[inline(always)]
        unsafe fn load(p: *const f32, m: __mmask16) -> __m512 {
            unsafe { _mm512_maskz_loadu_ps(m, p) }
        }
        #[inline(always)]
        unsafe fn store(p: *mut f32, v: __m512, m: __mmask16) {
            unsafe { _mm512_mask_storeu_ps(p, m, v) }
        }
        #[inline(always)]
        unsafe fn fma(a: __m512, b: __m512, c: __m512) -> __m512 {
            _mm512_fmadd_ps(a, b, c)
        }
        #[inline(always)]
        unsafe fn prefetch(p: *const f32) {
            unsafe { _mm_prefetch::<_MM_HINT_T0>(p.cast()) }
        }
        #[inline(always)]
        unsafe fn set(x: f32) -> __m512 {
            _mm512_set1_ps(x)
        }
        #[inline(always)]
        unsafe fn mul(a: __m512, b: __m512) -> __m512 {
            _mm512_mul_ps(a, b)
        }
        #[inline(always)]
        unsafe fn div(a: __m512, b: __m512) -> __m512 {
            _mm512_div_ps(a, b)
        }
        #[inline(always)]
        unsafe fn min(a: __m512, b: __m512) -> __m512 {
            _mm512_min_ps(a, b)
        }
        #[inline(always)]
        unsafe fn max(a: __m512, b: __m512) -> __m512 {
            _mm512_max_ps(a, b)
        }
    }

    impl Lanes for Avx2 {
        const N: usize = 8;
        const PANEL: usize = 2;
        type V = __m256;
        type M = __m256i;
        #[inline(always)]
        unsafe fn mask(valid: usize) -> __m256i {
            let v = valid.min(8) as i32;
            _mm256_cmpgt_epi32(_mm256_set1_epi32(v), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7))
        }
        #[inline(always)]
        unsafe fn zero() -> __m256 {
            _mm256_setzero_ps()
        }
        #[inline(always)]
        unsafe fn splat(p: *const f32) -> __m256 {
            unsafe { _mm256_set1_ps(*p) }
        }
        #[inline(always)]
        unsafe fn load(p: *const f32, m: __m256i) -> __m256 {
            unsafe { _mm256_maskload_ps(p, m) }
        }
        #[inline(always)]
        unsafe fn store(p: *mut f32, v: __m256, m: __m256i) {
            unsafe { _mm256_maskstore_ps(p, m, v) }
        }
        #[inline(always)]
        unsafe fn fma(a: __m256, b: __m256, c: __m256) -> __m256 {
            _mm256_fmadd_ps(a, b, c)
        }
        #[inline(always)]
        unsafe fn prefetch(p: *const f32) {
            unsafe { _mm_prefetch::<_MM_HINT_T0>(p.cast()) }
        }
        #[inline(always)]
        unsafe fn set(x: f32) -> __m256 {
            _mm256_set1_ps(x)
        }
        #[inline(always)]
        unsafe fn mul(a: __m256, b: __m256) -> __m256 {
            _mm256_mul_ps(a, b)
        }
        #[inline(always)]
        unsafe fn div(a: __m256, b: __m256) -> __m256 {
            _mm256_div_ps(a, b)
        }
        #[inline(always)]
        unsafe fn min(a: __m256, b: __m256) -> __m256 {
            _mm256_min_ps(a, b)
        }
        #[inline(always)]
        unsafe fn max(a: __m256, b: __m256) -> __m256 {
            _mm256_max_ps(a, b)
        }
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,fma")]
unsafe fn product_avx512(g: &Geometry) {
    // SAFETY: as `product_on`.
    unsafe { panels::<x86::Avx512>(g) }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn product_avx2(g: &Geometry) {
    // SAFETY: as `product_on`.
    unsafe { panels::<x86::Avx2>(g) }
}

/// Column panels of up to `PANEL` vectors; rows per tile chosen so the
/// accumulators, one row of `B` and a broadcast fit the register file
/// (32 registers with AVX-512, 16 with AVX2).
#[inline(always)]
unsafe fn panels<L: Lanes>(g: &Geometry) {
    let width = L::PANEL * L::N;
    let mut j0 = 0;
    while j0 < g.n {
        let w = width.min(g.n - j0);
        let nv = w.div_ceil(L::N);
        // SAFETY (the calls below): the tiles stay inside m × [j0, j0 + w).
        unsafe {
            let mask = |v: usize| L::mask(w - v * L::N);
            match (L::PANEL, nv) {
                (4, 4) => rows::<L, 4, 6>(g, j0, [mask(0), mask(1), mask(2), mask(3)]),
                (4, 3) => rows::<L, 3, 8>(g, j0, [mask(0), mask(1), mask(2)]),
                (4, 2) => rows::<L, 2, 12>(g, j0, [mask(0), mask(1)]),
                (4, 1) => rows::<L, 1, 24>(g, j0, [mask(0)]),
                (_, 2) => rows::<L, 2, 6>(g, j0, [mask(0), mask(1)]),
                _ => rows::<L, 1, 12>(g, j0, [mask(0)]),
            }
        }
        j0 += w;
    }
    // The activation, over C while it is still in cache. Not in the tile:
    // its constants there took the registers the accumulators need.
    let then = match g.then {
        Epilogue::None => return,
        then => then,
    };
    for r in 0..g.m {
        let mut j = 0;
        while j < g.n {
            // SAFETY: row r < m, columns j..j + N masked to n.
            unsafe {
                let (p, m) = (g.c.add(r * g.rsc + j), L::mask(g.n - j));
                let x = L::load(p, m);
                let y = if then == Epilogue::Tanh { tanh_v::<L>(x) } else { relu_v::<L>(x) };
                L::store(p, y, m);
            }
            j += L::N;
        }
    }
}

/// All rows of one column panel: tiles of `MR` rows, then the remainder in
/// tiles of 16, 8, 4, 2 and 1.
#[inline(always)]
unsafe fn rows<L: Lanes, const NV: usize, const MR: usize>(g: &Geometry, j0: usize, masks: [L::M; NV]) {
    let mut i = 0;
    // SAFETY (all tiles): rows i..i + rows are below m.
    unsafe {
        while i + MR <= g.m {
            // The next tile's rows of A, a cache line at a time.
            if g.csa == 1 && i + 2 * MR <= g.m {
                for r in i + MR..i + 2 * MR {
                    let row = g.a.add(r * g.rsa);
                    let mut p = 0;
                    while p < g.k {
                        L::prefetch(row.add(p));
                        p += 16;
                    }
                }
            }
            tile::<L, NV, MR>(g, i, j0, &masks);
            i += MR;
        }
        macro_rules! rest {
            ($($t:literal),*) => {$(
                if $t < MR && g.m - i >= $t {
                    tile::<L, NV, $t>(g, i, j0, &masks);
                    i += $t;
                }
            )*};
        }
        rest!(16, 8, 4, 2, 1);
    }
    debug_assert_eq!(i, g.m);
}

/// `C[i0..i0+MR, j0..j0+NV·N] (=|+=) init + A[i0.., ·]·B[·, j0..]`.
#[inline(always)]
unsafe fn tile<L: Lanes, const NV: usize, const MR: usize>(g: &Geometry, i0: usize, j0: usize, masks: &[L::M; NV]) {
    // SAFETY: every offset below is a row < m, a column < n or a p < k of
    // an operand the caller checked; masked lanes are not accessed.
    unsafe {
        let c = g.c.add(i0 * g.rsc + j0);
        let mut acc = [[L::zero(); NV]; MR];
        if g.accumulate {
            for (r, row) in acc.iter_mut().enumerate() {
                for (v, x) in row.iter_mut().enumerate() {
                    *x = L::load(c.add(r * g.rsc + v * L::N), masks[v]);
                }
            }
        } else if !g.bias.is_null() {
            for v in 0..NV {
                let bias = L::load(g.bias.add(j0 + v * L::N), masks[v]);
                for row in acc.iter_mut() {
                    row[v] = bias;
                }
            }
        }
        // One pointer per row of A and one into B, each moved once per p.
        let mut ap = [g.a; MR];
        for (r, p) in ap.iter_mut().enumerate() {
            *p = g.a.add((i0 + r) * g.rsa);
        }
        let mut bp = g.b.add(j0);
        for _ in 0..g.k {
            let mut bv = [L::zero(); NV];
            for (v, x) in bv.iter_mut().enumerate() {
                *x = L::load(bp.add(v * L::N), masks[v]);
            }
            for (row, p) in acc.iter_mut().zip(ap.iter_mut()) {
                let av = L::splat(*p);
                *p = p.add(g.csa);
                for (x, &bv) in row.iter_mut().zip(&bv) {
                    *x = L::fma(av, bv, *x);
                }
            }
            bp = bp.add(g.rsb);
        }
        for (r, row) in acc.iter().enumerate() {
            for (v, &x) in row.iter().enumerate() {
                L::store(c.add(r * g.rsc + v * L::N), x, masks[v]);
            }
        }
    }
}

#[cfg(all(test, target_arch = "x86_64"))]
mod tests {
    use super::*;
    use crate::nn::scalar::general_product;
    use rand::{RngExt, SeedableRng};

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
                    let p =
                        Product { m, k, n, a: &a, rsa, csa, b: &b, rsb, init, then: Epilogue::None, c: &mut ours, rsc };
                    assert!(product_on(level, p));
                    general_product(m, k, n, &a, rsa, csa, &b, rsb, init, Epilogue::None, &mut gemm, rsc);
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
    /// the same order), so a run does not depend on which one the CPU has.
    #[test]
    fn avx512_and_avx2_round_the_same() {
        if !(is_x86_feature_detected!("avx512f") && is_x86_feature_detected!("avx2")) {
            return;
        }
        let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(3);
        let (m, k, n) = (37, 29, 70);
        let a: Vec<f32> = (0..m * k).map(|_| rng.random_range(-1.0f32..1.0)).collect();
        let b: Vec<f32> = (0..k * n).map(|_| rng.random_range(-1.0f32..1.0)).collect();
        let run = |level| {
            let mut c = vec![0.0f32; m * n];
            let (rsa, rsb, then) = (k, n, Epilogue::None);
            let p = Product { m, k, n, a: &a, rsa, csa: 1, b: &b, rsb, init: Init::Zero, then, c: &mut c, rsc: n };
            assert!(product_on(level, p));
            c
        };
        let (x, y) = (run(Level::Avx512), run(Level::Avx2));
        assert!(x.iter().zip(&y).all(|(p, q)| p.to_bits() == q.to_bits()));
    }

    /// A fused activation stores what the product followed by the
    /// separate pass stores, bit for bit, NaN included.
    #[test]
    fn fused_activations_equal_the_separate_passes() {
        use crate::nn::fast_math::tanh_slice_f32;
        let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(11);
        let (m, k, n) = (29, 17, 40);
        let mut a: Vec<f32> = (0..m * k).map(|_| rng.random_range(-3.0f32..3.0)).collect();
        a[5 * k] = f32::NAN;
        let b: Vec<f32> = (0..k * n).map(|_| rng.random_range(-1.0f32..1.0)).collect();
        for level in [Level::Avx512, Level::Avx2] {
            if level == Level::Avx512 && !is_x86_feature_detected!("avx512f") || !is_x86_feature_detected!("avx2") {
                continue;
            }
            let run = |then| {
                let mut c = vec![0.0f32; m * n];
                let p = Product {
                    m,
                    k,
                    n,
                    a: &a,
                    rsa: k,
                    csa: 1,
                    b: &b,
                    rsb: n,
                    init: Init::Zero,
                    then,
                    c: &mut c,
                    rsc: n,
                };
                assert!(product_on(level, p));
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
}
