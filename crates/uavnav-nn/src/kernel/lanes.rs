//! The vector units the kernel runs on, as one trait: AVX-512F (16 lanes,
//! 32 registers) and AVX2 + FMA (8 lanes, 16 registers), and the fused
//! activations written once over it.

// std::arch intrinsics on pointers the kernel keeps in bounds.
#![allow(unsafe_code)]
#![cfg_attr(not(target_arch = "x86_64"), allow(dead_code))]

/// One vector unit's registers and the five operations the kernel needs.
pub(super) trait Lanes {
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
    /// All `N` lanes.
    unsafe fn load(p: *const f32) -> Self::V;
    unsafe fn store(p: *mut f32, v: Self::V);
    /// The lanes of `m` (the rest read as 0, never touched). Only for a
    /// row's last, partial vector: AVX2's masked store is microcoded on
    /// AMD (AVX2 tiles ran 2–3× slower with every access masked).
    unsafe fn load_masked(p: *const f32, m: Self::M) -> Self::V;
    unsafe fn store_masked(p: *mut f32, v: Self::V, m: Self::M);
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
    /// The sum of sixteen lanes (one AVX-512 vector; two AVX2 ones, low
    /// lanes first) in a fixed tree: lane l with l + 8, then + 4, + 2, + 1.
    unsafe fn sum16(v: [Self::V; 2]) -> f32;
}

/// `fast_math::tanh_f32` on a vector, operation for operation. `clamp`
/// keeps a NaN, so the constant goes first (x86 returns the second
/// operand of min/max when either is NaN).
#[inline(always)]
pub(super) unsafe fn tanh_v<L: Lanes>(x: L::V) -> L::V {
    use crate::fast_math::{TANH_LIMIT, TANH_P as P, TANH_Q as Q};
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
        // Inside (−1, 1) without a clamp (`fast_math::tanh_f32`).
        L::div(L::mul(x, p), q)
    }
}

/// `v.max(0)` as `Activation::Relu` computes it (a NaN becomes 0).
#[inline(always)]
pub(super) unsafe fn relu_v<L: Lanes>(x: L::V) -> L::V {
    // SAFETY: register arithmetic only.
    unsafe { L::max(x, L::zero()) }
}

#[cfg(target_arch = "x86_64")]
pub(super) mod x86 {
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
        unsafe fn load(p: *const f32) -> __m512 {
            unsafe { _mm512_loadu_ps(p) }
        }
        #[inline(always)]
        unsafe fn store(p: *mut f32, v: __m512) {
            unsafe { _mm512_storeu_ps(p, v) }
        }
        #[inline(always)]
        unsafe fn load_masked(p: *const f32, m: __mmask16) -> __m512 {
            unsafe { _mm512_maskz_loadu_ps(m, p) }
        }
        #[inline(always)]
        unsafe fn store_masked(p: *mut f32, v: __m512, m: __mmask16) {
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
        #[inline(always)]
        unsafe fn sum16(v: [__m512; 2]) -> f32 {
            let hi = _mm256_castpd_ps(_mm512_extractf64x4_pd::<1>(_mm512_castps_pd(v[0])));
            sum8(_mm256_add_ps(_mm512_castps512_ps256(v[0]), hi))
        }
    }

    /// Eight lanes: l with l + 4, then + 2, then + 1.
    #[inline(always)]
    unsafe fn sum8(v: __m256) -> f32 {
        let s4 = _mm_add_ps(_mm256_castps256_ps128(v), _mm256_extractf128_ps::<1>(v));
        let s2 = _mm_add_ps(s4, _mm_movehl_ps(s4, s4));
        _mm_cvtss_f32(_mm_add_ss(s2, _mm_shuffle_ps::<1>(s2, s2)))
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
        unsafe fn load(p: *const f32) -> __m256 {
            unsafe { _mm256_loadu_ps(p) }
        }
        #[inline(always)]
        unsafe fn store(p: *mut f32, v: __m256) {
            unsafe { _mm256_storeu_ps(p, v) }
        }
        #[inline(always)]
        unsafe fn load_masked(p: *const f32, m: __m256i) -> __m256 {
            unsafe { _mm256_maskload_ps(p, m) }
        }
        #[inline(always)]
        unsafe fn store_masked(p: *mut f32, v: __m256, m: __m256i) {
            // Through the stack, lane by lane: `vmaskmovps` to memory is
            // microcoded on AMD (tens of cycles on Zen 3: `kernel_shapes`'
            // 16 × 3 head ran twice as fast this way).
            unsafe {
                let mut lanes = [0f32; 8];
                _mm256_storeu_ps(lanes.as_mut_ptr(), v);
                let valid = _mm256_movemask_ps(_mm256_castsi256_ps(m)).count_ones() as usize;
                for (i, &x) in lanes.iter().enumerate().take(valid) {
                    *p.add(i) = x;
                }
            }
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
        #[inline(always)]
        unsafe fn sum16(v: [__m256; 2]) -> f32 {
            sum8(_mm256_add_ps(v[0], v[1]))
        }
    }
}
