//! The depth camera's own errors, per pixel of the exact image
//! (`sensor_model = "pixel"`): Gaussian noise whose standard deviation
//! grows with depth, σ = a + b·d; dropout, a pixel reading invalid with
//! probability q, which the camera's driver reports as the maximum range;
//! and quantisation to 8 bits over [0, range], as the paper's code base
//! feeds uint8 depth. Applied in that order; depths stay in [0, range].

use rand::{Rng, RngExt};
use rand_distr::{Distribution, StandardNormal};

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
}
