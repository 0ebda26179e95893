//! The features extractor E of an image observation (SB3's
//! `BaseFeaturesExtractor` with a CNN): the state's first h·w numbers are
//! a depth image, which a convolutional encoder (`uavnav_nn::cnn`) turns
//! into features; the rest of the state (Eq. 9/13 without the bands) goes
//! past it. The networks after E read `f = [E(image), rest]`, so the DPCA
//! gate of Eq. 26–30 acts on the encoder's features and the non-visual
//! state together (docs/architecture.md, "Perception").
//!
//! Without an image, E is the identity (the flatten extractor) and no
//! encoder exists. The actor and each critic set have encoders of their
//! own (SB3's default for SAC and TD3, `share_features_extractor = False`),
//! or with `shared` the critics read the actor's (`ImageInput::shared`).

use rand::Rng;
use serde::{Deserialize, Serialize};
use uavnav_nn::{Access, Cnn, CnnTape, MapShape, Name, Params, Scalar, StageSpec, Visitor};

/// The image at the start of the state and the encoder that reads it.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct ImageInput {
    /// Rows × columns of the one-channel image.
    pub size: [usize; 2],
    pub stages: Vec<StageSpec>,
    /// One encoder, the actor's, which the critics read without training
    /// it (SB3's `share_features_extractor = True`: the critics' loss does
    /// not reach it, the actor's does); SAC's target critics keep a copy
    /// of their own that follows it by Polyak averaging, TD3's read the
    /// target actor's.
    pub shared: bool,
}

impl ImageInput {
    pub fn shape(&self) -> MapShape {
        MapShape::new(self.size[0], self.size[1], 1)
    }

    /// The encoder's features per sample (`uavnav_nn::cnn::out_dim`).
    pub fn out_dim(&self) -> Result<usize, uavnav_nn::CnnError> {
        uavnav_nn::cnn::out_dim(self.shape(), &self.stages)
    }
}

#[derive(Clone, Debug)]
pub struct Encoder<T: Scalar> {
    cnn: Cnn<T>,
    obs_dim: usize,
}

/// One pass of E: the image gathered from the state rows, the CNN's tape,
/// the features `f`, and the backward's buffer.
#[derive(Clone, Debug, Default)]
pub struct EncoderTape<T: Scalar> {
    image: Vec<T>,
    cnn: CnnTape<T>,
    f: Vec<T>,
    d_cnn: Vec<T>,
}

impl<T: Scalar> EncoderTape<T> {
    /// `f = [E(image), rest]` of the last forward pass.
    pub fn features(&self) -> &[T] {
        &self.f
    }
}

impl<T: Scalar> Encoder<T> {
    /// `None` if the stages do not fit the image (a run's config checks
    /// this first, `RunConfig::net_spec`).
    pub fn new(input: &ImageInput, obs_dim: usize, rng: &mut impl Rng) -> Option<Self> {
        let cnn = Cnn::new(input.shape(), &input.stages, rng).ok()?;
        (cnn.input().len() <= obs_dim).then_some(Encoder { cnn, obs_dim })
    }

    pub fn cnn(&self) -> &Cnn<T> {
        &self.cnn
    }

    /// The state's size (the image and the rest).
    pub fn obs_dim(&self) -> usize {
        self.obs_dim
    }

    /// `|f|`: the encoder's features and the rest of the state.
    pub fn out_dim(&self) -> usize {
        self.cnn.out_dim() + self.rest()
    }

    /// The numbers of the state after the image.
    fn rest(&self) -> usize {
        self.obs_dim - self.cnn.input().len()
    }

    /// `f = [E(image), rest]` for `batch` state rows, `[batch × out_dim]`.
    pub fn forward<'t>(&self, tape: &'t mut EncoderTape<T>, batch: usize, obs: &[T]) -> &'t [T] {
        let (d, pixels, rest) = (self.obs_dim, self.cnn.input().len(), self.rest());
        let EncoderTape { image, cnn, f, .. } = tape;
        image.clear();
        for row in obs[..batch * d].chunks_exact(d) {
            image.extend_from_slice(&row[..pixels]);
        }
        let e = self.cnn.forward(cnn, batch, image);
        let m = self.cnn.out_dim();
        f.clear();
        for (features, row) in e.chunks_exact(m).zip(obs.chunks_exact(d)) {
            f.extend_from_slice(features);
            f.extend_from_slice(&row[pixels..pixels + rest]);
        }
        &tape.f
    }

    /// Accumulates the CNN's gradients from `∂L/∂f`, rows of `stride`
    /// numbers whose first `out_dim` are f's (a critic's input row also
    /// holds the action after them).
    pub fn backward(&mut self, tape: &mut EncoderTape<T>, df: &[T], stride: usize) {
        let m = self.cnn.out_dim();
        let EncoderTape { cnn, d_cnn, .. } = tape;
        d_cnn.clear();
        for row in df.chunks_exact(stride) {
            d_cnn.extend_from_slice(&row[..m]);
        }
        self.cnn.backward(cnn, d_cnn);
    }
}

impl<T: Scalar> Params<T> for Encoder<T> {
    fn visit_with(&mut self, prefix: &Name, access: Access, f: &mut Visitor<T>) {
        self.cnn.visit_with(&prefix.join("features_extractor.cnn."), access, f);
    }
}
