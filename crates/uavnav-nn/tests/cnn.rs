//! The image layers against PyTorch (fixtures by
//! `scripts/pytorch_conv_reference.py`) and against central finite
//! differences, in f64; and in f32, on our kernel, against f64.

use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;
use serde_json::Value;
use uavnav_nn::conv::{Conv2d, ConvGeometry};
use uavnav_nn::pool::{GlobalAvgPool, MaxPool};
use uavnav_nn::{Activation, Cnn, CnnTape, MapShape, Name, Params, Scalar, StageSpec};

const FIXTURE: &str = include_str!("fixtures/pytorch_cnn.json");

fn fixture() -> Value {
    serde_json::from_str(FIXTURE).expect("fixture")
}

fn floats(v: &Value) -> Vec<f64> {
    v.as_array().expect("array").iter().map(|x| x.as_f64().expect("number")).collect()
}

fn n(v: &Value) -> usize {
    v.as_u64().expect("integer") as usize
}

fn shape(v: &Value) -> MapShape {
    let s: Vec<usize> = v.as_array().expect("shape").iter().map(n).collect();
    MapShape::new(s[0], s[1], s[2])
}

fn close(what: &str, got: &[f64], want: &[f64], tol: f64) {
    assert_eq!(got.len(), want.len(), "{what}: length");
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        assert!((g - w).abs() <= tol * (1.0 + w.abs()), "{what}[{i}]: {g} against {w}");
    }
}

fn rng() -> Xoshiro256PlusPlus {
    Xoshiro256PlusPlus::seed_from_u64(7)
}

/// Sets every named tensor from `values` and returns the gradients by name.
fn load<T: Scalar>(net: &mut impl Params<T>, values: &dyn Fn(&str) -> Vec<f64>) {
    net.visit(&Name::ROOT, &mut |name, p, _| {
        let v = values(&name.to_string());
        assert_eq!(v.len(), p.len(), "{name}: size");
        p.iter_mut().zip(v).for_each(|(p, v)| *p = T::of(v));
    });
}

fn grads<T: Scalar>(net: &mut impl Params<T>) -> Vec<(String, Vec<f64>)> {
    let mut out = Vec::new();
    net.visit_with(&Name::ROOT, uavnav_nn::Access::Read, &mut |name, _, g| {
        out.push((name.to_string(), g.iter().map(|x| x.f64()).collect()));
    });
    out
}

fn geometry(case: &Value) -> ConvGeometry {
    let k = n(&case["kernel"]);
    let (c_out, stride, padding) = (n(&case["c_out"]), n(&case["stride"]), n(&case["padding"]));
    ConvGeometry { input: shape(&case["input"]), c_out, kernel: [k, k], stride, padding }
}

#[test]
fn convolutions_equal_pytorch() {
    for (ci, case) in fixture()["conv"].as_array().expect("cases").iter().enumerate() {
        let mut conv = Conv2d::<f64>::new(geometry(case), &mut rng()).expect("geometry");
        load(&mut conv, &|name| floats(&case[if name == "weight" { "weight" } else { "bias" }]));
        let batch = n(&case["batch"]);
        let (mut cols, mut y, mut dx, mut dcols) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        conv.forward(batch, &floats(&case["x"]), None, &mut cols, &mut y);
        close(&format!("conv {ci} y"), &y, &floats(&case["y"]), 1e-12);
        conv.zero_grad();
        conv.backward(batch, &cols, &floats(&case["dy"]), Some((&mut dx, &mut dcols)));
        close(&format!("conv {ci} dx"), &dx, &floats(&case["dx"]), 1e-12);
        let g = grads(&mut conv);
        close(&format!("conv {ci} dW"), &g[0].1, &floats(&case["d_weight"]), 1e-12);
        close(&format!("conv {ci} db"), &g[1].1, &floats(&case["d_bias"]), 1e-12);
    }
}

#[test]
fn pooling_equals_pytorch() {
    let f = fixture();
    for case in f["max_pool"].as_array().expect("cases") {
        let pool = MaxPool::new(shape(&case["input"]), n(&case["k"])).expect("pool");
        let batch = n(&case["batch"]);
        let (mut y, mut arg, mut dx) = (Vec::new(), Vec::new(), Vec::new());
        pool.forward(batch, &floats(&case["x"]), &mut y, &mut arg);
        close("max pool y", &y, &floats(&case["y"]), 0.0);
        pool.backward(batch, &arg, &floats(&case["dy"]), &mut dx);
        close("max pool dx", &dx, &floats(&case["dx"]), 0.0);
    }
    for case in f["gap"].as_array().expect("cases") {
        let gap = GlobalAvgPool::new(shape(&case["input"]));
        let batch = n(&case["batch"]);
        let (mut y, mut dx) = (Vec::new(), Vec::new());
        gap.forward(batch, &floats(&case["x"]), &mut y);
        close("gap y", &y, &floats(&case["y"]), 1e-14);
        gap.backward(batch, &floats(&case["dy"]), &mut dx);
        close("gap dx", &dx, &floats(&case["dx"]), 1e-14);
    }
}

fn stages(case: &Value) -> Vec<StageSpec> {
    serde_json::from_value(case["stages"].clone()).expect("stages")
}

/// The whole encoder, in f64 to 1e-12 and in f32 (our kernel) to 1e-5.
#[test]
fn encoders_equal_pytorch() {
    for (ci, case) in fixture()["encoder"].as_array().expect("cases").iter().enumerate() {
        let params = |name: &str| floats(&case["params"][name]);
        let (x, dy, batch) = (floats(&case["x"]), floats(&case["dy"]), n(&case["batch"]));
        let mut net = Cnn::<f64>::new(shape(&case["input"]), &stages(case), &mut rng()).expect("encoder");
        load(&mut net, &params);
        let mut tape = CnnTape::default();
        close(&format!("encoder {ci} y"), net.forward(&mut tape, batch, &x), &floats(&case["y"]), 1e-12);
        net.zero_grad();
        net.backward(&mut tape, &dy);
        for (name, g) in grads(&mut net) {
            close(&format!("encoder {ci} {name}"), &g, &floats(&case["grads"][&name]), 1e-12);
        }

        let mut net32 = Cnn::<f32>::new(shape(&case["input"]), &stages(case), &mut rng()).expect("encoder");
        load(&mut net32, &params);
        let mut tape = CnnTape::default();
        let x32: Vec<f32> = x.iter().map(|&v| v as f32).collect();
        let y: Vec<f64> = net32.forward(&mut tape, batch, &x32).iter().map(|&v| v as f64).collect();
        close(&format!("encoder {ci} y (f32)"), &y, &floats(&case["y"]), 1e-5);
        net32.zero_grad();
        net32.backward(&mut tape, &dy.iter().map(|&v| v as f32).collect::<Vec<_>>());
        for (name, g) in grads(&mut net32) {
            close(&format!("encoder {ci} {name} (f32)"), &g, &floats(&case["grads"][&name]), 1e-4);
        }
    }
}

/// `L = Σ r ⊙ E(x)` against central differences of every parameter, on an
/// encoder with padding, stride, a pool and both endings; inputs and
/// weights random, so that no ReLU sits at its kink.
#[test]
fn encoder_gradients_equal_finite_differences() {
    use rand::RngExt;
    let conv = |channels, kernel, stride, padding| StageSpec::Conv { channels, kernel, stride, padding };
    let layouts = [
        vec![conv(3, 3, 1, 1), StageSpec::MaxPool { k: 2 }, conv(4, 3, 2, 1), StageSpec::Gap],
        vec![conv(2, 2, 2, 0), conv(3, 3, 1, 2), StageSpec::Flatten],
    ];
    for spec in layouts {
        let mut r = rng();
        let input = MapShape::new(6, 8, 1);
        let mut net = Cnn::<f64>::new(input, &spec, &mut r).expect("encoder");
        let batch = 2;
        let x: Vec<f64> = (0..batch * input.len()).map(|_| r.random_range(0.0..1.0)).collect();
        let mut tape = CnnTape::default();
        let out = net.forward(&mut tape, batch, &x).len();
        let weights: Vec<f64> = (0..out).map(|_| r.random_range(-1.0..1.0)).collect();
        let loss = |net: &Cnn<f64>| {
            let mut t = CnnTape::default();
            net.forward(&mut t, batch, &x).iter().zip(&weights).map(|(y, w)| y * w).sum::<f64>()
        };
        net.zero_grad();
        net.forward(&mut tape, batch, &x);
        net.backward(&mut tape, &weights);
        let analytic = grads(&mut net);
        let mut values = Vec::new();
        net.visit(&Name::ROOT, &mut |_, p, _| values.push(p.clone()));
        for (t, (name, g)) in analytic.iter().enumerate() {
            for i in 0..g.len() {
                let h = 1e-6;
                let shifted = |delta: f64| {
                    let mut probe = net.clone();
                    let mut k = 0;
                    probe.visit(&Name::ROOT, &mut |_, p, _| {
                        p.copy_from_slice(&values[k]);
                        if k == t {
                            p[i] += delta;
                        }
                        k += 1;
                    });
                    loss(&probe)
                };
                let fd = (shifted(h) - shifted(-h)) / (2.0 * h);
                assert!((fd - g[i]).abs() < 1e-6 * (1.0 + fd.abs()), "{name}[{i}]: analytic {} fd {fd}", g[i]);
            }
        }
    }
}

/// The adjoint identity ⟨im2col(x), c⟩ = ⟨x, col2im(c)⟩ at every geometry
/// the encoders use and a few odd ones (it is what makes dx right).
#[test]
fn col2im_is_the_adjoint_of_im2col() {
    use rand::RngExt;
    use uavnav_nn::conv::{col2im, im2col};
    let mut r = rng();
    for &(h, w, c, k, s, p) in &[(12, 16, 1, 3, 2, 1), (6, 8, 8, 3, 2, 1), (3, 4, 16, 3, 1, 1), (5, 7, 2, 4, 3, 2)] {
        let g = ConvGeometry { input: MapShape::new(h, w, c), c_out: 1, kernel: [k, k], stride: s, padding: p };
        let x: Vec<f64> = (0..2 * h * w * c).map(|_| r.random_range(-1.0..1.0)).collect();
        let mut cols = Vec::new();
        im2col(&g, 2, &x, &mut cols);
        let d: Vec<f64> = (0..cols.len()).map(|_| r.random_range(-1.0..1.0)).collect();
        let mut dx = Vec::new();
        col2im(&g, 2, &d, &mut dx);
        let left: f64 = cols.iter().zip(&d).map(|(a, b)| a * b).sum();
        let right: f64 = x.iter().zip(&dx).map(|(a, b)| a * b).sum();
        assert!((left - right).abs() < 1e-10, "{h}×{w}×{c} k{k} s{s} p{p}: {left} vs {right}");
    }
}

/// A ReLU convolution in f32 on our kernel equals the f64 one, forward and
/// backward, at the small encoder's shapes and a batch of 256.
#[test]
fn f32_convolution_matches_f64() {
    use rand::RngExt;
    let mut r = rng();
    for &(h, w, c, out, k, s, p) in &[(12, 16, 1, 8, 3, 2, 1), (6, 8, 8, 16, 3, 2, 1), (3, 4, 16, 16, 3, 1, 1)] {
        let g = ConvGeometry { input: MapShape::new(h, w, c), c_out: out, kernel: [k, k], stride: s, padding: p };
        let mut c64 = Conv2d::<f64>::new(g, &mut r).expect("geometry");
        let mut c32 = Conv2d::<f32>::new(g, &mut r).expect("geometry");
        let mut values = Vec::new();
        c64.visit(&Name::ROOT, &mut |_, p, _| values.push(p.clone()));
        let mut i = 0;
        c32.visit(&Name::ROOT, &mut |_, p, _| {
            p.iter_mut().zip(&values[i]).for_each(|(a, b)| *a = *b as f32);
            i += 1;
        });
        let batch = 256;
        let x: Vec<f64> = (0..batch * h * w * c).map(|_| r.random_range(0.0..1.0)).collect();
        let x32: Vec<f32> = x.iter().map(|&v| v as f32).collect();
        let (mut cols, mut y, mut cols32, mut y32) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        c64.forward(batch, &x, Some(Activation::Relu), &mut cols, &mut y);
        c32.forward(batch, &x32, Some(Activation::Relu), &mut cols32, &mut y32);
        close("f32 y", &y32.iter().map(|&v| v as f64).collect::<Vec<_>>(), &y, 1e-5);
        let dy: Vec<f64> = (0..y.len()).map(|_| r.random_range(-1.0..1.0)).collect();
        let dy32: Vec<f32> = dy.iter().map(|&v| v as f32).collect();
        let (mut dx, mut dc, mut dx32, mut dc32) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        c64.zero_grad();
        c32.zero_grad();
        c64.backward(batch, &cols, &dy, Some((&mut dx, &mut dc)));
        c32.backward(batch, &cols32, &dy32, Some((&mut dx32, &mut dc32)));
        close("f32 dx", &dx32.iter().map(|&v| v as f64).collect::<Vec<_>>(), &dx, 1e-5);
        // dW sums over batch·pixels rows: compare relative to the sum's scale.
        for ((_, a), (_, b)) in grads(&mut c32).iter().zip(grads(&mut c64).iter()) {
            let scale = b.iter().fold(1.0f64, |m, v| m.max(v.abs()));
            close(
                "f32 dW",
                &a.iter().map(|v| v / scale).collect::<Vec<_>>(),
                &b.iter().map(|v| v / scale).collect::<Vec<_>>(),
                1e-5,
            );
        }
    }
}

#[test]
fn stacks_that_do_not_fit_are_named() {
    let conv = |channels, kernel, stride, padding| StageSpec::Conv { channels, kernel, stride, padding };
    let input = MapShape::new(12, 16, 1);
    let err = |spec: &[StageSpec]| Cnn::<f32>::new(input, spec, &mut rng()).err().map(|e| e.to_string());
    assert_eq!(
        err(&[conv(8, 5, 2, 0), conv(8, 5, 2, 0), StageSpec::Gap]).as_deref(),
        Some("stage 1 (Conv { channels: 8, kernel: 5, stride: 2, padding: 0 }) does not fit its 8×4×6 input")
    );
    assert_eq!(err(&[conv(8, 3, 1, 1)]).as_deref(), Some("the encoder does not end in `gap` or `flatten`"));
    assert_eq!(
        err(&[StageSpec::Gap, conv(8, 3, 1, 1)]).as_deref(),
        Some("stage 1 follows `gap` or `flatten`, which end an encoder")
    );
    assert!(err(&[conv(0, 3, 1, 1), StageSpec::Gap]).is_some_and(|e| e.contains("out of bounds")));
    // Sizes a config could hold but no memory: refused before anything is computed from them.
    assert!(err(&[conv(8, 3, 1, usize::MAX), StageSpec::Gap]).is_some_and(|e| e.contains("padding from 0 to 64")));
    assert!(err(&[conv(1 << 40, 3, 1, 1), StageSpec::Gap]).is_some_and(|e| e.contains("channels from 1 to 4096")));
    assert!(err(&[StageSpec::MaxPool { k: 13 }, StageSpec::Gap]).is_some());
    // (12 + 2 − 5)/2 + 1 = 5 rows, (16 − 5 + 2)/2 + 1 = 7 columns: 8·5·7 flattened.
    assert_eq!(
        Cnn::<f32>::new(input, &[conv(8, 5, 2, 1), StageSpec::Flatten], &mut rng()).map(|c| c.out_dim()),
        Ok(280)
    );
}
