//! `maps/<map>`: one chart per map of no generated family whose queries have `.scen` buckets
//! (MovingAI), two panels to a row: the bucket against the median (solid) and worst (dashed) length ratio, the
//! success rate with its Wilson band, and the median time (log y), one line per planner, in the
//! planner's colour and marker ([`crate::maps::bucket_rows`] gives the numbers).

use std::path::{Path, PathBuf};

use super::grid::Grid;
use super::lines::{Panel, Series};
use super::render::{planner_colour, planner_marker, render};
use crate::error::ReportError;
use crate::maps::{BucketRow, bucket_rows};
use crate::record::RunRecord;

/// Draws each bucketed map's chart into `dir/maps/`; returns the files written (none without
/// such a map).
pub fn draw(
    records: &[RunRecord],
    planners: &[String],
    dir: &Path,
) -> Result<Vec<PathBuf>, ReportError> {
    let rows = bucket_rows(records);
    let mut maps: Vec<&str> = rows
        .iter()
        .filter(|r| r.bucket.is_some())
        .map(|r| r.map.as_str())
        .collect();
    maps.dedup();
    let mut files = Vec::new();
    for map in maps {
        let mine: Vec<&BucketRow> = rows
            .iter()
            .filter(|r| r.map == map && r.bucket.is_some())
            .collect();
        let stem = dir.join("maps").join(scenarios::files::file_stem(map));
        files.extend(render(
            &Grid::new(panels(map, &mine, planners), 2, 3),
            &stem,
        )?);
    }
    Ok(files)
}

/// What one series plots: legend suffix, hover statistic, unit, dashed.
struct Stat<'a>(&'a str, &'a str, &'a str, bool);

/// One series per planner of `rows`: `value` the point, `n` its sample, `band` the band.
fn series(
    rows: &[&BucketRow],
    planners: &[String],
    stat: Stat,
    value: impl Fn(&BucketRow) -> Option<f64>,
    n: impl Fn(&BucketRow) -> u64,
    band: impl Fn(&BucketRow) -> Option<(f64, f64)>,
) -> Vec<Series> {
    let Stat(label, what, unit, dashed) = stat;
    let mut out = Vec::new();
    for (k, p) in planners.iter().enumerate() {
        let mine: Vec<&&BucketRow> = rows.iter().filter(|r| &r.planner == p).collect();
        let x = |r: &BucketRow| f64::from(r.bucket.unwrap_or(0));
        let (points, samples) = mine
            .iter()
            .filter_map(|r| Some(((x(r), value(r)?), n(r))))
            .unzip();
        out.push(Series {
            name: format!("{p}{label}"),
            colour: planner_colour(p, k),
            points,
            samples,
            what: what.into(),
            unit: unit.into(),
            band: mine
                .iter()
                .filter_map(|r| band(r).map(|(lo, hi)| (x(r), lo, hi)))
                .collect(),
            dashed,
            marker: Some(planner_marker(p)),
            x_text: "bucket {}".into(),
            marker_every: 1,
        });
    }
    out
}

/// The three panels of `map`.
fn panels(map: &str, rows: &[&BucketRow], planners: &[String]) -> Vec<Panel> {
    let none = |_: &BucketRow| None;
    let mut ratio = series(
        rows,
        planners,
        Stat(" median", "median length ratio", "", false),
        |r| r.ratio_median,
        |r| r.ratio_count,
        none,
    );
    ratio.extend(series(
        rows,
        planners,
        Stat(" max", "largest length ratio", "", true),
        |r| r.ratio_max,
        |r| r.ratio_count,
        none,
    ));
    let success = series(
        rows,
        planners,
        Stat("", "success rate", "", false),
        |r| r.success_rate,
        |r| r.solvable,
        |r| r.success_rate.map(|_| r.success_ci),
    );
    let time = series(
        rows,
        planners,
        Stat("", "median time", " ms", false),
        |r| r.time_median,
        |r| r.runs,
        none,
    );
    let panel = |title: String, y_label: &str, log_y, y_range, series| Panel {
        title,
        x_label: ".scen bucket".into(),
        y_label: y_label.into(),
        count_x: true,
        log_y,
        y_range,
        dodge: true,
        series,
    };
    vec![
        panel(
            format!("{map}: length ratio per bucket (successes)"),
            "path length / exact optimum",
            false,
            None,
            ratio,
        ),
        panel(
            format!("{map}: success rate per bucket (Wilson 95%)"),
            "success rate",
            false,
            Some((0.0, 1.05)),
            success,
        ),
        panel(
            format!("{map}: median time per bucket"),
            "prepare + query (ms, log scale)",
            true,
            None,
            time,
        ),
    ]
}
