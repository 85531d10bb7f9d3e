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
/// the 2.5% and 97.5% quantiles of their medians. `None` for an empty sample, or when a
/// resample holds only NaNs.
///
/// A resample is kept as counts per rank of the sorted sample, and its median read off the
/// running count: linear per resample instead of a sort, and the same order statistics, so
/// the same bits as sorting each resample ([`median`]).
pub fn bootstrap_median_ci(values: &[f64], resamples: usize, seed: u64) -> Option<(f64, f64)> {
    use rand_core::{Rng, SeedableRng};
    if values.is_empty() || resamples == 0 {
        return None;
    }
    let ranked = Ranked::new(values);
    let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(seed);
    let n = Modulus::new(values.len() as u64);
    let mut counts = vec![0u32; ranked.sorted.len()];
    let mut medians = Vec::with_capacity(resamples);
    for _ in 0..resamples {
        counts.fill(0);
        let mut kept = 0;
        for _ in 0..values.len() {
            // Modulo bias is below n / 2^64: nothing at report sizes.
            let rank = ranked.rank[n.of(rng.next_u64()) as usize];
            if rank != Ranked::NAN {
                counts[rank as usize] += 1;
                kept += 1;
            }
        }
        medians.push(ranked.median(&counts, kept)?);
    }
    Some((quantile(&medians, 0.025)?, quantile(&medians, 0.975)?))
}

/// `a % d` for a fixed `d` by multiplications (Lemire, Kaser and Kurz, "Faster remainder by
/// direct computation", 2019): with `m = ceil(2^128 / d)`, the remainder is the high 64 bits of
/// `(m a mod 2^128) d`, exact for every 64-bit `a`. A division costs several times more, and the
/// bootstrap takes one remainder per value drawn.
#[derive(Debug, Clone, Copy)]
struct Modulus {
    d: u64,
    /// `ceil(2^128 / d)`; 0 for `d = 1`, where it does not fit and every remainder is 0.
    m: u128,
}

impl Modulus {
    /// `d` at least 1.
    fn new(d: u64) -> Self {
        let m = if d == 1 {
            0
        } else {
            u128::MAX / u128::from(d) + 1
        };
        Modulus { d, m }
    }

    fn of(self, a: u64) -> u64 {
        let low = self.m.wrapping_mul(u128::from(a));
        let d = u128::from(self.d);
        let carry = ((low as u64 as u128) * d) >> 64;
        (((low >> 64) * d + carry) >> 64) as u64
    }
}

/// A sample's non-NaN values sorted, and each value's position among them.
struct Ranked {
    sorted: Vec<f64>,
    /// Per input value, its index in `sorted`, or [`Ranked::NAN`].
    rank: Vec<u32>,
}

impl Ranked {
    const NAN: u32 = u32::MAX;

    fn new(values: &[f64]) -> Self {
        let mut order: Vec<u32> = (0..values.len() as u32)
            .filter(|&i| !values[i as usize].is_nan())
            .collect();
        order.sort_by(|&a, &b| values[a as usize].total_cmp(&values[b as usize]));
        let mut rank = vec![Self::NAN; values.len()];
        for (r, &i) in order.iter().enumerate() {
            rank[i as usize] = r as u32;
        }
        let sorted = order.iter().map(|&i| values[i as usize]).collect();
        Ranked { sorted, rank }
    }

    /// The type-7 median of the resample that holds `counts[r]` copies of `sorted[r]`,
    /// `kept` values in all; `None` when `kept` is 0.
    fn median(&self, counts: &[u32], kept: usize) -> Option<f64> {
        if kept == 0 {
            return None;
        }
        let h = 0.5 * (kept - 1) as f64;
        let lo = h.floor() as usize;
        let hi = (lo + 1).min(kept - 1);
        let (mut x_lo, mut seen) = (None, 0usize);
        for (r, &c) in counts.iter().enumerate() {
            seen += c as usize;
            if x_lo.is_none() && seen > lo {
                x_lo = Some(self.sorted[r]);
            }
            if seen > hi {
                let (a, b) = (x_lo?, self.sorted[r]);
                return Some(a + (h - lo as f64) * (b - a));
            }
        }
        None
    }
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

    /// The bootstrap as defined: every resample sorted ([`median`]).
    fn bootstrap_by_sorting(values: &[f64], resamples: usize, seed: u64) -> Option<(f64, f64)> {
        use rand_core::{Rng, SeedableRng};
        let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(seed);
        let n = values.len() as u64;
        let mut medians = Vec::new();
        for _ in 0..resamples {
            let sample: Vec<f64> = (0..values.len())
                .map(|_| values[(rng.next_u64() % n) as usize])
                .collect();
            medians.push(median(&sample)?);
        }
        Some((quantile(&medians, 0.025)?, quantile(&medians, 0.975)?))
    }

    #[test]
    fn the_modulus_by_multiplication_equals_the_remainder() {
        let mut x = 0x2545_f491_4f6c_dd1d_u64;
        for d in [
            1,
            2,
            3,
            7,
            10,
            64,
            1000,
            1023,
            4097,
            u32::MAX as u64,
            u64::MAX / 3,
            u64::MAX,
        ] {
            let m = Modulus::new(d);
            for a in [0, 1, d - 1, d, d.wrapping_add(1), u64::MAX, u64::MAX - 1] {
                assert_eq!(m.of(a), a % d, "{a} % {d}");
            }
            for _ in 0..10_000 {
                x ^= x << 13;
                x ^= x >> 7;
                x ^= x << 17;
                assert_eq!(m.of(x), x % d, "{x} % {d}");
            }
        }
    }

    #[test]
    fn the_bootstrap_equals_sorting_every_resample() {
        let mut x = 0x9e37_79b9_7f4a_7c15_u64;
        let mut next = move || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            x
        };
        for len in [1, 2, 3, 10, 101, 1000] {
            // Continuous values, heavy ties, signed zeros and a few NaNs.
            let samples: [Vec<f64>; 3] = [
                (0..len)
                    .map(|_| (next() % 1_000_000) as f64 / 7.0)
                    .collect(),
                (0..len).map(|_| (next() % 4) as f64).collect(),
                (0..len)
                    .map(|i| match next() % 5 {
                        0 if i > 0 => f64::NAN,
                        1 => -0.0,
                        2 => 0.0,
                        _ => (next() % 100) as f64 - 50.0,
                    })
                    .collect(),
            ];
            for values in &samples {
                for seed in [1, 7] {
                    let fast = bootstrap_median_ci(values, 200, seed);
                    let plain = bootstrap_by_sorting(values, 200, seed);
                    let bits = |c: Option<(f64, f64)>| c.map(|(a, b)| (a.to_bits(), b.to_bits()));
                    assert_eq!(bits(fast), bits(plain), "len {len} seed {seed}");
                }
            }
        }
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
