//! How precisely positions are kept where a person reads them: the replay
//! page, the trajectory figures and a publication's stored trajectories
//! (`scripts/publish-study` computes the same rounding in Python) hold them
//! to the millimetre, so a figure drawn from a publication is the figure
//! drawn from the run's own files, pixel for pixel.

/// `x` metres to the nearest millimetre (halves away from zero).
pub fn mm(x: f64) -> f64 {
    (x * 1e3).round() / 1e3
}

/// `x` to four decimals (angles, risks, actions and reward terms on the
/// replay page).
pub fn r4(x: f64) -> f64 {
    (x * 1e4).round() / 1e4
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rounding_to_the_millimetre_is_idempotent_and_halves_go_away_from_zero() {
        assert_eq!(mm(1.0005), 1.001);
        assert_eq!(mm(-0.0025), -0.003);
        for i in 0..100_000 {
            let x = (i as f64 * 0.7318).sin() * 150.0;
            assert_eq!(mm(mm(x)), mm(x), "{x}");
            assert!((mm(x) - x).abs() <= 0.5e-3 + 1e-12);
        }
    }
}
