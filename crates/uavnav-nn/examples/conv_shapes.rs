//! The convolutions of the small image encoder (12×16 depth image:
//! conv 8 s2 → conv 16 s2 → conv 16 s1, 3×3, padding 1) as im2col plus a
//! product, on our small-shape kernel against the general GEMM (the `gemm`
//! crate) on the same im2col matrix, and the layer's forward as it runs
//! (`Conv2d::forward`: im2col through its index table, then our kernel),
//! interleaved, medians of 21 rounds:
//! `cargo run --release -p uavnav-nn --example conv_shapes` (pin it with
//! `taskset -c 0`). `BATCH=n` changes the batch (default 256, SAC's). Also
//! times the whole encoder's forward and backward at that batch and its
//! forward at batch 1 (the policy's inference).

use uavnav_nn::conv::{im2col, Conv2d, ConvGeometry};
use uavnav_nn::{general_product, product, Cnn, CnnTape, Epilogue, Init, MapShape, Params, Product, StageSpec};

mod timing;

/// Median µs per call of each closure, rounds of `reps` interleaved.
fn medians(calls: &mut [timing::Call], reps: usize) -> Vec<f64> {
    timing::medians(calls, reps).into_iter().map(|s| s * 1e6).collect()
}

/// The three products of a convolution on its im2col matrix `X`
/// (`m × k`), for `n` output channels: `Y = X·Ŵᵀ + b` with the ReLU, `dŴ =
/// dYᵀ·X`, `dX = dY·Ŵ`.
#[derive(Clone, Copy)]
struct Products {
    m: usize,
    k: usize,
    n: usize,
}

impl Products {
    fn forward<'a>(self, x: &'a [f32], wt: &'a [f32], bias: &'a [f32], y: &'a mut [f32]) -> Product<'a, f32> {
        let Products { m, k, n } = self;
        Product {
            m,
            k,
            n,
            a: x,
            rsa: k,
            csa: 1,
            b: wt,
            rsb: n,
            init: Init::Bias(bias),
            then: Epilogue::Relu,
            c: y,
            rsc: n,
        }
    }
    fn weight_gradient<'a>(self, dy: &'a [f32], x: &'a [f32], dw: &'a mut [f32]) -> Product<'a, f32> {
        let Products { m, k, n } = self;
        Product {
            m: n,
            k: m,
            n: k,
            a: dy,
            rsa: 1,
            csa: n,
            b: x,
            rsb: k,
            init: Init::Zero,
            then: Epilogue::None,
            c: dw,
            rsc: k,
        }
    }
    fn input_gradient<'a>(self, dy: &'a [f32], w: &'a [f32], dx: &'a mut [f32]) -> Product<'a, f32> {
        let Products { m, k, n } = self;
        Product {
            m,
            k: n,
            n: k,
            a: dy,
            rsa: n,
            csa: 1,
            b: w,
            rsb: k,
            init: Init::Zero,
            then: Epilogue::None,
            c: dx,
            rsc: k,
        }
    }
}

fn main() {
    let b: usize = std::env::var("BATCH").ok().and_then(|v| v.parse().ok()).unwrap_or(256);
    let conv = |channels| StageSpec::Conv { channels, kernel: 3, stride: 2, padding: 1 };
    let last = StageSpec::Conv { channels: 16, kernel: 3, stride: 1, padding: 1 };
    let spec = [conv(8), conv(16), last, StageSpec::Gap];
    let input = MapShape::new(12, 16, 1);
    let geometries = [
        ConvGeometry { input, c_out: 8, kernel: [3, 3], stride: 2, padding: 1 },
        ConvGeometry { input: MapShape::new(6, 8, 8), c_out: 16, kernel: [3, 3], stride: 2, padding: 1 },
        ConvGeometry { input: MapShape::new(3, 4, 16), c_out: 16, kernel: [3, 3], stride: 1, padding: 1 },
    ];
    let val = |len: usize, s: f32| (0..len).map(|i| (i as f32 * s).sin().abs()).collect::<Vec<f32>>();
    println!("batch {b}; µs per call: im2col | forward ours / gemm | weight gradient ours / gemm | input gradient ours / gemm | the layer's forward");
    let mut rng = <rand_xoshiro::Xoshiro256PlusPlus as rand::SeedableRng>::seed_from_u64(1);
    let mut flops = 0.0;
    for g in geometries {
        let out = g.output().expect("geometry");
        let (m, k, n) = (b * out.pixels(), g.field(), g.c_out);
        flops += 2.0 * (m * k * n) as f64;
        let x = val(b * g.input.len(), 0.37);
        let mut cols = Vec::new();
        im2col(&g, b, &x, &mut cols);
        let (wt, w, dy, bias) = (val(k * n, 0.11), val(n * k, 0.13), val(m * n, 0.21), val(n, 0.5));
        let (mut y1, mut y2) = (vec![0f32; m * n], vec![0f32; m * n]);
        let (mut g1, mut g2) = (vec![0f32; n * k], vec![0f32; n * k]);
        let (mut d1, mut d2) = (vec![0f32; m * k], vec![0f32; m * k]);
        let (mut c2, mut c3, mut y3) = (Vec::new(), Vec::new(), Vec::new());
        let layer = Conv2d::<f32>::new(g, &mut rng).expect("geometry");
        let p = Products { m, k, n };
        let t = medians(
            &mut [
                Box::new(|| im2col(&g, b, &x, &mut c2)),
                Box::new(|| product(p.forward(&cols, &wt, &bias, &mut y1))),
                Box::new(|| general_product(p.forward(&cols, &wt, &bias, &mut y2))),
                Box::new(|| product(p.weight_gradient(&dy, &cols, &mut g1))),
                Box::new(|| general_product(p.weight_gradient(&dy, &cols, &mut g2))),
                Box::new(|| product(p.input_gradient(&dy, &w, &mut d1))),
                Box::new(|| general_product(p.input_gradient(&dy, &w, &mut d2))),
                Box::new(|| layer.forward(b, &x, Some(uavnav_nn::Activation::Relu), &mut c3, &mut y3)),
            ],
            20,
        );
        println!(
            "{} → {} (m {m}, k {k}, n {n}): {:.1} | {:.1} / {:.1} | {:.1} / {:.1} | {:.1} / {:.1} | {:.1}",
            g.input, out, t[0], t[1], t[2], t[3], t[4], t[5], t[6], t[7],
        );
    }
    let mut net = Cnn::<f32>::new(input, &spec, &mut rng).expect("encoder");
    let x = val(b * input.len(), 0.37);
    let d = val(b * net.out_dim(), 0.29);
    let (mut tape, mut one) = (CnnTape::default(), CnnTape::default());
    let single = net.clone();
    let t = medians(
        &mut [
            Box::new(|| {
                net.forward(&mut tape, b, &x);
                net.backward(&mut tape, &d);
                net.zero_grad();
            }),
            Box::new(|| {
                single.forward(&mut one, 1, &x);
            }),
        ],
        20,
    );
    println!(
        "whole encoder: forward + backward at batch {b} {:.1} µs ({:.1} GFLOP/s over the three products' {:.1} MFLOP); forward at batch 1 {:.2} µs",
        t[0],
        3.0 * flops / t[0] / 1e3,
        3.0 * flops / 1e6,
        t[1]
    );
}
