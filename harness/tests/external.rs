//! External planners through the library API: the shipped Python example and deliberately
//! broken planners, each fault recorded with its reason and no child left behind.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use harness::external::{ExternalPlanner, ExternalSpec};
use planners::{Outcome, Planner};
use scenarios::{Obstacle, Point, World};

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn spec(name: &str, command: &str) -> ExternalSpec {
    ExternalSpec::parse(&format!("{name}={command}")).unwrap()
}

fn world() -> World {
    let wall = Obstacle::rectangle(4.0, 0.0, 6.0, 8.0).unwrap();
    World::new(10.0, 10.0, 1.0, vec![wall]).unwrap()
}

fn alive(pid: &str) -> bool {
    std::fs::read_to_string(format!("/proc/{pid}/stat"))
        .is_ok_and(|s| s.split(' ').nth(2).is_none_or(|state| state != "Z"))
}

#[test]
fn straight_line_planner_answers_every_query() {
    let script = repo().join("examples/external/straight_line.py");
    let command = format!("python3 {}", script.display());
    let planner = ExternalPlanner::probe(&spec("line", &command), Duration::from_secs(10)).unwrap();
    assert_eq!(planner.name(), "line");
    assert_eq!(planner.hello().precision, "f64");
    let mut prepared = planner.prepare(&world());
    let (s, g) = (Point::new(1.0, 1.0), Point::new(9.0, 1.0));
    let r = prepared.query(s, g);
    assert_eq!(r.outcome, Outcome::Path(vec![s, g]));
    assert!(prepared.own_query_ns().is_some());
    assert!(prepared.own_prepare_ns().is_some());
}

#[test]
fn a_command_that_cannot_start_is_refused_up_front() {
    let err = ExternalPlanner::probe(
        &spec("nope", "/nonexistent/planner --x"),
        Duration::from_secs(5),
    )
    .err()
    .unwrap()
    .to_string();
    assert!(err.contains("nope: cannot start"), "{err}");
    let err = ExternalPlanner::probe(&spec("mute", "true"), Duration::from_secs(5))
        .err()
        .unwrap()
        .to_string();
    assert!(err.contains("did not answer hello"), "{err}");
}

fn misbehaving(mode: &str, limit: Duration) -> (Outcome, Vec<String>, Duration) {
    let dir = tempfile::tempdir().unwrap();
    let pids = dir.path().join("pids");
    let script = repo().join("harness/tests/planners/misbehave.py");
    let command = format!("python3 {} {mode} {}", script.display(), pids.display());
    let planner = ExternalPlanner::probe(&spec(mode, &command), limit).unwrap();
    let t = Instant::now();
    let outcome = {
        let mut prepared = planner.prepare(&world());
        prepared
            .query(Point::new(1.0, 1.0), Point::new(9.0, 1.0))
            .outcome
    };
    let took = t.elapsed();
    let pids = std::fs::read_to_string(&pids).unwrap();
    (outcome, pids.lines().map(String::from).collect(), took)
}

#[test]
fn a_crash_a_hang_and_garbage_are_named_and_leave_no_process() {
    let limit = Duration::from_secs(2);
    for (mode, reason) in [
        ("crash", "crashed"),
        ("garbage", "protocol_error"),
        ("hang", "no_reply"),
        ("fork", "no_reply"),
    ] {
        let (outcome, pids, took) = misbehaving(mode, limit);
        assert_eq!(outcome, Outcome::Failed(reason), "{mode}");
        assert!(took < limit + Duration::from_secs(2), "{mode}: {took:?}");
        std::thread::sleep(Duration::from_millis(100));
        for pid in &pids {
            assert!(!alive(pid), "{mode}: process {pid} outlived its planner");
        }
    }
}

fn pathbench(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_pathbench"))
        .args(args)
        .current_dir(repo())
        .output()
        .unwrap()
}

/// `pathbench sweep --preset smoke ARGS --out OUT`.
fn smoke_sweep(args: &[&str], out: &Path) -> std::process::Output {
    let out = out.to_str().unwrap();
    pathbench(&[&["sweep", "--preset", "smoke"], args, &["--out", out]].concat())
}

#[test]
fn a_smoke_sweep_records_the_straight_line_planner() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let run = smoke_sweep(
        &[
            "--families",
            "rectangles,mixed",
            "--external",
            "line=python3 examples/external/straight_line.py",
            "--planners",
            "line,visgraph",
        ],
        &out,
    );
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let records = reports::read_runs(&out.join("runs.csv")).unwrap();
    let line: Vec<_> = records.iter().filter(|r| r.planner == "line").collect();
    assert_eq!(line.len(), 8);
    for r in &line {
        let straight = r.optimal.map(|o| (o - r.length.unwrap()).abs() < 1e-9);
        match r.status {
            reports::Status::Ok => assert_eq!(straight, Some(true), "{r:?}"),
            reports::Status::Invalid => assert_ne!(straight, Some(true), "{r:?}"),
            other => panic!("unexpected status {other:?}: {r:?}"),
        }
        assert!(r.own_query_ns.is_some() && r.query_ns >= r.own_query_ns.unwrap());
    }
    assert!(line.iter().any(|r| r.status == reports::Status::Invalid));
    let summary = std::fs::read_to_string(out.join("summary.csv")).unwrap();
    assert!(summary.contains("line"), "{summary}");
}

#[test]
fn a_planner_that_fails_its_handshake_stops_the_sweep_before_out_is_made() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let run = smoke_sweep(&["--external", "mute=true", "--planners", "mute"], &out);
    let err = String::from_utf8_lossy(&run.stderr);
    assert_eq!(run.status.code(), Some(2), "{err}");
    assert!(err.contains("did not answer hello"), "{err}");
    assert!(!out.exists(), "{err}");
}

#[test]
fn misbehaving_planners_are_recorded_per_run_and_the_sweep_finishes() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let pids = dir.path().join("pids");
    let script = repo().join("harness/tests/planners/misbehave.py");
    let ext = |mode: &str| {
        format!(
            "{mode}=python3 {} {mode} {}",
            script.display(),
            pids.display()
        )
    };
    let (crash, hang, garbage) = (ext("crash"), ext("hang"), ext("garbage"));
    let run = pathbench(&[
        "sweep",
        "--preset",
        "smoke",
        "--families",
        "rectangles",
        "--obstacles",
        "5",
        "--timeout",
        "1",
        "--external",
        &crash,
        "--external",
        &hang,
        "--external",
        &garbage,
        "--planners",
        "crash,hang,garbage,astar",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let records = reports::read_runs(&out.join("runs.csv")).unwrap();
    let of = |p: &str| -> Vec<(reports::Status, String)> {
        records
            .iter()
            .filter(|r| r.planner == p)
            .map(|r| (r.status, r.reason.clone()))
            .collect()
    };
    assert!(
        of("crash")
            .iter()
            .all(|(s, r)| *s == reports::Status::Failed && r == "crashed")
    );
    assert!(
        of("garbage")
            .iter()
            .all(|(s, r)| *s == reports::Status::Failed && r == "protocol_error")
    );
    assert!(
        of("hang")
            .iter()
            .all(|(s, _)| *s == reports::Status::Timeout),
        "{:?}",
        of("hang")
    );
    assert!(of("astar").iter().all(|(s, _)| *s == reports::Status::Ok));
    assert_eq!(of("crash").len(), 2);
    let err = String::from_utf8_lossy(&run.stderr);
    let warned = "warning: external planner garbage: protocol_error: ";
    assert_eq!(err.matches(warned).count(), 1, "the detail, once: {err}");
    std::thread::sleep(Duration::from_millis(300));
    for pid in std::fs::read_to_string(&pids).unwrap().lines() {
        assert!(!alive(pid), "process {pid} outlived the sweep");
    }
}

#[test]
fn ctrl_c_twice_leaves_no_child_behind() {
    let dir = tempfile::tempdir().unwrap();
    let pids = dir.path().join("pids");
    let script = repo().join("harness/tests/planners/misbehave.py");
    let hang = format!("hang=python3 {} fork {}", script.display(), pids.display());
    let mut sweep = std::process::Command::new(env!("CARGO_BIN_EXE_pathbench"))
        .args(["sweep", "--preset", "smoke", "--families", "rectangles"])
        .args(["--external", &hang, "--planners", "hang", "--timeout", "60"])
        .arg("--out")
        .arg(dir.path().join("run"))
        .current_dir(repo())
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let deadline = Instant::now() + Duration::from_secs(30);
    while std::fs::read_to_string(&pids).map_or(0, |s| s.lines().count()) < 3 {
        assert!(
            Instant::now() < deadline,
            "the planner never started its grandchild"
        );
        std::thread::sleep(Duration::from_millis(50));
    }
    let interrupt = || {
        let pid = sweep.id().to_string();
        let sent = std::process::Command::new("kill")
            .args(["-INT", &pid])
            .status();
        assert!(sent.unwrap().success());
    };
    interrupt();
    std::thread::sleep(Duration::from_millis(300));
    interrupt();
    let status = sweep.wait().unwrap();
    assert_eq!(status.code(), Some(130));
    std::thread::sleep(Duration::from_millis(300));
    for pid in std::fs::read_to_string(&pids).unwrap().lines() {
        assert!(!alive(pid), "process {pid} outlived the interrupted sweep");
    }
}
