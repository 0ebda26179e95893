//! The depth camera's own errors, per pixel of the exact image
//! (`sensor_model = "pixel"`): Gaussian noise whose standard deviation
//! grows with depth, σ = a + b·d; dropout, a pixel reading invalid with
//! probability q, which the camera's driver reports as the maximum range;
//! and quantisation to 8 bits over [0, range], as the paper's code base
//! feeds uint8 depth. Applied in that order; depths stay in [0, range].
//!
//! The band form (`sensor_model = "band"`, `corrupt_minima`) is an
//! approximation for the fast sensor, which knows each band's minimum
//! depth d and not its pixels. A band's noisy minimum is the minimum over
//! its pixels of d_i + σ(d_i)·z_i, and the pixels at or near the minimum
//! are many: an upright face has one planar depth down a whole column,
//! the ground one along a whole row. So the band form draws the minimum of
//! k independent normals, d + σ(d)·min_k z_k (one uniform through the
//! inverse of that minimum's distribution): for an empty band (every pixel
//! at the range) k is all its pixels, which is exact; otherwise k is
//! [`BAND_TIES`], fitted to the pixel model on the built-in maps
//! (`examples/fit_band_noise.rs`, `docs/architecture.md`), and the test
//! `band_form_agrees_with_the_pixel_model` bounds how far the two laws of
//! the noisy risks are apart. Dropout
//! moves a band's minimum only when every pixel at it drops out, which the
//! band form neglects; 8-bit quantisation is monotone, so it commutes with
//! the minimum and is exact.

use crate::sensor::DepthCamera;
use rand::{Rng, RngExt};
use rand_distr::{Distribution, StandardNormal};
use statrs::distribution::{ContinuousCDF, Normal};

#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DepthNoise {
    /// σ at zero depth, m.
    pub a: f64,
    /// Growth of σ per metre of depth.
    pub b: f64,
    pub dropout: f64,
    pub uint8: bool,
}

impl DepthNoise {
    pub fn corrupt<R: Rng>(&self, image: &mut [f64], range: f64, rng: &mut R) {
        let noisy = self.a > 0.0 || self.b > 0.0;
        for d in image.iter_mut() {
            let mut x = *d;
            if noisy {
                let z: f64 = StandardNormal.sample(rng);
                x = (x + (self.a + self.b * x) * z).clamp(0.0, range);
            }
            if self.dropout > 0.0 && rng.random_bool(self.dropout) {
                x = range;
            }
            if self.uint8 {
                x = (x / range * 255.0).round() / 255.0 * range;
            }
            *d = x;
        }
    }
}

/// In the band form, the number of pixels whose noise a band's minimum is
/// the minimum of when something is in range: fitted to the pixel model
/// (`examples/fit_band_noise.rs`). An empty band (every pixel at the
/// range) takes all its pixels, exactly.
pub const BAND_TIES: usize = 16;

/// The minimum of `k` independent standard normals, from one uniform `u`:
/// P(min ≤ z) = 1 − (1 − Φ(z))^k, so z = Φ⁻¹(1 − (1 − u)^(1/k)).
pub fn min_of_normals(k: usize, u: f64) -> f64 {
    let p = -((-u).ln_1p() / k as f64).exp_m1();
    Normal::standard().inverse_cdf(p.clamp(f64::MIN_POSITIVE, 1.0 - f64::EPSILON))
}

impl DepthNoise {
    /// The band form on band-minimum depths (module doc): the noise of the
    /// minimum of [`BAND_TIES`] pixels (all of an empty band's), dropout
    /// neglected, quantisation exact.
    pub fn corrupt_minima<R: Rng>(&self, minima: &mut [f64], cam: &DepthCamera, rng: &mut R) {
        self.corrupt_minima_with(minima, cam, BAND_TIES, rng);
    }

    /// The band form with `ties` pixels at an occupied band's minimum (for fitting).
    pub fn corrupt_minima_with<R: Rng>(&self, minima: &mut [f64], cam: &DepthCamera, ties: usize, rng: &mut R) {
        let (noisy, range) = (self.a > 0.0 || self.b > 0.0, cam.range);
        for (b, d) in minima.iter_mut().enumerate() {
            let mut x = *d;
            if noisy {
                let k = if x >= range { cam.band_pixels(b) } else { ties };
                let z = min_of_normals(k, rng.random::<f64>());
                x = (x + (self.a + self.b * x) * z).clamp(0.0, range);
            }
            if self.uint8 {
                x = (x / range * 255.0).round() / 255.0 * range;
            }
            *d = x;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    fn stats(xs: &[f64]) -> (f64, f64) {
        let m = xs.iter().sum::<f64>() / xs.len() as f64;
        (m, xs.iter().map(|x| (x - m).powi(2)).sum::<f64>() / xs.len() as f64)
    }

    #[test]
    fn noise_grows_with_depth_as_declared() {
        // σ = 0.05 + 0.02·d: 0.15 m at 5 m, far from the clamps.
        let n = DepthNoise { a: 0.05, b: 0.02, ..Default::default() };
        let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(1);
        let mut img = vec![5.0; 200_000];
        n.corrupt(&mut img, 15.0, &mut rng);
        let (m, v) = stats(&img);
        assert!((m - 5.0).abs() < 4.0 * 0.15 / (img.len() as f64).sqrt(), "mean {m}");
        assert!((v.sqrt() / 0.15 - 1.0).abs() < 0.01, "sd {}", v.sqrt());
    }

    #[test]
    fn dropout_reads_max_range_at_its_rate_and_uint8_has_256_levels() {
        let n = DepthNoise { dropout: 0.1, uint8: true, ..Default::default() };
        let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(2);
        let mut img: Vec<f64> = (0..100_000).map(|i| (i % 1000) as f64 * 0.014).collect();
        let clean = img.clone();
        n.corrupt(&mut img, 15.0, &mut rng);
        let dropped = img.iter().zip(&clean).filter(|(x, c)| **x == 15.0 && **c < 14.9).count() as f64 / 1e5;
        assert!((dropped - 0.1).abs() < 0.004, "dropout rate {dropped}");
        for (x, c) in img.iter().zip(&clean) {
            let level = x / 15.0 * 255.0;
            assert!((level - level.round()).abs() < 1e-9, "{x} is not on a level");
            assert!(*x == 15.0 || (x - c).abs() <= 15.0 / 255.0 / 2.0 + 1e-12, "{c} quantised to {x}");
        }
    }

    #[test]
    fn min_of_normals_has_the_law_of_the_minimum() {
        // Against brute force: the minimum of 16 normal draws, 100 000 times.
        let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(3);
        let n = 100_000;
        let brute: Vec<f64> =
            (0..n).map(|_| (0..16).map(|_| StandardNormal.sample(&mut rng)).fold(f64::INFINITY, f64::min)).collect();
        let formula: Vec<f64> = (0..n).map(|_| min_of_normals(16, rng.random::<f64>())).collect();
        let ((m1, v1), (m2, v2)) = (stats(&brute), stats(&formula));
        assert!((m1 - m2).abs() < 0.01 && (m2 + 1.766).abs() < 0.01, "means {m1} {m2}");
        assert!((v1 / v2 - 1.0).abs() < 0.03, "variances {v1} {v2}");
        assert!((min_of_normals(1, 0.5)).abs() < 1e-9, "k = 1 is the normal itself");
    }
}
