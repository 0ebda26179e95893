//! Experience replay: one transition store with uniform sampling, or
//! prioritized sampling (PER, Eq. 40–44) over sum and min trees, and the
//! trainer's replay that is one or the other.

pub mod batch;
pub mod buffer;
pub mod per;
pub mod sum_tree;
pub mod uniform;

pub use batch::Batch;
pub use buffer::Replay;
pub use per::Per;
pub use uniform::Transitions;
