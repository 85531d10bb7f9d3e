//! Descriptive statistics for run records: quantiles, the interquartile range, means, the
//! Wilson score interval for a success rate, and a least-squares slope.
//!
//! Decisions:
//! - Quantiles use Hyndman and Fan's type 7 (linear interpolation between order statistics at
//!   position `p (n - 1)`), the default of R and NumPy, so the numbers can be checked there.
//! - Every function ignores NaN inputs and returns `None` on an empty (or all-NaN) sample, so a
//!   group without data gives an empty cell rather than a made-up number.
//! - The Wilson interval uses z = 1.959964 (two-sided 95%); for n = 0 it is the whole [0, 1].

/// The two-sided 95% normal quantile used by [`wilson`].
pub const Z95: f64 = 1.959_963_984_540_054;

/// The sample without NaNs, sorted ascending.
fn sorted(values: &[f64]) -> Vec<f64> {
    let mut v: Vec<f64> = values.iter().copied().filter(|x| !x.is_nan()).collect();
    v.sort_by(f64::total_cmp);
    v
}

/// The `p`-quantile (`0 <= p <= 1`, clamped) of `values`, type 7: with the sorted sample
/// `x[0..n]`, `h = p (n - 1)`, the result is `x[floor h] + (h - floor h) (x[floor h + 1] -
/// x[floor h])`. `None` when there is no (non-NaN) value.
pub fn quantile(values: &[f64], p: f64) -> Option<f64> {
    quantile_sorted(&sorted(values), p)
}

/// [`quantile`] of an already sorted, NaN-free sample.
fn quantile_sorted(v: &[f64], p: f64) -> Option<f64> {
    if v.is_empty() {
        return None;
    }
    let p = if p.is_nan() { 0.5 } else { p.clamp(0.0, 1.0) };
    let h = p * (v.len() - 1) as f64;
    let lo = h.floor() as usize;
    let hi = (lo + 1).min(v.len() - 1);
    Some(v[lo] + (h - lo as f64) * (v[hi] - v[lo]))
}

/// The median (type-7 0.5-quantile: the middle value, or the mean of the two middle values).
pub fn median(values: &[f64]) -> Option<f64> {
    quantile(values, 0.5)
}

/// The first and third quartiles `(q1, q3)`, type 7.
pub fn quartiles(values: &[f64]) -> Option<(f64, f64)> {
    let v = sorted(values);
    Some((quantile_sorted(&v, 0.25)?, quantile_sorted(&v, 0.75)?))
}

/// The interquartile range `q3 - q1`, type 7.
pub fn iqr(values: &[f64]) -> Option<f64> {
    quartiles(values).map(|(q1, q3)| q3 - q1)
}

/// The arithmetic mean of the non-NaN values.
pub fn mean(values: &[f64]) -> Option<f64> {
    let v: Vec<f64> = values.iter().copied().filter(|x| !x.is_nan()).collect();
    if v.is_empty() {
        None
    } else {
        Some(v.iter().sum::<f64>() / v.len() as f64)
    }
}

/// The largest non-NaN value.
pub fn max(values: &[f64]) -> Option<f64> {
    sorted(values).last().copied()
}

/// A seeded percentile bootstrap 95% interval of the median of `values`: `resamples` resamples
/// with replacement (a PCG stream from `seed`, so a report is the same every time it is drawn),
/// the 2.5% and 97.5% quantiles of their medians. `None` for an empty sample.
pub fn bootstrap_median_ci(values: &[f64], resamples: usize, seed: u64) -> Option<(f64, f64)> {
    use rand_core::{Rng, SeedableRng};
    if values.is_empty() || resamples == 0 {
        return None;
    }
    let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(seed);
    let n = values.len() as u64;
    let mut sample = vec![0.0; values.len()];
    let mut medians = Vec::with_capacity(resamples);
    for _ in 0..resamples {
        for slot in sample.iter_mut() {
            // Modulo bias is below n / 2^64: nothing at report sizes.
            *slot = values[(rng.next_u64() % n) as usize];
        }
        medians.push(median(&sample)?);
    }
    Some((quantile(&medians, 0.025)?, quantile(&medians, 0.975)?))
}

/// The Wilson score 95% interval `(lo, hi)` for `successes` out of `n` trials. `successes` is
/// capped at `n`; `n = 0` gives `(0, 1)`. Unlike the normal (Wald) interval it stays inside
/// [0, 1] and is not empty at 0 or n successes.
pub fn wilson(successes: u64, n: u64) -> (f64, f64) {
    if n == 0 {
        return (0.0, 1.0);
    }
    let n_f = n as f64;
    let p = successes.min(n) as f64 / n_f;
    let z2 = Z95 * Z95;
    let denom = 1.0 + z2 / n_f;
    let centre = (p + z2 / (2.0 * n_f)) / denom;
    let half = Z95 * (p * (1.0 - p) / n_f + z2 / (4.0 * n_f * n_f)).sqrt() / denom;
    ((centre - half).max(0.0), (centre + half).min(1.0))
}

/// The least-squares slope of `y` on `x` over the pairs where both are finite. `None` with
/// fewer than two distinct `x` values.
pub fn linear_fit_slope(points: &[(f64, f64)]) -> Option<f64> {
    let pts: Vec<(f64, f64)> = points
        .iter()
        .copied()
        .filter(|(x, y)| x.is_finite() && y.is_finite())
        .collect();
    if pts.len() < 2 {
        return None;
    }
    let n = pts.len() as f64;
    let mx = pts.iter().map(|p| p.0).sum::<f64>() / n;
    let my = pts.iter().map(|p| p.1).sum::<f64>() / n;
    let sxx: f64 = pts.iter().map(|p| (p.0 - mx) * (p.0 - mx)).sum();
    let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    if sxx <= 0.0 { None } else { Some(sxy / sxx) }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_bootstrap_interval_is_seeded_and_holds_the_median() {
        let values: Vec<f64> = (1..=101).map(f64::from).collect();
        let (lo, hi) = bootstrap_median_ci(&values, 1000, 7).unwrap();
        assert!(lo < 51.0 && 51.0 < hi, "{lo} {hi}");
        assert!(lo > 35.0 && hi < 67.0, "{lo} {hi}");
        assert_eq!(bootstrap_median_ci(&values, 1000, 7), Some((lo, hi)));
        assert_eq!(bootstrap_median_ci(&[2.0], 10, 1), Some((2.0, 2.0)));
        assert_eq!(bootstrap_median_ci(&[], 10, 1), None);
    }

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-4
    }

    #[test]
    fn wilson_matches_reference_values() {
        // Reference values from the closed form (also R's prop.test(correct = FALSE)).
        let (lo, hi) = wilson(0, 10);
        assert!(close(lo, 0.0) && close(hi, 0.27753), "{lo} {hi}");
        let (lo, hi) = wilson(5, 10);
        assert!(close(lo, 0.23659) && close(hi, 0.76341), "{lo} {hi}");
        let (lo, hi) = wilson(10, 10);
        assert!(close(lo, 0.72247) && close(hi, 1.0), "{lo} {hi}");
        let (lo, hi) = wilson(1, 100);
        assert!(close(lo, 0.001767) && close(hi, 0.054489), "{lo} {hi}");
    }

    #[test]
    fn wilson_of_no_trials_is_the_unit_interval() {
        assert_eq!(wilson(0, 0), (0.0, 1.0));
        assert_eq!(wilson(7, 5), wilson(5, 5));
    }

    #[test]
    fn median_of_odd_and_even_lists() {
        assert_eq!(median(&[3.0, 1.0, 2.0]), Some(2.0));
        assert_eq!(median(&[4.0, 1.0, 3.0, 2.0]), Some(2.5));
        assert_eq!(median(&[7.0]), Some(7.0));
        assert_eq!(median(&[]), None);
        assert_eq!(median(&[f64::NAN, 1.0, 3.0]), Some(2.0));
    }

    #[test]
    fn quantile_type_seven() {
        let v = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0];
        // R: quantile(1:10, c(0.25, 0.75, 0.95)) = 3.25, 7.75, 9.55
        assert!(close(quantile(&v, 0.25).unwrap(), 3.25));
        assert!(close(quantile(&v, 0.75).unwrap(), 7.75));
        assert!(close(quantile(&v, 0.95).unwrap(), 9.55));
        assert_eq!(quantile(&v, 0.0), Some(1.0));
        assert_eq!(quantile(&v, 1.0), Some(10.0));
        assert_eq!(quantile(&v, 2.0), Some(10.0));
    }

    #[test]
    fn iqr_of_small_lists() {
        assert!(close(iqr(&[1.0, 2.0, 3.0, 4.0]).unwrap(), 1.5));
        assert_eq!(iqr(&[5.0]), Some(0.0));
        assert_eq!(iqr(&[]), None);
        assert_eq!(quartiles(&[1.0, 2.0, 3.0, 4.0, 5.0]), Some((2.0, 4.0)));
    }

    #[test]
    fn mean_and_max() {
        assert_eq!(mean(&[1.0, 2.0, 6.0]), Some(3.0));
        assert_eq!(mean(&[]), None);
        assert_eq!(max(&[1.0, 9.0, 2.0]), Some(9.0));
    }

    #[test]
    fn slope_of_a_line_and_of_a_flat_cloud() {
        let line: Vec<(f64, f64)> = (0..5).map(|i| (i as f64, 2.0 * i as f64 + 1.0)).collect();
        assert!(close(linear_fit_slope(&line).unwrap(), 2.0));
        assert!(close(
            linear_fit_slope(&[(0.0, 1.0), (1.0, 2.0), (2.0, 1.0)]).unwrap(),
            0.0
        ));
        assert_eq!(linear_fit_slope(&[(1.0, 1.0), (1.0, 5.0)]), None);
        assert_eq!(linear_fit_slope(&[(1.0, 1.0)]), None);
    }
}
