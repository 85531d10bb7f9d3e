//! `progress`: the cost-over-time chart of anytime planners, like Planner Arena's progress
//! plots: per planner, the median and interquartile band of best cost / optimal against time,
//! over the runs that had a solution by then ([`crate::progress`]).

use crate::plots::{Panel, Series, planner_colour, planner_marker};
use crate::progress::{Progress, curve};
use crate::record::RunRecord;
use crate::stats::{median, quartiles};

/// Time points each curve is evaluated at.
const STEPS: usize = 60;

/// A run's curve: `(seconds, best cost / optimal)` at each improvement.
type Curve = Vec<(f64, f64)>;

/// The value of a step curve at time `t`: its last sample at or before `t`.
fn at(curve: &[(f64, f64)], t: f64) -> Option<f64> {
    curve.iter().take_while(|p| p.0 <= t).last().map(|p| p.1)
}

/// The panel, or `None` when no run has a curve.
pub fn progress_panel(
    records: &[RunRecord],
    progress: &Progress,
    planners: &[String],
) -> Option<Panel> {
    let mut series = Vec::new();
    let mut end: f64 = 0.0;
    let curves: Vec<(String, Vec<Curve>)> = planners
        .iter()
        .map(|p| {
            let mine: Vec<Curve> = records
                .iter()
                .filter(|r| &r.planner == p)
                .filter_map(|r| curve(r, progress))
                .filter(|c| !c.is_empty())
                .collect();
            for c in &mine {
                end = end.max(c.last().map_or(0.0, |p| p.0));
            }
            (p.clone(), mine)
        })
        .collect();
    if end <= 0.0 {
        return None;
    }
    for (k, (name, runs)) in curves.iter().enumerate() {
        if runs.is_empty() {
            continue;
        }
        let (mut points, mut band, mut samples) = (Vec::new(), Vec::new(), Vec::new());
        for step in 1..=STEPS {
            let t = end * step as f64 / STEPS as f64;
            let values: Vec<f64> = runs.iter().filter_map(|c| at(c, t)).collect();
            let (Some(m), Some((q1, q3))) = (median(&values), quartiles(&values)) else {
                continue;
            };
            points.push((t, m));
            band.push((t, q1, q3));
            samples.push(values.len() as u64);
        }
        // About ten markers a curve, each with its n as hover text.
        let marker_every = (points.len() / 10).max(1);
        series.push(Series {
            name: format!("{name} ({} runs)", runs.len()),
            x_text: "{} s".into(),
            marker_every,
            colour: planner_colour(name, k),
            points,
            samples,
            what: "median best cost / optimal".into(),
            unit: String::new(),
            band,
            dashed: false,
            marker: Some(planner_marker(name)),
        });
    }
    Some(Panel {
        title: "Best cost over time (median and IQR over the runs solved by then)".into(),
        x_label: "time since the query started (s)".into(),
        y_label: "best cost / optimal length".into(),
        count_x: false,
        log_y: false,
        y_range: None,
        dodge: false,
        series,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_step_curve_holds_its_last_value() {
        let c = [(0.1, 1.5), (0.5, 1.2)];
        assert_eq!(at(&c, 0.05), None);
        assert_eq!(at(&c, 0.3), Some(1.5));
        assert_eq!(at(&c, 0.9), Some(1.2));
    }
}
