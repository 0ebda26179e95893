//! The features extractor E of an image observation as ONNX nodes
//! (`policy/encoder.rs`): the state's first h·w numbers reshaped to a
//! one-channel image (NCHW; one channel is the same in NHWC), each
//! convolution a `Conv` and a `Relu`, max pooling a `MaxPool`, global
//! average pooling `GlobalAveragePool` then `Flatten`, a flatten of the
//! channels-last order a `Transpose` then `Flatten`; then the features
//! and the rest of the state concatenated. Weights are stored in ONNX's
//! (and PyTorch's) `[out, in, kh, kw]` order already.

use super::graph::{int, ints, Graph};
use uavnav_nn::StageRef;
use uavnav_rl::policy::encoder::Encoder;

/// `f = [E(image), rest]` for the state `obs` (`[batch, obs_dim]`).
pub fn encoder(g: &mut Graph, e: &Encoder<f32>, prefix: &str, obs: &str) -> String {
    let cnn = e.cnn();
    let input = cnn.input();
    let pixels = input.len() as i64;
    let slice = |g: &mut Graph, from: i64, to: i64| {
        let (starts, ends, axes) = (g.ints("starts", &[from]), g.ints("ends", &[to]), g.ints("axes", &[1]));
        g.node("Slice", &[obs, &starts, &ends, &axes], vec![])
    };
    let image = slice(g, 0, pixels);
    let rest = slice(g, pixels, e.obs_dim() as i64);
    let shape = g.ints("image_shape", &[-1, 1, input.h as i64, input.w as i64]);
    let mut x = g.node("Reshape", &[&image, &shape], vec![]);
    for (index, stage) in cnn.stages() {
        x = match stage {
            StageRef::Conv(c) => {
                let geo = c.geometry();
                let [kh, kw] = geo.kernel;
                let name = format!("{prefix}features_extractor.cnn.{index}.");
                let w = g.constant(&format!("{name}weight"), &[geo.c_out, geo.input.c, kh, kw], c.weight());
                let b = g.constant(&format!("{name}bias"), &[geo.c_out], c.bias());
                let (s, p) = (geo.stride as i64, geo.padding as i64);
                let attrs = vec![
                    ints("kernel_shape", &[kh as i64, kw as i64]),
                    ints("strides", &[s, s]),
                    ints("pads", &[p, p, p, p]),
                ];
                let y = g.node("Conv", &[&x, &w, &b], attrs);
                g.node("Relu", &[&y], vec![])
            }
            StageRef::MaxPool(m) => {
                let k = m.k() as i64;
                g.node("MaxPool", &[&x], vec![ints("kernel_shape", &[k, k]), ints("strides", &[k, k])])
            }
            StageRef::Gap(_) => {
                let y = g.node("GlobalAveragePool", &[&x], vec![]);
                g.node("Flatten", &[&y], vec![int("axis", 1)])
            }
            StageRef::Flatten => {
                let y = g.node("Transpose", &[&x], vec![ints("perm", &[0, 2, 3, 1])]);
                g.node("Flatten", &[&y], vec![int("axis", 1)])
            }
        };
    }
    g.node("Concat", &[&x, &rest], vec![int("axis", 1)])
}
