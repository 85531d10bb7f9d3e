//! End-to-end tests of the `pathbench` binary: the smoke sweep's outputs, `run` on a
//! hand-written scenario, interruption and resume, shards and merge, and bad input.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

use reports::{COLUMNS, RunRecord, Status, read_runs};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_pathbench"))
}

fn run_ok(args: &[&str]) -> Output {
    let out = bin().args(args).output().unwrap();
    assert!(
        out.status.success(),
        "pathbench {args:?} failed: {}\n{}",
        String::from_utf8_lossy(&out.stderr),
        String::from_utf8_lossy(&out.stdout)
    );
    out
}

fn stderr_of(args: &[&str]) -> (i32, String) {
    let out = bin().args(args).output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// The deterministic part of a record: everything but the timing, calibration and heap columns.
fn deterministic(r: &RunRecord) -> String {
    let mut r = r.clone();
    r.model_ns = 0;
    r.query_ns = 0;
    r.model_mean_ns = 0;
    r.query_mean_ns = 0;
    r.peak_bytes = None;
    r.calibration_ns = 0;
    format!("{r:?}")
}

fn keyed(dir: &Path) -> BTreeMap<reports::record::RunKey, String> {
    read_runs(&dir.join("runs.csv"))
        .unwrap()
        .iter()
        .map(|r| (r.key(), deterministic(r)))
        .collect()
}

#[test]
fn smoke_sweep_writes_every_output() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("s");
    let o = out.to_str().unwrap();
    run_ok(&["sweep", "--preset", "smoke", "--out", o]);
    for f in [
        "runs.csv",
        "summary.csv",
        "paths.jsonl",
        "manifest.json",
        "index.html",
    ] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    let header = std::fs::read_to_string(out.join("runs.csv")).unwrap();
    assert_eq!(header.lines().next().unwrap(), COLUMNS.join(","));
    let records = read_runs(&out.join("runs.csv")).unwrap();
    for planner in ["heightmap", "heightmap+", "visgraph", "astar", "potential"] {
        assert!(
            records.iter().any(|r| r.planner == planner),
            "no {planner} records"
        );
    }
    // Every family x 2 counts x 1 map x 2 queries x 5 planners.
    let families = scenarios::generators::FAMILIES.len();
    assert_eq!(records.len(), families * 2 * 2 * 5);
    for r in records.iter().filter(|r| r.planner == "visgraph") {
        assert!(matches!(r.status, Status::Ok | Status::Unsolvable), "{r:?}");
        if r.status == Status::Ok {
            assert!((r.ratio.unwrap() - 1.0).abs() < 1e-9, "{r:?}");
        }
    }
    for r in records.iter().filter(|r| r.status == Status::Ok) {
        assert!(
            r.ratio.is_none_or(|x| x >= 1.0 - 1e-9),
            "shorter than the optimum: {r:?}"
        );
    }
    let paths = std::fs::read_to_string(out.join("paths.jsonl")).unwrap();
    assert_eq!(paths.lines().count(), records.len());
    let scenarios = std::fs::read_dir(out.join("scenarios")).unwrap().count();
    assert_eq!(scenarios, families * 2);
    let manifest: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("manifest.json")).unwrap()).unwrap();
    assert_eq!(manifest["complete"], true);
    assert_eq!(manifest["config"]["name"], "smoke");
    check_plots(&out);
}

/// Every chart of a sweep exists as SVG and PNG, each a valid file of non-trivial size, and
/// the page embeds them without anything external.
fn check_plots(out: &Path) {
    let charts = [
        "fig14_runtime",
        "optimality",
        "success",
        "handled",
        "query_box",
    ];
    let gallery: Vec<PathBuf> = std::fs::read_dir(out.join("plots/gallery"))
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .collect();
    assert!(
        gallery
            .iter()
            .any(|p| p.extension().is_some_and(|e| e == "png")),
        "no gallery PNG"
    );
    let mut files: Vec<PathBuf> = charts
        .iter()
        .flat_map(|c| ["svg", "png"].map(|e| out.join(format!("plots/{c}.{e}"))))
        .collect();
    files.extend(gallery);
    for f in &files {
        let bytes = std::fs::read(f).unwrap_or_else(|e| panic!("{}: {e}", f.display()));
        if f.extension().is_some_and(|e| e == "png") {
            assert!(
                bytes.len() > 2048 && bytes.starts_with(b"\x89PNG\r\n\x1a\n"),
                "{}",
                f.display()
            );
            let (w, h) = (
                u32::from_be_bytes(bytes[16..20].try_into().unwrap()),
                u32::from_be_bytes(bytes[20..24].try_into().unwrap()),
            );
            assert!(w >= 400 && h >= 300, "{}: {w} x {h}", f.display());
        } else {
            let text = String::from_utf8(bytes).unwrap();
            assert!(
                text.len() > 1024 && text.contains("<svg") && text.trim_end().ends_with("</svg>"),
                "{}",
                f.display()
            );
        }
    }
    let page = std::fs::read_to_string(out.join("index.html")).unwrap();
    assert!(
        !page.contains("<script src") && !page.contains("src=\"http"),
        "external content in index.html"
    );
    for c in charts {
        assert!(page.contains(c), "index.html lacks {c}");
    }
}

#[test]
fn run_on_a_hand_written_scenario_matches_an_independent_optimum() {
    // A 20 x 10 workspace, one wall from y = 0 to y = 7 at x in [9, 11]; start (2, 2), goal
    // (18, 2). The shortest path goes over the wall's top corners (9, 7) and (11, 7):
    // |(2,2)-(9,7)| + 2 + |(11,7)-(18,2)| = 2 sqrt(74) + 2.
    let text = r#"{
      "id": "wall", "family": "file", "seed": 0, "width": 20, "height": 10, "cell_size": 0.5,
      "obstacles": [{"vertices": [[9, 0], [11, 0], [11, 7], [9, 7]]}],
      "queries": [{"start": [2, 2], "goal": [18, 2]}, {"start": [2, 9], "goal": [18, 9]}]
    }"#;
    let tmp = tempfile::tempdir().unwrap();
    let file = tmp.path().join("wall.json");
    std::fs::write(&file, text).unwrap();
    let out = tmp.path().join("r");
    let o = run_ok(&[
        "run",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--repeats",
        "1",
    ]);
    let table = String::from_utf8_lossy(&o.stdout);
    assert!(table.contains("visgraph"), "{table}");
    let records = read_runs(&out.join("runs.csv")).unwrap();
    let vg: Vec<_> = records.iter().filter(|r| r.planner == "visgraph").collect();
    let expected = 2.0 * 74f64.sqrt() + 2.0;
    assert!(
        (vg[0].length.unwrap() - expected).abs() < 1e-9,
        "{:?}",
        vg[0]
    );
    assert!((vg[1].length.unwrap() - 16.0).abs() < 1e-9, "{:?}", vg[1]);
    assert!(records.iter().all(|r| r.optimal.is_some()));
}

fn wait_for_rows(file: &Path, rows: usize, limit: Duration) -> bool {
    let t = Instant::now();
    while t.elapsed() < limit {
        if std::fs::read_to_string(file).map_or(0, |s| s.lines().count()) > rows {
            return true;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    false
}

const INTERRUPT_SWEEP: [&str; 12] = [
    "sweep",
    "--preset",
    "smoke",
    "--families",
    "mixed,traps,irregular",
    "--obstacles",
    "20,40",
    "--queries",
    "3",
    "--threads",
    "1",
    "--out",
];

/// Starts the interruption sweep into `dir` in the background; returns it and its arguments.
fn spawn_interrupt_sweep(dir: &Path) -> (std::process::Child, Vec<String>) {
    let mut args: Vec<String> = INTERRUPT_SWEEP.iter().map(|s| s.to_string()).collect();
    args.push(dir.to_str().unwrap().to_string());
    let child = bin()
        .args(&args)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    (child, args)
}

#[test]
fn killed_sweep_keeps_whole_rows_and_resume_completes_it() {
    let tmp = tempfile::tempdir().unwrap();
    let full = tmp.path().join("full");
    let mut args = INTERRUPT_SWEEP.to_vec();
    let full_s = full.to_str().unwrap().to_string();
    args.push(&full_s);
    run_ok(&args);

    let cut = tmp.path().join("cut");
    let (mut child, args) = spawn_interrupt_sweep(&cut);
    assert!(
        wait_for_rows(&cut.join("runs.csv"), 5, Duration::from_secs(60)),
        "no rows appeared"
    );
    child.kill().unwrap();
    child.wait().unwrap();
    let partial = read_runs(&cut.join("runs.csv")).unwrap();
    let total = read_runs(&full.join("runs.csv")).unwrap().len();
    assert!(
        partial.len() < total,
        "the sweep finished before it was killed"
    );
    let mut args: Vec<&str> = args.iter().map(String::as_str).collect();
    args.push("--resume");
    run_ok(&args);
    assert_eq!(keyed(&cut), keyed(&full));
}

/// Ctrl-C (SIGINT) and SIGTERM (what Slurm and `kill` send) stop the same way: the runs in
/// progress finish, the manifest says the run was interrupted, and the exit code is 130.
#[test]
fn ctrl_c_and_sigterm_stop_cleanly_with_exit_130() {
    let tmp = tempfile::tempdir().unwrap();
    for signal in ["-INT", "-TERM"] {
        let dir = tmp.path().join(&signal[1..]);
        let (mut child, _) = spawn_interrupt_sweep(&dir);
        assert!(wait_for_rows(
            &dir.join("runs.csv"),
            3,
            Duration::from_secs(60)
        ));
        let status = Command::new("kill")
            .args([signal, &child.id().to_string()])
            .status()
            .unwrap();
        assert!(status.success());
        let code = child.wait().unwrap().code();
        let manifest = std::fs::read_to_string(dir.join("manifest.json")).unwrap();
        if code == Some(0) {
            continue; // it finished in the meantime: nothing to check
        }
        assert_eq!(code, Some(130), "{signal}");
        assert!(
            manifest.contains("\"interrupted\": true"),
            "{signal}: {manifest}"
        );
        read_runs(&dir.join("runs.csv")).unwrap();
    }
}

#[test]
fn shards_merge_to_the_unsharded_records() {
    let tmp = tempfile::tempdir().unwrap();
    let p = |n: &str| tmp.path().join(n).to_str().unwrap().to_string();
    let base = [
        "sweep",
        "--preset",
        "smoke",
        "--families",
        "mixed,types,mazes",
        "--out",
    ];
    let (whole, a, b, merged) = (p("whole"), p("a"), p("b"), p("merged"));
    run_ok(&[&base[..], &[whole.as_str()]].concat());
    run_ok(&[&base[..], &[a.as_str(), "--shard", "1/2"]].concat());
    run_ok(&[&base[..], &[b.as_str(), "--shard", "2/2"]].concat());
    run_ok(&["merge", &a, &b, "--out", &merged]);
    assert_eq!(keyed(Path::new(&merged)), keyed(Path::new(&whole)));
    assert!(keyed(Path::new(&a)).len() < keyed(Path::new(&whole)).len());
    assert!(Path::new(&merged).join("index.html").is_file());
    let (code, err) = stderr_of(&["merge", &a, &a, "--out", &p("twice")]);
    assert_eq!(code, 2);
    assert!(err.contains("is given twice"), "{err}");
}

fn bad(args: &[&str], needle: &str) {
    let (code, err) = stderr_of(args);
    assert_eq!(code, 2, "{args:?}: {err}");
    assert!(
        err.contains(needle),
        "{args:?}: expected `{needle}` in: {err}"
    );
    assert_eq!(
        err.trim().lines().count(),
        1,
        "{args:?}: not one line: {err}"
    );
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn bad_input_is_a_one_line_error_with_exit_2() {
    let tmp = tempfile::tempdir().unwrap();
    let out = |n: &str| tmp.path().join(n).to_str().unwrap().to_string();
    let o = out("x");
    bad(
        &["sweep", "--preset", "nope", "--out", &o],
        "unknown preset `nope`",
    );
    bad(
        &[
            "sweep",
            "--preset",
            "smoke",
            "--planners",
            "dstar",
            "--out",
            &o,
        ],
        "unknown planner `dstar`",
    );
    bad(
        &[
            "sweep",
            "--preset",
            "smoke",
            "--families",
            "lava",
            "--out",
            &o,
        ],
        "unknown family `lava`",
    );
    bad(
        &["sweep", "--preset", "smoke", "--maps", "0", "--out", &o],
        "maps",
    );
    bad(
        &["sweep", "--preset", "smoke", "--shard", "3/2", "--out", &o],
        "--shard",
    );
    bad(
        &[
            "sweep",
            "--preset",
            "smoke",
            "--obstacles",
            "100000",
            "--out",
            &o,
        ],
        "100000 obstacles",
    );
    bad(
        &["sweep", "--config", &out("missing.toml"), "--out", &o],
        "missing.toml",
    );
    let cfg = tmp.path().join("bad.toml");
    std::fs::write(&cfg, "name = \"b\"\nfamilies = [\"mixed\"]\nobstacles = [5]\nmaps = 1\nqueries = 1\nrepeats = 1\nseed = 1\nplanners = [\"astar\"]\ncell_size = 0.001\n").unwrap();
    bad(
        &["sweep", "--config", cfg.to_str().unwrap(), "--out", &o],
        "cells",
    );
    std::fs::write(&cfg, "name = \"b\"\nfamilies = 5\n").unwrap();
    bad(
        &["sweep", "--config", cfg.to_str().unwrap(), "--out", &o],
        "bad.toml:2: families: invalid type",
    );
    let scen = tmp.path().join("s.json");
    std::fs::write(&scen, "{\"id\": 1}").unwrap();
    bad(&["run", scen.to_str().unwrap(), "--out", &o], "s.json");
    bad(&["run", &out("none.json"), "--out", &o], "none.json");
    bad(&["gen", "--family", "lava"], "unknown family `lava`");
    let (code, err) = stderr_of(&["sweep", "--maps", "-3", "--out", &o]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("'-3'"), "{err}");
    // An unwritable output folder: a path under a regular file.
    let file = tmp.path().join("plain");
    std::fs::write(&file, "x").unwrap();
    bad(
        &[
            "sweep",
            "--preset",
            "smoke",
            "--out",
            file.join("sub").to_str().unwrap(),
        ],
        "cannot create the output folder",
    );
    assert!(
        !PathBuf::from(&o).join("runs.csv").exists(),
        "a failed run left records behind"
    );
}

#[test]
fn gen_writes_a_scenario_that_run_accepts() {
    let tmp = tempfile::tempdir().unwrap();
    let file = tmp.path().join("g.json");
    run_ok(&[
        "gen",
        "--family",
        "traps",
        "--obstacles",
        "8",
        "--seed",
        "3",
        "--out",
        file.to_str().unwrap(),
    ]);
    let s = scenarios::json::read_scenario(&file).unwrap();
    assert_eq!(s.family, "traps");
    let out = tmp.path().join("r");
    run_ok(&[
        "run",
        file.to_str().unwrap(),
        "--planners",
        "visgraph,astar",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(read_runs(&out.join("runs.csv")).unwrap().len(), 2);
}

#[test]
fn movingai_checks_astar_against_the_scen_file() {
    let fx = concat!(env!("CARGO_MANIFEST_DIR"), "/../fixtures/movingai/");
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("m");
    run_ok(&[
        "movingai",
        "--map",
        &format!("{fx}arena.map"),
        "--scen",
        &format!("{fx}arena.map.scen"),
        "--planners",
        "astar,visgraph",
        "--limit",
        "40",
        "--out",
        out.to_str().unwrap(),
    ]);
    let records = read_runs(&out.join("runs.csv")).unwrap();
    assert_eq!(records.len(), 80);
    for r in records.iter().filter(|r| r.planner == "astar") {
        assert_eq!(r.status, Status::Ok, "{r:?}");
        assert!(
            (r.length.unwrap() - r.scen_optimal.unwrap()).abs() < 1e-4,
            "{r:?}"
        );
        assert!(r.ratio.unwrap() >= 1.0 - 1e-9);
    }
}

#[test]
fn reference_timeout_zero_skips_the_reference_and_says_so() {
    let text = r#"{
      "id": "wall", "family": "file", "seed": 0, "width": 20, "height": 10, "cell_size": 0.5,
      "obstacles": [{"vertices": [[9, 0], [11, 0], [11, 7], [9, 7]]}],
      "queries": [{"start": [2, 2], "goal": [18, 2]}]
    }"#;
    let tmp = tempfile::tempdir().unwrap();
    let file = tmp.path().join("wall.json");
    std::fs::write(&file, text).unwrap();
    let out = tmp.path().join("r");
    let (f, o) = (file.to_str().unwrap(), out.to_str().unwrap());
    let args = [
        "run",
        f,
        "--out",
        o,
        "--repeats",
        "1",
        "--planners",
        "astar,visgraph",
    ];
    let done = run_ok(&[&args[..], &["--reference-timeout", "0"]].concat());
    let stderr = String::from_utf8_lossy(&done.stderr);
    assert!(
        stderr.contains("2 rows have no optimum (optimal_status: 2 skipped)"),
        "{stderr}"
    );
    let records = read_runs(&out.join("runs.csv")).unwrap();
    assert!(
        records
            .iter()
            .all(|r| r.optimal.is_none()
                && r.optimal_status == Some(reports::OptimalStatus::Skipped))
    );
    let summary = std::fs::read_to_string(out.join("summary.csv")).unwrap();
    assert!(
        summary.lines().nth(1).unwrap().contains(",1,0,0,0,0,1,"),
        "{summary}"
    );
    let html = std::fs::read_to_string(out.join("index.html")).unwrap();
    assert!(html.contains("2 of 2 runs have no exact optimum"), "{html}");
    let again = tmp.path().join("r2");
    let a = again.to_str().unwrap();
    let done = run_ok(&[
        "run",
        f,
        "--out",
        a,
        "--repeats",
        "1",
        "--planners",
        "astar",
    ]);
    assert!(!String::from_utf8_lossy(&done.stderr).contains("no optimum"));
    let records = read_runs(&again.join("runs.csv")).unwrap();
    assert_eq!(records[0].optimal_status, Some(reports::OptimalStatus::Ok));
    let (code, err) = stderr_of(&[&args[..], &["--reference-timeout=-1"]].concat());
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--reference-timeout:"), "{err}");
}

#[test]
fn planners_all_runs_every_built_in_and_external_planner() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("all");
    let line = concat!(
        "line=python3 ",
        env!("CARGO_MANIFEST_DIR"),
        "/../examples/external/straight_line.py"
    );
    run_ok(&[
        "sweep",
        "--preset",
        "smoke",
        "--families",
        "rectangles",
        "--obstacles",
        "5",
        "--planners",
        "all",
        "--external",
        line,
        "--out",
        out.to_str().unwrap(),
    ]);
    let mut seen: Vec<String> = read_runs(&out.join("runs.csv"))
        .unwrap()
        .into_iter()
        .map(|r| r.planner)
        .collect();
    seen.sort();
    seen.dedup();
    let mut want: Vec<String> = planners::catalogue::names(|_| true)
        .into_iter()
        .map(String::from)
        .chain(["line".to_string()])
        .collect();
    want.sort();
    assert_eq!(seen, want);
}

#[test]
fn a_bare_pathbench_prints_help_and_runs_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let out = bin().current_dir(dir.path()).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    let help = String::from_utf8_lossy(&out.stdout);
    assert!(
        help.contains("Usage: pathbench") && help.contains("sweep"),
        "{help}"
    );
    assert!(String::from_utf8_lossy(&out.stderr).contains("try `pathbench sweep`"));
    assert!(!dir.path().join("results").exists());
}

#[test]
fn a_sweep_ends_with_a_table_per_planner() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o");
    let args = [
        "sweep",
        "--preset",
        "smoke",
        "--families",
        "mixed",
        "--obstacles",
        "5",
        "--planners",
        "heightmap,visgraph",
        "--out",
    ];
    let done = run_ok(&[&args[..], &[out.to_str().unwrap()]].concat());
    let text = String::from_utf8_lossy(&done.stdout);
    let lines: Vec<&str> = text.lines().collect();
    assert!(
        lines[0].starts_with("planner") && lines[0].contains("ratio (n="),
        "{text}"
    );
    assert!(
        lines[1].starts_with("heightmap") && lines[2].starts_with("visgraph"),
        "{text}"
    );
    assert!(lines[3].starts_with("pathbench: records in"), "{text}");
}

#[test]
fn a_map_that_cannot_be_generated_is_refused_before_anything_is_written() {
    let dir = tempfile::tempdir().unwrap();
    let config = dir.path().join("far.toml");
    std::fs::write(
        &config,
        "preset = \"smoke\"\nname = \"far\"\nfamilies = [\"rectangles\"]\nobstacles = [5]\n\
         maps = 3\nplanners = [\"astar\"]\nmin_separation = 1000.0\n",
    )
    .unwrap();
    let out = dir.path().join("o");
    bad(
        &[
            "sweep",
            "--config",
            config.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ],
        "rectangles with 5 obstacles, map 0:",
    );
    assert!(!out.exists(), "a refused sweep wrote {}", out.display());
}

/// A sweep generates each map where it runs it: the records and scenario files are the same
/// whatever the number of workers, and every scenario of the run has its file.
#[test]
fn maps_generated_by_the_workers_give_the_same_records_as_one_worker() {
    let dir = tempfile::tempdir().unwrap();
    let folder = |threads: &str| {
        let out = dir.path().join(format!("t{threads}"));
        run_ok(&[
            "sweep",
            "--families",
            "rectangles,mixed",
            "--obstacles",
            "3,6",
            "--maps",
            "4",
            "--queries",
            "3",
            "--planners",
            "astar,visgraph",
            "--threads",
            threads,
            "--out",
            out.to_str().unwrap(),
        ]);
        out
    };
    let (one, two) = (folder("1"), folder("2"));
    assert_eq!(keyed(&one).len(), 2 * 2 * 4 * 3 * 2);
    assert_eq!(keyed(&one), keyed(&two));
    let files = |d: &Path| {
        let mut names: Vec<_> = std::fs::read_dir(d.join("scenarios"))
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        names.sort();
        names
    };
    assert_eq!(files(&one).len(), 16);
    assert_eq!(files(&one), files(&two));
    for name in files(&one) {
        let a = std::fs::read(one.join("scenarios").join(&name)).unwrap();
        assert_eq!(a, std::fs::read(two.join("scenarios").join(&name)).unwrap());
    }
}
