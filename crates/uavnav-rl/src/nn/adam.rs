//! Adam (PyTorch's defaults: β₁ 0.9, β₂ 0.999, ε 1e-8, no weight decay).

use super::{Params, Scalar};

#[derive(Clone, Debug, PartialEq)]
pub struct Adam<T: Scalar> {
    pub lr: f64,
    pub beta1: f64,
    pub beta2: f64,
    pub eps: f64,
    pub step: u64,
    /// First and second moments, one entry per parameter tensor in visit order.
    pub m: Vec<Vec<T>>,
    pub v: Vec<Vec<T>>,
}

impl<T: Scalar> Adam<T> {
    pub fn new(lr: f64, params: &mut dyn Params<T>) -> Self {
        let mut m = Vec::new();
        params.visit("", &mut |_, p, _| m.push(vec![T::zero(); p.len()]));
        Adam { lr, beta1: 0.9, beta2: 0.999, eps: 1e-8, step: 0, v: m.clone(), m }
    }

    /// One update from the accumulated gradients, exactly as `torch.optim.Adam`.
    pub fn step(&mut self, params: &mut dyn Params<T>) {
        self.step += 1;
        let t = self.step as i32;
        let bc1 = 1.0 - self.beta1.powi(t);
        let bc2 = 1.0 - self.beta2.powi(t);
        let (b1, b2) = (T::of(self.beta1), T::of(self.beta2));
        let step_size = T::of(self.lr / bc1);
        let bc2_sqrt = T::of(bc2.sqrt());
        let eps = T::of(self.eps);
        let mut i = 0;
        let (m, v) = (&mut self.m, &mut self.v);
        params.visit("", &mut |_, p, g| {
            for (((p, g), m), v) in p.iter_mut().zip(g.iter()).zip(m[i].iter_mut()).zip(v[i].iter_mut()) {
                *m = b1 * *m + (T::one() - b1) * *g;
                *v = b2 * *v + (T::one() - b2) * *g * *g;
                let denom = v.sqrt() / bc2_sqrt + eps;
                *p -= step_size * *m / denom;
            }
            i += 1;
        });
    }
}
