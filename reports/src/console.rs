//! The short table `sweep`, `run`, `movingai` and `merge` print at the end: one line per
//! planner with its runs, success rate, median length ratio on the common-success set and
//! median times of its successes and failures, each with the n it rests on.

use std::fmt::Write as _;

use crate::paired::headlines;
use crate::record::{RunRecord, Status};

/// The table of `records`, planners in `order`.
pub fn planner_table(records: &[RunRecord], order: &[String]) -> String {
    let heads = headlines(records, order);
    let w = order
        .iter()
        .map(|p| p.chars().count())
        .chain(["planner".len()])
        .max()
        .unwrap_or(0);
    let common = heads.first().map_or(0, |h| h.common_n);
    let mut out = format!(
        "{:<w$} {:>6} {:>9} {:>14} {:>16} {:>16}\n",
        "planner",
        "runs",
        "success",
        format!("ratio (n={common})"),
        "ok ms (n)",
        "failed ms (n)"
    );
    for h in &heads {
        let mine: Vec<&RunRecord> = records.iter().filter(|r| r.planner == h.planner).collect();
        let solvable = mine
            .iter()
            .filter(|r| r.status != Status::Unsolvable)
            .count();
        let success = if solvable == 0 {
            "-".to_string()
        } else {
            format!("{:.1}%", 100.0 * h.ok_n as f64 / solvable as f64)
        };
        let short =
            |x: Option<f64>, digits: usize| x.map_or("-".to_string(), |v| format!("{v:.digits$}"));
        let _ = writeln!(
            out,
            "{:<w$} {:>6} {:>9} {:>14} {:>16} {:>16}",
            h.planner,
            mine.len(),
            success,
            short(h.common_ratio_median, 4),
            format!("{} ({})", short(h.time_ok_median, 3), h.ok_n),
            format!("{} ({})", short(h.time_fail_median, 3), h.fail_n),
        );
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_records::record;

    #[test]
    fn one_line_per_planner_with_its_samples() {
        let recs = vec![
            record("mixed", 5, "astar", Status::Ok, Some(1.05), 2_000_000),
            record("mixed", 5, "heightmap", Status::Failed, None, 1_000_000),
        ];
        let order = vec!["heightmap".to_string(), "astar".to_string()];
        let text = planner_table(&recs, &order);
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), 3, "{text}");
        assert!(lines[0].contains("ratio (n=0)"), "{text}");
        assert!(lines[1].starts_with("heightmap") && lines[1].contains("0.0%"));
        assert!(lines[1].contains("1.000 (1)"), "{text}");
        assert!(
            lines[2].contains("100.0%") && lines[2].contains("2.000 (1)"),
            "{text}"
        );
    }
}
