//! `query_box`: a box plot of query time per planner over every run of the sweep, log y. The
//! statistics are taken on log10 of the times, the scale they are drawn on: box: first to third
//! quartile (type 7) with the median as a bar; whiskers (Tukey): the most extreme runs within
//! 1.5 IQR of the box; runs beyond them are drawn as dots. Each box has a hover text with its n.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::hover;
use super::render::{Chart, DrawResult, planner_colour, text};
use super::ticks::{self, AxisFormat};
use crate::record::RunRecord;
use crate::stats;

/// One planner's box.
#[derive(Debug, Clone)]
pub struct QueryBox {
    /// Planner name.
    pub planner: String,
    /// Box colour.
    pub colour: RGBColor,
    /// Query times (ms, positive: zero is clamped to 1 ns), sorted.
    pub times: Vec<f64>,
}

/// The chart: one box per planner.
#[derive(Debug, Clone)]
pub struct QueryBoxes(pub Vec<QueryBox>);

impl QueryBoxes {
    /// Boxes of the query time of `records`, one per planner of `planners` (in that order).
    pub fn new(records: &[RunRecord], planners: &[String]) -> Self {
        let boxes = planners
            .iter()
            .enumerate()
            .map(|(k, p)| {
                let mut times: Vec<f64> = records
                    .iter()
                    .filter(|r| &r.planner == p)
                    .map(|r| (r.query_ns.max(1)) as f64 / 1e6)
                    .collect();
                times.sort_by(f64::total_cmp);
                QueryBox {
                    planner: p.clone(),
                    colour: planner_colour(p, k),
                    times,
                }
            })
            .collect();
        QueryBoxes(boxes)
    }

    fn y_range(&self) -> (f64, f64) {
        let all = self.0.iter().flat_map(|b| b.times.iter().copied());
        let (lo, hi) = all.fold((f64::INFINITY, 0.0f64), |(a, b), t| (a.min(t), b.max(t)));
        if lo.is_finite() {
            ticks::log_range(lo, hi)
        } else {
            (1e-3, 1.0)
        }
    }
}

/// The box of a sorted positive sample, computed on log10 of the values and returned in the
/// values' unit: `(whisker_lo, q1, median, q3, whisker_hi)`; `None` for an empty sample.
pub fn log_box(sorted: &[f64]) -> Option<(f64, f64, f64, f64, f64)> {
    let logs: Vec<f64> = sorted.iter().map(|t| t.log10()).collect();
    let (q1, q3) = stats::quartiles(&logs)?;
    let med = stats::median(&logs)?;
    let (lo, hi) = whiskers(&logs, q1, q3);
    let back = |v: f64| 10f64.powf(v);
    Some((back(lo), back(q1), back(med), back(q3), back(hi)))
}

/// Tukey whiskers of a sorted sample with quartiles `q1`, `q3`.
fn whiskers(sorted: &[f64], q1: f64, q3: f64) -> (f64, f64) {
    let reach = 1.5 * (q3 - q1);
    let lo = sorted
        .iter()
        .copied()
        .find(|t| *t >= q1 - reach)
        .unwrap_or(q1);
    let hi = sorted
        .iter()
        .rev()
        .copied()
        .find(|t| *t <= q3 + reach)
        .unwrap_or(q3);
    (lo.min(q1), hi.max(q3))
}

impl Chart for QueryBoxes {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        self.draw_hover(root, false)
    }

    fn draw_hover<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        hover: bool,
    ) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let n = self.0.len().max(1);
        let (y0, y1) = self.y_range();
        let names: Vec<String> = self
            .0
            .iter()
            .map(|b| format!("{} (n={})", b.planner, b.times.len()))
            .collect();
        let label = move |v: &f64| {
            let k = v.round();
            let ok = (v - k).abs() < 1e-6 && k >= 0.0 && (k as usize) < names.len();
            if ok {
                names[k as usize].clone()
            } else {
                String::new()
            }
        };
        let y_axis = ticks::log(y0..y1);
        let y_format = AxisFormat::of(y_axis.ticks());
        let x_ticks: Vec<f64> = (0..self.0.len()).map(|k| k as f64).collect();
        let x_axis = ticks::linear(-0.5..(n as f64 - 0.5), x_ticks);
        let mut chart = ChartBuilder::on(root)
            .caption(
                "Query time per planner, all runs (box: IQR, whiskers: 1.5 IQR, on log10 of the time)",
                text(22),
            )
            .margin(12)
            .x_label_area_size(48)
            .y_label_area_size(78)
            .build_cartesian_2d(x_axis, y_axis)?;
        chart
            .configure_mesh()
            .x_label_formatter(&label)
            .disable_x_mesh()
            .y_label_formatter(&|v| y_format.label(*v))
            .y_desc("query time (ms, log scale)")
            .x_desc("planner")
            .label_style(text(15))
            .axis_desc_style(text(17))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()?;
        for (k, b) in self.0.iter().enumerate() {
            let Some((lo, q1, med, q3, hi)) = log_box(&b.times) else {
                continue;
            };
            let x = k as f64;
            let title = format!(
                "{}: median query time {} ms, IQR {} to {} ms, n = {}",
                b.planner,
                super::lines::fmt_sig(med),
                super::lines::fmt_sig(q1),
                super::lines::fmt_sig(q3),
                b.times.len()
            );
            if hover {
                hover::open(chart.plotting_area(), (x, med), &title)?;
            }
            let style = b.colour.stroke_width(2);
            chart.draw_series([
                Rectangle::new([(x - 0.3, q1), (x + 0.3, q3)], b.colour.mix(0.25).filled()),
                Rectangle::new([(x - 0.3, q1), (x + 0.3, q3)], style),
            ])?;
            chart.draw_series([
                PathElement::new(
                    vec![(x - 0.3, med), (x + 0.3, med)],
                    b.colour.stroke_width(3),
                ),
                PathElement::new(vec![(x, q3), (x, hi)], style),
                PathElement::new(vec![(x, q1), (x, lo)], style),
                PathElement::new(vec![(x - 0.12, hi), (x + 0.12, hi)], style),
                PathElement::new(vec![(x - 0.12, lo), (x + 0.12, lo)], style),
            ])?;
            if hover {
                hover::close(chart.plotting_area(), (x, med))?;
            }
            let outliers = b.times.iter().filter(|t| **t < lo || **t > hi);
            chart.draw_series(outliers.map(|t| Circle::new((x, *t), 2, b.colour.filled())))?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn whiskers_stop_at_the_last_run_within_reach() {
        let v = [1.0, 2.0, 3.0, 4.0, 100.0];
        let (q1, q3) = stats::quartiles(&v).unwrap();
        assert_eq!((q1, q3), (2.0, 4.0));
        assert_eq!(whiskers(&v, q1, q3), (1.0, 4.0));
    }

    #[test]
    fn the_box_is_computed_on_the_log_scale_it_is_drawn_on() {
        // Linear quartiles of these are 0.1 and 10 (reach 14.85: the 1000 would be an outlier
        // and the whisker would stop at 10); in log10 they are -1 and 1 (reach 3), so the
        // whiskers end at 0.001 and 1000.
        let v = [0.001, 0.1, 1.0, 10.0, 1000.0];
        let (lo, q1, med, q3, hi) = log_box(&v).unwrap();
        let close = |a: f64, b: f64| (a / b - 1.0).abs() < 1e-9;
        assert!(close(q1, 0.1) && close(med, 1.0) && close(q3, 10.0));
        assert!(close(lo, 0.001) && close(hi, 1000.0), "{lo} {hi}");
    }
}
