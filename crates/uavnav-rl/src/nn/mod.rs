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

pub mod activation;
pub mod adam;
pub mod attention;
pub mod dpca;
pub mod fast_math;
pub mod linear;
pub mod mlp;
pub mod params;
pub mod scalar;
pub mod simd;
pub mod tape;

pub use activation::Activation;
pub use adam::Adam;
pub use linear::Linear;
pub use mlp::{Mlp, MlpTape};
pub use params::{Name, Params, Visitor};
pub use scalar::{matmul_nt, matmul_tn_acc, Scalar};
