//! Scenario JSON: exact round trips and an exact message for every kind of bad input.

use std::path::PathBuf;

use proptest::prelude::*;
use scenarios::json::{parse_scenario, read_scenario, to_json_string, write_scenario};
use scenarios::movingai::MovingAiMap;
use scenarios::{LoadError, Obstacle, Point, Query, Scenario, World};

fn fixture(name: &str) -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../fixtures/movingai")).join(name)
}

fn sample() -> Scenario {
    let p = |x: f64, y: f64| Point::new(x, y);
    let ring = vec![p(1.0, 1.0), p(9.0, 1.0), p(9.0, 9.0), p(1.0, 9.0)];
    let hole = vec![p(3.0, 3.0), p(3.0, 7.0), p(7.0, 7.0), p(7.0, 3.0)];
    let obstacles = vec![
        Obstacle::with_holes(ring, vec![hole]).unwrap(),
        Obstacle::new(vec![
            p(0.1, 10.3),
            p(1.0 / 3.0, 10.0),
            p(2.0f64.sqrt(), 11.7),
        ])
        .unwrap(),
    ];
    let world = World::new(12.5, 12.0, 0.25, obstacles).unwrap();
    let queries = vec![
        Query {
            start: p(0.0, 0.0),
            goal: p(5.0, 5.0),
        },
        Query {
            start: p(1e-300, 12.0),
            goal: p(12.5, 0.1 + 0.2),
        },
    ];
    Scenario::new("sample-1", "file", u64::MAX, world, queries).unwrap()
}

#[test]
fn write_then_read_gives_an_equal_scenario() {
    let s = sample();
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("sample.json");
    write_scenario(&s, &path).unwrap();
    assert_eq!(read_scenario(&path).unwrap(), s);
    let text = to_json_string(&s);
    assert_eq!(parse_scenario(&text, "s.json").unwrap(), s);
    assert!(
        text.contains("\"holes\"") && text.contains("0.30000000000000004"),
        "{text}"
    );
    assert_eq!(
        text.matches("\"holes\"").count(),
        1,
        "empty holes are omitted: {text}"
    );
}

#[test]
fn traced_movingai_world_round_trips() {
    let world = MovingAiMap::read(&fixture("arena.map")).unwrap().to_world();
    let s = Scenario::new("arena", "movingai", 0, world, vec![]).unwrap();
    assert_eq!(
        parse_scenario(&to_json_string(&s), "arena.json").unwrap(),
        s
    );
}

proptest! {
    #[test]
    fn random_numbers_round_trip(
        w in 1e-3f64..1e6, h in 1e-3f64..1e6,
        fx in prop::collection::vec((0.0f64..1.0, 0.0f64..1.0), 1..6),
    ) {
        let queries: Vec<Query> = fx
            .iter()
            .map(|&(a, b)| Query { start: Point::new(a * w, b * h), goal: Point::new(b * w, a * h) })
            .collect();
        let ob = Obstacle::new(vec![Point::new(-w, -h), Point::new(-w / 3.0, -h), Point::new(-w, -h / 7.0)]).unwrap();
        let world = World::new(w, h, w.max(h) / 1000.0, vec![ob]).unwrap();
        let s = Scenario::new("p", "prop", 3, world, queries).unwrap();
        prop_assert_eq!(parse_scenario(&to_json_string(&s), "p.json").unwrap(), s);
    }

    #[test]
    fn arbitrary_text_never_panics(text in "\\PC*") {
        let _ = parse_scenario(&text, "p.json");
    }
}

const OK: &str = r#"{"id": "a", "family": "f", "seed": 1, "width": 10, "height": 10, "cell_size": 1,
"obstacles": [{"vertices": [[2, 2], [4, 2], [4, 4], [2, 4]]}],
"queries": [{"start": [1, 1], "goal": [9, 9]}]}"#;

fn err(text: &str) -> String {
    parse_scenario(text, "bad.json").unwrap_err().to_string()
}

#[test]
fn the_base_document_is_valid() {
    let s = parse_scenario(OK, "ok.json").unwrap();
    assert_eq!(
        (s.id.as_str(), s.seed, s.world.obstacles().len()),
        ("a", 1, 1)
    );
}

#[test]
fn bad_documents_name_file_line_and_field() {
    let cases = [
        (
            OK.replace("\"width\": 10, ", ""),
            "bad.json:3: column 47: missing field `width`",
        ),
        (
            OK.replace("\"seed\": 1", "\"seed\": \"one\""),
            "bad.json:1: column 40: invalid type: string \"one\", expected u64",
        ),
        (
            OK.replace("[9, 9]", "[9, 1e999]"),
            "bad.json:3: column 47: number out of range",
        ),
        (
            OK.replace("[9, 9]", "[9]"),
            "bad.json:3: column 41: invalid length 1, expected an array of length 2",
        ),
        (
            OK.replace("\"seed\"", "\"sead\""),
            "bad.json:1: column 33: unknown field `sead`, expected one of `id`, `family`, `seed`, `width`, `height`, `cell_size`, `metadata`, `obstacles`, `queries`",
        ),
        (
            OK.replace("]]}]", "]], \"hole\": []}]"),
            "bad.json:2: column 67: unknown field `hole`, expected `vertices` or `holes`",
        ),
        (
            OK.replace("}]}", "}]"),
            "bad.json:3: column 46: EOF while parsing an object",
        ),
        ("".into(), "bad.json:1: column 0: EOF while parsing a value"),
        (
            OK.replace("[4, 4], [2, 4]", "[2, 4], [4, 4]"),
            "bad.json: obstacles[0]: outer boundary: is self-intersecting (edges 1 and 3 meet)",
        ),
        (
            OK.replace("[9, 9]", "[3, 3.5]"),
            "bad.json: queries[0].goal: (3, 3.5) lies inside obstacle 0",
        ),
        (
            OK.replace("[1, 1]", "[-1, 1]"),
            "bad.json: queries[0].start: (-1, 1) lies outside the workspace [0, 10] x [0, 10]",
        ),
        (
            OK.replace("\"cell_size\": 1", "\"cell_size\": 0"),
            "bad.json: cell_size: cell_size must be a positive finite number, got 0",
        ),
        (
            OK.replace("\"width\": 10", "\"width\": -10"),
            "bad.json: width: workspace width must be a positive finite number, got -10",
        ),
    ];
    let wrong: Vec<String> = cases
        .iter()
        .filter(|(text, msg)| err(text) != *msg)
        .map(|(text, msg)| format!("{text}\n  got      {}\n  expected {msg}", err(text)))
        .collect();
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

#[test]
fn a_bad_hole_is_named() {
    let text = OK.replace("]]}]", "]], \"holes\": [[[5, 5], [6, 5], [6, 6]]]}]");
    assert_eq!(
        err(&text),
        "bad.json: obstacles[0]: hole 0: has a vertex outside the outer boundary"
    );
}

#[test]
fn missing_file_is_an_io_error() {
    let err = read_scenario(&fixture("nope.json")).unwrap_err();
    assert!(
        matches!(err, LoadError::Io { .. }) && err.to_string().contains("nope.json: "),
        "{err}"
    );
}

#[test]
fn unsafe_ids_are_refused_naming_the_field() {
    let long = "x".repeat(scenarios::files::MAX_ID_LEN + 1);
    for id in [
        "/some/dir/package",
        "../../x",
        "a\\b",
        "",
        "a\nb",
        long.as_str(),
    ] {
        let text = format!(
            "{{\"id\": {}, \"family\": \"f\", \"seed\": 0, \"width\": 10, \"height\": 10, \
             \"cell_size\": 1, \"obstacles\": [], \"queries\": []}}",
            serde_json::to_string(id).unwrap()
        );
        let err = scenarios::json::parse_scenario(&text, "s.json").unwrap_err();
        assert!(err.to_string().starts_with("s.json: id: "), "{id:?}: {err}");
    }
    let world = scenarios::World::new(10.0, 10.0, 1.0, vec![]).unwrap();
    assert!(scenarios::Scenario::new("../x", "f", 0, world, vec![]).is_err());
}

#[test]
fn rewriting_a_scenario_never_shows_a_reader_half_a_file() {
    use std::io::Read;
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("s.json");
    write_scenario(&sample(), &path).unwrap();
    let old = std::fs::read_to_string(&path).unwrap();
    // A reader that opened the file before the rewrite keeps the whole old file: the new text
    // goes to a fresh file renamed over the old name, not into the open one.
    let mut reader = std::fs::File::open(&path).unwrap();
    let world = World::new(5.0, 5.0, 1.0, vec![]).unwrap();
    let other = Scenario::new("other", "file", 1, world, vec![]).unwrap();
    write_scenario(&other, &path).unwrap();
    let mut seen = String::new();
    reader.read_to_string(&mut seen).unwrap();
    assert_eq!(seen, old);
    assert_eq!(read_scenario(&path).unwrap(), other);
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
}
