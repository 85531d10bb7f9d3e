//! docs/scenario.schema.json against every scenario the project ships or makes: the fixture
//! scenario files, every imported fixture map (ROS maps and polygon files) and one generated
//! scenario of every family; and the schema refuses what the loader refuses for shape.

use std::path::{Path, PathBuf};

use scenarios::generators::{Family, GenParams, generate};
use scenarios::import::{ImportOptions, import_map};
use scenarios::json::{parse_scenario, to_json_string};
use scenarios::{Query, Scenario};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn validator() -> jsonschema::Validator {
    let text = std::fs::read_to_string(root().join("docs/scenario.schema.json")).unwrap();
    let schema: serde_json::Value = serde_json::from_str(&text).unwrap();
    jsonschema::validator_for(&schema).unwrap()
}

fn check(v: &jsonschema::Validator, name: &str, text: &str) {
    let doc: serde_json::Value = serde_json::from_str(text).unwrap();
    let errors: Vec<String> = v.iter_errors(&doc).map(|e| e.to_string()).collect();
    assert!(errors.is_empty(), "{name}: {errors:?}");
}

fn files(dir: &Path, ext: &str) -> Vec<PathBuf> {
    let mut out: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == ext))
        .collect();
    out.sort();
    out
}

#[test]
fn every_fixture_scenario_file_matches_the_schema_and_loads() {
    let v = validator();
    let found = files(&root().join("fixtures/scenarios"), "json");
    assert!(!found.is_empty());
    for path in found {
        let text = std::fs::read_to_string(&path).unwrap();
        check(&v, &path.display().to_string(), &text);
        parse_scenario(&text, &path.display().to_string()).unwrap();
    }
}

#[test]
fn every_imported_fixture_map_matches_the_schema() {
    let v = validator();
    let mut maps = files(&root().join("fixtures/rosmaps"), "yaml");
    maps.extend(files(&root().join("fixtures/polygons"), "geojson"));
    maps.extend(files(&root().join("fixtures/polygons"), "wkt"));
    assert_eq!(maps.len(), 7);
    for path in maps {
        let imp = import_map(&path, &ImportOptions::default()).unwrap();
        let q = scenarios::import::queries::random_queries(&imp.world, 2, 1, 0.0).unwrap();
        let s = Scenario::new(&imp.name, imp.format, 1, imp.world, q)
            .unwrap()
            .with_metadata(imp.metadata);
        let text = to_json_string(&s);
        check(&v, &path.display().to_string(), &text);
        assert_eq!(parse_scenario(&text, "again").unwrap(), s);
    }
}

#[test]
fn a_generated_scenario_of_every_family_matches_the_schema() {
    let v = validator();
    for family in Family::ALL {
        let mut p = GenParams::new(family, 8, 3);
        p.queries = 2;
        let s = generate(&p).unwrap();
        check(&v, family.name(), &to_json_string(&s));
    }
}

#[test]
fn the_schema_refuses_malformed_scenarios() {
    let v = validator();
    let world = scenarios::World::new(4.0, 4.0, 1.0, vec![]).unwrap();
    let q = Query {
        start: scenarios::Point::new(1.0, 1.0),
        goal: scenarios::Point::new(3.0, 3.0),
    };
    let good = to_json_string(&Scenario::new("g", "file", 0, world, vec![q]).unwrap());
    for bad in [
        good.replace("\"id\": \"g\",", ""),
        good.replace("\"cell_size\": 1.0", "\"cell_size\": 0"),
        good.replace("\"width\"", "\"extra\": 1, \"width\""),
        good.replace("\"id\": \"g\"", "\"id\": \"a/b\""),
        good.replace("[1.0,1.0]", "[1.0]"),
    ] {
        let doc: serde_json::Value = serde_json::from_str(&bad).unwrap();
        assert!(!v.is_valid(&doc), "accepted: {bad}");
    }
}
