//! Element-wise loops compiled for the widest vector unit the CPU has.
//!
//! The crate is built for baseline x86-64 (SSE2, 4 lanes), so that one binary
//! runs everywhere; `wide(f)` runs `f` inlined into a copy compiled for
//! AVX-512 or AVX2 + FMA, picked once at run time. LLVM never reassociates
//! floating-point sums or fuses `a·b + c` on its own, so every path gives
//! the same bits: only explicit `mul_add`s become FMAs, and they round once
//! on every path (in software where the CPU has no FMA).

// Calls into the copies compiled for each vector unit (see `wide`).
#![allow(unsafe_code)]

/// Runs `f` compiled for AVX-512F, AVX2 + FMA, or the baseline.
///
/// The compiler inlines a small closure into each copy by itself; a larger
/// one it may leave out of line, compiled for the baseline, so give such a
/// closure `#[inline(always)]` (`wide(#[inline(always)] || ...)`).
#[inline(always)]
pub fn wide<R>(f: impl FnOnce() -> R) -> R {
    #[cfg(target_arch = "x86_64")]
    {
        match level() {
            // SAFETY: the CPU supports the features each function is compiled for.
            Level::Avx512 => return unsafe { avx512(f) },
            Level::Avx2 => return unsafe { avx2(f) },
            Level::Base => {}
        }
    }
    f()
}

/// The code path taken on this CPU, for provenance: gemm's `x86-v4`
/// kernels follow the same detection.
pub fn path_name() -> &'static str {
    #[cfg(target_arch = "x86_64")]
    {
        match level() {
            Level::Avx512 => return "avx512",
            Level::Avx2 => return "avx2+fma",
            Level::Base => {}
        }
    }
    "baseline"
}

/// The vector units the code has paths for.
#[cfg(target_arch = "x86_64")]
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(crate) enum Level {
    Avx512,
    Avx2,
    Base,
}

/// The widest unit this CPU has, detected once.
#[cfg(target_arch = "x86_64")]
pub(crate) fn level() -> Level {
    use std::sync::OnceLock;
    static LEVEL: OnceLock<Level> = OnceLock::new();
    *LEVEL.get_or_init(|| {
        if is_x86_feature_detected!("avx512f") && is_x86_feature_detected!("fma") {
            Level::Avx512
        } else if is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma") {
            Level::Avx2
        } else {
            Level::Base
        }
    })
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,fma")]
unsafe fn avx512<R>(f: impl FnOnce() -> R) -> R {
    f()
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn avx2<R>(f: impl FnOnce() -> R) -> R {
    f()
}

/// A hint to load the cache line holding `x[0]` (replay sampling: the
/// store is larger than the cache). No effect on any value.
#[inline(always)]
pub fn prefetch<T>(x: &[T]) {
    #[cfg(target_arch = "x86_64")]
    if let Some(v) = x.first() {
        // SAFETY: SSE is part of x86-64; a prefetch never faults or writes.
        unsafe { std::arch::x86_64::_mm_prefetch::<{ std::arch::x86_64::_MM_HINT_T0 }>((v as *const T).cast()) }
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = x;
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The widened loop gives the baseline's bits, FMAs included.
    #[test]
    fn wide_and_baseline_agree_bit_for_bit() {
        let x: Vec<f32> = (0..1000).map(|i| (i as f32 * 0.37).sin() * 3.0).collect();
        let body = |x: &[f32]| -> Vec<f32> {
            x.iter().map(|&v| v.mul_add(0.3, 1.0 / (v * v + 1.0)).sqrt() - v * v * 0.5).collect()
        };
        let narrow = body(&x);
        let widened = wide(|| body(&x));
        assert!(narrow.iter().zip(&widened).all(|(a, b)| a.to_bits() == b.to_bits()));
    }
}
