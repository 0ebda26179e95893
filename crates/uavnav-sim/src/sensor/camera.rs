//! The forward depth camera's parameters and pinhole geometry: `width ×
//! height` pixels, a horizontal field of view (the vertical one from the
//! aspect ratio), planar depth capped at `range`, `bands` equal vertical
//! bands, and which rows the band minima read. Pixel (column c, row r)
//! looks along `forward + u_c·right + v_r·up` with
//! `u_c = tan(hfov/2)·(2(c+½)/W − 1)` and `v_r = tan(vfov/2)·(1 − 2(r+½)/H)`.
//! The band risks themselves are `depth.rs`.

use serde::{Deserialize, Serialize};

/// The widest and tallest image a camera may have, pixels.
pub const MAX_PIXELS: usize = 4096;

/// Camera parameters (defaults in `configs/scenarios/*.toml`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DepthCamera {
    pub width: usize,
    pub height: usize,
    pub hfov_deg: f64,
    pub range: f64,
    pub bands: usize,
    /// Which rows the band minima are taken over (a design variant; the
    /// paper does not say): the whole image, ground included (default), or
    /// the rows above the horizon only, where the ground never appears.
    #[serde(default, skip_serializing_if = "CameraRows::is_all")]
    pub rows: CameraRows,
    /// What the policy sees of the image: the band risks (Eq. 7, the
    /// paper's), the nearest depth in each cell of a grid (`cells.rs`) for
    /// the MLP, or the same at an image's size for a convolutional encoder.
    #[serde(default, skip_serializing_if = "Observation::is_bands")]
    pub observation: Observation,
    /// The grid's cells or the image's pixels, rows × columns, over the
    /// rows read (5 × 5 for a grid when not given, as heleidsn's No_CNN
    /// pools its image; 12 × 16 for an image).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cells: Option<[usize; 2]>,
}

/// What the policy sees of the depth image.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Observation {
    /// The band risks p₁..p_n of Eq. 7.
    #[default]
    Bands,
    /// Each grid cell's nearest planar depth over the range, exact over the
    /// cell's solid angle and quantised to 8 bits (`DepthCamera::grid_features`).
    Grid,
    /// The same at an image's size (12 × 16 by default), read by a
    /// convolutional encoder (`uavnav_nn::cnn`): the first rows·cols numbers
    /// of the state are the image, row by row (`EnvSpec::image`).
    Image,
}

impl Observation {
    pub fn is_bands(&self) -> bool {
        *self == Observation::Bands
    }

    /// The option's value, for an observation of cells (`grid`, `image`).
    pub fn cells(&self) -> Option<&'static str> {
        match self {
            Observation::Bands => None,
            Observation::Grid => Some("grid"),
            Observation::Image => Some("image"),
        }
    }
}

/// The image rows the band risks read.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CameraRows {
    /// Every row: the ground ahead is seen like any obstacle.
    #[default]
    All,
    /// The rows whose rays point above the horizon (slope v > 0: the top
    /// ⌊H/2⌋ rows), as a code base that crops the ground away would read.
    AboveHorizon,
}

impl CameraRows {
    pub fn is_all(&self) -> bool {
        *self == CameraRows::All
    }
}

impl Default for DepthCamera {
    fn default() -> Self {
        DepthCamera {
            width: 90,
            height: 60,
            hfov_deg: 90.0,
            range: 15.0,
            bands: 5,
            rows: CameraRows::All,
            observation: Observation::Bands,
            cells: None,
        }
    }
}

/// The pinhole's slopes with the image size: what a pixel's ray direction
/// needs, taken once per image (the sensor's hot loops had recomputed the
/// `tan` per column and row: 1.5 % of a training step).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pinhole {
    width: usize,
    height: usize,
    /// `tan(hfov/2)`: the largest |u| at the image edge.
    tan_half_h: f64,
    /// `tan(vfov/2)`, from the aspect ratio.
    tan_half_v: f64,
}

impl Pinhole {
    pub fn tan_half_h(&self) -> f64 {
        self.tan_half_h
    }
    pub fn tan_half_v(&self) -> f64 {
        self.tan_half_v
    }
    /// Lateral slope of column `c` (negative = left).
    pub fn column_u(&self, c: usize) -> f64 {
        self.tan_half_h * (2.0 * (c as f64 + 0.5) / self.width as f64 - 1.0)
    }
    /// Vertical slope of row `r` (row 0 is the top, looking up).
    pub fn row_v(&self, r: usize) -> f64 {
        self.tan_half_v * (1.0 - 2.0 * (r as f64 + 0.5) / self.height as f64)
    }
}

impl DepthCamera {
    /// The slopes of this camera's pixels (one `tan`), for a frame's loops.
    pub fn pinhole(&self) -> Pinhole {
        let tan_half_h = (0.5 * self.hfov_deg.to_radians()).tan();
        let tan_half_v = tan_half_h * self.height as f64 / self.width as f64;
        Pinhole { width: self.width, height: self.height, tan_half_h, tan_half_v }
    }
    /// How many rows, from the top, the band minima read.
    pub fn rows_read(&self) -> usize {
        match self.rows {
            CameraRows::All => self.height,
            CameraRows::AboveHorizon => self.height / 2,
        }
    }
    /// Band of column `c`: bands are equal, so W must be a multiple of bands.
    pub fn band_of(&self, c: usize) -> usize {
        c * self.bands / self.width
    }

    /// How many pixels band `b` reads (its columns × the rows read).
    pub fn band_pixels(&self, b: usize) -> usize {
        (0..self.width).filter(|&c| self.band_of(c) == b).count() * self.rows_read()
    }

    /// The grid's or image's rows and columns (`cells`; by default 5 × 5
    /// for a grid, 12 × 16 for an image).
    pub fn grid(&self) -> (usize, usize) {
        let default = if self.observation == Observation::Image { [12, 16] } else { [5, 5] };
        let [r, c] = self.cells.unwrap_or(default);
        (r, c)
    }

    /// The image the state begins with, rows × columns, with `image`.
    pub fn image(&self) -> Option<[usize; 2]> {
        (self.observation == Observation::Image).then(|| self.grid().into())
    }

    /// How many numbers of the state the image gives: the bands, or the cells.
    pub fn features(&self) -> usize {
        match self.observation {
            Observation::Bands => self.bands,
            Observation::Grid | Observation::Image => self.grid().0 * self.grid().1,
        }
    }

    /// The names of those numbers in the state: `p1`..`pn` (the bands), or
    /// `d_r{row}_c{col}` (the cells, row-major from the top left).
    pub fn feature_names(&self) -> Vec<String> {
        match self.observation {
            Observation::Bands => (1..=self.bands).map(|i| format!("p{i}")).collect(),
            Observation::Grid | Observation::Image => {
                let (rows, cols) = self.grid();
                (0..rows * cols).map(|k| format!("d_r{}_c{}", k / cols, k % cols)).collect()
            }
        }
    }

    /// A grid's features from its cells' nearest depths: d / range in
    /// [0, 1], quantised to 8 bits (k/255) once, so that the policy acts on
    /// the input it trained on whatever carries it.
    pub fn grid_features(&self, depths: &[f64], out: &mut [f64]) {
        for (o, d) in out.iter_mut().zip(depths) {
            *o = (255.0 * (d / self.range).clamp(0.0, 1.0)).round() / 255.0;
        }
    }

    /// What is wrong with these parameters, if anything (an image's size
    /// is bounded: the pixel sensor holds one of f64 depths).
    pub fn invalid_reason(&self) -> Option<String> {
        if self.width == 0 || self.height == 0 || self.bands == 0 {
            return Some(format!(
                "width, height and bands must be > 0, got {}x{} with {} bands",
                self.width, self.height, self.bands
            ));
        }
        if self.width > MAX_PIXELS || self.height > MAX_PIXELS || self.bands > self.width {
            return Some(format!(
                "width and height must be at most {MAX_PIXELS} and bands at most the width, got {}x{} with {} bands",
                self.width, self.height, self.bands
            ));
        }
        if !self.width.is_multiple_of(self.bands) {
            return Some(format!("width {} must be a multiple of bands {} (equal bands)", self.width, self.bands));
        }
        if !(self.hfov_deg > 0.0 && self.hfov_deg < 180.0) {
            return Some(format!("hfov_deg = {}: allowed 0 < hfov_deg < 180", self.hfov_deg));
        }
        if !(self.range.is_finite() && self.range > 0.0) {
            return Some(format!("range = {}: must be a finite number > 0", self.range));
        }
        if self.rows_read() == 0 {
            return Some(format!("rows = \"above_horizon\" needs a height of at least 2, got {}", self.height));
        }
        let (r, c) = self.grid();
        if r == 0 || c == 0 || r > self.rows_read() || c > self.width {
            return Some(format!(
                "cells = [{r}, {c}]: a grid or an image needs 1 to {} rows (the rows read) and 1 to {} columns (the width)",
                self.rows_read(),
                self.width
            ));
        }
        None
    }
}
