//! Many comparisons read at once. A study's declared comparisons of one
//! metric are one family under Holm's step-down adjustment (the chance of
//! any false claim among them stays at the level read); its exploratory
//! contrasts of one metric (the grid's levels, the test conditions' arms)
//! are another, under Benjamini–Hochberg's q (the expected share of false
//! claims among those read as found stays at the level read), which is the
//! usual control where many contrasts are scanned for leads.

/// Holm's step-down adjustment: with the m p-values sorted, the i-th
/// smallest becomes max over j ≤ i of min(1, (m − j + 1)·p₍ⱼ₎), returned
/// in the input's order.
pub fn holm(p: &[f64]) -> Vec<f64> {
    let m = p.len();
    let mut order: Vec<usize> = (0..m).collect();
    order.sort_by(|&a, &b| p[a].total_cmp(&p[b]));
    let mut out = vec![0.0; m];
    let mut running: f64 = 0.0;
    for (j, &i) in order.iter().enumerate() {
        running = running.max(((m - j) as f64 * p[i]).min(1.0));
        out[i] = running;
    }
    out
}

/// Benjamini–Hochberg's q-values (1995): with the m p-values sorted, the
/// i-th smallest becomes min over j ≥ i of min(1, m·p₍ⱼ₎/j), returned in
/// the input's order. Reading every q ≤ α as a finding keeps the false
/// discovery rate at α for independent or positively dependent tests.
pub fn benjamini_hochberg(p: &[f64]) -> Vec<f64> {
    let m = p.len();
    let mut order: Vec<usize> = (0..m).collect();
    order.sort_by(|&a, &b| p[a].total_cmp(&p[b]));
    let mut out = vec![0.0; m];
    let mut running: f64 = 1.0;
    for (j, &i) in order.iter().enumerate().rev() {
        running = running.min((m as f64 * p[i] / (j + 1) as f64).min(1.0));
        out[i] = running;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Holm by hand: p = (0.01, 0.04, 0.03) → sorted 0.01·3 = 0.03,
    /// 0.03·2 = 0.06, 0.04·1 = 0.04 → running max 0.03, 0.06, 0.06.
    #[test]
    fn holm_by_hand() {
        let adj = holm(&[0.01, 0.04, 0.03]);
        let want = [0.03, 0.06, 0.06];
        assert!(adj.iter().zip(want).all(|(a, w)| (a - w).abs() < 1e-15), "{adj:?}");
        // 0.6·2 caps at 1, and the running maximum carries it to 0.9's place.
        assert_eq!(holm(&[0.6, 0.9]), vec![1.0, 1.0]);
    }

    /// BH by hand: p = (0.01, 0.04, 0.03, 0.5), m = 4 → sorted 0.01·4/1 =
    /// 0.04, 0.03·4/2 = 0.06, 0.04·4/3 = 0.0533, 0.5·4/4 = 0.5 → running
    /// minimum from the top 0.5, 0.0533, 0.0533, 0.04.
    #[test]
    fn benjamini_hochberg_by_hand() {
        let q = benjamini_hochberg(&[0.01, 0.04, 0.03, 0.5]);
        let want = [0.04, 0.16 / 3.0, 0.16 / 3.0, 0.5];
        assert!(q.iter().zip(want).all(|(a, w)| (a - w).abs() < 1e-15), "{q:?}");
        assert!(benjamini_hochberg(&[]).is_empty());
        // Never below p, never above Holm.
        let p = [0.001, 0.2, 0.03, 0.04, 0.9, 0.011];
        for ((q, h), p) in benjamini_hochberg(&p).iter().zip(holm(&p)).zip(p) {
            assert!(p <= *q && *q <= h, "{p} {q} {h}");
        }
    }
}
