//! The few layers the paper's networks need, written out with explicit
//! forward and backward passes (the RL-core issue explains why: at this size
//! frameworks spend their time in per-op overhead). Matrix products go
//! through the `gemm` crate (faster than `matrixmultiply` at these sizes),
//! with its AVX-512 kernels enabled (`x86-v4`; picked at run time, 12 % on the
//! whole loop here). Everything is generic over `f32` (training) and `f64`
//! (checking against finite differences and PyTorch).
//!
//! Determinism: a run is bit-for-bit repeatable on one machine (and on any
//! machine with the same vector unit). gemm's AVX-512 and AVX2 kernels may
//! round differently, so an AVX2-only CPU reproduces our published runs
//! statistically rather than bit for bit; our own element-wise code
//! (`simd::wide`) gives the same bits on every path.
//!
//! Layout: a batch is row-major, one sample per row. Weights are stored as
//! PyTorch does, `[out, in]`, so checkpoints load there unchanged.

// The kernels call gemm and target-feature functions, each use under a SAFETY comment.
#![allow(unsafe_code)]

pub mod activation;
pub mod adam;
pub mod attention;
pub mod dpca;
pub mod linear;
pub mod mlp;
pub mod simd;

pub use activation::Activation;
pub use adam::Adam;
pub use linear::Linear;
pub use mlp::Mlp;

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
    activation::tanh_f32,
    activation::tanh_slice_f32,
    activation::exp_slice_f32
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

/// A parameter tensor's dotted name (`qf0.1.weight`), assembled only when
/// read: visits run several times per gradient step, and formatting every
/// name there cost 2 % of a step.
#[derive(Clone, Copy, Debug)]
pub struct Name<'a> {
    parent: Option<&'a Name<'a>>,
    part: &'a str,
    index: Option<usize>,
}

impl<'a> Name<'a> {
    /// The empty prefix.
    pub const ROOT: Name<'static> = Name { parent: None, part: "", index: None };

    pub fn root(prefix: &'a str) -> Self {
        Name { parent: None, part: prefix, index: None }
    }

    /// `self` followed by `part` (`"mu."`, `"weight"`).
    pub fn join(&'a self, part: &'a str) -> Name<'a> {
        Name { parent: Some(self), part, index: None }
    }

    /// `self` followed by `part`, the index `i` and a dot (`"qf1."`, `"0."`).
    pub fn item(&'a self, part: &'a str, i: usize) -> Name<'a> {
        Name { parent: Some(self), part, index: Some(i) }
    }
}

impl std::fmt::Display for Name<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if let Some(p) = self.parent {
            std::fmt::Display::fmt(p, f)?;
        }
        f.write_str(self.part)?;
        match self.index {
            Some(i) => write!(f, "{i}."),
            None => Ok(()),
        }
    }
}

/// Called with (name, parameter, gradient) for every parameter tensor.
pub type Visitor<'a, T> = dyn FnMut(&Name, &mut Vec<T>, &mut Vec<T>) + 'a;

/// Something with parameters and their gradients, visited in a fixed order
/// (that order is the optimizer's state layout and the checkpoint's names).
pub trait Params<T: Scalar> {
    fn visit(&mut self, prefix: &Name, f: &mut Visitor<T>);

    fn zero_grad(&mut self) {
        self.visit(&Name::ROOT, &mut |_, _, g| g.iter_mut().for_each(|x| *x = T::zero()));
    }

    /// `self ← τ·src + (1 − τ)·self` (Eq. 54), for target networks.
    fn polyak_from(&mut self, src: &mut dyn Params<T>, tau: T) {
        let mut values = Vec::new();
        src.visit(&Name::ROOT, &mut |_, p, _| values.extend_from_slice(p));
        let mut rest = &values[..];
        self.visit(&Name::ROOT, &mut |_, p, _| {
            let (s, tail) = rest.split_at(p.len());
            for (t, s) in p.iter_mut().zip(s) {
                *t = tau * *s + (T::one() - tau) * *t;
            }
            rest = tail;
        });
    }

    fn copy_from(&mut self, src: &mut dyn Params<T>) {
        self.polyak_from(src, T::one());
    }
}
