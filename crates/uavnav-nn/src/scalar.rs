//! The floating-point types the networks run in (`f32` to train, `f64` to
//! check against finite differences and PyTorch), with the one matrix
//! product a linear layer needs: our small-shape kernel in f32
//! (`kernel/`), the `gemm` crate otherwise.

// gemm's entry point is unsafe; its operands are checked by `fits` first.
#![allow(unsafe_code)]

use super::fast_math;
use super::kernel::product_f32;
pub use super::kernel::{Epilogue, Init, Product};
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
    /// `tanh` over a slice for the Gaussian's squash; in f32 `squash_f32`
    /// (within 2e-7, and exact in `1 − |a|`).
    fn squash_slice(x: &mut [Self]);
    /// `ln` over a slice of positive values; in f32 `ln_f32` (2 ulp).
    fn ln_slice(x: &mut [Self]);
    /// The logistic `σ` over a slice; in f32 `sigmoid_f32` (via `exp_f32`).
    fn sigmoid_slice(x: &mut [Self]);
    /// `product` on a kernel made for this type and CPU, if there is one;
    /// `false` leaves `p.c` untouched (operands are already checked).
    fn small_product(_p: &mut Product<Self>) -> bool {
        false
    }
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
    ($t:ty, $gemm:ident, $dtype:expr, $tanh:expr, $tanh_slice:expr, $exp_slice:expr, $squash_slice:expr, $ln_slice:expr, $sigmoid_slice:expr $(, $extra:item)*) => {
        impl Scalar for $t {
            $($extra)*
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
            fn squash_slice(x: &mut [Self]) {
                $squash_slice(x)
            }
            fn ln_slice(x: &mut [Self]) {
                $ln_slice(x)
            }
            fn sigmoid_slice(x: &mut [Self]) {
                $sigmoid_slice(x)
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
    fast_math::exp_slice_f32,
    fast_math::squash_slice_f32,
    fast_math::ln_slice_f32,
    fast_math::sigmoid_slice_f32,
    fn small_product(p: &mut Product<f32>) -> bool {
        product_f32(p)
    }
);
scalar_impl!(
    f64,
    dgemm,
    safetensors::Dtype::F64,
    f64::tanh,
    tanh_slice_f64,
    exp_slice_f64,
    tanh_slice_f64,
    ln_slice_f64,
    sigmoid_slice_f64
);

fn tanh_slice_f64(x: &mut [f64]) {
    x.iter_mut().for_each(|v| *v = v.tanh());
}

fn exp_slice_f64(x: &mut [f64]) {
    x.iter_mut().for_each(|v| *v = v.exp());
}

fn ln_slice_f64(x: &mut [f64]) {
    x.iter_mut().for_each(|v| *v = v.ln());
}

fn sigmoid_slice_f64(x: &mut [f64]) {
    x.iter_mut().for_each(|v| *v = fast_math::sigmoid_f64(*v));
}

/// Runs the product `p` (`Product`): on our kernel in f32, else on the
/// general GEMM. Panics if an operand is too short for its shape (a bug in
/// the caller, never user input).
pub fn product<T: Scalar>(mut p: Product<T>) {
    let bias_fits = match p.init {
        Init::Bias(bias) => bias.len() >= p.n,
        _ => true,
    };
    assert!(
        fits(p.m, p.k, p.rsa as isize, p.csa as isize, p.a.len())
            && fits(p.k, p.n, p.rsb as isize, 1, p.b.len())
            && fits(p.m, p.n, p.rsc as isize, 1, p.c.len())
            && bias_fits,
        "product operand out of bounds"
    );
    if !T::small_product(&mut p) {
        general_product(p);
    }
}

/// `product` on the general GEMM (the `gemm` crate): f64, CPUs without
/// AVX2, and the reference the kernel is tested against.
pub fn general_product<T: Scalar>(p: Product<T>) {
    let Product { m, k, n, a, rsa, csa, b, rsb, init, then, c, rsc } = p;
    let beta = match init {
        Init::Zero => T::zero(),
        Init::Accumulate => T::one(),
        Init::Bias(bias) => {
            for r in 0..m {
                c[r * rsc..r * rsc + n].copy_from_slice(&bias[..n]);
            }
            T::one()
        }
    };
    if k == 0 {
        if let Init::Zero = init {
            for r in 0..m {
                c[r * rsc..r * rsc + n].iter_mut().for_each(|x| *x = T::zero());
            }
        }
    } else {
        T::gemm(m, k, n, T::one(), a, rsa as isize, csa as isize, b, rsb as isize, 1, beta, c, rsc as isize, 1);
    }
    for r in 0..m {
        let row = &mut c[r * rsc..r * rsc + n];
        match then {
            Epilogue::None => {}
            Epilogue::Tanh => T::tanh_slice(row),
            Epilogue::Relu => row.iter_mut().for_each(|v| *v = v.max(T::zero())),
        }
    }
}
