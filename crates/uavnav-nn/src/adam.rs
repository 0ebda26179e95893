//! Adam (PyTorch's defaults: β₁ 0.9, β₂ 0.999, ε 1e-8, no weight decay).

use super::params::{Access, Name, Params};
use super::scalar::Scalar;
use super::simd::wide;

#[derive(Clone, Debug, PartialEq)]
pub struct Adam<T: Scalar> {
    pub(crate) lr: f64,
    pub beta1: f64,
    pub beta2: f64,
    pub(crate) eps: f64,
    pub(crate) step: u64,
    /// First and second moments, one entry per parameter tensor in visit order.
    pub(crate) m: Vec<Vec<T>>,
    pub(crate) v: Vec<Vec<T>>,
}

impl<T: Scalar> Adam<T> {
    pub fn new(lr: f64, params: &mut dyn Params<T>) -> Self {
        let mut m = Vec::new();
        params.visit_with(&Name::ROOT, Access::Read, &mut |_, p, _| m.push(vec![T::zero(); p.len()]));
        Adam { lr, beta1: 0.9, beta2: 0.999, eps: 1e-8, step: 0, v: m.clone(), m }
    }

    /// Updates taken so far (t in the bias corrections); a checkpoint keeps it.
    pub fn steps(&self) -> u64 {
        self.step
    }

    /// Continues from `steps` updates (a checkpoint's counter).
    pub fn set_steps(&mut self, steps: u64) {
        self.step = steps;
    }

    /// The first and second moments, one tensor per parameter tensor in
    /// visit order (what a checkpoint saves and loads).
    pub fn moments_mut(&mut self) -> (&mut [Vec<T>], &mut [Vec<T>]) {
        (&mut self.m, &mut self.v)
    }

    /// One update from the accumulated gradients, exactly as `torch.optim.Adam`.
    /// Returns the first parameter tensor that is no longer finite after it
    /// (its name and the offending value), so divergence is caught at the
    /// update that caused it; the check reads each tensor while it is in cache.
    #[must_use]
    pub fn step(&mut self, params: &mut dyn Params<T>) -> Option<(String, f64)> {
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
        let mut bad = None;
        params.visit(&Name::ROOT, &mut |name, p, g| {
            let finite = wide(
                #[inline(always)]
                || moments_and_step(p, g, &mut m[i], &mut v[i], [b1, b2, step_size, bc2_sqrt, eps]),
            );
            if bad.is_none() && !finite {
                if let Some(x) = p.iter().find(|x| !x.is_finite()) {
                    bad = Some((name.to_string(), x.f64()));
                }
            }
            i += 1;
        });
        bad
    }
}

/// Adam's moments and step for one tensor; whether every new value is
/// finite. Always inlined, and so is the closure that calls it, so that
/// `wide`'s copy for the wide vector unit really contains the loop (left
/// to the compiler, it stayed out of line in baseline SSE: 5 % of a step).
#[inline(always)]
fn moments_and_step<T: Scalar>(p: &mut [T], g: &[T], m: &mut [T], v: &mut [T], c: [T; 5]) -> bool {
    let [b1, b2, step_size, bc2_sqrt, eps] = c;
    let mut finite = true;
    for (((p, g), m), v) in p.iter_mut().zip(g).zip(m.iter_mut()).zip(v.iter_mut()) {
        *m = b1 * *m + (T::one() - b1) * *g;
        *v = b2 * *v + (T::one() - b2) * *g * *g;
        let denom = v.sqrt() / bc2_sqrt + eps;
        *p -= step_size * *m / denom;
        finite &= p.is_finite();
    }
    finite
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two named tensors, enough to see which one is reported.
    struct Two {
        a: (Vec<f64>, Vec<f64>),
        b: (Vec<f64>, Vec<f64>),
    }
    impl Params<f64> for Two {
        fn visit_with(&mut self, prefix: &crate::Name, _: Access, f: &mut crate::Visitor<f64>) {
            f(&prefix.join("a"), &mut self.a.0, &mut self.a.1);
            f(&prefix.join("b"), &mut self.b.0, &mut self.b.1);
        }
    }

    #[test]
    fn first_step_moves_by_lr_and_reports_nothing_when_finite() {
        // Step 1: m̂ = g, v̂ = g², so the move is lr·g/(|g| + ε) ≈ lr·sign(g).
        let mut p = Two { a: (vec![1.0, -2.0], vec![0.5, -4.0]), b: (vec![3.0], vec![0.0]) };
        let mut opt = Adam::new(0.1, &mut p);
        assert_eq!(opt.step(&mut p), None);
        assert!((p.a.0[0] - 0.9).abs() < 1e-6 && (p.a.0[1] + 1.9).abs() < 1e-6);
        assert_eq!(p.b.0[0], 3.0);
    }

    #[test]
    fn a_non_finite_gradient_is_reported_with_its_tensor() {
        let mut p = Two { a: (vec![1.0], vec![0.5]), b: (vec![3.0, 4.0], vec![0.0, f64::INFINITY]) };
        let mut opt = Adam::new(0.1, &mut p);
        // inf/inf in m̂/√v̂ makes b[1] NaN; a stays finite.
        let (name, value) = opt.step(&mut p).expect("reported");
        assert_eq!(name, "b");
        assert!(value.is_nan());
        // A huge learning rate overflows a weight to infinity.
        let mut q = Two { a: (vec![f64::MAX], vec![-1.0]), b: (vec![0.0], vec![0.0]) };
        let mut opt = Adam::new(f64::MAX, &mut q);
        assert_eq!(opt.step(&mut q), Some(("a".to_string(), f64::INFINITY)));
    }
}
