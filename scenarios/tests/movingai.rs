//! MovingAI `.map` / `.scen` reading: every fixture, every kind of bad input, and no panics.

use std::path::PathBuf;

use proptest::prelude::*;
use scenarios::LoadError;
use scenarios::movingai::{MovingAiMap, cell_centre, corner_point, parse_scen, read_scen};

fn fixture(name: &str) -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../fixtures/movingai")).join(name)
}

/// (file, width, height, blocked cells) read off the headers and counted with `fold | uniq -c`.
const MAPS: [(&str, usize, usize, usize); 7] = [
    ("arena.map", 49, 49, 347),
    ("den312d.map", 65, 81, 2820),
    ("maze-128-128-10.map", 128, 128, 1566),
    ("maze-32-32-2.map", 32, 32, 358),
    ("random-32-32-10.map", 32, 32, 102),
    ("rmtst01.map", 182, 50, 3477),
    ("room-32-32-4.map", 32, 32, 342),
];

/// (file, rows) from `wc -l` minus the header line.
const SCENS: [(&str, usize); 7] = [
    ("arena.map.scen", 130),
    ("den312d-random-1.scen", 1000),
    ("maze-128-128-10-random-1.scen", 1000),
    ("maze-32-32-2-random-1.scen", 333),
    ("random-32-32-10-random-1.scen", 461),
    ("rmtst01.map.scen", 470),
    ("room-32-32-4-random-1.scen", 341),
];

#[test]
fn every_fixture_map_parses_with_its_dimensions() {
    for (name, w, h, blocked) in MAPS {
        let map = MovingAiMap::read(&fixture(name)).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!((map.width, map.height), (w, h), "{name}");
        let grid = map.to_grid();
        assert_eq!((grid.cols(), grid.rows()), (w, h), "{name}");
        assert_eq!(grid.blocked_count(), blocked, "{name}");
    }
}

#[test]
fn every_fixture_scen_parses_with_its_row_count() {
    for (name, rows) in SCENS {
        let entries = read_scen(&fixture(name)).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(entries.len(), rows, "{name}");
        assert_eq!(entries[0].line, 2, "{name}");
    }
}

#[test]
fn scen_fields_are_read_in_order() {
    let entries = read_scen(&fixture("arena.map.scen")).unwrap();
    let e = entries.last().unwrap();
    assert_eq!(e.line, 131);
    assert_eq!((e.bucket, e.map.as_str()), (12, "arena.map"));
    assert_eq!((e.map_width, e.map_height), (49, 49));
    assert_eq!(
        (e.start, e.goal, e.optimal),
        ((4, 32), (47, 19), 48.38477631)
    );
}

#[test]
fn file_cells_map_to_grid_cells_flipped() {
    let map =
        MovingAiMap::parse("type octile\nheight 2\nwidth 3\nmap\n@..\n..T\n", "t.map").unwrap();
    assert!(!map.is_passable(0, 0) && map.is_passable(1, 0) && !map.is_passable(2, 1));
    assert!(!map.is_passable(3, 0) && !map.is_passable(0, 2));
    let g = map.to_grid();
    assert!(g.is_blocked(0, 1) && !g.is_blocked(0, 0) && g.is_blocked(2, 0));
    assert_eq!(g.blocked_count(), 2);
    assert_eq!(cell_centre(2, 0, 0), g.cell_centre(0, 1));
    assert_eq!(
        corner_point(49, 1.0, 11.0),
        scenarios::Point::new(1.0, 38.0)
    );
}

#[test]
fn crlf_and_trailing_blanks_parse_like_lf() {
    for (name, ..) in MAPS {
        let text = std::fs::read_to_string(fixture(name)).unwrap();
        let crlf = text.replace('\n', " \r\n") + "\r\n\r\n";
        assert_eq!(
            MovingAiMap::parse(&crlf, name),
            MovingAiMap::parse(&text, name),
            "{name}"
        );
    }
    for (name, _) in SCENS {
        let text = std::fs::read_to_string(fixture(name)).unwrap();
        let crlf = text.replace('\n', "\r\n");
        assert_eq!(
            parse_scen(&crlf, name).unwrap(),
            parse_scen(&text, name).unwrap()
        );
    }
}

#[test]
fn header_order_is_free_and_version_is_optional() {
    let a = MovingAiMap::parse("width 2\ntype octile\nheight 1\nmap\n.@\n", "a.map").unwrap();
    assert_eq!((a.width, a.height), (2, 1));
    let row = "3\tm.map\t4\t5\t0\t1\t3\t4\t2.5\n";
    let with = parse_scen(&format!("version 1.0\n{row}"), "a.scen").unwrap();
    let without = parse_scen(row, "a.scen").unwrap();
    assert_eq!(with[0].start, without[0].start);
    assert_eq!((without[0].line, with[0].line), (1, 2));
    let spaces = parse_scen("version 1\n3 m.map 4 5 0 1 3 4 2.5\n", "a.scen").unwrap();
    assert_eq!(spaces[0].goal, (3, 4));
    assert_eq!(parse_scen("version 1\n\n", "a.scen").unwrap(), vec![]);
}

fn map_err(text: &str) -> String {
    MovingAiMap::parse(text, "bad.map").unwrap_err().to_string()
}

fn scen_err(text: &str) -> String {
    parse_scen(text, "bad.scen").unwrap_err().to_string()
}

const HEAD: &str = "type octile\nheight 2\nwidth 3\nmap\n";

#[test]
fn bad_maps_name_file_line_and_field() {
    let cases: [(String, &str); 11] = [
        ("".into(), "bad.map:1: header: file is empty"),
        (" \n\n".into(), "bad.map:1: header: file is empty"),
        (
            "type octile\nheight 2\nmap\n".into(),
            "bad.map:3: header: missing `width` before `map`",
        ),
        (
            "type octile\nheight 2\n".into(),
            "bad.map:3: header: missing the `map` line",
        ),
        (
            "type grid\nheight 1\nwidth 1\nmap\n.\n".into(),
            "bad.map:1: type: expected `octile`, got `grid`",
        ),
        (
            "type octile\nheight x\nwidth 1\nmap\n".into(),
            "bad.map:2: height: \"x\" is not a positive integer",
        ),
        (
            "type octile\nheight 1\nheight 1\nmap\n".into(),
            "bad.map:3: height: given twice",
        ),
        (
            "typo octile\n".into(),
            "bad.map:1: header: expected `type`, `height`, `width` or `map`, got `typo octile`",
        ),
        (
            format!("{HEAD}...\n.x.\n"),
            "bad.map:6: column 2: 'x' is not a map character (passable: . G S; blocked: @ O T W)",
        ),
        (
            format!("{HEAD}...\n....\n"),
            "bad.map:6: row: expected 3 characters, found 4",
        ),
        (
            format!("{HEAD}...\n"),
            "bad.map:6: map: expected 2 rows, found 1",
        ),
    ];
    for (text, msg) in cases {
        assert_eq!(map_err(&text), msg, "{text:?}");
    }
    assert_eq!(
        map_err(&format!("{HEAD}...\n...\n\n@@@\n")),
        "bad.map:8: map: unexpected text after the 2 rows"
    );
    let huge = "type octile\nheight 100000\nwidth 100000\nmap\n";
    assert_eq!(
        map_err(huge),
        "bad.map:4: header: 100000 x 100000 cells is more than the limit of 100000000"
    );
}

#[test]
fn bad_scens_name_file_line_and_field() {
    let v = "version 1\n";
    let cases: [(String, &str); 10] = [
        ("\n".into(), "bad.scen:1: header: file is empty"),
        (
            "version 2\n".into(),
            "bad.scen:1: version: unsupported version `2`",
        ),
        (
            format!("{v}0\tm\t4\t4\t0\t0\t1\t1\n"),
            "bad.scen:2: row: expected 9 fields, found 8",
        ),
        (
            format!("{v}0\tm\t4\t4\t0\t0\t1\t1\t1\t1\n"),
            "bad.scen:2: row: expected 9 fields, found 10",
        ),
        (
            format!("{v}0\tm\t4\t4\t0\t0\t1\t1\tabc\n"),
            "bad.scen:2: optimal: \"abc\" is not a number",
        ),
        (
            format!("{v}0\tm\t4\t4\t0\t0\t1\t1\tinf\n"),
            "bad.scen:2: optimal: \"inf\" is not a finite length >= 0",
        ),
        (
            format!("{v}\n0\tm\t4\t4\t0\t-1\t1\t1\t1\n"),
            "bad.scen:3: sy: \"-1\" is not a non-negative integer",
        ),
        (
            format!("{v}0\tm\t4\t4\t5\t0\t1\t1\t1\n"),
            "bad.scen:2: sx: 5 is outside the map width 4 (corners run from 0 to 4)",
        ),
        (
            format!("{v}0\tm\t4\t3\t0\t0\t1\t4\t1\n"),
            "bad.scen:2: gy: 4 is outside the map height 3 (corners run from 0 to 3)",
        ),
        (
            format!("{v}0\tm\t0\t3\t0\t0\t1\t3\t1\n"),
            "bad.scen:2: width: must be positive",
        ),
    ];
    for (text, msg) in cases {
        assert_eq!(scen_err(&text), msg, "{text:?}");
    }
    assert_eq!(
        scen_err("x\t\t4\t4\t0\t0\t1\t1\t1\n"),
        "bad.scen:1: bucket: \"x\" is not a non-negative integer"
    );
    assert_eq!(
        scen_err("0\t\t4\t4\t0\t0\t1\t1\t1\n"),
        "bad.scen:1: map: is empty"
    );
}

#[test]
fn missing_files_are_io_errors() {
    let err = MovingAiMap::read(&fixture("nope.map")).unwrap_err();
    assert!(
        matches!(err, LoadError::Io { .. }) && err.to_string().contains("nope.map: "),
        "{err}"
    );
    let err = read_scen(&fixture("nope.scen")).unwrap_err();
    assert!(matches!(err, LoadError::Io { .. }), "{err}");
}

proptest! {
    #[test]
    fn parsers_never_panic_on_arbitrary_text(text in "\\PC*") {
        let _ = MovingAiMap::parse(&text, "p.map");
        let _ = parse_scen(&text, "p.scen");
    }

    #[test]
    fn parsers_never_panic_on_near_valid_text(
        body in "[.@TGx \t\r\n0-9-]{0,80}",
        h in 0usize..4,
        w in 0usize..4,
    ) {
        let map = format!("type octile\nheight {h}\nwidth {w}\nmap\n{body}");
        if let Ok(m) = MovingAiMap::parse(&map, "p.map") {
            prop_assert_eq!(m.to_grid().cols() * m.to_grid().rows(), w * h);
        }
        let scen = format!("version 1\n{body}");
        let _ = parse_scen(&scen, "p.scen");
    }
}
