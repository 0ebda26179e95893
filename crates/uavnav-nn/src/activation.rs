//! Element-wise activations with their backward passes.

use super::kernel::Epilogue;
use super::scalar::Scalar;
use super::simd::wide;
use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Activation {
    Tanh,
    Relu,
}

impl Activation {
    /// The same function applied after a product (`kernel/`).
    pub fn epilogue(self) -> Epilogue {
        match self {
            Activation::Tanh => Epilogue::Tanh,
            Activation::Relu => Epilogue::Relu,
        }
    }

    pub fn forward<T: Scalar>(self, x: &mut [T]) {
        match self {
            Activation::Tanh => T::tanh_slice(x),
            Activation::Relu => wide(
                #[inline(always)]
                || x.iter_mut().for_each(|v| *v = v.max(T::zero())),
            ),
        }
    }

    /// `dx = dy · f'(x)`, written in terms of the output `y = f(x)`, into
    /// `dx` (resized to `dy`'s length). Out of place, because in place
    /// LLVM turns the ReLU's select into a store through a mask (`if y ≤ 0
    /// { *d = 0 }`), which AMD microcodes: 10 % of a TD3 step on the ReLU
    /// Pendulum table on Zen 3.
    pub fn backward<T: Scalar>(self, y: &[T], dy: &[T], dx: &mut Vec<T>) {
        dx.resize(dy.len(), T::zero());
        match self {
            Activation::Tanh => wide(
                #[inline(always)]
                || dx.iter_mut().zip(dy.iter().zip(y)).for_each(|(d, (&g, &y))| *d = g * (T::one() - y * y)),
            ),
            // A select, not a branch, so the loop vectorises (a blend).
            Activation::Relu => wide(
                #[inline(always)]
                || {
                    let pairs = dx.iter_mut().zip(dy.iter().zip(y));
                    pairs.for_each(|(d, (&g, &y))| *d = if y <= T::zero() { T::zero() } else { g })
                },
            ),
        }
    }
}
