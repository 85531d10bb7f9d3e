//! End-to-end tests of `pathbench import`: every fixture ROS map imports with map_server's cell
//! counts, the small ones run visgraph, astar and heightmap on 20 queries, the yaw is kept and
//! reported, polygon files and queries files import, a config's `maps` entries run in a sweep,
//! and every bad map exits 2 naming its file and field.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use reports::{Status, read_runs};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_pathbench"))
}

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn fixture(name: &str) -> String {
    root().join("fixtures").join(name).display().to_string()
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

fn import_json(args: &[&str]) -> serde_json::Value {
    let out = run_ok(&[&["import"], args].concat());
    serde_json::from_slice(&out.stdout).unwrap()
}

/// map_server's cell counts of each fixture map (fixtures/rosmaps/README.md): free, occupied,
/// unknown.
const COUNTS: [(&str, [u64; 3]); 5] = [
    ("turtlebot3_world", [7939, 795, 138722]),
    ("depot", [179481, 5947, 0]),
    ("willow_full_0.05", [549308, 13459, 538158]),
    ("stata_basement", [310278, 18384, 1920338]),
    ("intel_lab", [192948, 16796, 126655]),
];

#[test]
fn every_fixture_map_imports_with_map_servers_cell_counts() {
    for (name, [free, occupied, unknown]) in COUNTS {
        let s = import_json(&[&fixture(&format!("rosmaps/{name}.yaml")), "--queries", "3"]);
        let cells = &s["metadata"]["cells"];
        assert_eq!(cells["free"], free, "{name}");
        assert_eq!(cells["occupied"], occupied, "{name}");
        assert_eq!(cells["unknown"], unknown, "{name}");
        assert_eq!(s["id"], name);
        assert_eq!(s["metadata"]["map"], name);
        assert_eq!(s["family"], "ros");
        assert_eq!(s["queries"].as_array().unwrap().len(), 3);
    }
}

#[test]
fn small_maps_run_visgraph_astar_and_heightmap_on_20_queries() {
    let tmp = tempfile::tempdir().unwrap();
    for name in ["turtlebot3_world", "depot", "intel_lab"] {
        let scenario = tmp.path().join(format!("{name}.json"));
        let s = scenario.to_str().unwrap();
        run_ok(&[
            "import",
            &fixture(&format!("rosmaps/{name}.yaml")),
            "--out",
            s,
        ]);
        let out = tmp.path().join(name);
        let o = out.to_str().unwrap();
        let planners = "visgraph,astar,heightmap";
        run_ok(&[
            "run",
            s,
            "--planners",
            planners,
            "--repeats",
            "1",
            "--out",
            o,
        ]);
        let rows = read_runs(&out.join("runs.csv")).unwrap();
        assert_eq!(rows.len(), 60, "{name}");
        for r in &rows {
            assert_eq!(r.scenario, name);
            if r.planner == "visgraph" {
                assert_eq!(
                    r.status,
                    Status::Ok,
                    "{name} query {}: {}",
                    r.query,
                    r.reason
                );
            }
            assert_ne!(
                r.status,
                Status::Invalid,
                "{name} {} {}",
                r.planner,
                r.query
            );
        }
        assert!(out.join("index.html").is_file());
    }
}

#[test]
fn a_yaw_is_kept_and_reported_and_applied_on_request() {
    let map = fixture("rosmaps/stata_basement.yaml");
    let out = run_ok(&["import", &map, "--queries", "2"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("origin yaw 3.14 rad"), "{stderr}");
    let s: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(s["metadata"]["yaw"].to_string(), "3.14");
    assert_eq!(s["metadata"]["yaw_applied"], false);
    assert_eq!(s["metadata"]["offset"], serde_json::json!([25.9, 48.5]));
    let r = import_json(&[&map, "--queries", "2", "--apply-yaw"]);
    assert_eq!(r["metadata"]["yaw_applied"], true);
    let (w, rw) = (s["width"].as_f64().unwrap(), r["width"].as_f64().unwrap());
    assert!(rw > w && rw < w + 0.5, "{w} {rw}");
}

#[test]
fn unknown_cells_can_be_free() {
    let map = fixture("rosmaps/turtlebot3_world.yaml");
    let occupied = import_json(&[&map, "--queries", "1"]);
    let free = import_json(&[&map, "--queries", "1", "--unknown", "free"]);
    assert_ne!(occupied["obstacles"], free["obstacles"]);
    assert_eq!(free["metadata"]["unknown"], "free");
}

#[test]
fn polygon_files_and_queries_files_import() {
    let tmp = tempfile::tempdir().unwrap();
    let g = import_json(&[&fixture("polygons/rooms.geojson"), "--queries", "4"]);
    let w = import_json(&[&fixture("polygons/rooms.wkt"), "--queries", "4"]);
    assert_eq!(g["obstacles"], w["obstacles"]);
    assert_eq!(g["family"], "geojson");
    let q = tmp.path().join("q.txt");
    std::fs::write(&q, "# in the file's own coordinates\n5 5 35 25\n").unwrap();
    let s = import_json(&[
        &fixture("polygons/rooms.geojson"),
        "--workspace",
        "-1,-1,41,31",
        "--queries-file",
        q.to_str().unwrap(),
    ]);
    assert_eq!(s["queries"][0]["start"], serde_json::json!([6.0, 6.0]));
    assert_eq!(s["width"], 42.0);
    // A given query inside an obstacle names the queries file.
    std::fs::write(&q, "1 1 35 25\n").unwrap();
    let out = bin()
        .args(["import", &fixture("polygons/rooms.geojson")])
        .args(["--queries-file", q.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("q.txt") && err.contains("inside obstacle"),
        "{err}"
    );
}

#[test]
fn a_config_runs_its_maps_entries() {
    let tmp = tempfile::tempdir().unwrap();
    let cfg = tmp.path().join("maps.toml");
    let map = fixture("rosmaps/turtlebot3_world.yaml");
    std::fs::write(
        &cfg,
        format!(
            "name = \"rosmaps\"\nfamilies = []\nobstacles = []\nmaps = [{{ file = {map:?}, \
             queries = 3 }}]\nqueries = 1\nrepeats = 1\nseed = 4\nplanners = [\"visgraph\", \
             \"astar\"]\n"
        ),
    )
    .unwrap();
    let out = tmp.path().join("run");
    let o = out.to_str().unwrap();
    run_ok(&[
        "sweep",
        "--config",
        cfg.to_str().unwrap(),
        "--threads",
        "1",
        "--out",
        o,
    ]);
    let rows = read_runs(&out.join("runs.csv")).unwrap();
    assert_eq!(rows.len(), 6);
    assert!(
        rows.iter()
            .all(|r| r.scenario == "turtlebot3_world" && r.family == "ros")
    );
    let manifest = std::fs::read_to_string(out.join("manifest.json")).unwrap();
    assert!(manifest.contains("\"map_files\""), "{manifest}");
}

#[test]
fn queries_are_drawn_where_the_robot_fits() {
    let tmp = tempfile::tempdir().unwrap();
    let map = fixture("rosmaps/turtlebot3_world.yaml");
    let blocked = |radius: &str| {
        let scen = tmp.path().join(format!("q{radius}.json"));
        let s = scen.to_str().unwrap();
        let import = [
            "import",
            &map,
            "--queries",
            "20",
            "--robot-radius",
            radius,
            "--out",
            s,
        ];
        run_ok(&import);
        let out = tmp.path().join(format!("run{radius}"));
        let o = out.to_str().unwrap();
        let run = [
            "run",
            s,
            "--planners",
            "astar",
            "--robot-radius",
            "0.3",
            "--repeats",
            "1",
        ];
        run_ok(&[&run[..], &["--reference-timeout", "0", "--out", o]].concat());
        let rows = read_runs(&out.join("runs.csv")).unwrap();
        assert_eq!(rows.len(), 20);
        rows.iter()
            .filter(|r| r.reason.starts_with("endpoint_blocked"))
            .count()
    };
    // A point robot's pairs mostly stand where a robot of radius 0.3 cannot; its own never do.
    assert!(blocked("0") > 10);
    assert_eq!(blocked("0.3"), 0);
    let scen: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(tmp.path().join("q0.3.json")).unwrap())
            .unwrap();
    assert_eq!(
        scen["metadata"]["query_robot_radius"], 0.3,
        "{}",
        scen["metadata"]
    );
}

/// Runs `import FILE`, expecting exit 2 and an error naming `file` and `field`, no panic.
fn assert_bad(file: &Path, names: &str, field: &str) {
    let out = bin()
        .args(["import", file.to_str().unwrap()])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{}: {err}", file.display());
    assert!(!err.contains("panicked"), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains(names), "expected {names} in: {err}");
    assert!(
        err.contains(&format!(": {field}: ")),
        "expected {field} in: {err}"
    );
    assert!(out.stdout.is_empty());
}

#[test]
fn bad_maps_exit_2_naming_file_and_field() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    let yaml = |name: &str, body: &str| {
        let p = dir.join(name);
        std::fs::write(&p, body).unwrap();
        p
    };
    let head = "resolution: 0.05\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n";
    std::fs::write(dir.join("ok.pgm"), b"P5\n2 2\n255\n\x00\xfe\xfe\xfe").unwrap();
    let p = yaml("missing.yaml", &format!("image: gone.pgm\n{head}"));
    assert_bad(&p, "missing.yaml:1", "image");
    let p = yaml(
        "range.yaml",
        &format!("image: ok.pgm\n{head}occupied_thresh: 1.65\nfree_thresh: 0.196\n"),
    );
    assert_bad(&p, "range.yaml:5", "occupied_thresh");
    let p = yaml(
        "free.yaml",
        &format!("image: ok.pgm\n{head}occupied_thresh: 0.65\nfree_thresh: -0.2\n"),
    );
    assert_bad(&p, "free.yaml:6", "free_thresh");
    let p = yaml(
        "order.yaml",
        &format!("image: ok.pgm\n{head}occupied_thresh: 0.2\nfree_thresh: 0.6\n"),
    );
    assert_bad(&p, "order.yaml:5", "occupied_thresh");
    std::fs::write(
        dir.join("cut.pgm"),
        b"P5\n# truncated\n40 40\n255\n\x00\x00",
    )
    .unwrap();
    let p = yaml("cut.yaml", &format!("image: cut.pgm\n{head}"));
    assert_bad(&p, "cut.pgm", "pixels");
    std::fs::write(dir.join("huge.pgm"), b"P5\n100000 100000\n255\n\x00").unwrap();
    let p = yaml("huge.yaml", &format!("image: huge.pgm\n{head}"));
    assert_bad(&p, "huge.pgm", "width");
    assert_bad(&dir.join("huge.pgm"), "huge.pgm", "width");
    let p = yaml("syntax.yaml", "image: [ok.pgm\n");
    assert_bad(&p, "syntax.yaml:", "yaml");
}
