//! Element-wise activations with their backward passes, and the fast tanh.

use super::Scalar;
use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Activation {
    Tanh,
    Relu,
}

impl Activation {
    pub fn forward<T: Scalar>(self, x: &mut [T]) {
        match self {
            Activation::Tanh => T::tanh_slice(x),
            Activation::Relu => x.iter_mut().for_each(|v| *v = v.max(T::zero())),
        }
    }

    /// `dx = dy · f'(x)`, written in terms of the output `y = f(x)`.
    pub fn backward<T: Scalar>(self, y: &[T], dy: &mut [T]) {
        match self {
            Activation::Tanh => dy.iter_mut().zip(y).for_each(|(d, &y)| *d *= T::one() - y * y),
            Activation::Relu => dy.iter_mut().zip(y).for_each(|(d, &y)| {
                if y <= T::zero() {
                    *d = T::zero()
                }
            }),
        }
    }
}

pub fn sigmoid<T: Scalar>(x: T) -> T {
    if x >= T::zero() {
        T::one() / (T::one() + (-x).exp())
    } else {
        let e = x.exp();
        e / (T::one() + e)
    }
}

/// `tanh(x) ≈ x·P(x²)/Q(x²)` for |x| ≤ 7.9 (beyond, tanh is 1 to within
/// 3e-7), with P and Q of degree 4 in x². The coefficients were fitted for
/// this project (iterated weighted least squares on [0, 7.9]); evaluated in
/// f32 the absolute error stays below 3.5e-7 (the test checks 1e-6). One
/// division and no branches, so loops over it vectorise.
#[inline(always)]
pub fn tanh_f32(x: f32) -> f32 {
    const P: [f32; 5] = [1.0, 0.134_539_1, 0.003_583_086_2, 2.209_999e-5, 1.555_824_6e-8];
    const Q: [f32; 5] = [1.0, 0.467_872_35, 0.026_207_315, 0.000_343_072, 8.646_614_4e-7];
    let x = x.clamp(-7.9, 7.9);
    let x2 = x * x;
    let p = P[0] + x2 * (P[1] + x2 * (P[2] + x2 * (P[3] + x2 * P[4])));
    let q = Q[0] + x2 * (Q[1] + x2 * (Q[2] + x2 * (Q[3] + x2 * Q[4])));
    (x * p / q).clamp(-1.0, 1.0)
}

/// `tanh_f32` over a slice. On x86-64 CPUs with AVX-512 or AVX2 (detected
/// once, at run time) the same code is compiled 16 or 8 lanes wide; elsewhere
/// the portable build runs. Rust never fuses `a·b + c` on its own, so both give the same bits.
pub fn tanh_slice_f32(x: &mut [f32]) {
    #[cfg(target_arch = "x86_64")]
    {
        match simd_level() {
            // SAFETY: the CPU supports the features each function is compiled for.
            2 => return unsafe { tanh_slice_avx512(x) },
            1 => return unsafe { tanh_slice_avx2(x) },
            _ => {}
        }
    }
    x.iter_mut().for_each(|v| *v = tanh_f32(*v));
}

/// 2 with AVX-512F, 1 with AVX2 and FMA, else 0; detected once.
#[cfg(target_arch = "x86_64")]
fn simd_level() -> u8 {
    use std::sync::OnceLock;
    static LEVEL: OnceLock<u8> = OnceLock::new();
    *LEVEL.get_or_init(|| {
        if is_x86_feature_detected!("avx512f") {
            2
        } else if is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma") {
            1
        } else {
            0
        }
    })
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
unsafe fn tanh_slice_avx512(x: &mut [f32]) {
    x.iter_mut().for_each(|v| *v = tanh_f32(*v));
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn tanh_slice_avx2(x: &mut [f32]) {
    x.iter_mut().for_each(|v| *v = tanh_f32(*v));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fast_tanh_is_within_1e_6_everywhere() {
        let mut worst = 0.0f64;
        let mut x = -20.0f64;
        while x <= 20.0 {
            let e = (tanh_f32(x as f32) as f64 - x.tanh()).abs();
            worst = worst.max(e);
            x += 1e-4;
        }
        assert!(worst <= 1e-6, "worst error {worst}");
        assert_eq!(tanh_f32(0.0), 0.0);
        assert!(tanh_f32(-1e-3) < 0.0 && tanh_f32(1e-3) > 0.0);
    }

    #[test]
    fn sigmoid_is_stable_at_the_extremes() {
        assert_eq!(sigmoid(-1000.0f64), 0.0);
        assert_eq!(sigmoid(1000.0f64), 1.0);
        assert!((sigmoid(0.3f64) - 1.0 / (1.0 + (-0.3f64).exp())).abs() < 1e-15);
    }
}
