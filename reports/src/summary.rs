//! `summary.csv`: one [`SummaryRow`] per family x obstacle count x planner.
//!
//! Decisions:
//! - A run is *solvable* unless its status is `unsolvable`; the success rate is `ok` runs over
//!   solvable runs, with its Wilson 95% interval ([`stats::wilson`]).
//! - Times (milliseconds) are computed over **all** runs of the group, failures included: the
//!   time to give up is a time the user waits. Total = prepare + query of the same run. The
//!   total is also split by outcome: `time_ok_*` over `ok` runs, `time_fail_*` over runs that
//!   neither succeeded nor were unsolvable, so a planner that gives up fast does not look fast.
//! - The `common_*` columns are over the common-success set ([`crate::paired::common_success`]):
//!   the queries every planner of the records solved, `common_n` of them in the group.
//! - Length ratios exist only for successful runs, so their columns end in
//!   `_over_successes` and `ratio_count` says how many there were (Planner Arena's warning: one
//!   success in a hundred gives a beautiful mean).
//! - Failure and invalid reasons are counted by kind ([`crate::failures::reason_kind`]: the
//!   text up to the first `:`, numbers and coordinates replaced), for the report's table;
//!   `reasons.csv` holds the counts, not `summary.csv`.
//! - Runs without an exact optimum (their `optimal_status` is recorded and neither `ok` nor
//!   `unsolvable`: the reference timed out, failed, was invalid, panicked or was skipped) are
//!   counted in `no_optimum`, by status in `no_optimum_by`; their ratio is empty.
//! - [`pooled`] gives the same rows with every family merged (family `all`): the curves of the
//!   plots and the paper's claims are over all families. [`summarise`] appends them when there
//!   is more than one family, so `summary.csv` holds both (never sum across its rows).

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

use crate::paired::{QueryKey, common_success};

#[cfg(test)]
use crate::record::OptimalStatus;
use crate::record::{RunRecord, Status};
use crate::stats;

/// Median, quartiles and mean of one time, in milliseconds; `None` for an empty group.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TimeStats {
    /// Median.
    pub median: Option<f64>,
    /// First quartile.
    pub q1: Option<f64>,
    /// Third quartile.
    pub q3: Option<f64>,
    /// Mean.
    pub mean: Option<f64>,
}

impl TimeStats {
    /// The statistics of `ms`.
    pub fn of(ms: &[f64]) -> Self {
        let q = stats::quartiles(ms);
        TimeStats {
            median: stats::median(ms),
            q1: q.map(|q| q.0),
            q3: q.map(|q| q.1),
            mean: stats::mean(ms),
        }
    }

    /// The interquartile range `q3 - q1`.
    pub fn iqr(&self) -> Option<f64> {
        Some(self.q3? - self.q1?)
    }
}

/// The statistics of one family x obstacle count x planner group.
#[derive(Debug, Clone, PartialEq)]
pub struct SummaryRow {
    /// Generator family (`all` in [`pooled`] rows).
    pub family: String,
    /// Number of obstacles.
    pub obstacles: usize,
    /// Planner name.
    pub planner: String,
    /// Runs in the group.
    pub runs: u64,
    /// Runs whose query the exact planner did not prove unsolvable.
    pub solvable: u64,
    /// Runs with status `ok`.
    pub successes: u64,
    /// `successes / solvable`; `None` without solvable runs.
    pub success_rate: Option<f64>,
    /// Wilson 95% interval of the success rate.
    pub success_ci: (f64, f64),
    /// Runs per status, in [`Status::ALL`] order.
    pub status_counts: [u64; 7],
    /// `failed` runs by reason.
    pub failed_reasons: BTreeMap<String, u64>,
    /// `invalid` runs by reason.
    pub invalid_reasons: BTreeMap<String, u64>,
    /// Prepare (environment modelling) time over all runs, ms.
    pub prepare: TimeStats,
    /// Query time over all runs, ms.
    pub query: TimeStats,
    /// Prepare + query time over all runs, ms.
    pub total: TimeStats,
    /// Number of successful runs with a length ratio.
    pub ratio_count: u64,
    /// Mean length ratio over successful runs.
    pub ratio_mean: Option<f64>,
    /// Median length ratio over successful runs.
    pub ratio_median: Option<f64>,
    /// 95th percentile length ratio over successful runs.
    pub ratio_p95: Option<f64>,
    /// Largest length ratio over successful runs.
    pub ratio_max: Option<f64>,
    /// Mean `obstacles_handled` over all runs.
    pub handled_mean: Option<f64>,
    /// Runs whose query the exact reference did not decide (no `optimal`, not unsolvable).
    pub no_optimum: u64,
    /// Those runs by `optimal_status` name.
    pub no_optimum_by: BTreeMap<String, u64>,
    /// Prepare + query time of the `ok` runs, ms.
    pub time_ok: TimeStats,
    /// Prepare + query time of the runs that failed (neither `ok` nor `unsolvable`), ms.
    pub time_fail: TimeStats,
    /// Runs of the group on the common-success set.
    pub common_n: u64,
    /// Mean length ratio over the common-success set.
    pub common_ratio_mean: Option<f64>,
    /// Median length ratio over the common-success set.
    pub common_ratio_median: Option<f64>,
    /// Prepare + query time over the common-success set, ms.
    pub common_time: TimeStats,
    /// Path quality of the successful runs, medians.
    pub quality: Quality,
    /// Seeded bootstrap 95% intervals of the group's medians.
    pub median_ci: MedianCi,
}

/// Seeded percentile-bootstrap 95% intervals ([`stats::bootstrap_median_ci`], the resamples and
/// seed of [`crate::paired`]) of a group's medians: how far a median could move on another
/// sample of the same size.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MedianCi {
    /// Of the median prepare + query time over all runs, ms.
    pub total: Option<(f64, f64)>,
    /// Of the median prepare + query time of the `ok` runs, ms.
    pub time_ok: Option<(f64, f64)>,
    /// Of the median length ratio over the successes.
    pub ratio: Option<(f64, f64)>,
}

impl MedianCi {
    /// The intervals of a group's `total`, `ok` (times of `ok` runs) and `ratios` samples.
    fn of(total: &[f64], ok: &[f64], ratios: &[f64]) -> MedianCi {
        use crate::paired::{BOOTSTRAP_RESAMPLES, BOOTSTRAP_SEED};
        let ci = |v: &[f64]| stats::bootstrap_median_ci(v, BOOTSTRAP_RESAMPLES, BOOTSTRAP_SEED);
        MedianCi {
            total: ci(total),
            time_ok: ci(ok),
            ratio: ci(ratios),
        }
    }
}

/// Medians of the path-quality columns over a group's successful runs.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Quality {
    /// Median least distance to the obstacles and the border.
    pub clearance_min: Option<f64>,
    /// Median of the paths' mean distance to the obstacles and the border.
    pub clearance_mean: Option<f64>,
    /// Median total turning, radians.
    pub turn_total_rad: Option<f64>,
    /// Median sharpest turn, radians.
    pub turn_max_rad: Option<f64>,
    /// Median waypoint count.
    pub waypoints: Option<f64>,
}

impl Quality {
    /// The medians over the `ok` runs of `runs`.
    fn of(runs: &[&RunRecord]) -> Quality {
        let ok: Vec<&&RunRecord> = runs.iter().filter(|r| r.status == Status::Ok).collect();
        let median = |f: &dyn Fn(&RunRecord) -> Option<f64>| {
            let v: Vec<f64> = ok
                .iter()
                .filter_map(|r| f(r))
                .filter(|x| x.is_finite())
                .collect();
            stats::median(&v)
        };
        Quality {
            clearance_min: median(&|r| r.clearance_min.or(r.clearance)),
            clearance_mean: median(&|r| r.clearance_mean),
            turn_total_rad: median(&|r| r.turn_total_rad.or(r.turning)),
            turn_max_rad: median(&|r| r.turn_max_rad),
            waypoints: median(&|r| Some(r.waypoints as f64)),
        }
    }
}

impl SummaryRow {
    /// The number of runs with `status`.
    pub fn count(&self, status: Status) -> u64 {
        let k = Status::ALL.iter().position(|s| *s == status).unwrap_or(0);
        self.status_counts[k]
    }
}

/// One row per family x obstacle count x planner, sorted by family, count, planner; when the
/// records hold more than one family, followed by the [`pooled`] rows (family `all`).
pub fn summarise(records: &[RunRecord]) -> Vec<SummaryRow> {
    let common = common_success(records);
    let mut rows = group_rows(records, &common, |r| r.family.clone());
    let first = records.first().map(|r| &r.family);
    if records.iter().any(|r| Some(&r.family) != first) {
        rows.extend(group_rows(records, &common, |_| "all".to_string()));
    }
    rows
}

/// One row per family x obstacle count x planner, without pooled rows; the common-success set
/// is taken over all of `records`.
pub fn by_family(records: &[RunRecord]) -> Vec<SummaryRow> {
    group_rows(records, &common_success(records), |r| r.family.clone())
}

/// One row per obstacle count x planner over every family (family `all`).
pub fn pooled(records: &[RunRecord]) -> Vec<SummaryRow> {
    group_rows(records, &common_success(records), |_| "all".to_string())
}

fn group_rows(
    records: &[RunRecord],
    common: &BTreeSet<QueryKey>,
    family: impl Fn(&RunRecord) -> String,
) -> Vec<SummaryRow> {
    let mut groups: BTreeMap<(String, usize, String), Vec<&RunRecord>> = BTreeMap::new();
    for r in records {
        let key = (family(r), r.obstacles, r.planner.clone());
        groups.entry(key).or_default().push(r);
    }
    groups
        .into_iter()
        .map(|((family, obstacles, planner), runs)| {
            let mut row = row(family, obstacles, planner, &runs);
            add_common(&mut row, &runs, common);
            row
        })
        .collect()
}

/// The common-success statistics of one group's `runs`.
fn add_common(row: &mut SummaryRow, runs: &[&RunRecord], common: &BTreeSet<QueryKey>) {
    let on_common: Vec<&&RunRecord> = runs
        .iter()
        .filter(|r| common.contains(&(r.scenario.clone(), r.query)))
        .collect();
    let ratios: Vec<f64> = on_common
        .iter()
        .filter_map(|r| r.ratio)
        .filter(|x| x.is_finite())
        .collect();
    let times: Vec<f64> = on_common
        .iter()
        .map(|r| ms(r.model_ns + r.query_ns))
        .collect();
    row.common_n = on_common.len() as u64;
    row.common_ratio_mean = stats::mean(&ratios);
    row.common_ratio_median = stats::median(&ratios);
    row.common_time = TimeStats::of(&times);
}

fn ms(ns: u64) -> f64 {
    ns as f64 / 1e6
}

fn reason_kind(reason: &str) -> String {
    let kind = crate::failures::reason_kind(reason.split(':').next().unwrap_or_default().trim());
    if kind.is_empty() {
        "unknown".into()
    } else {
        kind
    }
}

fn row(family: String, obstacles: usize, planner: String, runs: &[&RunRecord]) -> SummaryRow {
    let mut status_counts = [0u64; 7];
    let mut failed_reasons = BTreeMap::new();
    let mut invalid_reasons = BTreeMap::new();
    let mut no_optimum_by = BTreeMap::new();
    for r in runs {
        if let Some(s) = r.optimal_status.filter(|s| !s.decided()) {
            *no_optimum_by.entry(s.name().to_string()).or_insert(0) += 1;
        }
        let k = Status::ALL.iter().position(|s| *s == r.status).unwrap_or(0);
        status_counts[k] += 1;
        match r.status {
            Status::Failed => *failed_reasons.entry(reason_kind(&r.reason)).or_insert(0) += 1,
            Status::Invalid => *invalid_reasons.entry(reason_kind(&r.reason)).or_insert(0) += 1,
            _ => {}
        }
    }
    let n = runs.len() as u64;
    let successes = runs.iter().filter(|r| r.status == Status::Ok).count() as u64;
    let solvable = n - runs
        .iter()
        .filter(|r| r.status == Status::Unsolvable)
        .count() as u64;
    let prepare: Vec<f64> = runs.iter().map(|r| ms(r.model_ns)).collect();
    let query: Vec<f64> = runs.iter().map(|r| ms(r.query_ns)).collect();
    let total: Vec<f64> = runs.iter().map(|r| ms(r.model_ns + r.query_ns)).collect();
    let ratios: Vec<f64> = runs
        .iter()
        .filter(|r| r.status == Status::Ok)
        .filter_map(|r| r.ratio)
        .filter(|x| x.is_finite())
        .collect();
    let handled: Vec<f64> = runs.iter().map(|r| r.obstacles_handled as f64).collect();
    let outcome_times = |keep: fn(Status) -> bool| -> Vec<f64> {
        runs.iter()
            .zip(&total)
            .filter(|(r, _)| keep(r.status))
            .map(|(_, t)| *t)
            .collect()
    };
    let ok = outcome_times(|s| s == Status::Ok);
    let fail = outcome_times(|s| !matches!(s, Status::Ok | Status::Unsolvable));
    SummaryRow {
        family,
        obstacles,
        planner,
        runs: n,
        solvable,
        successes,
        success_rate: (solvable > 0).then(|| successes as f64 / solvable as f64),
        success_ci: stats::wilson(successes, solvable),
        status_counts,
        failed_reasons,
        invalid_reasons,
        prepare: TimeStats::of(&prepare),
        query: TimeStats::of(&query),
        total: TimeStats::of(&total),
        ratio_count: ratios.len() as u64,
        ratio_mean: stats::mean(&ratios),
        ratio_median: stats::median(&ratios),
        ratio_p95: stats::quantile(&ratios, 0.95),
        ratio_max: stats::max(&ratios),
        handled_mean: stats::mean(&handled),
        no_optimum: no_optimum_by.values().sum(),
        no_optimum_by,
        time_ok: TimeStats::of(&ok),
        time_fail: TimeStats::of(&fail),
        common_n: 0,
        common_ratio_mean: None,
        common_ratio_median: None,
        common_time: TimeStats::default(),
        quality: Quality::of(runs),
        median_ci: MedianCi::of(&total, &ok, &ratios),
    }
}

/// Writes `rows` as `summary.csv` to `path` in one atomic write
/// ([`scenarios::files::write_atomic`]), so a reader never sees half a file. Columns:
/// [`crate::summary_csv::HEADER`].
pub fn write_summary(rows: &[SummaryRow], path: &Path) -> std::io::Result<()> {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(crate::summary_csv::HEADER)?;
    for r in rows {
        w.write_record(crate::summary_csv::fields(r))?;
    }
    let bytes = w
        .into_inner()
        .map_err(|e| std::io::Error::other(e.to_string()))?;
    scenarios::files::write_atomic(path, &bytes)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::summary_csv::HEADER;
    use crate::test_records::record;

    #[test]
    fn medians_get_seeded_bootstrap_intervals() {
        let recs: Vec<RunRecord> = (1..=20)
            .map(|k| {
                let ratio = 1.0 + f64::from(k) / 100.0;
                record(
                    "mixed",
                    5,
                    "astar",
                    Status::Ok,
                    Some(ratio),
                    1_000_000 * k as u64,
                )
            })
            .collect();
        let r = &summarise(&recs)[0];
        let (lo, hi) = r.median_ci.ratio.unwrap();
        let median = r.ratio_median.unwrap();
        assert!(lo < median && median < hi, "{lo} {median} {hi}");
        let (lo, hi) = r.median_ci.total.unwrap();
        assert!(lo < r.total.median.unwrap() && r.total.median.unwrap() < hi);
        assert_eq!(summarise(&recs)[0].median_ci, r.median_ci);
    }

    #[test]
    fn one_success_in_a_hundred_is_named_over_successes() {
        let mut recs = vec![record(
            "traps",
            10,
            "potential",
            Status::Ok,
            Some(1.0),
            2_000_000,
        )];
        for _ in 0..99 {
            recs.push(record(
                "traps",
                10,
                "potential",
                Status::Failed,
                None,
                4_000_000,
            ));
        }
        let rows = summarise(&recs);
        assert_eq!(rows.len(), 1);
        let r = &rows[0];
        assert_eq!(
            (r.runs, r.solvable, r.successes, r.ratio_count),
            (100, 100, 1, 1)
        );
        assert_eq!(r.success_rate, Some(0.01));
        assert!((r.success_ci.0 - 0.001767).abs() < 1e-4 && (r.success_ci.1 - 0.0545).abs() < 1e-3);
        assert_eq!(r.ratio_mean, Some(1.0));
        // Times over all runs: the median is the failures' 4 ms, not the success's 2 ms.
        assert_eq!(r.total.median, Some(4.0));
        assert_eq!(r.failed_reasons.get("local_minimum"), Some(&99));
        let ratio_cols: Vec<&str> = HEADER
            .iter()
            .copied()
            .filter(|h| h.starts_with("ratio_"))
            .collect();
        assert!(
            ratio_cols
                .iter()
                .all(|h| *h == "ratio_count" || h.ends_with("_over_successes"))
        );
    }

    #[test]
    fn unsolvable_runs_leave_the_rate_and_reasons_group_by_kind() {
        let recs = vec![
            record("mazes", 5, "astar", Status::Ok, Some(1.2), 1_000_000),
            record("mazes", 5, "astar", Status::Unsolvable, None, 3_000_000),
            record("mazes", 5, "astar", Status::Invalid, Some(0.9), 5_000_000),
            record("mazes", 5, "astar", Status::Invalid, None, 7_000_000),
        ];
        let r = &summarise(&recs)[0];
        assert_eq!((r.solvable, r.successes), (3, 1));
        assert_eq!(r.count(Status::Invalid), 2);
        assert_eq!(r.invalid_reasons.get("enters obstacle"), Some(&2));
        // The invalid path's ratio is not a success's.
        assert_eq!((r.ratio_count, r.ratio_max), (1, Some(1.2)));
        assert_eq!(r.total.median, Some(4.0));
        assert_eq!(r.total.iqr(), Some(3.0));
        assert_eq!(r.prepare.mean, Some(2.0));
    }

    #[test]
    fn rows_without_an_optimum_are_counted_by_why() {
        let mut recs = vec![
            record("mazes", 5, "astar", Status::Ok, Some(1.2), 1_000_000),
            record("mazes", 5, "astar", Status::Ok, None, 1_000_000),
            record("mazes", 5, "astar", Status::Ok, None, 1_000_000),
            record("mazes", 5, "astar", Status::Unsolvable, None, 1_000_000),
        ];
        recs[0].optimal_status = Some(OptimalStatus::Ok);
        recs[1].optimal_status = Some(OptimalStatus::Timeout);
        recs[2].optimal_status = Some(OptimalStatus::Failed);
        recs[3].optimal_status = Some(OptimalStatus::Unsolvable);
        let r = &summarise(&recs)[0];
        assert_eq!(r.no_optimum, 2);
        assert_eq!(
            crate::summary_csv::reasons(&r.no_optimum_by),
            "failed=1;timeout=1"
        );
        let f = crate::summary_csv::fields(r);
        assert_eq!(f.len(), HEADER.len());
        let at = HEADER.iter().position(|h| *h == "no_optimum").unwrap();
        assert_eq!(&f[at..at + 6], ["2", "1", "1", "0", "0", "0"]);
    }
}
