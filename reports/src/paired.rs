//! Comparisons that do not flatter a planner that gives up on hard queries.
//!
//! - [`common_success`]: the queries every compared planner solved. A length or time statistic
//!   over each planner's own successes rewards failing on hard queries; over this set every
//!   planner answers the same questions.
//! - [`paired`]: one [`PairedRow`] per planner pair, over the queries both solved: how often
//!   each is shorter, and the median of `a_length / b_length` with a seeded bootstrap 95%
//!   interval (`paired.csv`).
//! - [`profile`]: the performance profile of Dolan and Moré: the share of a planner's decided
//!   queries (those with an exact optimum) solved within ratio `tau` of the optimum; a failure
//!   is never within, so it counts against the planner at every `tau`.
//!
//! A query is a `(scenario, query)` pair; a run of a query counts as solved when its status is
//! `ok` and it has a length.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

use crate::record::{RunRecord, Status};
use crate::stats;

/// The bootstrap's resamples and seed: fixed, so a report is the same each time it is drawn.
pub const BOOTSTRAP_RESAMPLES: usize = 2000;
/// See [`BOOTSTRAP_RESAMPLES`].
pub const BOOTSTRAP_SEED: u64 = 0x5eed_0f9a_1d5e;

/// Two lengths closer than this, relative to the larger, are a tie.
pub const TIE_TOLERANCE: f64 = 1e-9;

/// A query: scenario id and query index.
pub type QueryKey = (String, usize);

/// The queries every planner of `records` solved.
pub fn common_success(records: &[RunRecord]) -> BTreeSet<QueryKey> {
    let planners: BTreeSet<&str> = records.iter().map(|r| r.planner.as_str()).collect();
    let mut solved_by: BTreeMap<QueryKey, BTreeSet<&str>> = BTreeMap::new();
    for r in records.iter().filter(|r| solved(r)) {
        solved_by
            .entry((r.scenario.clone(), r.query))
            .or_default()
            .insert(r.planner.as_str());
    }
    solved_by
        .into_iter()
        .filter(|(_, by)| by.len() == planners.len())
        .map(|(k, _)| k)
        .collect()
}

fn solved(r: &RunRecord) -> bool {
    r.status == Status::Ok && r.length.is_some_and(f64::is_finite)
}

/// One planner pair over the queries both solved.
#[derive(Debug, Clone, PartialEq)]
pub struct PairedRow {
    /// The first planner.
    pub planner_a: String,
    /// The second planner.
    pub planner_b: String,
    /// Queries both solved.
    pub n: usize,
    /// Queries where `a`'s path is shorter (beyond [`TIE_TOLERANCE`]).
    pub a_shorter: usize,
    /// Queries with equal lengths (within [`TIE_TOLERANCE`]).
    pub ties: usize,
    /// Queries where `b`'s path is shorter.
    pub b_shorter: usize,
    /// Median of `a_length / b_length`; `None` when `n` is 0.
    pub median_ratio: Option<f64>,
    /// Bootstrap 95% interval of that median.
    pub ratio_ci: Option<(f64, f64)>,
}

/// One row per pair of planners in `order` (each pair once, `a` before `b`).
pub fn paired(records: &[RunRecord], order: &[String]) -> Vec<PairedRow> {
    let mut lengths: BTreeMap<&str, BTreeMap<QueryKey, f64>> = BTreeMap::new();
    for r in records.iter().filter(|r| solved(r)) {
        let length = r.length.unwrap_or(f64::NAN);
        lengths
            .entry(r.planner.as_str())
            .or_default()
            .insert((r.scenario.clone(), r.query), length);
    }
    let empty = BTreeMap::new();
    let mut rows = Vec::new();
    for (k, a) in order.iter().enumerate() {
        for b in &order[k + 1..] {
            let la = lengths.get(a.as_str()).unwrap_or(&empty);
            let lb = lengths.get(b.as_str()).unwrap_or(&empty);
            rows.push(pair(a, b, la, lb));
        }
    }
    rows
}

fn pair(a: &str, b: &str, la: &BTreeMap<QueryKey, f64>, lb: &BTreeMap<QueryKey, f64>) -> PairedRow {
    let (mut a_shorter, mut ties, mut b_shorter) = (0, 0, 0);
    let mut ratios = Vec::new();
    for (key, &x) in la {
        let Some(&y) = lb.get(key) else { continue };
        if (x - y).abs() <= TIE_TOLERANCE * x.max(y) {
            ties += 1;
        } else if x < y {
            a_shorter += 1;
        } else {
            b_shorter += 1;
        }
        if y > 0.0 {
            ratios.push(x / y);
        }
    }
    PairedRow {
        planner_a: a.to_string(),
        planner_b: b.to_string(),
        n: a_shorter + ties + b_shorter,
        a_shorter,
        ties,
        b_shorter,
        median_ratio: stats::median(&ratios),
        ratio_ci: stats::bootstrap_median_ci(&ratios, BOOTSTRAP_RESAMPLES, BOOTSTRAP_SEED),
    }
}

/// The `paired.csv` header.
pub const PAIRED_HEADER: [&str; 9] = [
    "planner_a",
    "planner_b",
    "n",
    "a_shorter",
    "ties",
    "b_shorter",
    "median_ratio",
    "ratio_ci_low",
    "ratio_ci_high",
];

/// Writes `rows` as `paired.csv` to `path` in one atomic write.
pub fn write_paired(rows: &[PairedRow], path: &Path) -> std::io::Result<()> {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(PAIRED_HEADER)?;
    let num = crate::summary_csv::num;
    for r in rows {
        w.write_record([
            r.planner_a.clone(),
            r.planner_b.clone(),
            r.n.to_string(),
            r.a_shorter.to_string(),
            r.ties.to_string(),
            r.b_shorter.to_string(),
            num(r.median_ratio),
            num(r.ratio_ci.map(|c| c.0)),
            num(r.ratio_ci.map(|c| c.1)),
        ])?;
    }
    let bytes = w.into_inner().map_err(|e| e.into_error())?;
    scenarios::files::write_atomic(path, &bytes)
}

/// One planner over the whole run folder: its statistics on the common-success set beside its
/// outcome-split times, the report's headline table.
#[derive(Debug, Clone, PartialEq)]
pub struct Headline {
    /// The planner.
    pub planner: String,
    /// Queries in the common-success set (the same for every planner).
    pub common_n: usize,
    /// Mean length ratio on the common-success set.
    pub common_ratio_mean: Option<f64>,
    /// Median length ratio on the common-success set.
    pub common_ratio_median: Option<f64>,
    /// Median prepare + query time on the common-success set, ms.
    pub common_time_median: Option<f64>,
    /// Its `ok` runs.
    pub ok_n: usize,
    /// Median prepare + query time of its `ok` runs, ms.
    pub time_ok_median: Option<f64>,
    /// Its failed runs (neither `ok` nor `unsolvable`).
    pub fail_n: usize,
    /// Median prepare + query time of its failed runs, ms.
    pub time_fail_median: Option<f64>,
}

/// The [`Headline`] of each planner in `order`.
pub fn headlines(records: &[RunRecord], order: &[String]) -> Vec<Headline> {
    let common = common_success(records);
    let ms = |r: &&RunRecord| (r.model_ns + r.query_ns) as f64 / 1e6;
    order
        .iter()
        .map(|p| {
            let mine: Vec<&RunRecord> = records.iter().filter(|r| &r.planner == p).collect();
            let on_common: Vec<&RunRecord> = mine
                .iter()
                .copied()
                .filter(|r| common.contains(&(r.scenario.clone(), r.query)))
                .collect();
            let ratios: Vec<f64> = on_common.iter().filter_map(|r| r.ratio).collect();
            let ok: Vec<f64> = mine
                .iter()
                .filter(|r| r.status == Status::Ok)
                .map(ms)
                .collect();
            let fail: Vec<f64> = mine
                .iter()
                .filter(|r| !matches!(r.status, Status::Ok | Status::Unsolvable))
                .map(ms)
                .collect();
            let common_times: Vec<f64> = on_common.iter().map(ms).collect();
            Headline {
                planner: p.clone(),
                common_n: common.len(),
                common_ratio_mean: stats::mean(&ratios),
                common_ratio_median: stats::median(&ratios),
                common_time_median: stats::median(&common_times),
                ok_n: ok.len(),
                time_ok_median: stats::median(&ok),
                fail_n: fail.len(),
                time_fail_median: stats::median(&fail),
            }
        })
        .collect()
}

/// The performance profile of `planner` at each of `taus`: the share of its runs on decided
/// queries (an `optimal` length exists) that are solved with `length / optimal <= tau`.
/// `None` when the planner has no run on a decided query.
pub fn profile(records: &[RunRecord], planner: &str, taus: &[f64]) -> Option<Vec<(f64, f64)>> {
    let decided: Vec<&RunRecord> = records
        .iter()
        .filter(|r| r.planner == planner && r.optimal.is_some_and(|o| o > 0.0))
        .collect();
    if decided.is_empty() {
        return None;
    }
    let ratios: Vec<f64> = decided
        .iter()
        .filter(|r| solved(r))
        .filter_map(|r| Some(r.length? / r.optimal?))
        .collect();
    let n = decided.len() as f64;
    Some(
        taus.iter()
            .map(|&t| (t, ratios.iter().filter(|&&x| x <= t).count() as f64 / n))
            .collect(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_records::record;

    /// `quitter` solves only the easy query 0, perfectly; `steady` solves both, 10% long.
    fn runs() -> Vec<RunRecord> {
        let mut out = Vec::new();
        for q in 0..2 {
            let mut s = record("mixed", 5, "steady", Status::Ok, Some(1.1), 1_000_000);
            s.query = q;
            s.optimal = Some(10.0);
            s.length = Some(11.0);
            out.push(s);
            let status = if q == 0 { Status::Ok } else { Status::Failed };
            let mut f = record("mixed", 5, "quitter", status, Some(1.0), 1_000_000);
            f.query = q;
            f.optimal = Some(10.0);
            f.length = (q == 0).then_some(10.0);
            out.push(f);
        }
        out
    }

    #[test]
    fn the_common_set_holds_only_queries_everyone_solved() {
        let common = common_success(&runs());
        assert_eq!(common.len(), 1);
        assert!(common.contains(&(runs()[0].scenario.clone(), 0)));
    }

    #[test]
    fn pairs_count_wins_ties_and_give_the_median_ratio() {
        let order = vec!["quitter".to_string(), "steady".to_string()];
        let rows = paired(&runs(), &order);
        assert_eq!(rows.len(), 1);
        let r = &rows[0];
        assert_eq!((r.n, r.a_shorter, r.ties, r.b_shorter), (1, 1, 0, 0));
        assert!((r.median_ratio.unwrap() - 10.0 / 11.0).abs() < 1e-12);
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("paired.csv");
        write_paired(&rows, &path).unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        assert_eq!(text.lines().next().unwrap(), PAIRED_HEADER.join(","));
    }

    #[test]
    fn the_profile_counts_a_failure_as_never_within() {
        let taus = [1.0, 1.05, 1.2];
        let quitter = profile(&runs(), "quitter", &taus).unwrap();
        assert_eq!(quitter, vec![(1.0, 0.5), (1.05, 0.5), (1.2, 0.5)]);
        let steady = profile(&runs(), "steady", &taus).unwrap();
        assert_eq!(steady, vec![(1.0, 0.0), (1.05, 0.0), (1.2, 1.0)]);
        assert!(profile(&runs(), "nobody", &taus).is_none());
    }
}
