//! The `summary.csv` columns of a [`SummaryRow`].

use crate::record::Status;
use crate::summary::{SummaryRow, TimeStats};

/// The `summary.csv` header. `scope` is `family` for a row of one family and `pooled` for the
/// rows of family `all` (every family merged), so a reader never sums across scopes; reasons
/// are counted in `reasons.csv`. Times are milliseconds over all runs; the `_over_successes`
/// columns are computed over successful runs only (`ratio_count` of them); `time_ok_*` over
/// `ok` runs and `time_fail_*` over failed runs (prepare + query); `common_*` over the queries
/// every planner solved (`common_n` runs of the group); the path-quality medians
/// (`clearance_*`, `turn_*`, `waypoints_median`) over successful runs; `*_median_ci_*` the
/// seeded bootstrap 95% intervals of the total-time, success-time and ratio medians.
pub const HEADER: [&str; 70] = [
    "scope",
    "family",
    "obstacles",
    "planner",
    "runs",
    "solvable",
    "successes",
    "success_rate",
    "success_ci_lo",
    "success_ci_hi",
    "ok",
    "no_path",
    "failed",
    "invalid",
    "timeout",
    "panic",
    "unsolvable",
    "prepare_median_ms",
    "prepare_q1_ms",
    "prepare_q3_ms",
    "prepare_iqr_ms",
    "prepare_mean_ms",
    "query_median_ms",
    "query_q1_ms",
    "query_q3_ms",
    "query_iqr_ms",
    "query_mean_ms",
    "total_median_ms",
    "total_q1_ms",
    "total_q3_ms",
    "total_iqr_ms",
    "total_mean_ms",
    "ratio_count",
    "ratio_mean_over_successes",
    "ratio_median_over_successes",
    "ratio_p95_over_successes",
    "ratio_max_over_successes",
    "obstacles_handled_mean",
    "excluded_unsolvable",
    "no_optimum",
    "no_optimum_timeout",
    "no_optimum_failed",
    "no_optimum_invalid",
    "no_optimum_panic",
    "no_optimum_skipped",
    "time_ok_median_ms",
    "time_ok_q1_ms",
    "time_ok_q3_ms",
    "time_ok_iqr_ms",
    "time_ok_mean_ms",
    "time_fail_median_ms",
    "time_fail_q1_ms",
    "time_fail_q3_ms",
    "time_fail_iqr_ms",
    "time_fail_mean_ms",
    "common_n",
    "common_ratio_mean",
    "common_ratio_median",
    "common_time_median_ms",
    "clearance_min_median",
    "clearance_mean_median",
    "turn_total_rad_median",
    "turn_max_rad_median",
    "waypoints_median",
    "total_median_ci_lo_ms",
    "total_median_ci_hi_ms",
    "time_ok_median_ci_lo_ms",
    "time_ok_median_ci_hi_ms",
    "ratio_median_ci_lo_over_successes",
    "ratio_median_ci_hi_over_successes",
];

/// The reference's outcomes that leave a run without an exact optimum, one column each.
const NO_OPTIMUM: [&str; 5] = ["timeout", "failed", "invalid", "panic", "skipped"];

/// A number with enough digits to compare, or an empty cell.
pub fn num(x: Option<f64>) -> String {
    x.map_or(String::new(), |v| format!("{v:.6}"))
}

fn times(t: &TimeStats) -> [String; 5] {
    [
        num(t.median),
        num(t.q1),
        num(t.q3),
        num(t.iqr()),
        num(t.mean),
    ]
}

/// `reason=count;...` in reason order.
pub fn reasons(map: &std::collections::BTreeMap<String, u64>) -> String {
    let parts: Vec<String> = map.iter().map(|(k, v)| format!("{k}={v}")).collect();
    parts.join(";")
}

/// The cells of one row, in [`HEADER`] order.
pub fn fields(r: &SummaryRow) -> Vec<String> {
    let scope = if r.family == "all" {
        "pooled"
    } else {
        "family"
    };
    let mut out = vec![
        scope.to_string(),
        r.family.clone(),
        r.obstacles.to_string(),
        r.planner.clone(),
        r.runs.to_string(),
        r.solvable.to_string(),
        r.successes.to_string(),
        num(r.success_rate),
        num(Some(r.success_ci.0)),
        num(Some(r.success_ci.1)),
    ];
    out.extend(Status::ALL.iter().map(|s| r.count(*s).to_string()));
    for t in [&r.prepare, &r.query, &r.total] {
        out.extend(times(t));
    }
    out.push(r.ratio_count.to_string());
    out.extend([r.ratio_mean, r.ratio_median, r.ratio_p95, r.ratio_max].map(num));
    out.push(num(r.handled_mean));
    out.push((r.runs - r.solvable).to_string());
    out.push(r.no_optimum.to_string());
    for status in NO_OPTIMUM {
        out.push(
            r.no_optimum_by
                .get(status)
                .copied()
                .unwrap_or(0)
                .to_string(),
        );
    }
    for t in [&r.time_ok, &r.time_fail] {
        out.extend(times(t));
    }
    out.push(r.common_n.to_string());
    out.extend(
        [
            r.common_ratio_mean,
            r.common_ratio_median,
            r.common_time.median,
        ]
        .map(num),
    );
    let q = &r.quality;
    out.extend(
        [
            q.clearance_min,
            q.clearance_mean,
            q.turn_total_rad,
            q.turn_max_rad,
            q.waypoints,
        ]
        .map(num),
    );
    let c = &r.median_ci;
    for interval in [c.total, c.time_ok, c.ratio] {
        out.push(num(interval.map(|i| i.0)));
        out.push(num(interval.map(|i| i.1)));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_records::record;

    #[test]
    fn several_families_add_pooled_rows_and_the_csv_round_trips() {
        let recs = vec![
            record("mazes", 5, "astar", Status::Ok, Some(1.0), 1_000_000),
            record("traps", 5, "astar", Status::Ok, Some(1.5), 3_000_000),
        ];
        let rows = crate::summary::summarise(&recs);
        let fams: Vec<&str> = rows.iter().map(|r| r.family.as_str()).collect();
        assert_eq!(fams, ["mazes", "traps", "all"]);
        assert_eq!(rows[2].ratio_median, Some(1.25));
        let dir = std::env::temp_dir().join(format!("pathbench-summary-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("summary.csv");
        crate::summary::write_summary(&rows, &path).unwrap();
        let mut rd = csv::Reader::from_path(&path).unwrap();
        assert!(rd.headers().unwrap().iter().eq(HEADER.iter().copied()));
        let back: Vec<csv::StringRecord> = rd.records().map(|r| r.unwrap()).collect();
        assert_eq!(back.len(), 3);
        assert_eq!((&back[2][0], &back[2][1]), ("pooled", "all"));
        assert!(!dir.join(".summary.csv.tmp").exists());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
