//! A convolutional encoder E: a declared stack of stages — convolutions
//! (each followed by a ReLU), max pooling, and at the end global average
//! pooling or a flatten — from a depth image to the feature vector the
//! networks after it read (SB3's `NatureCNN` shape of extractor; heleidsn's
//! CNN_GAP is one such stack). Parameters are named as the equal PyTorch
//! `nn.Sequential` names its modules (a ReLU and a flatten take an index),
//! so `0.weight` is the first convolution's.
//!
//! A flatten reads the map channels last (`map.rs`): its features are in
//! (row, column, channel) order, PyTorch's `x.permute(0, 2, 3, 1).flatten(1)`.

use super::activation::Activation;
use super::conv::{Conv2d, ConvGeometry};
use super::map::MapShape;
use super::params::{Access, Name, Params, Visitor};
use super::pool::{GlobalAvgPool, MaxPool};
use super::scalar::Scalar;
use super::tape::{NetId, Stamp};
use rand::Rng;
use serde::{Deserialize, Serialize};

/// One stage of an encoder, as a run's config declares it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(tag = "op", rename_all = "snake_case", deny_unknown_fields)]
pub enum StageSpec {
    /// `Conv2d(c_in, channels, kernel, stride, padding)` then a ReLU.
    Conv { channels: usize, kernel: usize, stride: usize, padding: usize },
    /// `MaxPool2d(k)`.
    MaxPool { k: usize },
    /// Global average pooling: one feature per channel. Last only.
    Gap,
    /// All of the map as features. Last only.
    Flatten,
}

/// Why a stack of stages does not fit its input.
#[derive(Debug, thiserror::Error, PartialEq, Eq)]
pub enum CnnError {
    #[error("stage {stage} ({what}) does not fit its {input} input")]
    DoesNotFit { stage: usize, what: String, input: MapShape },
    #[error("stage {stage} ({what}) is out of bounds: channels from 1 to {MAX_CHANNELS}, kernel, stride and k from 1 to {MAX_SIDE}, padding from 0 to {MAX_SIDE}")]
    OutOfBounds { stage: usize, what: String },
    #[error("stage {stage} follows `gap` or `flatten`, which end an encoder")]
    AfterEnding { stage: usize },
    #[error("the encoder does not end in `gap` or `flatten`")]
    NoEnding,
}

/// A stage of an encoder, as an exporter reads it.
#[derive(Clone, Copy, Debug)]
pub enum StageRef<'a, T: Scalar> {
    /// A convolution, then a ReLU.
    Conv(&'a Conv2d<T>),
    MaxPool(&'a MaxPool),
    Gap(&'a GlobalAvgPool),
    /// Channels last: (row, column, channel).
    Flatten,
}

#[derive(Clone, Debug)]
#[allow(clippy::large_enum_variant)] // a handful of stages per encoder: size does not matter
enum Stage<T: Scalar> {
    Conv(Conv2d<T>),
    MaxPool(MaxPool),
    Gap(GlobalAvgPool),
    Flatten,
}

#[derive(Clone, Debug)]
pub struct Cnn<T: Scalar> {
    input: MapShape,
    stages: Vec<Stage<T>>,
    out_dim: usize,
    id: NetId,
}

/// One pass of an encoder: every stage's output (after its ReLU), each
/// convolution's im2col matrix and each pooling's argmax; and the
/// backward's buffers.
#[derive(Clone, Debug, Default)]
pub struct CnnTape<T: Scalar> {
    outs: Vec<Vec<T>>,
    cols: Vec<Vec<T>>,
    argmax: Vec<Vec<u32>>,
    grad: Vec<T>,
    next: Vec<T>,
    dcols: Vec<T>,
    stamp: Stamp,
}

/// The most channels a convolution may have.
pub const MAX_CHANNELS: usize = 4096;
/// The largest kernel, stride, pooling window and padding.
pub const MAX_SIDE: usize = 64;

/// The features a stack of stages gives per sample on `input`, or why it
/// does not fit (checked before any weight exists, e.g. by a run's config).
pub fn out_dim(input: MapShape, spec: &[StageSpec]) -> Result<usize, CnnError> {
    plan(input, spec).map(|(_, out)| out)
}

/// About how many values one pass's tape holds per sample (each
/// convolution's im2col matrix twice, for the forward and the input
/// gradient, and every stage's output twice, for the output and its
/// gradient): what a memory check counts before any tape exists.
pub fn tape_values(input: MapShape, spec: &[StageSpec]) -> Result<usize, CnnError> {
    let (planned, _) = plan(input, spec)?;
    Ok(planned
        .iter()
        .map(|p| match p {
            Planned::Conv(g) => {
                let out = g.output().expect("plan checked the geometry");
                2 * out.pixels() * g.field() + 2 * out.len()
            }
            Planned::MaxPool(m) => 3 * m.output().len(),
            Planned::Gap(g) => 2 * g.input().len(),
            Planned::Flatten => 0,
        })
        .sum::<usize>()
        + input.len())
}

/// Each stage's shape on its input (a stage without weights yet), and the
/// features at the end.
fn plan(input: MapShape, spec: &[StageSpec]) -> Result<(Vec<Planned>, usize), CnnError> {
    let mut stages = Vec::with_capacity(spec.len());
    let mut map = input;
    let mut out_dim = None;
    for (i, s) in spec.iter().enumerate() {
        let not_fit = || CnnError::DoesNotFit { stage: i, what: format!("{s:?}"), input: map };
        if out_dim.is_some() {
            return Err(CnnError::AfterEnding { stage: i });
        }
        let side = |v: usize| (1..=MAX_SIDE).contains(&v);
        let bounded = match *s {
            StageSpec::Conv { channels, kernel, stride, padding } => {
                (1..=MAX_CHANNELS).contains(&channels) && side(kernel) && side(stride) && padding <= MAX_SIDE
            }
            StageSpec::MaxPool { k } => side(k),
            StageSpec::Gap | StageSpec::Flatten => true,
        };
        if !bounded {
            return Err(CnnError::OutOfBounds { stage: i, what: format!("{s:?}") });
        }
        match *s {
            StageSpec::Conv { channels, kernel, stride, padding } => {
                let g = ConvGeometry { input: map, c_out: channels, kernel: [kernel, kernel], stride, padding };
                map = g.output().ok_or_else(not_fit)?;
                stages.push(Planned::Conv(g));
            }
            StageSpec::MaxPool { k } => {
                let pool = MaxPool::new(map, k).ok_or_else(not_fit)?;
                map = pool.output();
                stages.push(Planned::MaxPool(pool));
            }
            StageSpec::Gap => {
                stages.push(Planned::Gap(GlobalAvgPool::new(map)));
                out_dim = Some(map.c);
            }
            StageSpec::Flatten => {
                stages.push(Planned::Flatten);
                out_dim = Some(map.len());
            }
        }
    }
    Ok((stages, out_dim.ok_or(CnnError::NoEnding)?))
}

/// A stage of `plan`: a convolution's geometry, or the stage itself.
enum Planned {
    Conv(ConvGeometry),
    MaxPool(MaxPool),
    Gap(GlobalAvgPool),
    Flatten,
}

impl<T: Scalar> Cnn<T> {
    pub fn new(input: MapShape, spec: &[StageSpec], rng: &mut impl Rng) -> Result<Self, CnnError> {
        let (planned, out_dim) = plan(input, spec)?;
        let stages = planned
            .into_iter()
            .map(|p| match p {
                Planned::Conv(g) => Stage::Conv(Conv2d::new(g, rng).expect("plan checked the geometry")),
                Planned::MaxPool(m) => Stage::MaxPool(m),
                Planned::Gap(g) => Stage::Gap(g),
                Planned::Flatten => Stage::Flatten,
            })
            .collect();
        Ok(Cnn { input, stages, out_dim, id: NetId::new() })
    }

    pub fn input(&self) -> MapShape {
        self.input
    }

    /// Features per sample.
    pub fn out_dim(&self) -> usize {
        self.out_dim
    }

    /// The stages in order, each with its index in the equal PyTorch
    /// `nn.Sequential` (its parameters' names), for an exporter.
    pub fn stages(&self) -> impl Iterator<Item = (usize, StageRef<'_, T>)> {
        let mut index = 0;
        self.stages.iter().map(move |s| {
            let at = index;
            index += s.modules();
            let r = match s {
                Stage::Conv(c) => StageRef::Conv(c),
                Stage::MaxPool(m) => StageRef::MaxPool(m),
                Stage::Gap(g) => StageRef::Gap(g),
                Stage::Flatten => StageRef::Flatten,
            };
            (at, r)
        })
    }

    /// E(x) for `batch` images `x` (`[batch, h, w, c]`), `[batch × out_dim]`.
    pub fn forward<'t>(&self, tape: &'t mut CnnTape<T>, batch: usize, x: &[T]) -> &'t [T] {
        let n = self.stages.len();
        let CnnTape { outs, cols, argmax, .. } = tape;
        outs.resize_with(n, Vec::new);
        cols.resize_with(n, Vec::new);
        argmax.resize_with(n, Vec::new);
        for (i, stage) in self.stages.iter().enumerate() {
            let (done, rest) = outs.split_at_mut(i);
            let input: &[T] = if i == 0 { &x[..batch * self.input.len()] } else { &done[i - 1] };
            let y = &mut rest[0];
            match stage {
                Stage::Conv(c) => c.forward(batch, input, Some(Activation::Relu), &mut cols[i], y),
                Stage::MaxPool(p) => p.forward(batch, input, y, &mut argmax[i]),
                Stage::Gap(g) => g.forward(batch, input, y),
                Stage::Flatten => {
                    y.clear();
                    y.extend_from_slice(input);
                }
            }
        }
        tape.stamp.record(&self.id, batch);
        &tape.outs[n - 1]
    }

    /// Accumulates every convolution's gradients from `∂L/∂E(x)`. The
    /// image's own gradient is not computed: nothing before it learns.
    pub fn backward(&mut self, tape: &mut CnnTape<T>, d_out: &[T]) {
        let batch = tape.stamp.take(&self.id, "Cnn::backward");
        let CnnTape { outs, cols, argmax, grad, next, dcols, .. } = tape;
        grad.clear();
        grad.extend_from_slice(d_out);
        for (i, stage) in self.stages.iter_mut().enumerate().rev() {
            match stage {
                Stage::Conv(c) => {
                    Activation::Relu.backward(&outs[i], grad, next);
                    let dx = (i > 0).then_some((&mut *grad, &mut *dcols));
                    c.backward(batch, &cols[i], next, dx);
                    continue;
                }
                Stage::MaxPool(p) => p.backward(batch, &argmax[i], grad, next),
                Stage::Gap(g) => g.backward(batch, grad, next),
                Stage::Flatten => continue,
            }
            std::mem::swap(grad, next);
        }
    }
}

impl<T: Scalar> Stage<T> {
    /// The PyTorch modules a stage is: a convolution and its ReLU, global
    /// average pooling and its flatten; the rest one each.
    fn modules(&self) -> usize {
        match self {
            Stage::Conv(_) | Stage::Gap(_) => 2,
            Stage::MaxPool(_) | Stage::Flatten => 1,
        }
    }
}

impl<T: Scalar> Params<T> for Cnn<T> {
    fn visit_with(&mut self, prefix: &Name, access: Access, f: &mut Visitor<T>) {
        let mut index = 0;
        for stage in &mut self.stages {
            let at = index;
            index += stage.modules();
            if let Stage::Conv(c) = stage {
                c.visit_with(&prefix.item("", at), access, f);
            }
        }
    }
}
