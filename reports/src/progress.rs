//! Anytime planners in the report: `progress.csv` (each run's best cost over time, written by
//! planners such as OMPL's RRT*, BIT* and PRM*), the cost-over-time chart drawn from it
//! ([`crate::plots::progress`]), and the table of success within the budget, median length
//! ratio, time to first solution and time to within 5% of the optimum.
//!
//! Decisions: a run's curve is its best cost divided by the query's exact optimum, a step
//! function from its first solution on; runs without an optimum are left out. Time to within 5%
//! is the first progress sample at most 1.05 x optimal; for a planner without progress data it is
//! the run's query time when its path is within 5%, so deterministic planners stand in the same
//! table. Medians are over the runs that reached the mark, with that count beside them.

use std::collections::BTreeMap;
use std::fmt::Write;
use std::path::Path;

use crate::error::ReportError;
use crate::html::escape;
use crate::record::{RunRecord, Status};
use crate::stats::median;

/// How close to the optimum "within 5%" is: cost at most this times the optimum.
pub const WITHIN: f64 = 1.05;

pub use crate::record::RunKey;

/// `progress.csv` of a run folder: per run, its `(seconds, best cost)` samples in time order.
pub type Progress = BTreeMap<RunKey, Vec<(f64, f64)>>;

/// Reads `dir/progress.csv`; empty when the folder has none.
pub fn read_progress(dir: &Path) -> Result<Progress, ReportError> {
    let path = dir.join("progress.csv");
    let mut out = Progress::new();
    if !path.exists() {
        return Ok(out);
    }
    let bad = |line: usize, what: &str| {
        ReportError::io(
            &path,
            "cannot read",
            std::io::Error::other(format!("line {line}: {what}")),
        )
    };
    let mut reader = csv::Reader::from_path(&path).map_err(|e| bad(1, &e.to_string()))?;
    for (k, row) in reader.records().enumerate() {
        let line = k + 2;
        let row = row.map_err(|e| bad(line, &e.to_string()))?;
        let get = |i: usize| row.get(i).unwrap_or_default();
        let query = get(1)
            .parse()
            .map_err(|_| bad(line, "query: not a number"))?;
        let seed = match get(3) {
            "" => None,
            s => Some(s.parse().map_err(|_| bad(line, "seed_run: not a number"))?),
        };
        let t: f64 = get(4)
            .parse()
            .map_err(|_| bad(line, "time_s: not a number"))?;
        let c: f64 = get(5)
            .parse()
            .map_err(|_| bad(line, "best_cost: not a number"))?;
        let key = (get(0).to_string(), query, get(2).to_string(), seed);
        out.entry(key).or_default().push((t, c));
    }
    Ok(out)
}

/// The key of `r`'s progress ([`RunRecord::key`]).
pub fn key_of(r: &RunRecord) -> RunKey {
    r.key()
}

/// A run's curve: `(seconds, best cost / optimal)` at each improvement; `None` without an
/// optimum or without progress.
pub fn curve(r: &RunRecord, progress: &Progress) -> Option<Vec<(f64, f64)>> {
    let optimal = r.optimal.filter(|o| *o > 0.0)?;
    let samples = progress.get(&key_of(r))?;
    Some(samples.iter().map(|&(t, c)| (t, c / optimal)).collect())
}

/// When a run first came within [`WITHIN`] of the optimum, seconds; `None` if it never did.
pub fn time_within(r: &RunRecord, progress: &Progress) -> Option<f64> {
    if r.status != Status::Ok {
        return None;
    }
    match curve(r, progress) {
        Some(c) => c.iter().find(|p| p.1 <= WITHIN).map(|p| p.0),
        None => {
            let time = r.own_query_ns.unwrap_or(r.query_ns) as f64 * 1e-9;
            r.ratio.filter(|&x| x <= WITHIN).map(|_| time)
        }
    }
}

/// One row of the anytime table.
#[derive(Debug, Clone, PartialEq)]
pub struct AnytimeRow {
    /// The planner.
    pub planner: String,
    /// Runs on solvable queries.
    pub runs: usize,
    /// `ok` runs among them.
    pub solved: usize,
    /// Median length ratio over the `ok` runs with an optimum.
    pub ratio_median: Option<f64>,
    /// Median time to first solution, seconds, over the runs that report one (for others:
    /// the query time of `ok` runs), and how many.
    pub first_median_s: Option<f64>,
    /// Runs behind `first_median_s`.
    pub first_n: usize,
    /// Median time to within 5% of the optimum over the runs that got there, and how many.
    pub within_median_s: Option<f64>,
    /// Runs behind `within_median_s`.
    pub within_n: usize,
}

/// The table's rows, one per planner in `order`, for every planner when any run has progress
/// data (else none: the table is for runs with anytime planners).
pub fn anytime_rows(
    records: &[RunRecord],
    progress: &Progress,
    order: &[String],
) -> Vec<AnytimeRow> {
    if progress.is_empty() {
        return Vec::new();
    }
    order
        .iter()
        .map(|p| {
            let mine: Vec<&RunRecord> = records
                .iter()
                .filter(|r| &r.planner == p && r.status != Status::Unsolvable)
                .collect();
            let ok: Vec<&&RunRecord> = mine.iter().filter(|r| r.status == Status::Ok).collect();
            let ratios: Vec<f64> = ok.iter().filter_map(|r| r.ratio).collect();
            let firsts: Vec<f64> = ok
                .iter()
                .map(|r| {
                    r.time_first_s
                        .unwrap_or(r.own_query_ns.unwrap_or(r.query_ns) as f64 * 1e-9)
                })
                .collect();
            let within: Vec<f64> = mine
                .iter()
                .filter_map(|r| time_within(r, progress))
                .collect();
            AnytimeRow {
                planner: p.clone(),
                runs: mine.len(),
                solved: ok.len(),
                ratio_median: median(&ratios),
                first_median_s: median(&firsts),
                first_n: firsts.len(),
                within_median_s: median(&within),
                within_n: within.len(),
            }
        })
        .collect()
}

fn seconds(v: Option<f64>) -> String {
    v.map_or("-".into(), |s| {
        if s < 1e-3 {
            format!("{:.1} µs", s * 1e6)
        } else if s < 1.0 {
            format!("{:.1} ms", s * 1e3)
        } else {
            format!("{s:.2} s")
        }
    })
}

/// The table as an HTML section (empty without rows).
pub fn anytime_section(rows: &[AnytimeRow]) -> String {
    if rows.is_empty() {
        return String::new();
    }
    let mut s = String::from(
        "<h2>Anytime planners</h2><p>Per planner over its runs on solvable queries (every seed \
         of a randomised planner is a run): success within the time budget, the median length \
         ratio of its paths, the median time to its first solution, and the median time until \
         its best cost came within 5% of the exact optimum (over the runs that got there; a \
         planner without progress data counts its query time when its path is within 5%). The \
         chart <code>plots/progress</code> shows the cost over time.</p><table><tr><th \
         class=\"l\">planner</th><th>runs</th><th>success</th><th>median ratio</th><th>first \
         solution</th><th>within 5%</th></tr>",
    );
    for r in rows {
        let rate = if r.runs == 0 {
            "-".to_string()
        } else {
            format!("{:.1}%", 100.0 * r.solved as f64 / r.runs as f64)
        };
        let ratio = r.ratio_median.map_or("-".into(), |x| format!("{x:.4}"));
        let _ = write!(
            s,
            "<tr><td class=\"l\">{}</td><td>{}</td><td>{rate}</td><td>{ratio}</td><td>{} \
             (n={})</td><td>{} (n={})</td></tr>",
            escape(&r.planner),
            r.runs,
            seconds(r.first_median_s),
            r.first_n,
            seconds(r.within_median_s),
            r.within_n
        );
    }
    s + "</table>\n"
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_records::record;

    #[test]
    fn time_within_five_percent_is_the_first_close_sample() {
        let mut r = record("s", 0, "ompl-rrtstar", Status::Ok, Some(1.02), 1000);
        r.seed_run = Some(3);
        let mut progress = Progress::new();
        progress.insert(key_of(&r), vec![(0.1, 13.0), (0.4, 10.6), (0.9, 10.2)]);
        assert_eq!(time_within(&r, &progress), Some(0.9));
        progress.insert(key_of(&r), vec![(0.1, 13.0), (0.4, 10.4)]);
        assert_eq!(time_within(&r, &progress), Some(0.4));
        let rows = anytime_rows(&[r], &progress, &["ompl-rrtstar".to_string()]);
        assert_eq!(rows[0].within_n, 1);
        assert_eq!(rows[0].solved, 1);
        assert!(anytime_section(&rows).contains("ompl-rrtstar"));
    }
}
