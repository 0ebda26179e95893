//! What ties a forward pass to its backward. Every network keeps only its
//! parameters and their gradients; what a forward pass computes for the
//! backward goes into a tape (a workspace, one per pass the caller needs,
//! allocated on first use and reused at the same batch size after). A tape
//! is stamped by the network that wrote it, and its backward takes the stamp:
//! a backward without its forward, with another network's tape, or twice
//! after one forward fails a check in every build.

use std::sync::atomic::{AtomicU64, Ordering};

/// A network's identity. A clone (a target network) is another network and
/// gets its own.
#[derive(Debug, PartialEq, Eq)]
pub struct NetId(u64);

impl NetId {
    pub fn new() -> Self {
        static NEXT: AtomicU64 = AtomicU64::new(1);
        NetId(NEXT.fetch_add(1, Ordering::Relaxed))
    }
}

impl Default for NetId {
    fn default() -> Self {
        Self::new()
    }
}

impl Clone for NetId {
    fn clone(&self) -> Self {
        NetId::new()
    }
}

/// Which network filled a tape, at which batch size; empty until a forward.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Stamp(Option<(u64, usize)>);

impl Stamp {
    /// A forward pass of `net` on `batch` rows filled the tape.
    pub fn record(&mut self, net: &NetId, batch: usize) {
        self.0 = Some((net.0, batch));
    }

    /// The batch of the forward pass `net` filled the tape with, for reading
    /// it without consuming it (a gate to log, an action to take).
    pub fn batch(&self, net: &NetId, what: &str) -> usize {
        match self.0 {
            Some((owner, batch)) if owner == net.0 => batch,
            Some(_) => panic!("{what}: this tape holds another network's forward pass"),
            None => panic!("{what}: this tape holds no forward pass"),
        }
    }

    /// Consumes the stamp for a backward pass of `net`.
    pub fn take(&mut self, net: &NetId, what: &str) -> usize {
        let batch = self.batch(net, what);
        self.0 = None;
        batch
    }
}
