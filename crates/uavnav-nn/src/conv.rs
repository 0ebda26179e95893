//! `nn.Conv2d`: a 2-D convolution with a square stride and zero padding,
//! `y[o, k] = b_k + Σ_{i,j,c} W[k, c, i, j] · x[o·s + (i, j) − p, c]`, on
//! channels-last maps (`map.rs`), with PyTorch's default initialisation
//! U(−1/√fan_in, 1/√fan_in), fan_in = c·kh·kw, for weights and bias.
//!
//! It runs as im2col and one product: each output pixel's receptive field
//! becomes a row of `X` (`[batch·ho·wo, kh·kw·c]`, columns in (i, j, c)
//! order, zeros where the field leaves the map), and `Y = X·Ŵᵀ + b` on our
//! small-shape kernel, the activation fused, the output already channels
//! last. The backward is the same kernel twice: `dŴ = dYᵀ X` and
//! `dX = dY Ŵ`, then col2im adds `dX`'s rows back onto the input pixels.
//! `Ŵ` is `W` with its columns in (i, j, c) order; the layer keeps it and
//! its transpose packed beside `W` (which stays in PyTorch's `[k, c, i, j]`
//! order, for checkpoints and export), refreshed by every visit that may
//! write the weights, as `Linear` does.

use super::activation::Activation;
use super::linear::add_column_sums;
use super::map::MapShape;
use super::params::{Access, Name, Params, Visitor};
use super::scalar::{product, Epilogue, Init, Product, Scalar};
use rand::{Rng, RngExt};

/// The geometry of a convolution: its input map, output channels, kernel,
/// stride and padding.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ConvGeometry {
    pub input: MapShape,
    pub c_out: usize,
    pub kernel: [usize; 2],
    pub stride: usize,
    pub padding: usize,
}

impl ConvGeometry {
    /// The output map, `⌊(h + 2p − kh)/s⌋ + 1` by the same in w; `None` if
    /// the kernel does not fit the padded input or a size is zero.
    pub fn output(&self) -> Option<MapShape> {
        let [kh, kw] = self.kernel;
        let (p, s) = (self.padding, self.stride);
        let fits = |n: usize, k: usize| n + 2 * p >= k && k > 0 && n > 0;
        if s == 0 || self.c_out == 0 || self.input.c == 0 || !fits(self.input.h, kh) || !fits(self.input.w, kw) {
            return None;
        }
        Some(MapShape::new((self.input.h + 2 * p - kh) / s + 1, (self.input.w + 2 * p - kw) / s + 1, self.c_out))
    }

    /// Columns of the im2col matrix: one receptive field, `kh·kw·c`.
    pub fn field(&self) -> usize {
        self.kernel[0] * self.kernel[1] * self.input.c
    }
}

#[derive(Clone, Debug)]
pub struct Conv2d<T: Scalar> {
    geometry: ConvGeometry,
    output: MapShape,
    /// `[c_out, c_in, kh, kw]`, PyTorch's order.
    w: Vec<T>,
    /// `Ŵ`: `[c_out, kh·kw·c_in]`, columns in (i, j, c) order.
    w_hat: Vec<T>,
    /// `Ŵᵀ`, `[kh·kw·c_in, c_out]`.
    w_hat_t: Vec<T>,
    b: Vec<T>,
    gw: Vec<T>,
    gb: Vec<T>,
    /// `dŴ` of one backward, before it is added to `gw` in PyTorch's order.
    gw_hat: Vec<T>,
    /// For each output pixel and tap of its field, the input value it reads
    /// (`PAD` in the padding), where im2col gathers (`gathers`); else empty.
    taps: Vec<u32>,
}

impl<T: Scalar> Conv2d<T> {
    /// A convolution of this geometry; `None` if the geometry has no output
    /// (`ConvGeometry::output`).
    pub fn new(geometry: ConvGeometry, rng: &mut impl Rng) -> Option<Self> {
        let output = geometry.output()?;
        let field = geometry.field();
        let bound = 1.0 / (field as f64).sqrt();
        let mut u = || T::of(rng.random_range(-bound..bound));
        let w: Vec<T> = (0..geometry.c_out * field).map(|_| u()).collect();
        let b: Vec<T> = (0..geometry.c_out).map(|_| u()).collect();
        let mut conv = Conv2d {
            geometry,
            output,
            gw: vec![T::zero(); w.len()],
            gb: vec![T::zero(); b.len()],
            w,
            b,
            w_hat: Vec::new(),
            w_hat_t: Vec::new(),
            gw_hat: Vec::new(),
            taps: if gathers(&geometry) { taps(&geometry) } else { Vec::new() },
        };
        conv.pack();
        Some(conv)
    }

    pub fn geometry(&self) -> &ConvGeometry {
        &self.geometry
    }
    pub fn output(&self) -> MapShape {
        self.output
    }
    /// W in PyTorch's `[c_out, c_in, kh, kw]` order.
    pub fn weight(&self) -> &[T] {
        &self.w
    }
    pub fn bias(&self) -> &[T] {
        &self.b
    }

    /// The index in `w` of `W[k, c, i, j]` for each column `(i, j, c)` of Ŵ.
    fn torch_index(&self, k: usize, col: usize) -> usize {
        let ConvGeometry { input, kernel: [kh, kw], .. } = self.geometry;
        let (c, ij) = (col % input.c, col / input.c);
        let (i, j) = (ij / kw, ij % kw);
        ((k * input.c + c) * kh + i) * kw + j
    }

    /// `Ŵ` and `Ŵᵀ` from `W`.
    fn pack(&mut self) {
        let (n_out, field) = (self.geometry.c_out, self.geometry.field());
        self.w_hat = (0..n_out * field).map(|e| self.w[self.torch_index(e / field, e % field)]).collect();
        self.w_hat_t.resize(n_out * field, T::zero());
        transpose::transpose(&self.w_hat, &mut self.w_hat_t, field, n_out);
    }

    /// `y = f(conv(x) + b)` for `batch` maps `x` (`[batch, h, w, c_in]`),
    /// writing `y` (`[batch, ho, wo, c_out]`) and the im2col matrix `cols`,
    /// which the backward reads.
    pub fn forward(&self, batch: usize, x: &[T], f: Option<Activation>, cols: &mut Vec<T>, y: &mut Vec<T>) {
        match self.taps.is_empty() {
            true => copy_runs(&self.geometry, batch, x, cols),
            false => gather(&self.taps, self.geometry.input.len(), batch, x, cols),
        }
        let (m, k, n) = (batch * self.output.pixels(), self.geometry.field(), self.geometry.c_out);
        y.resize(m * n, T::zero());
        let then = f.map_or(Epilogue::None, Activation::epilogue);
        let init = Init::Bias(&self.b);
        product(Product { m, k, n, a: cols, rsa: k, csa: 1, b: &self.w_hat_t, rsb: n, init, then, c: y, rsc: n });
    }

    /// Accumulates `dW` and `db` from `dy` (the gradient of the product's
    /// output: the activation's backward is the caller's) and the forward's
    /// `cols`; writes `dx` (`[batch, h, w, c_in]`) if asked, using `dcols`
    /// as its workspace.
    pub fn backward(&mut self, batch: usize, cols: &[T], dy: &[T], dx: Option<(&mut Vec<T>, &mut Vec<T>)>) {
        let (m, field, n) = (batch * self.output.pixels(), self.geometry.field(), self.geometry.c_out);
        // dŴ[k, q] = Σ_r dy[r, k]·X[r, q]: A = dyᵀ (a strided view), B = X.
        self.gw_hat.resize(n * field, T::zero());
        let c = &mut self.gw_hat[..];
        product(Product {
            m: n,
            k: m,
            n: field,
            a: dy,
            rsa: 1,
            csa: n,
            b: cols,
            rsb: field,
            init: Init::Zero,
            then: Epilogue::None,
            c,
            rsc: field,
        });
        for e in 0..n * field {
            let t = self.torch_index(e / field, e % field);
            self.gw[t] += self.gw_hat[e];
        }
        add_column_sums(&mut self.gb, dy);
        if let Some((dx, dcols)) = dx {
            // dX = dy·Ŵ: A = dy, B = Ŵ.
            dcols.resize(m * field, T::zero());
            let (init, then) = (Init::Zero, Epilogue::None);
            product(Product {
                m,
                k: n,
                n: field,
                a: dy,
                rsa: n,
                csa: 1,
                b: &self.w_hat,
                rsb: field,
                init,
                then,
                c: dcols,
                rsc: field,
            });
            match self.taps.is_empty() {
                true => add_runs(&self.geometry, batch, dcols, dx),
                false => scatter(&self.taps, self.geometry.input.len(), batch, dcols, dx),
            }
        }
    }
}

/// The input pixel a receptive field's offset `i` reads at output `o`:
/// `o·s + i − p`, if it is inside `0..n`.
#[inline]
fn source(o: usize, i: usize, s: usize, p: usize, n: usize) -> Option<usize> {
    (o * s + i).checked_sub(p).filter(|&v| v < n)
}

/// A tap that lies in the padding: it reads no input value (`taps`).
const PAD: u32 = u32::MAX;

/// im2col's index table for one map (a layer that `gathers`): for each output pixel (row-major) and
/// each tap of its receptive field in (i, j, c) order, the index within the
/// map of the input value it reads, or `PAD`. Built once per layer, so that
/// im2col is one gather and its adjoint one scatter.
pub fn taps(g: &ConvGeometry) -> Vec<u32> {
    let out = g.output().expect("taps: a geometry without output");
    let (inp, [kh, kw], s, p) = (g.input, g.kernel, g.stride, g.padding);
    let mut taps = Vec::with_capacity(out.pixels() * g.field());
    for oh in 0..out.h {
        for ow in 0..out.w {
            for i in 0..kh {
                for j in 0..kw {
                    let at = source(oh, i, s, p, inp.h).zip(source(ow, j, s, p, inp.w));
                    taps.extend((0..inp.c).map(|c| at.map_or(PAD, |(ih, iw)| ((ih * inp.w + iw) * inp.c + c) as u32)));
                }
            }
        }
    }
    taps
}

/// `batch` maps of `map_len` values gathered through `taps` into `cols`,
/// a row per output pixel, zeros for `PAD`.
fn gather<T: Scalar>(taps: &[u32], map_len: usize, batch: usize, x: &[T], cols: &mut Vec<T>) {
    cols.resize(batch * taps.len(), T::zero());
    for (image, row) in x[..batch * map_len].chunks_exact(map_len).zip(cols.chunks_exact_mut(taps.len())) {
        // `PAD` is out of every map's range, so `get` is the padding's zero.
        for (d, &t) in row.iter_mut().zip(taps) {
            *d = image.get(t as usize).copied().unwrap_or(T::zero());
        }
    }
}

/// The adjoint of `gather`: every row's values added back onto the input
/// values they were read from, into `dx` (overwritten).
fn scatter<T: Scalar>(taps: &[u32], map_len: usize, batch: usize, dcols: &[T], dx: &mut Vec<T>) {
    dx.clear();
    dx.resize(batch * map_len, T::zero());
    for (image, row) in dx.chunks_exact_mut(map_len).zip(dcols.chunks_exact(taps.len())) {
        for (&v, &t) in row.iter().zip(taps) {
            if let Some(d) = image.get_mut(t as usize) {
                *d += v;
            }
        }
    }
}

/// Whether a kernel row's run of input values (`kw·c`) is too short to
/// copy as a slice (a `memcpy` call would cost more than the copy), so
/// that im2col gathers value by value through `taps` instead
/// (`examples/conv_shapes`: 45 against 160 µs for the 12×16 one-channel
/// layer at batch 256; 58 against 190 µs the other way for 16 channels).
fn gathers(g: &ConvGeometry) -> bool {
    g.kernel[1] * g.input.c < 16
}

/// The kernel columns `j` whose input column `ow·s + j − p` is inside
/// `0..w`: `j0..j1`, and the first such input column.
#[inline]
fn columns(ow: usize, s: usize, p: usize, kw: usize, w: usize) -> (usize, usize, usize) {
    let start = ow * s;
    let j0 = p.saturating_sub(start);
    let j1 = kw.min((w + p).saturating_sub(start));
    (j0, j1.max(j0), start + j0 - p)
}

/// im2col by runs: channels last, a kernel row's columns `j0..j1` inside
/// the map are one contiguous run of the input, so each is one copy.
fn copy_runs<T: Scalar>(g: &ConvGeometry, batch: usize, x: &[T], cols: &mut Vec<T>) {
    let out = g.output().expect("im2col: a geometry without output");
    let (inp, [_, kw], s, p) = (g.input, g.kernel, g.stride, g.padding);
    let c = inp.c;
    cols.resize(batch * out.pixels() * g.field(), T::zero());
    let mut rows = cols.chunks_exact_mut(g.field());
    for image in x[..batch * inp.len()].chunks_exact(inp.len()) {
        for oh in 0..out.h {
            for ow in 0..out.w {
                let row = rows.next().expect("im2col: a row per output pixel");
                let (j0, j1, iw0) = columns(ow, s, p, kw, inp.w);
                for (i, dst) in row.chunks_exact_mut(kw * c).enumerate() {
                    let Some(ih) = source(oh, i, s, p, inp.h) else {
                        dst.fill(T::zero());
                        continue;
                    };
                    let from = (ih * inp.w + iw0) * c;
                    dst[j0 * c..j1 * c].copy_from_slice(&image[from..from + (j1 - j0) * c]);
                    if j0 > 0 || j1 < kw {
                        dst[..j0 * c].fill(T::zero());
                        dst[j1 * c..].fill(T::zero());
                    }
                }
            }
        }
    }
}

/// The adjoint of `copy_runs`, into `dx` (overwritten).
fn add_runs<T: Scalar>(g: &ConvGeometry, batch: usize, dcols: &[T], dx: &mut Vec<T>) {
    let out = g.output().expect("col2im: a geometry without output");
    let (inp, [_, kw], s, p) = (g.input, g.kernel, g.stride, g.padding);
    let c = inp.c;
    dx.clear();
    dx.resize(batch * inp.len(), T::zero());
    let mut rows = dcols.chunks_exact(g.field());
    for image in dx.chunks_exact_mut(inp.len()) {
        for oh in 0..out.h {
            for ow in 0..out.w {
                let row = rows.next().expect("col2im: a row per output pixel");
                let (j0, j1, iw0) = columns(ow, s, p, kw, inp.w);
                for (i, src) in row.chunks_exact(kw * c).enumerate() {
                    let Some(ih) = source(oh, i, s, p, inp.h) else { continue };
                    let from = (ih * inp.w + iw0) * c;
                    for (t, v) in image[from..from + (j1 - j0) * c].iter_mut().zip(&src[j0 * c..j1 * c]) {
                        *t += *v;
                    }
                }
            }
        }
    }
}

/// The im2col matrix of `batch` maps: a row per output pixel (batch, then
/// row, then column), its receptive field in (i, j, c) order, zeros where
/// the field lies in the padding. A layer keeps its `taps`; this builds
/// them when it gathers.
pub fn im2col<T: Scalar>(g: &ConvGeometry, batch: usize, x: &[T], cols: &mut Vec<T>) {
    match gathers(g) {
        true => gather(&taps(g), g.input.len(), batch, x, cols),
        false => copy_runs(g, batch, x, cols),
    }
}

/// The adjoint of `im2col`: every row's field added back onto the input
/// values it was read from (padding dropped), into `dx` (overwritten).
pub fn col2im<T: Scalar>(g: &ConvGeometry, batch: usize, dcols: &[T], dx: &mut Vec<T>) {
    match gathers(g) {
        true => scatter(&taps(g), g.input.len(), batch, dcols, dx),
        false => add_runs(g, batch, dcols, dx),
    }
}

impl<T: Scalar> Params<T> for Conv2d<T> {
    fn visit_with(&mut self, prefix: &Name, access: Access, f: &mut Visitor<T>) {
        f(&prefix.join("weight"), &mut self.w, &mut self.gw);
        f(&prefix.join("bias"), &mut self.b, &mut self.gb);
        if access == Access::Write {
            self.pack();
        }
    }
}
