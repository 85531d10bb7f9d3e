//! `query_box`: a box plot of query time per planner over every run of the sweep, log y. Box:
//! first to third quartile (type 7) with the median as a bar; whiskers (Tukey): the most extreme
//! runs within 1.5 IQR of the box; runs beyond them are drawn as dots.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::render::{Chart, DrawResult, planner_colour, text};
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
            (lo / 2.0, hi * 2.0)
        } else {
            (1e-3, 1.0)
        }
    }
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
        let mut chart = ChartBuilder::on(root)
            .caption(
                "Query time per planner, all runs (box: IQR, whiskers: 1.5 IQR)",
                text(22),
            )
            .margin(12)
            .x_label_area_size(48)
            .y_label_area_size(78)
            .build_cartesian_2d(-0.5..(n as f64 - 0.5), (y0..y1).log_scale())?;
        chart
            .configure_mesh()
            .x_labels(n)
            .x_label_formatter(&label)
            .disable_x_mesh()
            .y_label_formatter(&|v| super::lines::fmt_num(*v))
            .y_desc("query time (ms, log scale)")
            .x_desc("planner")
            .label_style(text(15))
            .axis_desc_style(text(17))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()?;
        for (k, b) in self.0.iter().enumerate() {
            let (Some((q1, q3)), Some(med)) = (stats::quartiles(&b.times), stats::median(&b.times))
            else {
                continue;
            };
            let x = k as f64;
            let (lo, hi) = whiskers(&b.times, q1, q3);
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
}
