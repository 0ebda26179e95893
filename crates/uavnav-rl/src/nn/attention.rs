//! Feature-token self-attention for AM-SAC. The paper does not define it;
//! ours (docs/architecture.md, "Methods"): each state feature is a token, `q, k, v = W_q s, W_k s,
//! W_v s` (n×n each, no bias), `A_ij = softmax_j(q_i k_j / √n)`, and the body
//! passes `s + A v` on to the MLP.

use super::simd::wide;
use super::{Linear, Name, Params, Scalar, Visitor};
use rand::Rng;

#[derive(Clone, Debug)]
pub struct SelfAttention<T: Scalar> {
    pub wq: Linear<T>,
    pub wk: Linear<T>,
    pub wv: Linear<T>,
    pub dim: usize,
    s: Vec<T>,
    q: Vec<T>,
    k: Vec<T>,
    v: Vec<T>,
    /// Attention weights of the last forward pass, `[batch × n × n]`.
    pub attn: Vec<T>,
    batch: usize,
}

impl<T: Scalar> SelfAttention<T> {
    pub fn new(dim: usize, rng: &mut impl Rng) -> Self {
        SelfAttention {
            wq: Linear::new(dim, dim, false, rng),
            wk: Linear::new(dim, dim, false, rng),
            wv: Linear::new(dim, dim, false, rng),
            dim,
            s: Vec::new(),
            q: Vec::new(),
            k: Vec::new(),
            v: Vec::new(),
            attn: Vec::new(),
            batch: 0,
        }
    }

    pub fn forward(&mut self, batch: usize, s: &[T]) -> Vec<T> {
        let n = self.dim;
        self.batch = batch;
        self.s.clear();
        self.s.extend_from_slice(s);
        self.wq.forward(batch, s, &mut self.q);
        self.wk.forward(batch, s, &mut self.k);
        self.wv.forward(batch, s, &mut self.v);
        let scale = T::one() / T::of(n as f64).sqrt();
        self.attn.resize(batch * n * n, T::zero());
        // The scores are an outer product q kᵀ, so the row softmax and A·v are
        // small element-wise loops, not layer products. Row i's largest score
        // is q_i·max_j k_j (or ·min_j k_j when q_i < 0): rounding is monotone.
        for b in 0..batch {
            let (q, k) = (&self.q[b * n..(b + 1) * n], &self.k[b * n..(b + 1) * n]);
            let k_max = k.iter().fold(T::neg_infinity(), |m, &x| m.max(x));
            let k_min = k.iter().fold(T::infinity(), |m, &x| m.min(x));
            let rows = self.attn[b * n * n..(b + 1) * n * n].chunks_exact_mut(n);
            for (&qi, row) in q.iter().zip(rows) {
                let k_top = if qi >= T::zero() { k_max } else { k_min };
                let mx = qi * k_top * scale;
                for (r, &kj) in row.iter_mut().zip(k) {
                    *r = qi * kj * scale - mx;
                }
            }
        }
        // One pass of exp over every score of the batch (vectorised in f32).
        T::exp_slice(&mut self.attn);
        let mut out = s.to_vec();
        let (attn, vs) = (&mut self.attn, &self.v);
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
        out
    }

    /// Accumulates the gradients of W_q, W_k, W_v and returns `∂L/∂s`.
    pub fn backward(&mut self, d_out: &[T]) -> Vec<T> {
        let (batch, n) = (self.batch, self.dim);
        let scale = T::one() / T::of(n as f64).sqrt();
        let mut dq = vec![T::zero(); batch * n];
        let mut dk = vec![T::zero(); batch * n];
        let mut dv = vec![T::zero(); batch * n];
        let mut ds_row = vec![T::zero(); n];
        wide(|| {
            for b in 0..batch {
                let (q, k, v) = (&self.q[b * n..(b + 1) * n], &self.k[b * n..(b + 1) * n], &self.v[b * n..(b + 1) * n]);
                let (dq, dk, dv) =
                    (&mut dq[b * n..(b + 1) * n], &mut dk[b * n..(b + 1) * n], &mut dv[b * n..(b + 1) * n]);
                for i in 0..n {
                    let a = &self.attn[(b * n + i) * n..(b * n + i + 1) * n];
                    let g = d_out[b * n + i];
                    // out_i = Σ_j a_ij v_j: dv_j += g a_ij; da_ij = g v_j.
                    dv.iter_mut().zip(a).for_each(|(dv, a)| *dv += g * *a);
                    let dot = a.iter().zip(v).fold(T::zero(), |acc, (a, v)| acc + *a * g * *v);
                    // Softmax backward: ds_ij = a_ij (da_ij − Σ_l a_il da_il); s_ij = q_i k_j·scale.
                    for ((d, a), v) in ds_row.iter_mut().zip(a).zip(v) {
                        *d = *a * (g * *v - dot) * scale;
                    }
                    dq[i] += ds_row.iter().zip(k).fold(T::zero(), |acc, (d, k)| acc + *d * *k);
                    dk.iter_mut().zip(&ds_row).for_each(|(dk, d)| *dk += *d * q[i]);
                }
            }
        });
        let mut ds = d_out.to_vec(); // the residual path
        let mut tmp = Vec::new();
        for (lin, d) in [(&mut self.wq, &dq), (&mut self.wk, &dk), (&mut self.wv, &dv)] {
            lin.backward(batch, &self.s, d, Some(&mut tmp));
            for (x, y) in ds.iter_mut().zip(&tmp) {
                *x += *y;
            }
        }
        ds
    }
}

impl<T: Scalar> Params<T> for SelfAttention<T> {
    fn visit(&mut self, prefix: &Name, f: &mut Visitor<T>) {
        self.wq.visit(&prefix.join("q."), f);
        self.wk.visit(&prefix.join("k."), f);
        self.wv.visit(&prefix.join("v."), f);
    }
}
