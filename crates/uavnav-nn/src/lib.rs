//! `uavnav-nn`: the few layers the paper's networks need, written out with explicit
//! forward and backward passes (the RL-core issue explains why: at this size
//! frameworks spend their time in per-op overhead). Matrix products run on
//! our small-shape f32 kernel (`kernel/`: no packing, masked narrow
//! columns, AVX-512 or AVX2 picked at run time) and otherwise on the `gemm`
//! crate (f64, other CPUs). Everything is generic over `f32` (training) and `f64`
//! (checking against finite differences and PyTorch).
//!
//! Determinism: a run is bit-for-bit repeatable on one machine (and on any
//! machine with the same vector unit). Our kernel and element-wise code
//! (`simd::wide`) give the same bits on AVX-512 and AVX2; a CPU with
//! neither takes gemm's kernels, which round differently, and reproduces
//! our published runs statistically rather than bit for bit.
//!
//! Layout: a batch is row-major, one sample per row. Weights are stored as
//! PyTorch does, `[out, in]`, so checkpoints load there unchanged; each
//! layer also keeps `Wᵀ` packed for its forward product (`linear.rs`).
//!
//! This is the workspace's only crate with `unsafe` code (the kernels and
//! the run-time dispatch, each use with a SAFETY comment), and it knows
//! nothing of the learner: the actors, critics and algorithms are
//! `uavnav-rl`'s. Hot functions are `#[inline]` or generic, so they inline
//! across the crate boundary into the learner's loops.

#![deny(clippy::unwrap_used)]

pub mod activation;
pub mod adam;
pub mod attention;
pub mod cnn;
pub mod conv;
pub mod dpca;
pub mod fast_math;
pub mod kernel;
pub mod linear;
pub mod map;
pub mod mlp;
pub mod params;
pub mod pool;
pub mod scalar;
pub mod scale;
pub mod simd;
pub mod tape;

pub use activation::Activation;
pub use adam::Adam;
pub use cnn::{Cnn, CnnError, CnnTape, StageRef, StageSpec};
pub use linear::Linear;
pub use map::MapShape;
pub use mlp::{Mlp, MlpTape};
pub use params::{Access, Name, Params, Visitor};
pub use scalar::{general_product, product, Epilogue, Init, Product, Scalar};
