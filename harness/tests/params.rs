//! Planner parameters end to end: `NAME:key=value` on the command line and in configs, one set
//! of rows per configuration with its resolved settings in `planner_config` and the manifest,
//! and usage errors (exit 2) that name the planner's known keys.

use std::path::Path;
use std::process::{Command, Output};

use reports::read_runs;

fn run_in(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_pathbench"))
        .current_dir(dir)
        .args(args)
        .output()
        .unwrap()
}

fn usage_error(dir: &Path, args: &[&str]) -> String {
    let out = run_in(dir, args);
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(2), "pathbench {args:?}: {err}");
    err
}

#[test]
fn two_configurations_of_one_planner_get_their_own_rows() {
    let t = tempfile::tempdir().unwrap();
    let args = [
        "sweep",
        "--preset",
        "smoke",
        "--families",
        "mixed",
        "--planners",
        "potential,potential:k_rep=2,step_limit=5000,astar",
        "--out",
        "o",
    ];
    let out = run_in(t.path(), &args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let records = read_runs(&t.path().join("o/runs.csv")).unwrap();
    let of = |label: &'static str| records.iter().filter(move |r| r.planner == label);
    assert_eq!(of("potential").count(), 4);
    assert_eq!(of("astar").count(), 4);
    let tuned: Vec<_> = of("potential:k_rep=2,step_limit=5000").collect();
    assert_eq!(tuned.len(), 4);
    assert_eq!(
        tuned[0].planner_config,
        "k_att=1,conic_radius=5,k_rep=2,influence=3,step_limit_factor=4,step_limit=5000"
    );
    assert!(of("potential").all(|r| r.planner_config.contains("k_rep=25,")));
    assert!(of("astar").all(|r| r.planner_config.is_empty()));
    let manifest: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(t.path().join("o/manifest.json")).unwrap())
            .unwrap();
    assert_eq!(
        manifest["planner_configs"]["potential:k_rep=2,step_limit=5000"],
        tuned[0].planner_config
    );
    let summary = std::fs::read_to_string(t.path().join("o/summary.csv")).unwrap();
    assert!(summary.contains("potential:k_rep=2"), "{summary}");
}

#[test]
fn a_config_file_takes_specs_too() {
    let t = tempfile::tempdir().unwrap();
    let config = "preset = \"smoke\"\nfamilies = [\"rectangles\"]\nobstacles = [5]\n\
                  planners = [\"potential:influence = 4\", \"visgraph\"]\n";
    std::fs::write(t.path().join("c.toml"), config).unwrap();
    let out = run_in(t.path(), &["sweep", "--config", "c.toml", "--out", "o"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let records = read_runs(&t.path().join("o/runs.csv")).unwrap();
    assert!(
        records
            .iter()
            .any(|r| r.planner == "potential:influence=4"
                && r.planner_config.contains("influence=4"))
    );
}

#[test]
fn unknown_keys_and_bad_values_are_usage_errors() {
    let t = tempfile::tempdir().unwrap();
    let sweep = |planners: &str| {
        let args = [
            "sweep",
            "--preset",
            "smoke",
            "--planners",
            planners,
            "--out",
            "o",
        ];
        usage_error(t.path(), &args)
    };
    let err = sweep("potential:rho=2");
    assert!(
        err.contains("unknown key `rho` (known keys: k_att, conic_radius, k_rep, influence"),
        "{err}"
    );
    assert!(sweep("astar:w=2").contains("it takes no keys"));
    assert!(sweep("potential:k_rep=-1").contains("k_rep: -1 is not a number >= 0"));
    assert!(sweep("potential:k_rep").contains("`k_rep` is not key=value"));
    let same = sweep("potential,potential:k_rep=25");
    assert!(same.contains("are the same configuration"), "{same}");
    let err = usage_error(
        t.path(),
        &[
            "sweep",
            "--preset",
            "smoke",
            "--external",
            "line=python3 x.py",
            "--planners",
            "line:k=1",
            "--out",
            "o",
        ],
    );
    assert!(err.contains("external and takes no keys"), "{err}");
    assert!(!t.path().join("o").exists());
}
