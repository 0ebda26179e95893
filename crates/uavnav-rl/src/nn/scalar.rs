//! The floating-point types the networks run in (`f32` to train, `f64` to
//! check against finite differences and PyTorch), with the one matrix
//! product a linear layer needs: our small-shape kernel in f32
//! (`kernel.rs`), the `gemm` crate otherwise.

// gemm's entry point is unsafe; its operands are checked by `fits` first.
#![allow(unsafe_code)]

use super::fast_math;
use super::kernel::{product_f32, Product};
pub use super::kernel::{Epilogue, Init};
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
    /// `product` on a kernel made for this type and CPU, if there is one;
    /// `false` leaves `c` untouched (operands are already checked).
    #[allow(clippy::too_many_arguments)]
    fn small_product(
        _m: usize,
        _k: usize,
        _n: usize,
        _a: &[Self],
        _rsa: usize,
        _csa: usize,
        _b: &[Self],
        _rsb: usize,
        _init: Init<Self>,
        _then: Epilogue,
        _c: &mut [Self],
        _rsc: usize,
    ) -> bool {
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
    ($t:ty, $gemm:ident, $dtype:expr, $tanh:expr, $tanh_slice:expr, $exp_slice:expr, $squash_slice:expr, $ln_slice:expr $(, $extra:item)*) => {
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
    fn small_product(
        m: usize,
        k: usize,
        n: usize,
        a: &[f32],
        rsa: usize,
        csa: usize,
        b: &[f32],
        rsb: usize,
        init: Init<f32>,
        then: Epilogue,
        c: &mut [f32],
        rsc: usize,
    ) -> bool {
        product_f32(Product { m, k, n, a, rsa, csa, b, rsb, init, then, c, rsc })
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
    ln_slice_f64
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

/// `C[m×n] = then(init + A[m×k]·B[k×n])`: `A[r, p]` at `a[r·rsa + p·csa]`, `B`
/// and `C` row-major with row strides `rsb` and `rsc`. Panics if an operand
/// is too short for its shape (a bug in the caller, never user input).
#[allow(clippy::too_many_arguments)]
pub fn product<T: Scalar>(
    m: usize,
    k: usize,
    n: usize,
    a: &[T],
    rsa: usize,
    csa: usize,
    b: &[T],
    rsb: usize,
    init: Init<T>,
    then: Epilogue,
    c: &mut [T],
    rsc: usize,
) {
    let bias_fits = match init {
        Init::Bias(bias) => bias.len() >= n,
        _ => true,
    };
    assert!(
        fits(m, k, rsa as isize, csa as isize, a.len())
            && fits(k, n, rsb as isize, 1, b.len())
            && fits(m, n, rsc as isize, 1, c.len())
            && bias_fits,
        "product operand out of bounds"
    );
    if !T::small_product(m, k, n, a, rsa, csa, b, rsb, init, then, c, rsc) {
        general_product(m, k, n, a, rsa, csa, b, rsb, init, then, c, rsc);
    }
}

/// `product` on the general GEMM (the `gemm` crate): f64, CPUs without
/// AVX2, and the reference the kernel is tested against.
#[allow(clippy::too_many_arguments)]
pub fn general_product<T: Scalar>(
    m: usize,
    k: usize,
    n: usize,
    a: &[T],
    rsa: usize,
    csa: usize,
    b: &[T],
    rsb: usize,
    init: Init<T>,
    then: Epilogue,
    c: &mut [T],
    rsc: usize,
) {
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
