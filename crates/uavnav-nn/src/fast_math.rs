//! f32 tanh, exp and log, fast and close (tanh within 3e-7, exp within 1e-7
//! relative, log within 2 ulp), written so that loops over them vectorise;
//! the f32 `Scalar` uses them.

use super::simd::wide;

/// `tanh(x) ≈ x·P(x²)/Q(x²)` for |x| ≤ 7.9 (beyond, tanh is 1 to within
/// 3e-7), with P and Q of degree 4 in x². The coefficients were fitted for
/// this project (iterated weighted least squares on [0, 7.9]); evaluated in
/// f32 by Horner's rule with FMAs the absolute error stays below 2.9e-7 (the
/// test checks 1e-6). One division and no branches, so loops over it vectorise.
///
/// No clamp of the result is needed: over every f32 the quotient stays in
/// [−0.9999999, 0.9999999] (checked once over all 2³¹ non-negative floats,
/// and by the test below over [2, 7.9], where it comes near 1; it is odd in
/// x bit for bit). It had cost two of the fused epilogue's fifteen operations.
#[inline(always)]
pub fn tanh_f32(x: f32) -> f32 {
    let (cp, cq) = (TANH_P, TANH_Q);
    let x = x.clamp(-TANH_LIMIT, TANH_LIMIT);
    let x2 = x * x;
    let p = x2.mul_add(x2.mul_add(x2.mul_add(x2.mul_add(cp[4], cp[3]), cp[2]), cp[1]), cp[0]);
    let q = x2.mul_add(x2.mul_add(x2.mul_add(x2.mul_add(cq[4], cq[3]), cq[2]), cq[1]), cq[0]);
    x * p / q
}

/// `tanh_f32`'s coefficients and its input's clamp (the kernel's fused epilogue
/// evaluates the same rational function).
pub(crate) const TANH_P: [f32; 5] = [1.0, 0.134_539_1, 0.003_583_086_2, 2.209_999e-5, 1.555_824_6e-8];
pub(crate) const TANH_Q: [f32; 5] = [1.0, 0.467_872_35, 0.026_207_315, 0.000_343_072, 8.646_614_4e-7];
pub(crate) const TANH_LIMIT: f32 = 7.9;

/// `tanh_f32` over a slice, 16 or 8 lanes wide where the CPU allows
/// (`simd::wide`; the same bits on every path).
pub fn tanh_slice_f32(x: &mut [f32]) {
    wide(
        #[inline(always)]
        || x.iter_mut().for_each(|v| *v = tanh_f32(*v)),
    );
}

/// `exp(x)` to within 1e-7 relative (libm: 0.5 ulp, 6e-8), vectorisable: `x = k·ln 2 + r` with
/// |r| ≤ ln 2 / 2, `e^r` by its Taylor series to degree 7 (Horner, FMAs),
/// and `2^k` put into the exponent bits. Below −87 it returns 0 (the true
/// value is under 2e-38); above 88 it saturates at e^88. For softmax, where
/// libm's `expf` was an eighth of an AM-SAC step.
#[inline(always)]
pub fn exp_f32(x: f32) -> f32 {
    const LN2_HI: f32 = 0.693_145_75;
    const LN2_LO: f32 = 1.428_606_8e-6;
    // 1.5·2²³: adding and subtracting it rounds to the nearest integer.
    const ROUND: f32 = 12_582_912.0;
    let xc = x.clamp(-87.0, 88.0);
    let rounded = xc * std::f32::consts::LOG2_E + ROUND;
    let k = rounded - ROUND;
    let r = k.mul_add(-LN2_LO, k.mul_add(-LN2_HI, xc));
    let mut p: f32 = 1.0 / 5040.0;
    for c in [1.0 / 720.0, 1.0 / 120.0, 1.0 / 24.0, 1.0 / 6.0, 0.5, 1.0, 1.0] {
        p = p.mul_add(r, c);
    }
    // k as an integer, read from the bits of ROUND + k (one ulp is 1 there,
    // and |k| ≤ 127): the same value as `k as i32`, whose saturating
    // conversion x86 cannot do on a vector (it ran lane by lane, 16 scalar
    // conversions per vector, a tenth of an AM-SAC step).
    let k_int = rounded.to_bits() as i32 - ROUND.to_bits() as i32;
    let two_k = f32::from_bits(((k_int + 127) as u32) << 23);
    if x < -87.0 {
        0.0
    } else {
        p * two_k
    }
}

/// `exp_f32` over a slice, widened like `tanh_slice_f32`.
pub fn exp_slice_f32(x: &mut [f32]) {
    wide(
        #[inline(always)]
        || x.iter_mut().for_each(|v| *v = exp_f32(*v)),
    );
}

/// `tanh(u)` as `sign(u)·(1 − 2/(e^{2|u|} + 1))` with `exp_f32`: within
/// 2e-7 absolute everywhere and, unlike the rational `tanh_f32`, exact in
/// its distance from ±1 out to |u| = 44, where `1 − a²` in the squashed
/// Gaussian's log-density (Eq. 35) is all that is left. libm's `tanhf`
/// there was a tenth of a step.
#[inline(always)]
pub fn squash_f32(u: f32) -> f32 {
    let t = 1.0 - 2.0 / (exp_f32(2.0 * u.abs()) + 1.0);
    t.copysign(u)
}

/// `squash_f32` over a slice, widened like `tanh_slice_f32`.
pub fn squash_slice_f32(x: &mut [f32]) {
    wide(
        #[inline(always)]
        || x.iter_mut().for_each(|v| *v = squash_f32(*v)),
    );
}

/// The logistic `σ(x) = 1/(1 + e^{−x})` as `sigmoid_f64` writes it
/// (stable at both ends: `e = e^{−|x|}`, then `1/(1 + e)` or `e/(1 + e)`),
/// with `exp_f32` and no branch, so the DPCA gate's loop vectorises (libm's
/// `expf` there was 3.5 % of a step). Within 2e-7 of the f64 logistic.
#[inline(always)]
pub fn sigmoid_f32(x: f32) -> f32 {
    let e = exp_f32(-x.abs());
    let s = 1.0 / (1.0 + e);
    if x >= 0.0 {
        s
    } else {
        e * s
    }
}

/// The logistic in f64 (the networks' reference precision), stable at
/// both ends: `1/(1 + e^{−x})` for x ≥ 0, `e^x/(1 + e^x)` below.
pub fn sigmoid_f64(x: f64) -> f64 {
    if x >= 0.0 {
        1.0 / (1.0 + (-x).exp())
    } else {
        let e = x.exp();
        e / (1.0 + e)
    }
}

/// `sigmoid_f32` over a slice, widened like `tanh_slice_f32`.
pub fn sigmoid_slice_f32(x: &mut [f32]) {
    wide(
        #[inline(always)]
        || x.iter_mut().for_each(|v| *v = sigmoid_f32(*v)),
    );
}

/// `ln(x)` for positive normal `x`, within 2 ulp (a relative error of
/// 2.4e-7 of the result, or 1e-7 absolute near x = 1): `x = 2^e·m` with
/// m in [√½, √2), `ln m = 2·atanh(s)` with `s = (m − 1)/(m + 1)` by its
/// series to s⁹ (|s| ≤ 0.172), and `e·ln 2` in two parts.
#[inline(always)]
pub fn ln_f32(x: f32) -> f32 {
    const LN2_HI: f32 = 0.693_145_75;
    const LN2_LO: f32 = 1.428_606_8e-6;
    let bits = x.to_bits();
    let m1 = f32::from_bits((bits & 0x007f_ffff) | 0x3f80_0000);
    let e1 = ((bits >> 23) & 0xff) as i32 - 127;
    let big = m1 > std::f32::consts::SQRT_2;
    let m = if big { 0.5 * m1 } else { m1 };
    let e = (if big { e1 + 1 } else { e1 }) as f32;
    let s = (m - 1.0) / (m + 1.0);
    let s2 = s * s;
    let p = s2.mul_add(s2.mul_add(s2.mul_add(s2.mul_add(1.0 / 9.0, 1.0 / 7.0), 1.0 / 5.0), 1.0 / 3.0), 1.0);
    e.mul_add(LN2_HI, e.mul_add(LN2_LO, 2.0 * s * p))
}

/// `ln_f32` over a slice, widened like `tanh_slice_f32`.
pub fn ln_slice_f32(x: &mut [f32]) {
    wide(
        #[inline(always)]
        || x.iter_mut().for_each(|v| *v = ln_f32(*v)),
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sigmoid_f64_is_stable_at_the_extremes() {
        assert_eq!(sigmoid_f64(-1000.0), 0.0);
        assert_eq!(sigmoid_f64(1000.0), 1.0);
        assert!((sigmoid_f64(0.3) - 1.0 / (1.0 + (-0.3f64).exp())).abs() < 1e-15);
    }

    #[test]
    fn fast_tanh_is_within_1e_6_everywhere() {
        let mut worst = 0.0f64;
        let mut x = -20.0f64;
        while x <= 20.0 {
            let e = (tanh_f32(x as f32) as f64 - x.tanh()).abs();
            worst = worst.max(e);
            x += 1e-4;
        }
        assert!(worst <= 1e-6, "worst error {worst}");
        assert_eq!(tanh_f32(0.0), 0.0);
        assert!(tanh_f32(-1e-3) < 0.0 && tanh_f32(1e-3) > 0.0);
    }

    #[test]
    fn fast_exp_is_within_1e_7_relative() {
        let mut worst = 0.0f64;
        let mut x = -87.0f64;
        while x <= 88.0 {
            let e = exp_f32(x as f32) as f64;
            let want = (x as f32 as f64).exp();
            worst = worst.max((e - want).abs() / want);
            x += 1e-3;
        }
        assert!(worst <= 1e-7, "worst relative error {worst}");
        assert_eq!(exp_f32(0.0), 1.0);
        assert_eq!(exp_f32(-100.0), 0.0);
        assert_eq!(exp_f32(f32::NEG_INFINITY), 0.0);
        let mut v = vec![-1.5f32, 0.25, 3.0];
        exp_slice_f32(&mut v);
        assert_eq!(v, vec![exp_f32(-1.5), exp_f32(0.25), exp_f32(3.0)]);
    }

    /// Where tanh comes near 1, every float: the quotient never leaves the
    /// unit interval (so no clamp of the result), and the function is odd.
    #[test]
    fn tanh_stays_inside_the_unit_interval_without_a_clamp() {
        let (from, to) = (2.0f32.to_bits(), TANH_LIMIT.to_bits() + 1);
        let xs: Vec<f32> = (from..=to).map(f32::from_bits).chain([f32::MAX, f32::INFINITY]).collect();
        let mut v = xs.clone();
        tanh_slice_f32(&mut v);
        let largest = v.iter().copied().fold(0.0f32, f32::max);
        assert!(largest < 1.0, "tanh reached {largest}");
        assert!(largest > 0.999_999, "the sweep missed the top: {largest}");
        for x in xs.iter().step_by(97) {
            assert_eq!(tanh_f32(-x).to_bits(), (-tanh_f32(*x)).to_bits(), "x = {x}");
        }
    }

    /// The exponent read from the rounding constant's bits is `k as i32`:
    /// every finite input (and a dense sweep of the working range) gives
    /// the bits of the formula written with the conversion, scalar and
    /// widened.
    #[test]
    fn exp_reads_k_as_the_conversion_would() {
        fn with_conversion(x: f32) -> f32 {
            const ROUND: f32 = 12_582_912.0;
            let xc = x.clamp(-87.0, 88.0);
            let k = (xc * std::f32::consts::LOG2_E + ROUND) - ROUND;
            let r = k.mul_add(-1.428_606_8e-6, k.mul_add(-0.693_145_75, xc));
            let mut p: f32 = 1.0 / 5040.0;
            for c in [1.0 / 720.0, 1.0 / 120.0, 1.0 / 24.0, 1.0 / 6.0, 0.5, 1.0, 1.0] {
                p = p.mul_add(r, c);
            }
            let two_k = f32::from_bits(((k as i32 + 127) as u32) << 23);
            if x < -87.0 {
                0.0
            } else {
                p * two_k
            }
        }
        let sweep = (-1_000_000..1_000_000).map(|i| i as f32 * 1e-4);
        let spread = (0..1 << 16).map(|i| f32::from_bits((i as u32) << 16)).filter(|x| x.is_finite());
        let xs: Vec<f32> = sweep.chain(spread).chain([f32::MAX, -f32::MAX, f32::INFINITY]).collect();
        let mut v = xs.clone();
        exp_slice_f32(&mut v);
        for (x, y) in xs.iter().zip(&v) {
            let want = with_conversion(*x).to_bits();
            assert_eq!(exp_f32(*x).to_bits(), want, "x = {x}");
            assert_eq!(y.to_bits(), want, "x = {x}, widened");
        }
    }

    /// The vectorised slice gives the scalar function's bits.
    #[test]
    fn tanh_slice_matches_the_scalar_path_bit_for_bit() {
        let xs: Vec<f32> = (-100_000..100_000).map(|i| i as f32 * 1e-4).chain([f32::MAX, -f32::MAX]).collect();
        let mut v = xs.clone();
        tanh_slice_f32(&mut v);
        for (x, y) in xs.iter().zip(&v) {
            assert_eq!(tanh_f32(*x).to_bits(), y.to_bits(), "x = {x}");
        }
    }

    #[test]
    fn squash_is_within_2e_7_and_keeps_its_distance_from_one() {
        let mut worst = 0.0f64;
        let mut u = -50.0f64;
        while u <= 50.0 {
            let a = squash_f32(u as f32) as f64;
            let want = (u as f32 as f64).tanh();
            worst = worst.max((a - want).abs());
            u += 1e-4;
        }
        assert!(worst <= 2e-7, "worst error {worst}");
        // 1 − tanh(u) = 2/(e^{2u} + 1) ≈ 2e^{−2u} keeps its relative precision.
        for u in [5.0f32, 8.0, 9.0] {
            let gap = 1.0 - squash_f32(u) as f64;
            let want = 1.0 - (u as f64).tanh();
            assert!((gap - want).abs() <= 6e-8, "u = {u}: 1 - a = {gap}, want {want}");
        }
        assert_eq!(squash_f32(0.0), 0.0);
        assert_eq!(squash_f32(100.0), 1.0);
        assert_eq!(squash_f32(-100.0), -1.0);
        let mut v = vec![-1.5f32, 0.25, 3.0];
        squash_slice_f32(&mut v);
        assert_eq!(v, vec![squash_f32(-1.5), squash_f32(0.25), squash_f32(3.0)]);
    }

    #[test]
    fn sigmoid_is_within_2e_7_and_saturates() {
        let mut worst = 0.0f64;
        let mut x = -60.0f64;
        while x <= 60.0 {
            let xf = x as f32;
            let want = 1.0 / (1.0 + (-(xf as f64)).exp());
            worst = worst.max((sigmoid_f32(xf) as f64 - want).abs());
            x += 1e-4;
        }
        assert!(worst <= 2e-7, "worst error {worst}");
        assert_eq!(sigmoid_f32(0.0), 0.5);
        assert_eq!(sigmoid_f32(100.0), 1.0);
        assert_eq!(sigmoid_f32(-100.0), 0.0);
        let mut v = vec![-1.5f32, 0.25, 3.0];
        sigmoid_slice_f32(&mut v);
        assert_eq!(v, vec![sigmoid_f32(-1.5), sigmoid_f32(0.25), sigmoid_f32(3.0)]);
    }

    #[test]
    fn ln_is_within_2_ulp_of_the_f64_log() {
        let mut worst = 0.0f64;
        let mut x = 1e-30f64;
        while x < 1e30 {
            let xf = x as f32;
            let got = ln_f32(xf) as f64;
            let want = (xf as f64).ln();
            // ulp of the result, and the input's own rounding near 1.
            let ulp = (want.abs() as f32).max(f32::MIN_POSITIVE);
            let ulp = (f32::from_bits(ulp.to_bits() + 1) - ulp) as f64;
            worst = worst.max((got - want).abs() / ulp.max(6e-8));
            x *= 1.000_37;
        }
        assert!(worst <= 2.0, "worst error {worst} ulp");
        assert_eq!(ln_f32(1.0), 0.0);
        let mut v = vec![1e-6f32, 0.5, 3.0];
        ln_slice_f32(&mut v);
        assert_eq!(v, vec![ln_f32(1e-6), ln_f32(0.5), ln_f32(3.0)]);
    }
}
