//! The learner's tests, in one test binary (one link instead of six):
//! gradients against finite differences and PyTorch, f32 against f64,
//! replay and PER, the training loop's exact resume and its stops, and runs
//! written by earlier releases. `common` holds what they share.

mod common;

mod encoders;
mod gradients;
mod old_runs;
mod precision;
mod pytorch;
mod replay;
mod trainer;
