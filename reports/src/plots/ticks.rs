//! Axis ticks chosen here rather than by plotters, so every axis gets labels where the data are:
//! integer ticks on obstacle-count axes, round ticks on linear axes, and on log axes a range
//! snapped out to whole decades with a label at every decade (and at 2 and 5 when the range is
//! short). [`Ticked`] binds such ticks to a plotters coordinate; [`AxisFormat`] gives every label
//! of one axis the same notation.

use std::ops::Range;

use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint, Ranged};
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::{IntoLogRange, LogCoord};

/// A coordinate `inner` with its own bold ticks `ticks` and light grid lines `light`.
pub struct Ticked<R> {
    inner: R,
    ticks: Vec<f64>,
    light: Vec<f64>,
}

impl<R: Ranged<ValueType = f64>> Ticked<R> {
    /// Binds `ticks` (labelled) and `light` (grid lines only) to `inner`.
    pub fn new(inner: R, ticks: Vec<f64>, light: Vec<f64>) -> Self {
        Ticked {
            inner,
            ticks,
            light,
        }
    }

    /// The labelled ticks.
    pub fn ticks(&self) -> &[f64] {
        &self.ticks
    }
}

/// A linear axis over `range` with `ticks`.
pub fn linear(range: Range<f64>, ticks: Vec<f64>) -> Ticked<RangedCoordf64> {
    Ticked::new(range.into(), ticks, Vec::new())
}

/// A log axis over `range` (both ends positive) with [`log_ticks`] and light lines at 2 to 9
/// times each decade.
pub fn log(range: Range<f64>) -> Ticked<LogCoord<f64>> {
    let ticks = log_ticks(range.start, range.end);
    let light = log_light(range.start, range.end);
    Ticked::new(LogCoord::from(range.log_scale()), ticks, light)
}

impl<R: Ranged<ValueType = f64>> Ranged for Ticked<R> {
    type ValueType = f64;
    type FormatOption = DefaultFormatting;

    fn range(&self) -> Range<f64> {
        self.inner.range()
    }

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        self.inner.map(value, limit)
    }

    fn key_points<H: KeyPointHint>(&self, hint: H) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            self.light.clone()
        } else {
            self.ticks.clone()
        }
    }

    fn axis_pixel_range(&self, limit: (i32, i32)) -> Range<i32> {
        self.inner.axis_pixel_range(limit)
    }
}

/// The step of at most `max` (at least 2) round ticks over `lo..hi`: 1, 2 or 5 times a power of
/// ten, no smaller than `min_step`.
fn step(lo: f64, hi: f64, max: usize, min_step: f64) -> f64 {
    let span = (hi - lo).max(1e-12);
    let rough = span / (max.max(2) - 1) as f64;
    let decade = 10f64.powf(rough.log10().floor());
    let nice = [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * decade)
        .find(|s| span / s <= (max - 1) as f64 + 1e-9)
        .unwrap_or(10.0 * decade);
    nice.max(min_step)
}

/// The multiples of `step` within `lo..=hi`.
fn multiples(lo: f64, hi: f64, step: f64) -> Vec<f64> {
    let first = (lo / step - 1e-9).ceil() as i64;
    let last = (hi / step + 1e-9).floor() as i64;
    (first..=last).map(|k| k as f64 * step).collect()
}

/// At most `max` round ticks over `lo..hi` (1, 2 or 5 times a power of ten apart).
pub fn round_ticks(lo: f64, hi: f64, max: usize) -> Vec<f64> {
    multiples(lo, hi, step(lo, hi, max, 0.0))
}

/// At most `max` integer ticks over `lo..hi` (counts: never a fractional tick).
pub fn integer_ticks(lo: f64, hi: f64, max: usize) -> Vec<f64> {
    multiples(lo, hi, step(lo, hi, max, 1.0))
}

/// The largest 1, 2 or 5 times a power of ten at most `v` (positive).
fn round_down(v: f64) -> f64 {
    let decade = 10f64.powf(v.log10().floor());
    [5.0, 2.0, 1.0]
        .iter()
        .map(|m| m * decade)
        .find(|r| *r <= v * (1.0 + 1e-9))
        .unwrap_or(decade)
}

/// The smallest 1, 2 or 5 times a power of ten at least `v` (positive).
fn round_up(v: f64) -> f64 {
    let decade = 10f64.powf(v.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * decade)
        .find(|r| *r >= v * (1.0 - 1e-9))
        .unwrap_or(10.0 * decade)
}

/// `lo..hi` (positive, `lo <= hi`) widened by a fifth at each end and out to round values (1, 2
/// or 5 times a power of ten), which [`log_ticks`] labels: the smallest and the largest value
/// always have a label beyond them.
pub fn log_range(lo: f64, hi: f64) -> (f64, f64) {
    (round_down(lo / 1.25), round_up(hi * 1.25))
}

/// The labelled ticks of a log axis over `lo..hi`: both ends, every decade, and 2 and 5 times
/// each decade when the range spans at most two decades.
pub fn log_ticks(lo: f64, hi: f64) -> Vec<f64> {
    let decades = (hi / lo).log10();
    let factors: &[f64] = if decades <= 2.0 + 1e-9 {
        &[1.0, 2.0, 5.0]
    } else {
        &[1.0]
    };
    let mut out = per_decade(lo, hi, factors);
    out.extend([lo, hi]);
    out.sort_by(f64::total_cmp);
    out.dedup_by(|a, b| (*a / *b - 1.0).abs() < 1e-9);
    out
}

fn log_light(lo: f64, hi: f64) -> Vec<f64> {
    per_decade(lo, hi, &[2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0])
}

/// `factors` times each power of ten, within `lo..=hi`.
fn per_decade(lo: f64, hi: f64, factors: &[f64]) -> Vec<f64> {
    let (first, last) = (lo.log10().floor() as i32, hi.log10().ceil() as i32);
    let mut out = Vec::new();
    for e in first..=last {
        for f in factors {
            let v = f * 10f64.powi(e);
            if v >= lo * (1.0 - 1e-9) && v <= hi * (1.0 + 1e-9) {
                out.push(v);
            }
        }
    }
    out
}

/// One notation for every label of an axis: scientific (`2e-4`) when any tick is below 0.001 or
/// at least 100000, plain decimals otherwise.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AxisFormat {
    /// `1e-4`, `2e-4`, `1e-3`.
    Scientific,
    /// `0.01`, `0.5`, `20`.
    Decimal,
}

impl AxisFormat {
    /// The notation that suits all of `ticks`.
    pub fn of(ticks: &[f64]) -> Self {
        let odd = |t: &f64| *t != 0.0 && !(1e-3..1e5).contains(&t.abs());
        if ticks.iter().any(odd) {
            AxisFormat::Scientific
        } else {
            AxisFormat::Decimal
        }
    }

    /// The label of `v` in this notation.
    pub fn label(self, v: f64) -> String {
        match self {
            _ if v == 0.0 => "0".into(),
            AxisFormat::Scientific => format!("{v:.0e}"),
            AxisFormat::Decimal => {
                let s = format!("{v:.6}");
                s.trim_end_matches('0').trim_end_matches('.').to_string()
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_short_count_axis_has_integer_ticks() {
        assert_eq!(integer_ticks(14.0, 16.0, 10), vec![14.0, 15.0, 16.0]);
        assert_eq!(integer_ticks(13.9, 14.1, 10), vec![14.0]);
        let wide = integer_ticks(2.15, 102.85, 10);
        assert!(wide.iter().all(|t| t.fract() == 0.0), "{wide:?}");
        assert!(wide.len() <= 10 && wide.len() >= 4, "{wide:?}");
    }

    #[test]
    fn round_ticks_stay_within_the_count() {
        let t = round_ticks(0.0, 1.05, 8);
        assert_eq!(t.first(), Some(&0.0));
        assert!(t.len() <= 8, "{t:?}");
    }

    #[test]
    fn a_log_axis_has_a_label_below_the_smallest_value() {
        let (lo, hi) = log_range(0.03, 150.0);
        assert_eq!((lo, hi), (0.02, 200.0));
        let ticks = log_ticks(lo, hi);
        let want = [0.02, 0.1, 1.0, 10.0, 100.0, 200.0];
        assert_eq!(ticks.len(), want.len(), "{ticks:?}");
        for (t, w) in ticks.iter().zip(want) {
            assert!((t / w - 1.0).abs() < 1e-9, "{ticks:?}");
        }
        let short = log_ticks(0.1, 10.0);
        assert_eq!(short.len(), 7, "{short:?}");
        assert_eq!(log_range(0.0009, 0.09), (0.0005, 0.2));
    }

    #[test]
    fn one_axis_uses_one_notation() {
        let f = AxisFormat::of(&[1e-4, 1e-3, 1e-2]);
        let labels: Vec<String> = [1e-4, 1e-3, 1e-2].iter().map(|v| f.label(*v)).collect();
        assert_eq!(labels, ["1e-4", "1e-3", "1e-2"]);
        let f = AxisFormat::of(&[0.01, 0.1, 1.0, 20.0]);
        let labels: Vec<String> = [0.01, 0.1, 1.0, 20.0].iter().map(|v| f.label(*v)).collect();
        assert_eq!(labels, ["0.01", "0.1", "1", "20"]);
    }
}
