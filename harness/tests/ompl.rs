//! The OMPL driver and the OMPL exports through the built binary. The tests that need the
//! driver (`peers/ompl/build.sh`) and OMPL's `ompl_benchmark_statistics` run when both are
//! there; in CI (`CI` set) a missing one fails the test, elsewhere the test prints a note and
//! passes.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use rusqlite::Connection;

fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// `what` is missing: fail in CI, otherwise say why the test is skipped.
fn missing(what: &str) -> Option<PathBuf> {
    let why = format!(
        "{what} is missing: install OMPL (apt-get install -y libompl-dev ompl-demos) and run \
         `bash peers/ompl/build.sh`"
    );
    if std::env::var_os("CI").is_some_and(|v| !v.is_empty()) {
        panic!("{why}");
    }
    eprintln!("note: skipping: {why}");
    None
}

/// The OMPL driver: $PATHBENCH_OMPL, else peers/ompl/build/pathbench-ompl.
fn driver() -> Option<PathBuf> {
    let path = std::env::var_os("PATHBENCH_OMPL")
        .map(PathBuf::from)
        .unwrap_or_else(|| repo_root().join("peers/ompl/build/pathbench-ompl"));
    if path.is_file() {
        Some(path)
    } else {
        missing(&format!("the OMPL driver {}", path.display()))
    }
}

fn converter() -> Option<PathBuf> {
    let found = std::env::var_os("PATH").and_then(|paths| {
        std::env::split_paths(&paths)
            .map(|d| d.join("ompl_benchmark_statistics"))
            .find(|p| p.is_file())
    });
    found.or_else(|| missing("ompl_benchmark_statistics (package ompl-demos)"))
}

fn pathbench(driver: Option<&Path>, args: &[&str]) -> Output {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_pathbench"));
    cmd.env_remove("PATHBENCH_OMPL").args(args);
    if let Some(d) = driver {
        cmd.arg("--ompl-driver").arg(d);
    }
    cmd.output().expect("pathbench runs")
}

fn ok(out: &Output) {
    assert!(
        out.status.success(),
        "exit {:?}\n{}",
        out.status.code(),
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn ompl_planners_without_a_driver_say_how_to_build_it() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let out = pathbench(
        None,
        &[
            "sweep",
            "--preset",
            "smoke",
            "--planners",
            "visgraph,ompl-rrtstar",
            "--out",
            out.to_str().unwrap(),
        ],
    );
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("bash peers/ompl/build.sh"), "{err}");
    assert!(err.contains("PATHBENCH_OMPL"), "{err}");
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(!dir.path().join("run/runs.csv").exists());
}

/// A sweep of the smoke maps with `planners`, one query per map.
fn smoke_run(driver: &Path, dir: &Path, planners: &str, repeats: &str) -> PathBuf {
    let out = dir.join("run");
    let o = pathbench(
        Some(driver),
        &[
            "sweep",
            "--preset",
            "smoke",
            "--queries",
            "1",
            "--repeats",
            repeats,
            "--threads",
            "1",
            "--planners",
            planners,
            "--out",
            out.to_str().unwrap(),
        ],
    );
    ok(&o);
    out
}

#[test]
fn ompl_paths_are_valid_never_beat_the_optimum_and_costs_never_rise() {
    let Some(driver) = driver() else { return };
    let dir = tempfile::tempdir().unwrap();
    let planners = "visgraph,ompl-rrtstar:time=0.1,ompl-bitstar:time=0.1,ompl-prmstar:time=0.1";
    let run = smoke_run(&driver, dir.path(), planners, "2");
    let records = reports::read_runs(&run.join("runs.csv")).unwrap();
    let ompl: Vec<_> = records
        .iter()
        .filter(|r| r.planner.starts_with("ompl-"))
        .collect();
    assert!(!ompl.is_empty());
    for r in &ompl {
        assert_ne!(r.status, reports::Status::Invalid, "{r:?}");
        assert!(r.seed_run.is_some(), "{r:?}");
        if let (Some(l), Some(o)) = (r.length, r.optimal) {
            assert!(
                l >= o * (1.0 - 1e-9),
                "{} shorter than the optimum: {r:?}",
                r.planner
            );
        }
    }
    let solved = ompl.iter().filter(|r| r.status == reports::Status::Ok);
    assert!(
        solved.clone().count() * 2 > ompl.len(),
        "most OMPL runs solve"
    );
    assert!(solved.clone().all(|r| r.time_first_s.is_some()));
    // Two seeded runs per query: seeds 1 and 2.
    let seeds: std::collections::BTreeSet<_> = ompl.iter().filter_map(|r| r.seed_run).collect();
    assert_eq!(seeds.into_iter().collect::<Vec<_>>(), [1, 2]);
    let text = std::fs::read_to_string(run.join("progress.csv")).unwrap();
    let mut last: Option<(String, f64)> = None;
    for line in text.lines().skip(1) {
        let cut = line.rfind(',').unwrap();
        let (head, cost) = (&line[..cut], line[cut + 1..].parse::<f64>().unwrap());
        let key = head[..head.rfind(',').unwrap()].to_string();
        if let Some((k, c)) = &last
            && *k == key
        {
            assert!(cost <= *c, "the best cost rose: {line}");
        }
        last = Some((key, cost));
    }
}

/// The rows of `runs` with their experiment and planner names, in id order.
type Row = (String, String, i64, Option<f64>, Option<f64>, Option<i64>);

fn runs_of(db: &Path) -> (Vec<Row>, Vec<(i64, f64, f64)>) {
    let db = Connection::open(db).unwrap();
    let mut q = db
        .prepare(
            "SELECT e.name, p.name, r.solved, r.time, r.length, r.seed_run FROM runs r \
             JOIN experiments e ON e.id = r.experimentid \
             JOIN plannerConfigs p ON p.id = r.plannerid ORDER BY r.id",
        )
        .unwrap();
    let rows = q
        .query_map([], |r| {
            Ok((
                r.get(0)?,
                r.get(1)?,
                r.get(2)?,
                r.get(3)?,
                r.get(4)?,
                r.get(5)?,
            ))
        })
        .unwrap()
        .map(Result::unwrap)
        .collect();
    let mut q = db
        .prepare("SELECT runid, time, best_cost FROM progress ORDER BY runid, time")
        .unwrap();
    let progress = q
        .query_map([], |r| Ok((r.get(0)?, r.get(1)?, r.get(2)?)))
        .unwrap()
        .map(Result::unwrap)
        .collect();
    (rows, progress)
}

fn close(a: Option<f64>, b: Option<f64>) -> bool {
    match (a, b) {
        (Some(a), Some(b)) => (a - b).abs() <= 1e-12 * a.abs().max(b.abs()).max(1.0),
        (None, None) => true,
        _ => false,
    }
}

#[test]
fn planner_arena_database_matches_the_converted_log() {
    let (Some(driver), Some(converter)) = (driver(), converter()) else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let planners = "visgraph,heightmap,ompl-rrtconnect:time=0.05,ompl-rrtstar:time=0.05";
    let run = smoke_run(&driver, dir.path(), planners, "2");
    let log = dir.path().join("bench.log");
    let direct = dir.path().join("direct.db");
    let converted = dir.path().join("converted.db");
    ok(&pathbench(
        None,
        &[
            "export",
            "ompl-log",
            run.to_str().unwrap(),
            "--out",
            log.to_str().unwrap(),
        ],
    ));
    ok(&pathbench(
        None,
        &[
            "export",
            "planner-arena",
            run.to_str().unwrap(),
            "--out",
            direct.to_str().unwrap(),
        ],
    ));
    let mut logs: Vec<PathBuf> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "log"))
        .collect();
    logs.sort();
    assert!(logs.len() > 1, "one log per scenario: {logs:?}");
    let o = Command::new(&converter)
        .arg("-d")
        .arg(&converted)
        .args(&logs)
        .current_dir(dir.path())
        .output()
        .unwrap();
    ok(&o);
    let (want, want_progress) = runs_of(&converted);
    let (got, got_progress) = runs_of(&direct);
    let records = reports::read_runs(&run.join("runs.csv")).unwrap();
    assert_eq!(want.len(), records.len());
    assert_eq!(got.len(), want.len());
    for (g, w) in got.iter().zip(&want) {
        assert_eq!(
            (&g.0, &g.1, g.2, g.5),
            (&w.0, &w.1, w.2, w.5),
            "{g:?} vs {w:?}"
        );
        assert!(close(g.3, w.3) && close(g.4, w.4), "{g:?} vs {w:?}");
    }
    assert!(!want_progress.is_empty());
    assert_eq!(got_progress.len(), want_progress.len());
    for (g, w) in got_progress.iter().zip(&want_progress) {
        assert_eq!(g.0, w.0);
        assert!(
            close(Some(g.1), Some(w.1)) && close(Some(g.2), Some(w.2)),
            "{g:?} vs {w:?}"
        );
    }
}
