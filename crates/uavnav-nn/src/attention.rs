//! Feature-token self-attention for AM-SAC. The paper does not define it;
//! ours (docs/architecture.md, "Methods"): each state feature is a token, `q, k, v = W_q s, W_k s,
//! W_v s` (n×n each, no bias), `A_ij = softmax_j(q_i k_j / √n)`, and the body
//! passes `s + A v` on to the MLP.
//!
//! The scores are an outer product `q kᵀ` per row of the batch, so the
//! softmax and `A v` are small loops over `n` (≈ 10) tokens, not layer
//! products. They run with the batch innermost (`[token × batch]`, and the
//! weights `[i × j × batch]`): each sum over `j` is still one chain in `j`
//! order, as written below, but sixteen rows of the batch take one vector
//! (row-major, these loops were a third of an AM-SAC step).

use super::linear::Linear;
use super::params::{Access, Name, Params, Visitor};
use super::scalar::Scalar;
use super::simd::wide;
use super::tape::{NetId, Stamp};
use rand::Rng;

#[derive(Clone, Debug)]
pub struct SelfAttention<T: Scalar> {
    wq: Linear<T>,
    wk: Linear<T>,
    wv: Linear<T>,
    dim: usize,
    id: NetId,
}

/// One pass of the attention: its input `s` and the projections `[batch × n]`
/// (as the layers read and write them), the same transposed `[n × batch]`,
/// the weights `A` `[n·n × batch]` (row `i·n + j` is `a_ij` of every batch
/// row), the output, and the backward's buffers.
#[derive(Clone, Debug, Default)]
pub struct AttentionTape<T: Scalar> {
    batch: usize,
    s: Vec<T>,
    q: Vec<T>,
    k: Vec<T>,
    v: Vec<T>,
    s_t: Vec<T>,
    q_t: Vec<T>,
    k_t: Vec<T>,
    v_t: Vec<T>,
    attn: Vec<T>,
    out_t: Vec<T>,
    out: Vec<T>,
    /// Per batch row: `max_j k_j`, `min_j k_j`, a sum's running value.
    lanes: [Vec<T>; 3],
    /// `∂L/∂out`, then `∂L/∂q`, `∂L/∂k`, `∂L/∂v` and `∂L/∂s_ij`, transposed.
    d_out_t: Vec<T>,
    d_t: [Vec<T>; 3],
    ds_t: Vec<T>,
    /// `∂L/∂q`, `∂L/∂k`, `∂L/∂v` `[batch × n]`, and `∂L/∂s`.
    d: [Vec<T>; 3],
    ds: Vec<T>,
    tmp: Vec<T>,
    stamp: Stamp,
}

impl<T: Scalar> AttentionTape<T> {
    /// The attention weights of the pass this tape holds, `[batch × n × n]`.
    pub fn attention(&self) -> Vec<T> {
        let (b, mut rows) = (self.batch, vec![T::zero(); self.attn.len()]);
        if b > 0 {
            transpose::transpose(&self.attn, &mut rows, b, self.attn.len() / b);
        }
        rows
    }
}

/// Row `i` of a matrix of rows of `w` values.
fn row<T>(x: &[T], i: usize, w: usize) -> &[T] {
    &x[i * w..(i + 1) * w]
}
fn row_mut<T>(x: &mut [T], i: usize, w: usize) -> &mut [T] {
    &mut x[i * w..(i + 1) * w]
}

/// `dst[cols × rows] ← src[rows × cols]`.
fn transpose_into<T: Scalar>(src: &[T], rows: usize, cols: usize, dst: &mut Vec<T>) {
    dst.resize(rows * cols, T::zero());
    transpose::transpose(src, dst, cols, rows);
}

impl<T: Scalar> SelfAttention<T> {
    pub fn new(dim: usize, rng: &mut impl Rng) -> Self {
        SelfAttention {
            wq: Linear::new(dim, dim, false, rng),
            wk: Linear::new(dim, dim, false, rng),
            wv: Linear::new(dim, dim, false, rng),
            dim,
            id: NetId::new(),
        }
    }

    /// W_q, W_k, W_v.
    pub fn projections(&self) -> [&Linear<T>; 3] {
        [&self.wq, &self.wk, &self.wv]
    }

    /// `s + A v` for `batch` rows of `s`.
    pub fn forward<'t>(&self, tape: &'t mut AttentionTape<T>, batch: usize, s: &[T]) -> &'t [T] {
        let (n, nb) = (self.dim, batch);
        tape.batch = batch;
        tape.s.clear();
        tape.s.extend_from_slice(s);
        self.wq.forward(batch, s, &mut tape.q);
        self.wk.forward(batch, s, &mut tape.k);
        self.wv.forward(batch, s, &mut tape.v);
        transpose_into(s, nb, n, &mut tape.s_t);
        transpose_into(&tape.q, nb, n, &mut tape.q_t);
        transpose_into(&tape.k, nb, n, &mut tape.k_t);
        transpose_into(&tape.v, nb, n, &mut tape.v_t);
        let scale = T::one() / T::of(n as f64).sqrt();
        tape.attn.resize(n * n * nb, T::zero());
        tape.out_t.resize(n * nb, T::zero());
        tape.lanes.iter_mut().for_each(|l| l.resize(nb, T::zero()));
        let AttentionTape { s_t, q_t, k_t, v_t, attn, out_t, lanes: [k_max, k_min, sum], .. } = tape;
        // The scores less their row's largest, q_i k_j·scale − q_i k_top·scale,
        // with k_top = max_j k_j (min_j k_j when q_i < 0): rounding is monotone.
        wide(
            #[inline(always)]
            || {
                k_max.fill(T::neg_infinity());
                k_min.fill(T::infinity());
                for j in 0..n {
                    for ((hi, lo), &x) in k_max.iter_mut().zip(k_min.iter_mut()).zip(row(k_t, j, nb)) {
                        *hi = hi.max(x);
                        *lo = lo.min(x);
                    }
                }
                for i in 0..n {
                    for j in 0..n {
                        let it = row_mut(attn, i * n + j, nb).iter_mut().zip(row(q_t, i, nb)).zip(row(k_t, j, nb));
                        for (((r, &qi), &kj), (&hi, &lo)) in it.zip(k_max.iter().zip(k_min.iter())) {
                            let mx = qi * (if qi >= T::zero() { hi } else { lo }) * scale;
                            *r = qi * kj * scale - mx;
                        }
                    }
                }
            },
        );
        // One pass of exp over every score of the batch (vectorised in f32).
        T::exp_slice(attn);
        // Each row i normalised by its sum (in j order), then out_i = s_i + Σ_j a_ij v_j.
        wide(
            #[inline(always)]
            || {
                for i in 0..n {
                    sum.fill(T::zero());
                    for j in 0..n {
                        sum.iter_mut().zip(row(attn, i * n + j, nb)).for_each(|(s, &a)| *s += a);
                    }
                    for j in 0..n {
                        row_mut(attn, i * n + j, nb).iter_mut().zip(sum.iter()).for_each(|(a, &s)| *a = *a / s);
                    }
                    sum.fill(T::zero());
                    for j in 0..n {
                        let terms = sum.iter_mut().zip(row(attn, i * n + j, nb)).zip(row(v_t, j, nb));
                        terms.for_each(|((s, &a), &v)| *s += a * v);
                    }
                    let terms = row_mut(out_t, i, nb).iter_mut().zip(row(s_t, i, nb)).zip(sum.iter());
                    terms.for_each(|((o, &s), &av)| *o = s + av);
                }
            },
        );
        transpose_into(&tape.out_t, n, nb, &mut tape.out);
        tape.stamp.record(&self.id, batch);
        &tape.out
    }

    /// Accumulates the gradients of W_q, W_k, W_v; returns `∂L/∂s` if
    /// `want_ds` (as `Dpca::backward`: training never asks).
    pub fn backward<'t>(&mut self, tape: &'t mut AttentionTape<T>, d_out: &[T], want_ds: bool) -> Option<&'t [T]> {
        let batch = tape.stamp.take(&self.id, "SelfAttention::backward");
        let (n, nb) = (self.dim, batch);
        let scale = T::one() / T::of(n as f64).sqrt();
        transpose_into(d_out, nb, n, &mut tape.d_out_t);
        for d in tape.d_t.iter_mut() {
            d.clear();
            d.resize(n * nb, T::zero());
        }
        tape.ds_t.resize(n * nb, T::zero());
        let AttentionTape {
            q_t, k_t, v_t, attn, d_out_t, d_t: [dq_t, dk_t, dv_t], ds_t, lanes: [dot, dq_i, _], ..
        } = &mut *tape;
        wide(
            #[inline(always)]
            || {
                for i in 0..n {
                    let (g, q) = (row(d_out_t, i, nb), row(q_t, i, nb));
                    let a = |j: usize| row(attn, i * n + j, nb);
                    // out_i = Σ_j a_ij v_j: dv_j += g a_ij; da_ij = g v_j.
                    for j in 0..n {
                        let terms = row_mut(dv_t, j, nb).iter_mut().zip(a(j)).zip(g);
                        terms.for_each(|((d, &a), &g)| *d += g * a);
                    }
                    dot.fill(T::zero());
                    for j in 0..n {
                        let terms = dot.iter_mut().zip(a(j)).zip(g).zip(row(v_t, j, nb));
                        terms.for_each(|(((s, &a), &g), &v)| *s += a * g * v);
                    }
                    // Softmax backward: ds_ij = a_ij (da_ij − Σ_l a_il da_il); s_ij = q_i k_j·scale.
                    for j in 0..n {
                        let terms = row_mut(ds_t, j, nb).iter_mut().zip(a(j)).zip(g).zip(row(v_t, j, nb));
                        terms.zip(dot.iter()).for_each(|((((d, &a), &g), &v), &dot)| *d = a * (g * v - dot) * scale);
                    }
                    dq_i.fill(T::zero());
                    for j in 0..n {
                        let terms = dq_i.iter_mut().zip(row(ds_t, j, nb)).zip(row(k_t, j, nb));
                        terms.for_each(|((s, &d), &k)| *s += d * k);
                    }
                    row_mut(dq_t, i, nb).iter_mut().zip(dq_i.iter()).for_each(|(d, &x)| *d += x);
                    for j in 0..n {
                        let terms = row_mut(dk_t, j, nb).iter_mut().zip(row(ds_t, j, nb)).zip(q);
                        terms.for_each(|((d, &x), &q)| *d += x * q);
                    }
                }
            },
        );
        let AttentionTape { s, d_t, d, ds, tmp, .. } = tape;
        for (t, d) in d_t.iter().zip(d.iter_mut()) {
            transpose_into(t, n, nb, d);
        }
        ds.clear();
        if want_ds {
            ds.extend_from_slice(d_out); // the residual path
        }
        for (lin, d) in [&mut self.wq, &mut self.wk, &mut self.wv].into_iter().zip(d.iter()) {
            lin.backward(batch, s, d, want_ds.then_some(&mut *tmp));
            for (x, y) in ds.iter_mut().zip(tmp.iter()) {
                *x += *y;
            }
        }
        want_ds.then_some(&tape.ds)
    }
}

impl<T: Scalar> Params<T> for SelfAttention<T> {
    fn visit_with(&mut self, prefix: &Name, access: Access, f: &mut Visitor<T>) {
        self.wq.visit_with(&prefix.join("q."), access, f);
        self.wk.visit_with(&prefix.join("k."), access, f);
        self.wv.visit_with(&prefix.join("v."), access, f);
    }
}
