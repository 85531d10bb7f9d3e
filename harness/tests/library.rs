//! The harness as a library: a crate outside the workspace (in a temporary folder, with path
//! dependencies) adds a planner with one call and gets the whole command line; its rows appear
//! in `runs.csv`, the summary and the report. Built with the `cargo` running this test, offline,
//! from the workspace's `Cargo.lock`, into `target/outside-crate` so reruns are incremental.

use std::path::{Path, PathBuf};
use std::process::Command;

/// The outside crate's planner: the straight segment, so `ok` when it is free and `invalid`
/// when it crosses an obstacle.
const MAIN_RS: &str = r#"
use planners::{Counters, Outcome, Planner, Prepared, QueryResult};
use scenarios::{Point, World};

struct Straight;
struct Ready;

impl Planner for Straight {
    fn name(&self) -> &'static str {
        "straight"
    }
    fn prepare(&self, _world: &World) -> Box<dyn Prepared> {
        Box::new(Ready)
    }
}

impl Prepared for Ready {
    fn query(&mut self, start: Point, goal: Point) -> QueryResult {
        QueryResult {
            outcome: Outcome::Path(vec![start, goal]),
            counters: Counters::default(),
        }
    }
}

harness::count_allocations!();

fn main() -> std::process::ExitCode {
    harness::Pathbench::default().planner(Straight).main()
}
"#;

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("the workspace root")
        .to_path_buf()
}

fn manifest(ws: &Path) -> String {
    let dep = |name: &str| format!("{name} = {{ path = {:?} }}\n", ws.join(name));
    format!(
        "[package]\nname = \"outside-planner\"\nversion = \"0.1.0\"\nedition = \"2024\"\n\
         publish = false\n\n[dependencies]\n{}{}{}\n[workspace]\n\n\
         [profile.dev]\nopt-level = 1\ndebug = false\n",
        dep("harness"),
        dep("planners"),
        dep("scenarios")
    )
}

#[test]
fn an_outside_crate_adds_a_planner_with_one_call() {
    let ws = workspace();
    let krate = tempfile::tempdir().expect("temp dir");
    std::fs::create_dir_all(krate.path().join("src")).unwrap();
    std::fs::write(krate.path().join("Cargo.toml"), manifest(&ws)).unwrap();
    std::fs::write(krate.path().join("src/main.rs"), MAIN_RS).unwrap();
    std::fs::copy(ws.join("Cargo.lock"), krate.path().join("Cargo.lock")).unwrap();
    let out = krate.path().join("run");
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let run = Command::new(cargo)
        .current_dir(krate.path())
        .env("CARGO_TARGET_DIR", ws.join("target/outside-crate"))
        .args([
            "run",
            "--offline",
            "--quiet",
            "--",
            "sweep",
            "--preset",
            "smoke",
        ])
        .arg("--out")
        .arg(&out)
        .output()
        .expect("cargo runs");
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let runs = std::fs::read_to_string(out.join("runs.csv")).unwrap();
    let statuses: Vec<&str> = runs
        .lines()
        .filter(|l| l.split(',').nth(6) == Some("straight"))
        .filter_map(|l| l.split(',').nth(7))
        .collect();
    assert!(statuses.contains(&"ok"), "{statuses:?}");
    assert!(statuses.contains(&"invalid"), "{statuses:?}");
    assert!(statuses.iter().all(|s| *s == "ok" || *s == "invalid"));
    assert!(
        runs.lines()
            .any(|l| l.split(',').nth(6) == Some("visgraph"))
    );
    for file in ["summary.csv", "index.html"] {
        let text = std::fs::read_to_string(out.join(file)).unwrap();
        assert!(
            text.contains("straight"),
            "{file} does not name the added planner"
        );
    }
}
