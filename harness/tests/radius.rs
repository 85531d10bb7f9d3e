//! A disc robot (`--robot-radius`) and MovingAI corner endpoints (`movingai --endpoints`), end
//! to end through the binary, and the disc robot's optimum bracketed in the library.

use std::path::Path;
use std::process::{Command, Output};

use harness::config::{Endpoints, SweepConfig, preset_base};
use harness::sweep::{build_items, movingai_item};
use planners::{Outcome, Planner, VisGraph};
use reports::{Status, read_runs};
use scenarios::grow::Arcs;
use scenarios::{Point, World};

fn pathbench(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_pathbench"))
        .args(args)
        .output()
        .unwrap()
}

fn run_ok(args: &[&str]) -> Output {
    let out = pathbench(args);
    assert!(
        out.status.success(),
        "pathbench {args:?} failed: {}\n{}",
        String::from_utf8_lossy(&out.stderr),
        String::from_utf8_lossy(&out.stdout)
    );
    out
}

fn fixture(name: &str) -> String {
    format!("{}/../fixtures/movingai/{name}", env!("CARGO_MANIFEST_DIR"))
}

fn manifest(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("manifest.json")).unwrap()).unwrap()
}

/// The any-angle rows of `arena-anyangle.tsv` (`test mesh sx sy gx gy expected`, corners) as a
/// `.scen` file of `arena.map`.
fn any_angle_scen() -> String {
    let tsv = std::fs::read_to_string(fixture("arena-anyangle.tsv")).unwrap();
    let mut scen = String::from("version 1\n");
    for line in tsv.lines().filter(|l| !l.starts_with('#') && !l.is_empty()) {
        let f: Vec<&str> = line.split('\t').collect();
        let int = |k: usize| f[k].parse::<f64>().unwrap() as usize;
        scen += &format!(
            "0\tarena.map\t49\t49\t{}\t{}\t{}\t{}\t{}\n",
            int(2),
            int(3),
            int(4),
            int(5),
            f[6]
        );
    }
    scen
}

#[test]
fn corners_put_every_any_angle_row_of_arena_within_1e_4() {
    let tmp = tempfile::tempdir().unwrap();
    let map = tmp.path().join("arena.map");
    std::fs::copy(fixture("arena.map"), &map).unwrap();
    // Beside the map as MAP.scen, so `--scen` can be left out.
    std::fs::write(tmp.path().join("arena.map.scen"), any_angle_scen()).unwrap();
    let out = tmp.path().join("o");
    run_ok(&[
        "movingai",
        "--map",
        map.to_str().unwrap(),
        "--endpoints",
        "corners",
        "--planners",
        "visgraph,astar",
        "--threads",
        "1",
        "--out",
        out.to_str().unwrap(),
    ]);
    let records = read_runs(&out.join("runs.csv")).unwrap();
    let exact: Vec<_> = records.iter().filter(|r| r.planner == "visgraph").collect();
    assert_eq!(exact.len(), 160);
    for r in &exact {
        let (length, file) = (r.length.unwrap(), r.scen_optimal.unwrap());
        assert!(
            (length - file).abs() <= 1e-4,
            "query {}: {length} vs {file}",
            r.query
        );
        assert_eq!(r.status, Status::Ok, "{}", r.reason);
    }
    // A* is not the any-angle optimum, so its longer octile paths are not checked.
    assert!(
        records
            .iter()
            .filter(|r| r.planner == "astar")
            .all(|r| r.status == Status::Ok)
    );
    let spec = &manifest(&out)["config"]["movingai"][0];
    assert_eq!(spec["endpoints"], "corners");
    assert_eq!(spec["scen_checked"], "visgraph");
    assert!(spec["scen"].as_str().unwrap().ends_with("arena.map.scen"));
}

#[test]
fn centres_on_the_any_angle_rows_are_scen_mismatches_not_collisions() {
    let tmp = tempfile::tempdir().unwrap();
    let scen = tmp.path().join("aa.scen");
    let rows: Vec<String> = any_angle_scen().lines().take(6).map(String::from).collect();
    std::fs::write(&scen, rows.join("\n")).unwrap();
    let out = tmp.path().join("o");
    let args = [
        "movingai",
        "--map",
        &fixture("arena.map"),
        "--scen",
        scen.to_str().unwrap(),
        "--planners",
        "astar",
        "--out",
        out.to_str().unwrap(),
    ];
    let output = pathbench(&args);
    assert_eq!(output.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(stderr.contains("(reason scen_mismatch)"), "{stderr}");
    let records = read_runs(&out.join("runs.csv")).unwrap();
    let bad: Vec<_> = records
        .iter()
        .filter(|r| r.status == Status::Invalid)
        .collect();
    assert!(!bad.is_empty());
    for r in bad {
        assert!(
            r.reason.starts_with("scen_mismatch: octile length "),
            "{}",
            r.reason
        );
    }
}

#[test]
fn a_corner_outside_the_map_is_an_error_for_centres() {
    let tmp = tempfile::tempdir().unwrap();
    let scen = tmp.path().join("edge.scen");
    std::fs::write(&scen, "version 1\n0\tarena.map\t49\t49\t49\t20\t1\t12\t1\n").unwrap();
    let output = pathbench(&[
        "movingai",
        "--map",
        &fixture("arena.map"),
        "--scen",
        scen.to_str().unwrap(),
        "--out",
        tmp.path().join("o").to_str().unwrap(),
    ]);
    assert_eq!(output.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        stderr.contains("edge.scen:2: start: cell (49, 20) is outside the 49 x 49 map"),
        "{stderr}"
    );
}

#[test]
fn smoke_with_a_robot_radius_keeps_every_ok_path_clear() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("s");
    let r = 0.2;
    run_ok(&[
        "sweep",
        "--preset",
        "smoke",
        "--robot-radius",
        "0.2",
        "--out",
        out.to_str().unwrap(),
    ]);
    let records = read_runs(&out.join("runs.csv")).unwrap();
    let ok: Vec<_> = records.iter().filter(|r| r.status == Status::Ok).collect();
    assert!(ok.len() * 2 > records.len(), "{} ok", ok.len());
    for rec in &ok {
        let c = rec.clearance_min.unwrap();
        assert!(
            c >= r * (1.0 - 1e-9),
            "{} {}: {c}",
            rec.scenario,
            rec.planner
        );
    }
    assert!(records.iter().all(|rec| rec.robot_radius == r));
    assert_eq!(manifest(&out)["config"]["robot_radius"], r);
}

#[test]
fn generated_queries_are_drawn_for_the_disc_robot() {
    // At this radius the point robot's queries of `typical` put some endpoints inside the grown
    // obstacles (`unsolvable`, `endpoint_blocked`) and others in cells the grown raster blocks
    // (astar `failed`).
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("t");
    run_ok(&[
        "sweep",
        "--preset",
        "typical",
        "--planners",
        "visgraph,astar",
        "--robot-radius",
        "2",
        "--out",
        out.to_str().unwrap(),
    ]);
    let records = read_runs(&out.join("runs.csv")).unwrap();
    assert_eq!(records.len(), 40);
    for rec in &records {
        assert!(
            rec.status == Status::Ok || rec.status == Status::NoPath,
            "{} {} {}: {:?} {}",
            rec.scenario,
            rec.query,
            rec.planner,
            rec.status,
            rec.reason
        );
    }
    for entry in std::fs::read_dir(out.join("scenarios")).unwrap() {
        let sc = scenarios::json::read_scenario(&entry.unwrap().path()).unwrap();
        assert_eq!(sc.metadata["query_robot_radius"], 2.0, "{}", sc.id);
    }
    let file = tmp.path().join("g.json");
    run_ok(&[
        "gen",
        "--family",
        "mixed",
        "--robot-radius",
        "2",
        "--out",
        file.to_str().unwrap(),
    ]);
    let sc = scenarios::json::read_scenario(&file).unwrap();
    assert_eq!(sc.metadata["query_robot_radius"], 2.0);
}

#[test]
fn run_with_a_radius_writes_the_original_obstacles() {
    let tmp = tempfile::tempdir().unwrap();
    let file = tmp.path().join("s.json");
    let mut params = scenarios::generators::GenParams::new(
        scenarios::generators::Family::from_name("mixed").unwrap(),
        8,
        3,
    );
    params.queries = 2;
    let scenario = scenarios::generators::generate(&params).unwrap();
    std::fs::write(&file, scenarios::json::to_json_string(&scenario)).unwrap();
    let out = tmp.path().join("o");
    run_ok(&[
        "run",
        file.to_str().unwrap(),
        "--planners",
        "visgraph",
        "--robot-radius",
        "0.5",
        "--out",
        out.to_str().unwrap(),
    ]);
    let written = std::fs::read_dir(out.join("scenarios"))
        .unwrap()
        .next()
        .unwrap()
        .unwrap()
        .path();
    let back = scenarios::json::read_scenario(&written).unwrap();
    assert_eq!(back, scenario);
    let records = read_runs(&out.join("runs.csv")).unwrap();
    assert!(records.iter().all(|r| r.robot_radius == 0.5));
}

#[test]
fn a_negative_robot_radius_is_a_usage_error() {
    let tmp = tempfile::tempdir().unwrap();
    let output = pathbench(&[
        "sweep",
        "--preset",
        "smoke",
        "--robot-radius=-1",
        "--out",
        tmp.path().join("o").to_str().unwrap(),
    ]);
    assert_eq!(output.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        stderr.contains("robot_radius: must be a finite number"),
        "{stderr}"
    );
    assert!(!tmp.path().join("o").exists());
}

/// The length of visgraph's path from `a` to `b` in `world`, `None` without one.
fn exact_length(world: &World, a: Point, b: Point) -> Option<f64> {
    let mut prepared = VisGraph.prepare(world);
    match prepared.query(a, b).outcome {
        Outcome::Path(p) => Some(p.windows(2).map(|w| (w[1] - w[0]).norm()).sum()),
        _ => None,
    }
}

/// The disc robot's exact optimum lies between visgraph's length among obstacles grown by an
/// inscribed 256-gon (contained in the exact grown obstacles: a lower bound) and the length the
/// harness records (the circumscribed 32-gon: an upper bound). The gap is at most 1 %.
#[test]
fn visgraph_in_the_grown_world_is_within_one_percent_of_the_disc_optimum() {
    let r = 0.2;
    let cfg = SweepConfig::preset("smoke").unwrap();
    let mut items: Vec<_> = build_items(&cfg, &preset_base())
        .unwrap()
        .iter()
        .map(|source| source.build().unwrap())
        .collect();
    items.push(
        movingai_item(
            Path::new(&fixture("arena.map")),
            Path::new(&fixture("arena.map.scen")),
            Some(20),
            Endpoints::Centres,
        )
        .unwrap(),
    );
    let (mut worst, mut compared) = (1.0_f64, 0);
    for item in &items {
        let world = &item.scenario.world;
        let upper_world = world.grown(r).unwrap();
        let lower_world = world.grown_with(r, Arcs::Inside { segments: 256 }).unwrap();
        for q in &item.scenario.queries {
            if !(upper_world.is_free(q.start) && upper_world.is_free(q.goal)) {
                continue;
            }
            let upper = exact_length(&upper_world, q.start, q.goal);
            let lower = exact_length(&lower_world, q.start, q.goal);
            let (Some(upper), Some(lower)) = (upper, lower) else {
                assert!(
                    upper.is_none(),
                    "{}: a path only in the larger world",
                    item.scenario.id
                );
                continue;
            };
            assert!(
                upper >= lower - 1e-9,
                "{}: {upper} < {lower}",
                item.scenario.id
            );
            worst = worst.max(upper / lower);
            compared += 1;
        }
    }
    eprintln!("disc robot r = {r}: {compared} queries, worst upper / lower = {worst:.6}");
    assert!(compared >= 40, "{compared}");
    assert!(worst <= 1.01, "{worst}");
}

#[test]
fn a_disc_robot_is_not_held_to_the_point_robots_scen_lengths() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("o");
    run_ok(&[
        "movingai",
        "--map",
        &fixture("arena.map"),
        "--limit",
        "20",
        "--planners",
        "astar",
        "--robot-radius",
        "0.2",
        "--out",
        out.to_str().unwrap(),
    ]);
    let records = read_runs(&out.join("runs.csv")).unwrap();
    assert!(records.iter().all(|r| r.status != Status::Invalid));
    assert!(records.iter().all(|r| r.scen_optimal.is_some()));
}
