//! Every chart of a sweep, one chart per file, each as `plots/<name>.svg` and `.png`:
//!
//! - `fig14_runtime`: total time against obstacle count, one line per planner with its IQR band,
//!   and beside it prepare (solid) and query (dashed) apart; log y (the paper's Fig. 14);
//! - `optimality`: length ratio to the exact optimum, median (solid) and p95 (dashed);
//! - `success`: success rate on solvable queries with its Wilson 95% band;
//! - `handled`: obstacle regions dealt with against obstacles in the map (the Fig. 15 claim),
//!   with the diagonal "every obstacle" for reference;
//! - `quality`: median mean clearance and median total turning of successful paths;
//! - `profile`: the performance profile (share of decided queries within tau of the optimum);
//! - `query_box`: box plot of query time per planner over all runs (log y);
//! - `progress` (only for a run with `progress.csv`): anytime planners' best cost / optimal
//!   against time ([`progress`]).
//!
//! - `maps/<map>`: a MovingAI (or imported) map's `.scen` buckets against median and worst
//!   ratio, success and median time ([`buckets`]).
//!
//! Decisions: a sweep of several families gets a panel per family in each obstacle-count chart
//! (small multiples, [`grid`]), never one line pooling them; scenarios outside the generated
//! families (MovingAI, imported maps) stay off the obstacle-count axis; times are medians over
//! all runs of a count (failures included); ratios are over successful runs only.

pub mod boxplot;
pub mod buckets;
pub mod grid;
pub mod hover;
pub mod lines;
pub mod markers;
pub mod progress;
mod quality;
pub mod render;
pub mod ticks;

use std::path::{Path, PathBuf};

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::error::ReportError;
use crate::record::RunRecord;
use crate::summary::{SummaryRow, TimeStats};
use grid::per_family;
pub use lines::{Panel, Series};
pub use render::{Chart, DrawResult, planner_colour, planner_marker, render};

/// A chart of one panel.
pub struct Single(pub Panel);

impl Chart for Single {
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
        self.0.draw(root, hover)
    }
}

/// A chart of two panels side by side.
pub struct Pair(pub Panel, pub Panel);

impl Chart for Pair {
    fn size(&self) -> (u32, u32) {
        (1500, 620)
    }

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
        let halves = root.split_evenly((1, 2));
        self.0.draw(&halves[0], hover)?;
        self.1.draw(&halves[1], hover)
    }
}

/// Draws every chart of `records` into `out_dir/plots/`; returns the files written (SVG and PNG
/// of each chart). Charts without data (no records) are still drawn, empty, so the report always
/// has the same files. The obstacle-count charts draw the scenarios of generated families only,
/// a panel per family when there are several ([`grid::family_rows`]); they are left out when
/// every record is of another scenario (a MovingAI or imported map), which gets its per-map,
/// per-bucket chart instead ([`buckets`]).
pub fn draw_all(records: &[RunRecord], out_dir: &Path) -> Result<Vec<PathBuf>, ReportError> {
    let dir = out_dir.join("plots");
    let planners = planner_names(records);
    // Most runs are all of generated families: borrow them rather than copy every record.
    let generated: std::borrow::Cow<'_, [RunRecord]> =
        if records.iter().all(|r| crate::maps::generated(&r.family)) {
            std::borrow::Cow::Borrowed(records)
        } else {
            records
                .iter()
                .filter(|r| crate::maps::generated(&r.family))
                .cloned()
                .collect()
        };
    let mut files = Vec::new();
    if !generated.is_empty() || records.is_empty() {
        files.extend(count_charts(&generated, &planners, &dir)?);
    }
    if let Some(panel) = profile_panel(records, &planners) {
        files.extend(render(&Single(panel), &dir.join("profile"))?);
    }
    let boxes = boxplot::QueryBoxes::new(records, &planners);
    files.extend(render(&boxes, &dir.join("query_box"))?);
    files.extend(buckets::draw(records, &planners, &dir)?);
    Ok(files)
}

/// The charts against the obstacle count of `records` (all of generated families) into `dir`.
fn count_charts(
    records: &[RunRecord],
    planners: &[String],
    dir: &Path,
) -> Result<Vec<PathBuf>, ReportError> {
    let groups = grid::family_rows(records);
    let mut files = Vec::new();
    let runtime = per_family(&groups, |rows| {
        let Pair(total, parts) = runtime_chart(rows, planners);
        vec![total, parts]
    });
    files.extend(render(&runtime, &dir.join("fig14_runtime"))?);
    let optimality = per_family(&groups, |rows| vec![optimality_panel(rows, planners)]);
    files.extend(render(&optimality, &dir.join("optimality"))?);
    let success = per_family(&groups, |rows| vec![success_panel(rows, planners)]);
    files.extend(render(&success, &dir.join("success"))?);
    let handled = per_family(&groups, |rows| vec![handled_panel(rows, planners)]);
    files.extend(render(&handled, &dir.join("handled"))?);
    let quality = per_family(&groups, |rows| {
        let Pair(clearance, turning) = quality::quality_chart(rows, planners);
        vec![clearance, turning]
    });
    files.extend(render(&quality, &dir.join("quality"))?);
    Ok(files)
}

/// The planner names of `records`, sorted.
pub fn planner_names(records: &[RunRecord]) -> Vec<String> {
    let mut names: Vec<String> = records.iter().map(|r| r.planner.clone()).collect();
    names.sort();
    names.dedup();
    names
}

/// What a series of [`series_of`] plots: the legend suffix after the planner, the statistic and
/// unit of its hover text, and whether it is drawn dashed.
pub(super) struct Stat<'a> {
    pub(super) label: &'a str,
    pub(super) what: &'a str,
    pub(super) unit: &'a str,
    pub(super) dashed: bool,
}

/// One series per planner from `rows`: `value` gives the point, `n` the runs it rests on,
/// `band` the band.
pub(super) fn series_of(
    rows: &[SummaryRow],
    planners: &[String],
    stat: Stat,
    value: impl Fn(&SummaryRow) -> Option<f64>,
    n: impl Fn(&SummaryRow) -> u64,
    band: impl Fn(&SummaryRow) -> Option<(f64, f64)>,
) -> Vec<Series> {
    let mut out = Vec::new();
    for (k, p) in planners.iter().enumerate() {
        let mine: Vec<&SummaryRow> = rows.iter().filter(|r| &r.planner == p).collect();
        let (points, samples): (Vec<(f64, f64)>, Vec<u64>) = mine
            .iter()
            .filter_map(|r| Some(((r.obstacles as f64, value(r)?), n(r))))
            .unzip();
        let band: Vec<(f64, f64, f64)> = mine
            .iter()
            .filter_map(|r| band(r).map(|(lo, hi)| (r.obstacles as f64, lo, hi)))
            .collect();
        let name = if stat.label.is_empty() {
            p.clone()
        } else {
            format!("{p} {}", stat.label)
        };
        out.push(Series {
            name,
            colour: planner_colour(p, k),
            points,
            samples,
            what: stat.what.into(),
            unit: stat.unit.into(),
            band,
            dashed: stat.dashed,
            marker: Some(planner_marker(p)),
            x_text: "{} obstacles".into(),
            marker_every: 1,
        });
    }
    out
}

fn iqr_band(t: &TimeStats) -> Option<(f64, f64)> {
    Some((t.q1?, t.q3?))
}

const X_LABEL: &str = "number of obstacles";

fn runtime_chart(rows: &[SummaryRow], planners: &[String]) -> Pair {
    let stat = |label, what, dashed| Stat {
        label,
        what,
        unit: " ms",
        dashed,
    };
    let total = series_of(
        rows,
        planners,
        stat("", "median total time", false),
        |r| r.total.median,
        |r| r.runs,
        |r| iqr_band(&r.total),
    );
    let mut parts = series_of(
        rows,
        planners,
        stat("prepare", "median prepare time", false),
        |r| r.prepare.median,
        |r| r.runs,
        |_| None,
    );
    parts.extend(series_of(
        rows,
        planners,
        stat("query", "median query time", true),
        |r| r.query.median,
        |r| r.runs,
        |_| None,
    ));
    let panel = |title: &str, series| Panel {
        title: title.to_string(),
        x_label: X_LABEL.into(),
        y_label: "time (ms, log scale)".into(),
        count_x: true,
        log_y: true,
        y_range: None,
        dodge: false,
        series,
    };
    Pair(
        panel("Total time (median, IQR band)", total),
        panel("Prepare (solid) and query (dashed), median", parts),
    )
}

fn optimality_panel(rows: &[SummaryRow], planners: &[String]) -> Panel {
    let stat = |label, what, dashed| Stat {
        label,
        what,
        unit: "",
        dashed,
    };
    let mut series = series_of(
        rows,
        planners,
        stat("median", "median length ratio", false),
        |r| r.ratio_median,
        |r| r.ratio_count,
        |_| None,
    );
    series.extend(series_of(
        rows,
        planners,
        stat("p95", "95th percentile length ratio", true),
        |r| r.ratio_p95,
        |r| r.ratio_count,
        |_| None,
    ));
    Panel {
        title: "Length ratio to the exact optimum (successful runs)".into(),
        x_label: X_LABEL.into(),
        y_label: "path length / optimal length".into(),
        count_x: true,
        log_y: false,
        y_range: None,
        dodge: true,
        series,
    }
}

/// The performance profile ([`crate::paired::profile`]): per planner, the share of decided
/// queries solved within ratio tau of the optimum, tau from 1 to the largest ratio seen (at most
/// 3); failures are never within, so a curve ends below 1 by its failure share. Each legend
/// entry and each marker's hover text gives the queries its curve rests on; the markers are
/// hollow when that is under ten, as in every chart.
fn profile_panel(records: &[RunRecord], planners: &[String]) -> Option<Panel> {
    let worst = records
        .iter()
        .filter(|r| r.status == crate::record::Status::Ok)
        .filter_map(|r| r.ratio)
        .filter(|x| x.is_finite())
        .fold(1.0f64, f64::max);
    let top = worst.clamp(1.05, 3.0);
    let taus: Vec<f64> = (0..=200)
        .map(|k| 1.0 + (top - 1.0) * k as f64 / 200.0)
        .collect();
    let mut series = Vec::new();
    for (k, p) in planners.iter().enumerate() {
        let Some(points) = crate::paired::profile(records, p, &taus) else {
            continue;
        };
        let decided = records
            .iter()
            .filter(|r| &r.planner == p && r.optimal.is_some_and(|o| o > 0.0))
            .count();
        series.push(Series {
            name: format!("{p} (n = {decided})"),
            colour: planner_colour(p, k),
            samples: vec![decided as u64; points.len()],
            points,
            what: "share within tau".into(),
            unit: String::new(),
            band: Vec::new(),
            dashed: false,
            marker: Some(planner_marker(p)),
            x_text: "tau {}".into(),
            marker_every: PROFILE_MARK_EVERY,
        });
    }
    (!series.is_empty()).then(|| Panel {
        title: "Performance profile: share of decided queries within tau of the optimum".into(),
        x_label: "tau (path length / exact optimum)".into(),
        y_label: "share of queries (failures never within)".into(),
        count_x: false,
        log_y: false,
        y_range: Some((0.0, 1.05)),
        dodge: true,
        series,
    })
}

/// The profile's curves have a marker (with its hover text) every this many of their 201
/// points, so they read like the other charts without a marker crowding every step.
const PROFILE_MARK_EVERY: usize = 20;

fn success_panel(rows: &[SummaryRow], planners: &[String]) -> Panel {
    let stat = Stat {
        label: "",
        what: "success rate",
        unit: "",
        dashed: false,
    };
    let series = series_of(
        rows,
        planners,
        stat,
        |r| r.success_rate,
        |r| r.solvable,
        |r| r.success_rate.map(|_| r.success_ci),
    );
    Panel {
        title: "Success rate on solvable queries (Wilson 95% band)".into(),
        x_label: X_LABEL.into(),
        y_label: "success rate".into(),
        count_x: true,
        log_y: false,
        y_range: Some((0.0, 1.05)),
        dodge: true,
        series,
    }
}

fn handled_panel(rows: &[SummaryRow], planners: &[String]) -> Panel {
    let stat = Stat {
        label: "",
        what: "mean regions handled",
        unit: "",
        dashed: false,
    };
    // Planners that never count regions (all zero) would only clutter the baseline.
    let mut series: Vec<Series> = series_of(
        rows,
        planners,
        stat,
        |r| r.handled_mean,
        |r| r.runs,
        |_| None,
    )
    .into_iter()
    .filter(|s| s.points.iter().any(|p| p.1 > 0.0))
    .collect();
    let mut counts: Vec<f64> = rows.iter().map(|r| r.obstacles as f64).collect();
    counts.sort_by(f64::total_cmp);
    counts.dedup();
    series.push(Series {
        name: "every obstacle (y = x)".into(),
        colour: RGBColor(150, 150, 150),
        points: counts.iter().map(|c| (*c, *c)).collect(),
        samples: Vec::new(),
        what: String::new(),
        unit: String::new(),
        band: Vec::new(),
        dashed: true,
        marker: None,
        x_text: "{} obstacles".into(),
        marker_every: 1,
    });
    Panel {
        title: "Obstacle regions dealt with (mean over runs; paper Fig. 15)".into(),
        x_label: "obstacles in the map".into(),
        y_label: "obstacle regions handled".into(),
        count_x: true,
        log_y: false,
        y_range: None,
        dodge: false,
        series,
    }
}
