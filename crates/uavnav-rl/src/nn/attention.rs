//! Feature-token self-attention for AM-SAC. The paper does not define it;
//! ours (docs/architecture.md, "Methods"): each state feature is a token, `q, k, v = W_q s, W_k s,
//! W_v s` (n×n each, no bias), `A_ij = softmax_j(q_i k_j / √n)`, and the body
//! passes `s + A v` on to the MLP.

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

/// One pass of the attention: its input, q, k, v, the attention weights
/// `[batch × n × n]`, the output, and the backward's buffers.
#[derive(Clone, Debug, Default)]
pub struct AttentionTape<T: Scalar> {
    s: Vec<T>,
    q: Vec<T>,
    k: Vec<T>,
    v: Vec<T>,
    attn: Vec<T>,
    out: Vec<T>,
    dq: Vec<T>,
    dk: Vec<T>,
    dv: Vec<T>,
    ds_row: Vec<T>,
    ds: Vec<T>,
    tmp: Vec<T>,
    stamp: Stamp,
}

impl<T: Scalar> AttentionTape<T> {
    /// The attention weights of the pass this tape holds, `[batch × n × n]`.
    pub fn attention(&self) -> &[T] {
        &self.attn
    }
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
        let n = self.dim;
        tape.s.clear();
        tape.s.extend_from_slice(s);
        self.wq.forward(batch, s, &mut tape.q);
        self.wk.forward(batch, s, &mut tape.k);
        self.wv.forward(batch, s, &mut tape.v);
        let scale = T::one() / T::of(n as f64).sqrt();
        tape.attn.resize(batch * n * n, T::zero());
        // The scores are an outer product q kᵀ, so the row softmax and A·v are
        // small element-wise loops, not layer products. Row i's largest score
        // is q_i·max_j k_j (or ·min_j k_j when q_i < 0): rounding is monotone.
        for b in 0..batch {
            let (q, k) = (&tape.q[b * n..(b + 1) * n], &tape.k[b * n..(b + 1) * n]);
            let k_max = k.iter().fold(T::neg_infinity(), |m, &x| m.max(x));
            let k_min = k.iter().fold(T::infinity(), |m, &x| m.min(x));
            let rows = tape.attn[b * n * n..(b + 1) * n * n].chunks_exact_mut(n);
            for (&qi, row) in q.iter().zip(rows) {
                let k_top = if qi >= T::zero() { k_max } else { k_min };
                let mx = qi * k_top * scale;
                for (r, &kj) in row.iter_mut().zip(k) {
                    *r = qi * kj * scale - mx;
                }
            }
        }
        // One pass of exp over every score of the batch (vectorised in f32).
        T::exp_slice(&mut tape.attn);
        tape.out.clear();
        tape.out.extend_from_slice(s);
        let (attn, vs, out) = (&mut tape.attn, &tape.v, &mut tape.out);
        wide(|| {
            for b in 0..batch {
                let v = &vs[b * n..(b + 1) * n];
                for i in 0..n {
                    let row = &mut attn[(b * n + i) * n..(b * n + i + 1) * n];
                    let sum: T = row.iter().copied().sum();
                    row.iter_mut().for_each(|a| *a = *a / sum);
                    out[b * n + i] += row.iter().zip(v).fold(T::zero(), |acc, (a, v)| acc + *a * *v);
                }
            }
        });
        tape.stamp.record(&self.id, batch);
        &tape.out
    }

    /// Accumulates the gradients of W_q, W_k, W_v and returns `∂L/∂s`.
    pub fn backward<'t>(&mut self, tape: &'t mut AttentionTape<T>, d_out: &[T]) -> &'t [T] {
        let batch = tape.stamp.take(&self.id, "SelfAttention::backward");
        let n = self.dim;
        let scale = T::one() / T::of(n as f64).sqrt();
        let AttentionTape { s, q: tq, k: tk, v: tv, attn, dq, dk, dv, ds_row, ds, tmp, .. } = tape;
        for buf in [&mut *dq, &mut *dk, &mut *dv] {
            buf.clear();
            buf.resize(batch * n, T::zero());
        }
        ds_row.clear();
        ds_row.resize(n, T::zero());
        wide(|| {
            for b in 0..batch {
                let (q, k, v) = (&tq[b * n..(b + 1) * n], &tk[b * n..(b + 1) * n], &tv[b * n..(b + 1) * n]);
                let (dq, dk, dv) =
                    (&mut dq[b * n..(b + 1) * n], &mut dk[b * n..(b + 1) * n], &mut dv[b * n..(b + 1) * n]);
                for i in 0..n {
                    let a = &attn[(b * n + i) * n..(b * n + i + 1) * n];
                    let g = d_out[b * n + i];
                    // out_i = Σ_j a_ij v_j: dv_j += g a_ij; da_ij = g v_j.
                    dv.iter_mut().zip(a).for_each(|(dv, a)| *dv += g * *a);
                    let dot = a.iter().zip(v).fold(T::zero(), |acc, (a, v)| acc + *a * g * *v);
                    // Softmax backward: ds_ij = a_ij (da_ij − Σ_l a_il da_il); s_ij = q_i k_j·scale.
                    for ((d, a), v) in ds_row.iter_mut().zip(a).zip(v) {
                        *d = *a * (g * *v - dot) * scale;
                    }
                    dq[i] += ds_row.iter().zip(k).fold(T::zero(), |acc, (d, k)| acc + *d * *k);
                    dk.iter_mut().zip(ds_row.iter()).for_each(|(dk, d)| *dk += *d * q[i]);
                }
            }
        });
        ds.clear();
        ds.extend_from_slice(d_out); // the residual path
        for (lin, d) in [(&mut self.wq, &*dq), (&mut self.wk, &*dk), (&mut self.wv, &*dv)] {
            lin.backward(batch, s, d, Some(tmp));
            for (x, y) in ds.iter_mut().zip(tmp.iter()) {
                *x += *y;
            }
        }
        &tape.ds
    }
}

impl<T: Scalar> Params<T> for SelfAttention<T> {
    fn visit_with(&mut self, prefix: &Name, access: Access, f: &mut Visitor<T>) {
        self.wq.visit_with(&prefix.join("q."), access, f);
        self.wk.visit_with(&prefix.join("k."), access, f);
        self.wv.visit_with(&prefix.join("v."), access, f);
    }
}
