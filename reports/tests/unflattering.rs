//! A run folder built so that a planner which fails every hard query looks best on success-only
//! averages; the paired table, the performance profile, the outcome-split times and the claims'
//! verdicts must not flatter it.

use std::collections::HashMap;
use std::path::Path;

use reports::claims::{Verdict, claims};
use reports::paired::profile;
use reports::{COLUMNS, read_runs};

/// A `runs.csv` row: `set` columns given, numbers 0 and the rest empty otherwise.
fn row(set: &[(&str, String)]) -> Vec<String> {
    let set: HashMap<&str, &String> = set.iter().map(|(k, v)| (*k, v)).collect();
    let numeric = [
        "obstacles",
        "cell_size",
        "seed",
        "query",
        "waypoints",
        "model_ns",
        "query_ns",
        "model_mean_ns",
        "query_mean_ns",
        "repeats",
        "expansions",
        "segment_checks",
        "obstacles_handled",
        "corner_points",
        "cells_walked",
        "calibration_ns",
    ];
    COLUMNS
        .iter()
        .map(|c| match set.get(c) {
            Some(v) => (*v).clone(),
            None if numeric.contains(c) => "0".into(),
            None => String::new(),
        })
        .collect()
}

/// Two obstacle counts x 20 queries: `quitter` solves the 10 easy ones exactly in 1 ms and gives
/// up on the 10 hard ones in 0.01 ms (worse at 40 obstacles: 100 ms); `steady` solves all 20,
/// 2% long, in 2 ms.
fn write_folder(dir: &Path) {
    let mut w = csv::Writer::from_path(dir.join("runs.csv")).unwrap();
    w.write_record(COLUMNS).unwrap();
    for n in [10usize, 40] {
        let scenario = format!("mixed-n{n}");
        for q in 0..20usize {
            let hard = q >= 10;
            let optimal = 100.0;
            let base = |planner: &str| {
                vec![
                    ("scenario", scenario.clone()),
                    ("family", "mixed".to_string()),
                    ("obstacles", n.to_string()),
                    ("cell_size", "1".to_string()),
                    ("query", q.to_string()),
                    ("planner", planner.to_string()),
                    ("optimal", optimal.to_string()),
                    ("optimal_status", "ok".to_string()),
                    ("repeats", "1".to_string()),
                    ("calibration_ns", "1000".to_string()),
                ]
            };
            let mut quitter = base("quitter");
            if hard {
                quitter.push(("status", "failed".into()));
                quitter.push(("reason", "local_minimum".into()));
                quitter.push(("query_ns", "10000".into()));
            } else {
                let ms = if n == 40 { 100_000_000 } else { 1_000_000 };
                quitter.push(("status", "ok".into()));
                quitter.push(("length", optimal.to_string()));
                quitter.push(("ratio", "1".into()));
                quitter.push(("query_ns", ms.to_string()));
            }
            let mut steady = base("steady");
            steady.push(("status", "ok".into()));
            steady.push(("length", (optimal * 1.02).to_string()));
            steady.push(("ratio", "1.02".into()));
            steady.push(("query_ns", "2000000".into()));
            w.write_record(row(&quitter)).unwrap();
            w.write_record(row(&steady)).unwrap();
        }
    }
    w.flush().unwrap();
}

#[test]
fn a_planner_that_quits_on_hard_queries_is_not_flattered() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    write_folder(dir);
    reports::report_dir(dir).unwrap();
    let records = read_runs(&dir.join("runs.csv")).unwrap();
    let rows = reports::summary::summarise(&records);
    let of = |p: &str| {
        rows.iter()
            .find(|r| r.planner == p && r.obstacles == 10)
            .unwrap()
    };

    // The trap: over each planner's own successes the quitter looks shorter...
    assert!(of("quitter").ratio_mean.unwrap() < of("steady").ratio_mean.unwrap());
    // ... but the common-success set holds only the easy queries, and says so.
    assert_eq!(of("quitter").common_n, 10);
    assert_eq!(of("steady").common_n, 10);

    // The paired table compares on the 20 queries both solved, not on all 40.
    let paired = std::fs::read_to_string(dir.join("paired.csv")).unwrap();
    let line = paired.lines().nth(1).unwrap();
    assert!(line.starts_with("quitter,steady,20,20,0,0,"), "{paired}");

    // The profile counts each failure as never within: at tau = 1.05 the steady planner has
    // every query, the quitter half.
    let at = |p: &str| profile(&records, p, &[1.05]).unwrap()[0].1;
    assert_eq!((at("quitter"), at("steady")), (0.5, 1.0));

    // Failure time is kept apart from success time: giving up in 0.01 ms is not speed.
    let q = of("quitter");
    assert!(q.time_fail.median.unwrap() < 0.1 && q.time_ok.median.unwrap() >= 1.0);

    // The verdicts: the quitter does not always find a path, and its time grows 100x.
    let c = claims(&rows);
    let quitter = c.iter().find(|p| p.planner == "quitter").unwrap();
    let steady = c.iter().find(|p| p.planner == "steady").unwrap();
    assert_eq!(quitter.verdicts()[0], Verdict::Refuted);
    assert_eq!(quitter.verdicts()[3], Verdict::Refuted);
    assert_eq!(steady.verdicts(), [Verdict::Holds; 4]);
    let page = std::fs::read_to_string(dir.join("index.html")).unwrap();
    assert!(page.contains("Compared on the same queries") && page.contains("refuted"));
}
