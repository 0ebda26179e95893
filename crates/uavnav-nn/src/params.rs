//! Parameters and their names: every network visits its tensors (with
//! their gradients) in a fixed order, under PyTorch/SB3 names.

use super::scalar::Scalar;
use super::simd::wide;

/// A parameter tensor's dotted name (`qf0.1.weight`), assembled only when
/// read: visits run several times per gradient step, and formatting every
/// name there cost 2 % of a step.
#[derive(Clone, Copy, Debug)]
pub struct Name<'a> {
    parent: Option<&'a Name<'a>>,
    part: &'a str,
    index: Option<usize>,
}

impl<'a> Name<'a> {
    /// The empty prefix.
    pub const ROOT: Name<'static> = Name { parent: None, part: "", index: None };

    pub fn root(prefix: &'a str) -> Self {
        Name { parent: None, part: prefix, index: None }
    }

    /// `self` followed by `part` (`"mu."`, `"weight"`).
    pub fn join(&'a self, part: &'a str) -> Name<'a> {
        Name { parent: Some(self), part, index: None }
    }

    /// `self` followed by `part`, the index `i` and a dot (`"qf1."`, `"0."`).
    pub fn item(&'a self, part: &'a str, i: usize) -> Name<'a> {
        Name { parent: Some(self), part, index: Some(i) }
    }
}

impl std::fmt::Display for Name<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if let Some(p) = self.parent {
            std::fmt::Display::fmt(p, f)?;
        }
        f.write_str(self.part)?;
        match self.index {
            Some(i) => write!(f, "{i}."),
            None => Ok(()),
        }
    }
}

/// Called with (name, parameter, gradient) for every parameter tensor.
pub type Visitor<'a, T> = dyn FnMut(&Name, &mut Vec<T>, &mut Vec<T>) + 'a;

/// Whether a visitor may change the parameter values. A layer that keeps
/// a copy derived from its weights (`Linear`'s packed `Wᵀ`) refreshes it
/// after a visit that may have written them, and only then.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Access {
    /// The visitor reads the values (it may write gradients).
    Read,
    /// The visitor may write the values.
    Write,
}

/// `t ← τ·s + (1 − τ)·t`, always inlined so that `wide` widens it.
#[inline(always)]
fn blend<T: Scalar>(t: &mut [T], s: &[T], tau: T) {
    for (t, s) in t.iter_mut().zip(s) {
        *t = tau * *s + (T::one() - tau) * *t;
    }
}

/// Something with parameters and their gradients, visited in a fixed order
/// (that order is the optimizer's state layout and the checkpoint's names).
pub trait Params<T: Scalar> {
    fn visit_with(&mut self, prefix: &Name, access: Access, f: &mut Visitor<T>);

    /// A visit that may write the values.
    fn visit(&mut self, prefix: &Name, f: &mut Visitor<T>) {
        self.visit_with(prefix, Access::Write, f);
    }

    fn zero_grad(&mut self) {
        self.visit_with(&Name::ROOT, Access::Read, &mut |_, _, g| g.iter_mut().for_each(|x| *x = T::zero()));
    }

    /// `self ← τ·src + (1 − τ)·self` (Eq. 54), for target networks.
    fn polyak_from(&mut self, src: &mut dyn Params<T>, tau: T) {
        let mut len = 0;
        src.visit_with(&Name::ROOT, Access::Read, &mut |_, p, _| len += p.len());
        let mut values = Vec::with_capacity(len);
        src.visit_with(&Name::ROOT, Access::Read, &mut |_, p, _| values.extend_from_slice(p));
        let mut rest = &values[..];
        self.visit(&Name::ROOT, &mut |_, p, _| {
            let (s, tail) = rest.split_at(p.len());
            wide(
                #[inline(always)]
                || blend(p, s, tau),
            );
            rest = tail;
        });
    }

    fn copy_from(&mut self, src: &mut dyn Params<T>) {
        self.polyak_from(src, T::one());
    }
}
