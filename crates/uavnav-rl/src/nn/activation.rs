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

/// `e^x` for f32 by range reduction `x = n·ln2 + r`, |r| ≤ ln2/2, and a
/// degree-6 Taylor polynomial for `e^r` (relative error below 1e-7). No
/// branches and no libm calls, so loops over it vectorise.
#[inline(always)]
fn exp_f32(x: f32) -> f32 {
    let x = x.clamp(-87.0, 88.0);
    // Round to nearest by the 1.5·2^23 trick (`round()` is a libm call on
    // baseline x86-64); the integer n is then in the low mantissa bits of `t`.
    const MAGIC: f32 = 12_582_912.0;
    let t = x * std::f32::consts::LOG2_E + MAGIC;
    let n = t - MAGIC;
    let n_int = t.to_bits().wrapping_sub(MAGIC.to_bits()) as i32;
    // ln2 split as 0.693359375 (exact in f32) − 2.12194440e-4, so that n·ln2
    // is subtracted without rounding loss.
    let r = x - n * 0.693_359_4 + n * 2.121_944_4e-4;
    let p = 1.0 + r * (1.0 + r * (0.5 + r * (1.0 / 6.0 + r * (1.0 / 24.0 + r * (1.0 / 120.0 + r * (1.0 / 720.0))))));
    p * f32::from_bits((n_int.wrapping_add(127) as u32) << 23)
}

/// `tanh(x) = sign(x)·(1 − 2/(e^{2|x|} + 1))`, absolute error below 1e-6
/// (near 0 the subtraction loses relative, not absolute, accuracy).
#[inline(always)]
pub fn tanh_f32(x: f32) -> f32 {
    let a = x.abs().min(9.0);
    (1.0 - 2.0 / (exp_f32(2.0 * a) + 1.0)).copysign(x)
}

/// `tanh_f32` over a slice. On x86-64 CPUs with AVX2 and FMA (detected once,
/// at run time) the same code is compiled 8 lanes wide; elsewhere the portable
/// build runs. Rust never fuses `a·b + c` on its own, so both give the same bits.
pub fn tanh_slice_f32(x: &mut [f32]) {
    #[cfg(target_arch = "x86_64")]
    {
        if avx2_fma() {
            // SAFETY: the CPU supports the features the function is compiled for.
            unsafe { tanh_slice_avx2(x) };
            return;
        }
    }
    x.iter_mut().for_each(|v| *v = tanh_f32(*v));
}

#[cfg(target_arch = "x86_64")]
fn avx2_fma() -> bool {
    use std::sync::OnceLock;
    static HAS: OnceLock<bool> = OnceLock::new();
    *HAS.get_or_init(|| is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma"))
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
