//! The floating-point types the networks run in (`f32` to train, `f64` to
//! check against finite differences and PyTorch), with their gemm and the
//! two products a linear layer needs.

// gemm's entry point is unsafe; its operands are checked by `fits` first.
#![allow(unsafe_code)]

use super::fast_math;
use num_traits::Float;
use std::fmt::Debug;
use std::iter::Sum;
use std::ops::{AddAssign, MulAssign, SubAssign};

/// A floating-point type the networks run in.
pub trait Scalar:
    Float + Debug + Default + Send + Sync + 'static + AddAssign + SubAssign + MulAssign + Sum + std::fmt::Display
{
    fn of(x: f64) -> Self;
    fn f64(self) -> f64;
    /// `tanh` to within 1e-6: glibc's `tanhf` alone was over half of a step.
    fn fast_tanh(self) -> Self;
    /// `fast_tanh` over a slice, as fast as the CPU allows.
    fn tanh_slice(x: &mut [Self]);
    /// `exp` over a slice; in f32 the vectorised `exp_f32` (within 1e-7).
    fn exp_slice(x: &mut [Self]);
    /// `C = alpha·A·B + beta·C` with arbitrary strides (the `gemm` crate).
    #[allow(clippy::too_many_arguments)]
    fn gemm(
        m: usize,
        k: usize,
        n: usize,
        alpha: Self,
        a: &[Self],
        rsa: isize,
        csa: isize,
        b: &[Self],
        rsb: isize,
        csb: isize,
        beta: Self,
        c: &mut [Self],
        rsc: isize,
        csc: isize,
    );
    fn to_le_bytes_vec(v: &[Self]) -> Vec<u8>;
    fn from_le_bytes_slice(b: &[u8]) -> Vec<Self>;
    const DTYPE: safetensors::Dtype;
}

/// Checks that a strided `rows × cols` operand fits in `len` elements, so the
/// unsafe product below never reads or writes out of bounds.
fn fits(rows: usize, cols: usize, rs: isize, cs: isize, len: usize) -> bool {
    rows == 0 || cols == 0 || ((rows - 1) as isize * rs + (cols - 1) as isize * cs) < len as isize
}

macro_rules! scalar_impl {
    ($t:ty, $gemm:ident, $dtype:expr, $tanh:expr, $tanh_slice:expr, $exp_slice:expr) => {
        impl Scalar for $t {
            const DTYPE: safetensors::Dtype = $dtype;
            fn of(x: f64) -> Self {
                x as $t
            }
            fn f64(self) -> f64 {
                self as f64
            }
            fn fast_tanh(self) -> Self {
                $tanh(self)
            }
            fn tanh_slice(x: &mut [Self]) {
                $tanh_slice(x)
            }
            fn exp_slice(x: &mut [Self]) {
                $exp_slice(x)
            }
            fn gemm(
                m: usize,
                k: usize,
                n: usize,
                alpha: Self,
                a: &[Self],
                rsa: isize,
                csa: isize,
                b: &[Self],
                rsb: isize,
                csb: isize,
                beta: Self,
                c: &mut [Self],
                rsc: isize,
                csc: isize,
            ) {
                assert!(
                    fits(m, k, rsa, csa, a.len()) && fits(k, n, rsb, csb, b.len()) && fits(m, n, rsc, csc, c.len()),
                    "gemm operand out of bounds"
                );
                // SAFETY: the assertion above keeps every strided access in bounds.
                // gemm's convention: dst := alpha·dst + beta·lhs·rhs.
                unsafe {
                    gemm::gemm(
                        m,
                        n,
                        k,
                        c.as_mut_ptr(),
                        csc,
                        rsc,
                        beta != 0.0,
                        a.as_ptr(),
                        csa,
                        rsa,
                        b.as_ptr(),
                        csb,
                        rsb,
                        beta,
                        alpha,
                        false,
                        false,
                        false,
                        gemm::Parallelism::None,
                    )
                }
            }
            fn to_le_bytes_vec(v: &[Self]) -> Vec<u8> {
                v.iter().flat_map(|x| x.to_le_bytes()).collect()
            }
            fn from_le_bytes_slice(b: &[u8]) -> Vec<Self> {
                b.chunks_exact(std::mem::size_of::<$t>())
                    .map(|c| <$t>::from_le_bytes(c.try_into().expect("chunk size")))
                    .collect()
            }
        }
    };
}

scalar_impl!(
    f32,
    sgemm,
    safetensors::Dtype::F32,
    fast_math::tanh_f32,
    fast_math::tanh_slice_f32,
    fast_math::exp_slice_f32
);
scalar_impl!(f64, dgemm, safetensors::Dtype::F64, f64::tanh, tanh_slice_f64, exp_slice_f64);

fn tanh_slice_f64(x: &mut [f64]) {
    x.iter_mut().for_each(|v| *v = v.tanh());
}

fn exp_slice_f64(x: &mut [f64]) {
    x.iter_mut().for_each(|v| *v = v.exp());
}

/// `y[b×n] = x[b×k] · w[n×k]ᵀ` (+ `beta·y`).
pub fn matmul_nt<T: Scalar>(b: usize, k: usize, n: usize, x: &[T], w: &[T], beta: T, y: &mut [T]) {
    T::gemm(b, k, n, T::one(), x, k as isize, 1, w, 1, k as isize, beta, y, n as isize, 1);
}

/// `g[n×k] += dy[b×n]ᵀ · x[b×k]`: the weight gradient of a linear layer.
pub fn matmul_tn_acc<T: Scalar>(b: usize, n: usize, k: usize, dy: &[T], x: &[T], g: &mut [T]) {
    T::gemm(n, b, k, T::one(), dy, 1, n as isize, x, k as isize, 1, T::one(), g, k as isize, 1);
}
