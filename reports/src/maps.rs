//! Scenarios of no generated family (MovingAI maps, imported maps, hand-written files), grouped
//! by map (the scenario id) and, for MovingAI queries, by the `.scen` bucket: suboptimality per
//! bucket, as GPPC reports it. Their obstacle count is whatever the map's cells merged into, so
//! they stay off the obstacle-count axes of the other charts.
//!
//! Decisions: ratios are over successful runs, to the exact optimum (`ratio`), and beside it
//! to the `.scen` file's octile optimum (`length / scen_optimal`, the figure GPPC's grid track
//! uses); times are prepare + query over all runs of the group, in ms; a map without buckets
//! (an imported map) has one row per planner.

use std::collections::BTreeMap;
use std::fmt::Write as _;

use crate::html::escape;
use crate::record::{RunRecord, Status};
use crate::stats;

/// True when `family` is a generated family (one of the families table), whose scenarios sit on
/// the obstacle-count axes.
pub fn generated(family: &str) -> bool {
    scenarios::generators::families::names().contains(&family)
}

/// The statistics of one map x bucket x planner group.
#[derive(Debug, Clone, PartialEq)]
pub struct BucketRow {
    /// The map: its scenario id.
    pub map: String,
    /// The `.scen` bucket; `None` for queries not from a `.scen` file.
    pub bucket: Option<u32>,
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
    /// Successful runs with a length ratio.
    pub ratio_count: u64,
    /// Median length ratio to the exact optimum over the successes.
    pub ratio_median: Option<f64>,
    /// Largest length ratio to the exact optimum over the successes.
    pub ratio_max: Option<f64>,
    /// Median `length / scen_optimal` over the successes with a `.scen` optimum above 0.
    pub scen_ratio_median: Option<f64>,
    /// Median prepare + query time over all runs, ms.
    pub time_median: Option<f64>,
}

/// One row per map x bucket x planner of the records of no generated family, sorted by map,
/// bucket (rows without one first), then planner in catalogue order.
pub fn bucket_rows(records: &[RunRecord]) -> Vec<BucketRow> {
    type Key = (String, Option<u32>, (usize, String));
    let mut groups: BTreeMap<Key, Vec<&RunRecord>> = BTreeMap::new();
    for r in records.iter().filter(|r| !generated(&r.family)) {
        let planner = (planners::catalogue::order(&r.planner), r.planner.clone());
        let key = (r.scenario.clone(), r.scen_bucket, planner);
        groups.entry(key).or_default().push(r);
    }
    groups
        .into_iter()
        .map(|((map, bucket, (_, planner)), runs)| row(map, bucket, planner, &runs))
        .collect()
}

fn row(map: String, bucket: Option<u32>, planner: String, runs: &[&RunRecord]) -> BucketRow {
    let ok: Vec<&&RunRecord> = runs.iter().filter(|r| r.status == Status::Ok).collect();
    let solvable = runs
        .iter()
        .filter(|r| r.status != Status::Unsolvable)
        .count() as u64;
    let finite = |v: Vec<f64>| -> Vec<f64> { v.into_iter().filter(|x| x.is_finite()).collect() };
    let ratios = finite(ok.iter().filter_map(|r| r.ratio).collect());
    let scen = finite(
        ok.iter()
            .filter_map(|r| Some(r.length? / r.scen_optimal.filter(|o| *o > 0.0)?))
            .collect(),
    );
    let times: Vec<f64> = runs
        .iter()
        .map(|r| (r.model_ns + r.query_ns) as f64 / 1e6)
        .collect();
    let successes = ok.len() as u64;
    BucketRow {
        map,
        bucket,
        planner,
        runs: runs.len() as u64,
        solvable,
        successes,
        success_rate: (solvable > 0).then(|| successes as f64 / solvable as f64),
        success_ci: stats::wilson(successes, solvable),
        ratio_count: ratios.len() as u64,
        ratio_median: stats::median(&ratios),
        ratio_max: stats::max(&ratios),
        scen_ratio_median: stats::median(&scen),
        time_median: stats::median(&times),
    }
}

/// The page section of `rows` ([`bucket_rows`]): a table per map, one row per bucket and
/// planner; empty when there are no rows.
pub fn map_section(rows: &[BucketRow]) -> String {
    if rows.is_empty() {
        return String::new();
    }
    let mut s = String::from(
        "<h2>Maps by name and .scen bucket</h2><p>Maps of no generated family (MovingAI, \
         imported), grouped by map and by the bucket of each query's <code>.scen</code> row \
         (harder queries in higher buckets), as GPPC reports suboptimality. Ratios are over \
         successful runs; time is prepare + query over all runs, ms.</p>\n",
    );
    let mut maps: Vec<&str> = rows.iter().map(|r| r.map.as_str()).collect();
    maps.dedup();
    for map in maps {
        let mine: Vec<&BucketRow> = rows.iter().filter(|r| r.map == map).collect();
        let open = if mine.len() <= OPEN_ROWS { " open" } else { "" };
        let _ = write!(
            s,
            "<h3>{}</h3><details{open}><summary>{} rows: bucket x planner</summary>\
             <table><tr><th>bucket</th><th>planner</th><th>runs</th>\
             <th>success [Wilson 95%]</th><th>median ratio</th><th>max ratio</th>\
             <th>ratios (n)</th><th>median length / .scen optimum</th>\
             <th>median time ms</th></tr>",
            escape(map),
            mine.len()
        );
        for r in mine {
            let success = r.success_rate.map_or("n/a".into(), |v| {
                format!("{v:.3} [{:.3}, {:.3}]", r.success_ci.0, r.success_ci.1)
            });
            let _ = write!(
                s,
                "<tr><td>{}</td><td class=\"l\">{}</td><td>{}</td><td>{success}</td><td>{}</td>\
                 <td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
                r.bucket.map_or("-".into(), |b| b.to_string()),
                escape(&r.planner),
                r.runs,
                num(r.ratio_median),
                num(r.ratio_max),
                r.ratio_count,
                num(r.scen_ratio_median),
                num(r.time_median),
            );
        }
        s += "</table></details>\n";
    }
    s
}

/// A map's table with at most this many rows is shown open; a longer one starts folded, so the
/// charts after it stay in reach.
const OPEN_ROWS: usize = 40;

/// Three significant digits, or `-`.
fn num(x: Option<f64>) -> String {
    x.map_or("-".into(), crate::plots::lines::fmt_sig)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_records::record;

    #[test]
    fn movingai_rows_group_by_map_and_bucket() {
        let mut recs = Vec::new();
        for (bucket, ratio) in [(0, 1.0), (0, 1.2), (3, 1.5)] {
            let mut r = record("movingai", 6, "astar", Status::Ok, Some(ratio), 1_000_000);
            r.scenario = "movingai-arena".into();
            r.scen_bucket = Some(bucket);
            r.length = Some(10.0 * ratio);
            r.scen_optimal = Some(10.0);
            recs.push(r);
        }
        recs.push(record("mixed", 6, "astar", Status::Ok, Some(2.0), 1));
        let rows = bucket_rows(&recs);
        assert_eq!(rows.len(), 2, "{rows:?}");
        assert_eq!((rows[0].bucket, rows[0].runs), (Some(0), 2));
        assert_eq!(rows[0].ratio_max, Some(1.2));
        assert!((rows[0].scen_ratio_median.unwrap() - 1.1).abs() < 1e-9);
        assert_eq!((rows[1].bucket, rows[1].ratio_median), (Some(3), Some(1.5)));
        let html = map_section(&rows);
        assert!(html.contains("<h3>movingai-arena</h3>"), "{html}");
        assert_eq!(html.matches("<tr><td>").count(), 2);
    }
}
