//! A batch of feature maps, the layout every image layer reads and writes:
//! row-major `[batch, h, w, c]` (channels last, "NHWC"). A one-channel
//! image is then its pixels row by row, as the env writes them, and a
//! convolution is one product over the rows of its im2col matrix
//! (`conv.rs`) whose output is already channels last. PyTorch and ONNX use
//! `[batch, c, h, w]`; the weights are stored in their order, and the
//! export inserts the one transpose a flatten needs (`cnn.rs`).

use serde::{Deserialize, Serialize};

/// The size of one sample's feature map.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct MapShape {
    pub h: usize,
    pub w: usize,
    pub c: usize,
}

impl MapShape {
    pub fn new(h: usize, w: usize, c: usize) -> Self {
        MapShape { h, w, c }
    }

    /// Values per sample.
    pub fn len(&self) -> usize {
        self.h * self.w * self.c
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Pixels per channel.
    pub fn pixels(&self) -> usize {
        self.h * self.w
    }
}

impl std::fmt::Display for MapShape {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}×{}×{}", self.c, self.h, self.w)
    }
}
