//! Experience replay: one transition store with uniform sampling, or
//! prioritized sampling (PER, Eq. 40–44) over sum and min trees, and the
//! trainer's replay that is one or the other; an image observation's
//! frames kept in 8 bits, once each.

pub mod batch;
pub mod buffer;
pub mod frames;
pub mod per;
pub mod sum_tree;
pub mod uniform;

pub use batch::Batch;
pub use buffer::{Dims, Replay};
pub use per::Per;
pub use uniform::Transitions;
