//! `pathbench movingai` records each query's `.scen` bucket and reports the map by bucket.

use std::process::Command;

use reports::read_runs;

#[test]
fn movingai_records_the_scen_bucket_and_reports_by_bucket() {
    let fx = concat!(env!("CARGO_MANIFEST_DIR"), "/../fixtures/movingai/");
    let scen = format!("{fx}maze-32-32-2-random-1.scen");
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("m");
    let status = Command::new(env!("CARGO_BIN_EXE_pathbench"))
        .args(["movingai", "--map", &format!("{fx}maze-32-32-2.map")])
        .args(["--scen", &scen, "--planners", "astar", "--limit", "6"])
        .args(["--out", out.to_str().unwrap()])
        .status()
        .unwrap();
    assert!(status.success());
    let text = std::fs::read_to_string(&scen).unwrap();
    let buckets: Vec<u32> = text
        .lines()
        .skip(1)
        .take(6)
        .map(|l| l.split('\t').next().unwrap().parse().unwrap())
        .collect();
    let records = read_runs(&out.join("runs.csv")).unwrap();
    let recorded: Vec<Option<u32>> = records.iter().map(|r| r.scen_bucket).collect();
    assert_eq!(
        recorded,
        buckets.iter().map(|b| Some(*b)).collect::<Vec<_>>()
    );
    let page = std::fs::read_to_string(out.join("index.html")).unwrap();
    assert!(
        page.contains("<h3>movingai-maze-32-32-2</h3>"),
        "no map table"
    );
    let chart = out.join("plots/maps/movingai-maze-32-32-2.svg");
    assert!(chart.is_file(), "no bucket chart");
    assert!(!out.join("plots/fig14_runtime.svg").exists());
}
