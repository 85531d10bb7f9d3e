//! The example binary runs a real sweep with `theta-star` beside the built-ins: every query is
//! solved with a valid path no shorter than the exact optimum, and the planner shows in the
//! summary and the report.

use std::process::Command;

#[test]
fn theta_star_runs_the_smoke_preset_beside_visgraph() {
    let out = tempfile::tempdir().expect("temp dir");
    let dir = out.path().join("run");
    let status = Command::new(env!("CARGO_BIN_EXE_pathbench-theta-star"))
        .args([
            "sweep",
            "--preset",
            "smoke",
            "--planners",
            "theta-star,visgraph",
        ])
        .arg("--out")
        .arg(&dir)
        .output()
        .expect("the example runs");
    assert!(status.status.success(), "{status:?}");
    let mut rows = 0;
    for rec in csv::Reader::from_path(dir.join("runs.csv"))
        .expect("runs.csv")
        .into_records()
    {
        let rec = rec.expect("a row");
        let (planner, state, ratio) = (&rec[6], &rec[7], &rec[11]);
        if planner != "theta-star" {
            continue;
        }
        rows += 1;
        assert_eq!(state, "ok", "{rec:?}");
        let ratio: f64 = ratio.parse().expect("a ratio");
        assert!(ratio >= 1.0 - 1e-9, "shorter than the optimum: {rec:?}");
    }
    assert!(rows >= 20, "{rows} theta-star rows");
    for file in ["summary.csv", "index.html"] {
        let text = std::fs::read_to_string(dir.join(file)).expect(file);
        assert!(
            text.contains("theta-star"),
            "{file} does not name theta-star"
        );
    }
}

#[test]
fn an_added_planner_is_listed_and_refuses_keys() {
    let help = Command::new(env!("CARGO_BIN_EXE_pathbench-theta-star"))
        .args(["sweep", "--help"])
        .output()
        .expect("help");
    assert!(String::from_utf8_lossy(&help.stdout).contains("theta-star"));
    let out = tempfile::tempdir().expect("temp dir");
    let bad = Command::new(env!("CARGO_BIN_EXE_pathbench-theta-star"))
        .args(["sweep", "--preset", "smoke", "--planners", "theta-star:w=2"])
        .arg("--out")
        .arg(out.path().join("run"))
        .output()
        .expect("runs");
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("takes no keys"));
}
