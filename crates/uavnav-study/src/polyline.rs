//! Sub-pixel simplification of the lines a figure draws: a 3D test episode
//! is hundreds of steps of half a metre, a few pixels each, and an SVG
//! writes every vertex. Ramer–Douglas–Peucker in pixel space with a
//! tolerance below a pixel drops only vertices that no rendering can show,
//! which keeps a study's trajectory figures a fraction of their size.

/// The indices of the vertices of `pixels` (a polyline in pixel
/// coordinates) to keep so that no dropped vertex lies farther than
/// `tolerance` pixels from the kept line: the first and the last always,
/// in order.
pub fn simplify(pixels: &[(f64, f64)], tolerance: f64) -> Vec<usize> {
    let n = pixels.len();
    if n <= 2 {
        return (0..n).collect();
    }
    let mut keep = vec![false; n];
    keep[0] = true;
    keep[n - 1] = true;
    // Iterative, so that a long episode cannot overflow the stack.
    let mut spans = vec![(0, n - 1)];
    while let Some((a, b)) = spans.pop() {
        let (farthest, distance) = (a + 1..b)
            .map(|i| (i, distance_to_segment(pixels[i], pixels[a], pixels[b])))
            .fold((a, -1.0), |best, c| if c.1 > best.1 { c } else { best });
        if distance > tolerance {
            keep[farthest] = true;
            spans.push((a, farthest));
            spans.push((farthest, b));
        }
    }
    (0..n).filter(|&i| keep[i]).collect()
}

/// The distance from `p` to the segment from `a` to `b`.
fn distance_to_segment(p: (f64, f64), a: (f64, f64), b: (f64, f64)) -> f64 {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let length2 = dx * dx + dy * dy;
    let t = if length2 > 0.0 { (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / length2).clamp(0.0, 1.0) } else { 0.0 };
    ((p.0 - a.0 - t * dx).powi(2) + (p.1 - a.1 - t * dy).powi(2)).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_straight_line_keeps_its_ends_and_a_corner_keeps_its_corner() {
        let line: Vec<(f64, f64)> = (0..10).map(|i| (i as f64, 2.0 * i as f64)).collect();
        assert_eq!(simplify(&line, 0.5), vec![0, 9]);
        let corner = [(0.0, 0.0), (1.0, 0.0), (2.0, 0.0), (2.0, 1.0), (2.0, 2.0)];
        assert_eq!(simplify(&corner, 0.5), vec![0, 2, 4]);
    }

    #[test]
    fn no_dropped_vertex_is_farther_than_the_tolerance_from_the_kept_line() {
        // A wiggly path, checked against the definition by brute force.
        let path: Vec<(f64, f64)> =
            (0..400).map(|i| (i as f64 * 1.3, 40.0 * (i as f64 * 0.05).sin() + (i % 7) as f64 * 0.2)).collect();
        let kept = simplify(&path, 0.5);
        assert!(kept.len() < path.len() / 2, "{} of {}", kept.len(), path.len());
        for w in kept.windows(2) {
            for i in w[0]..w[1] {
                assert!(distance_to_segment(path[i], path[w[0]], path[w[1]]) <= 0.5 + 1e-12);
            }
        }
    }
}
