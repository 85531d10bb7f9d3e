//! Scenario JSON (the schema of docs/design.md, "Scenarios"): reading with errors that name file,
//! line and field; writing.
//!
//! ```text
//! {"id": "s", "family": "rectangles", "seed": 7, "width": 100, "height": 100, "cell_size": 1,
//!  "obstacles": [{"vertices": [[x, y], ...], "holes": [[[x, y], ...], ...]}, ...],
//!  "queries": [{"start": [x, y], "goal": [x, y]}, ...]}
//! ```
//!
//! `holes` is optional and omitted when empty. `family` and `seed` are optional (a world
//! imported or written by hand has neither; they read as `file` and 0), and so is `metadata`, a
//! free-form object of where the world came from (an imported map's source, origin and yaw),
//! written only when not empty. docs/scenario.schema.json is the JSON Schema. Unknown fields are rejected, so a misspelt key is
//! an error rather than silently ignored. Reading goes through raw serde structs and then the
//! validating constructors ([`World::from_rings`], [`Scenario::new`]); syntax and type errors
//! carry serde_json's line and column (`FILE:LINE: column C: message`), validation errors the
//! JSON path of the element at fault (`FILE: obstacles[3]: message`, `FILE: queries[0].goal:
//! ...`). Numbers are written in serde_json's shortest round-trip form and parsed with its
//! `float_roundtrip` feature, so write-then-read gives back an equal [`Scenario`]. Obstacles are
//! written as stored (outer ring counter-clockwise, holes clockwise), one per line, as are
//! queries, so files diff well and syntax errors point at a useful line.

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::files::write_atomic;
use crate::load_error::{LoadError, read_text};
use crate::math::Point;
use crate::world::{Query, Scenario, World, WorldError};

/// Reads and validates the scenario JSON file at `path`; errors name the path as given.
pub fn read_scenario(path: &Path) -> Result<Scenario, LoadError> {
    let text = read_text(path)?;
    parse_scenario(&text, &path.display().to_string())
}

/// Parses and validates scenario JSON; `file` is only used in error messages.
pub fn parse_scenario(text: &str, file: &str) -> Result<Scenario, LoadError> {
    let raw: RawScenario = serde_json::from_str(text).map_err(|e| syntax_error(&e, file))?;
    let invalid = |e: WorldError| invalid_error(e, file);
    let rings = raw
        .obstacles
        .into_iter()
        .map(|ob| {
            (
                points(ob.vertices),
                ob.holes.into_iter().map(points).collect(),
            )
        })
        .collect();
    let world = World::from_rings(raw.width, raw.height, raw.cell_size, rings).map_err(invalid)?;
    world.check_obstacle_sizes().map_err(invalid)?;
    let queries = raw
        .queries
        .iter()
        .map(|q| Query {
            start: point(q.start),
            goal: point(q.goal),
        })
        .collect();
    let family = raw.family.unwrap_or_else(|| DEFAULT_FAMILY.to_string());
    Scenario::new(raw.id, family, raw.seed.unwrap_or(0), world, queries)
        .map(|s| s.with_metadata(raw.metadata))
        .map_err(invalid)
}

/// The family of a scenario file that names none.
pub const DEFAULT_FAMILY: &str = "file";

/// Writes `scenario` as JSON to `path` (created or replaced) through a temporary file and a
/// rename ([`write_atomic`]), so a reader never sees half a scenario.
pub fn write_scenario(scenario: &Scenario, path: &Path) -> Result<(), LoadError> {
    write_atomic(path, to_json_string(scenario).as_bytes())
        .map_err(|e| LoadError::io(path.display(), &e))
}

/// The JSON text of `scenario`: one key a line, one obstacle or query a line.
pub fn to_json_string(scenario: &Scenario) -> String {
    let world = &scenario.world;
    let mut out = String::from("{\n");
    out += &format!("  \"id\": {},\n", json(&scenario.id));
    out += &format!("  \"family\": {},\n", json(&scenario.family));
    out += &format!("  \"seed\": {},\n", scenario.seed);
    out += &format!("  \"width\": {},\n", json(&world.width()));
    out += &format!("  \"height\": {},\n", json(&world.height()));
    out += &format!("  \"cell_size\": {},\n", json(&world.cell_size()));
    if !scenario.metadata.is_empty() {
        out += &format!("  \"metadata\": {},\n", json(&scenario.metadata));
    }
    let obstacles = world.obstacles().iter().map(|ob| RawObstacle {
        vertices: raw_points(ob.outer()),
        holes: ob.holes().iter().map(|h| raw_points(h)).collect(),
    });
    out += &format!("  \"obstacles\": {},\n", json_lines(obstacles));
    let queries = scenario.queries.iter().map(|q| RawQuery {
        start: [q.start.x, q.start.y],
        goal: [q.goal.x, q.goal.y],
    });
    out += &format!("  \"queries\": {}\n}}\n", json_lines(queries));
    out
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawScenario {
    id: String,
    #[serde(default)]
    family: Option<String>,
    #[serde(default)]
    seed: Option<u64>,
    width: f64,
    height: f64,
    cell_size: f64,
    #[serde(default)]
    metadata: crate::world::Metadata,
    obstacles: Vec<RawObstacle>,
    queries: Vec<RawQuery>,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawObstacle {
    vertices: Vec<[f64; 2]>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    holes: Vec<Vec<[f64; 2]>>,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawQuery {
    start: [f64; 2],
    goal: [f64; 2],
}

fn point(p: [f64; 2]) -> Point {
    Point::new(p[0], p[1])
}

fn points(ring: Vec<[f64; 2]>) -> Vec<Point> {
    ring.into_iter().map(point).collect()
}

fn raw_points(ring: &[Point]) -> Vec<[f64; 2]> {
    ring.iter().map(|p| [p.x, p.y]).collect()
}

/// Compact JSON of plain data (strings, numbers, arrays), which always serialises.
fn json<T: Serialize + ?Sized>(value: &T) -> String {
    serde_json::to_string(value).expect("plain data always serialises")
}

/// A JSON array with one element a line, indented under a top-level key.
fn json_lines<T: Serialize>(items: impl Iterator<Item = T>) -> String {
    let items: Vec<String> = items.map(|item| format!("    {}", json(&item))).collect();
    if items.is_empty() {
        "[]".into()
    } else {
        format!("[\n{}\n  ]", items.join(",\n"))
    }
}

/// A serde_json error as `FILE:LINE: column C: message` (the message without serde_json's own
/// position suffix).
fn syntax_error(e: &serde_json::Error, file: &str) -> LoadError {
    let full = e.to_string();
    let suffix = format!(" at line {} column {}", e.line(), e.column());
    let message = full.strip_suffix(&suffix).unwrap_or(&full);
    LoadError::parse(file, e.line(), format!("column {}", e.column()), message)
}

/// A validation error as `FILE: PATH: message`, the path naming the JSON element at fault.
fn invalid_error(e: WorldError, file: &str) -> LoadError {
    let (path, message) = match e {
        WorldError::Workspace { field, .. } => (field.to_string(), e.to_string()),
        WorldError::CellSize(_)
        | WorldError::GridTooLarge { .. }
        | WorldError::TooMuchMemory { .. } => ("cell_size".to_string(), e.to_string()),
        WorldError::Id(problem) => ("id".to_string(), problem),
        WorldError::OutOfRange {
            field,
            detail,
            value,
            range,
        } => (field, crate::world::out_of_range(&detail, value, range)),
        WorldError::ObstacleTooSmall { index, size, tol } => (
            format!("obstacles[{index}]"),
            format!(
                "is {size:e} across, not more than the validation tolerance {tol:e} (1e-9 x the \
                 larger workspace side)"
            ),
        ),
        WorldError::Obstacle { index, source } => {
            (format!("obstacles[{index}]"), source.to_string())
        }
        WorldError::Query {
            index,
            endpoint,
            x,
            y,
            problem,
        } => (
            format!("queries[{index}].{endpoint}"),
            format!("({x}, {y}) {problem}"),
        ),
    };
    LoadError::Invalid {
        file: file.to_string(),
        path,
        message,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn empty_lists_and_holes_are_written_compactly() {
        let world = World::new(2.0, 3.0, 0.5, vec![]).unwrap();
        let s = Scenario::new("e", "file", 0, world, vec![]).unwrap();
        let expected = "{\n  \"id\": \"e\",\n  \"family\": \"file\",\n  \"seed\": 0,\n  \"width\": 2.0,\n  \"height\": 3.0,\n  \"cell_size\": 0.5,\n  \"obstacles\": [],\n  \"queries\": []\n}\n";
        assert_eq!(to_json_string(&s), expected);
    }

    #[test]
    fn family_and_seed_are_optional_and_metadata_round_trips() {
        let text = r#"{"id": "m", "width": 2, "height": 2, "cell_size": 1,
            "metadata": {"yaw": 2.5, "map": "m"}, "obstacles": [], "queries": []}"#;
        let s = parse_scenario(text, "m.json").unwrap();
        assert_eq!((s.family.as_str(), s.seed), (DEFAULT_FAMILY, 0));
        assert_eq!(s.metadata["yaw"], 2.5);
        let again = parse_scenario(&to_json_string(&s), "m.json").unwrap();
        assert_eq!(again, s);
        let bad = text.replace(
            "\"metadata\": {\"yaw\": 2.5, \"map\": \"m\"}",
            "\"metadata\": 3",
        );
        let e = parse_scenario(&bad, "m.json").unwrap_err().to_string();
        assert!(e.starts_with("m.json:2: column"), "{e}");
    }

    #[test]
    fn syntax_errors_drop_serde_jsons_position_suffix() {
        let e = serde_json::from_str::<RawQuery>("{\"start\": [1, 2]").unwrap_err();
        let err = syntax_error(&e, "q.json");
        assert_eq!(
            err.to_string(),
            "q.json:1: column 16: EOF while parsing an object"
        );
    }
}
