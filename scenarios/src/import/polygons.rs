//! Polygon worlds: GeoJSON (a FeatureCollection, a Feature or a bare geometry) and WKT, read by
//! the georust crates (`geojson`, `wkt`) into `geo-types` geometries.
//!
//! A WKT file holds one geometry or several one after another (commonly one a line); every
//! Polygon and MultiPolygon (also inside a GeometryCollection) becomes obstacles, holes
//! kept; any other geometry is an error naming its feature. Each polygon is validated like a
//! scenario file's obstacle (simple rings, holes inside and apart). The workspace is
//! [`ImportOptions::workspace`] or the polygons' bounding box plus
//! [`ImportOptions::margin`] (5% of the box's longer side by default) on every side; the world
//! is shifted so the workspace's lower-left corner is `(0, 0)`, that corner being the offset.
//! The grid cell size is [`ImportOptions::resolution`], by default the longer workspace side
//! over [`DEFAULT_CELLS`].

use std::path::Path;
use std::str::FromStr;

use geo_types::{Geometry, LineString, Polygon};
use serde_json::json;

use super::{ImportOptions, Imported, map_name};
use crate::load_error::{LoadError, read_text};
use crate::math::Point;
use crate::obstacle::Obstacle;
use crate::world::{Metadata, World};

/// A polygon's label (its path in the file), outer ring and holes.
type LabelledRings = (String, Vec<Point>, Vec<Vec<Point>>);

/// Grid cells along the longer workspace side when no resolution is given.
pub const DEFAULT_CELLS: f64 = 200.0;

/// Imports the GeoJSON (`.geojson`, `.json`) or WKT (`.wkt`) file at `path`.
pub fn import(path: &Path, opts: &ImportOptions) -> Result<Imported, LoadError> {
    let file = path.display().to_string();
    let text = read_text(path)?;
    let is_wkt = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("wkt"));
    let (format, geometries) = if is_wkt {
        ("wkt", read_wkt(&text, &file)?)
    } else {
        ("geojson", read_geojson(&text, &file)?)
    };
    let invalid = |field: &str, message: String| LoadError::Invalid {
        file: file.clone(),
        path: field.into(),
        message,
    };
    let mut polygons = Vec::new();
    for (label, geometry) in geometries {
        flatten(geometry, &label, &mut polygons).map_err(|(l, m)| invalid(&l, m))?;
    }
    if polygons.is_empty() {
        return Err(invalid(
            "geometry",
            "holds no Polygon or MultiPolygon".into(),
        ));
    }
    let mut rings = Vec::with_capacity(polygons.len());
    for (label, polygon) in &polygons {
        let (outer, holes) = polygon.clone().into_inner();
        let holes: Vec<Vec<Point>> = holes.iter().map(points).collect();
        rings.push((label.clone(), points(&outer), holes));
    }
    let [x0, y0, x1, y1] = match opts.workspace {
        Some(ws) => ws,
        None => bounding_box(&rings, opts.margin),
    };
    if !(x1 > x0 && y1 > y0 && [x0, y0, x1, y1].iter().all(|v| v.is_finite())) {
        return Err(invalid(
            "--workspace",
            format!("[{x0}, {y0}, {x1}, {y1}] is not a box with x0 < x1 and y0 < y1"),
        ));
    }
    let (w, h) = (x1 - x0, y1 - y0);
    let cell = opts.resolution.unwrap_or(w.max(h) / DEFAULT_CELLS);
    let shift = |ring: Vec<Point>| -> Vec<Point> {
        ring.into_iter()
            .map(|p| Point::new(p.x - x0, p.y - y0))
            .collect()
    };
    let mut obstacles = Vec::with_capacity(rings.len());
    for (label, outer, holes) in rings {
        let ob = Obstacle::with_holes(shift(outer), holes.into_iter().map(shift).collect())
            .map_err(|e| invalid(&label, e.to_string()))?;
        obstacles.push(ob);
    }
    let world =
        World::new(w, h, cell, obstacles).map_err(|e| invalid("--resolution", e.to_string()))?;
    world
        .check_obstacle_sizes()
        .map_err(|e| invalid("geometry", e.to_string()))?;
    let mut metadata = Metadata::new();
    metadata.insert("workspace".into(), json!([x0, y0, x1, y1]));
    metadata.insert("resolution".into(), json!(cell));
    Ok(Imported {
        name: map_name(path),
        format,
        world,
        offset: [x0, y0],
        metadata,
    })
}

/// The geometries of a GeoJSON text, each with the JSON path that names it in errors.
fn read_geojson(text: &str, file: &str) -> Result<Vec<(String, Geometry)>, LoadError> {
    let doc: geojson::GeoJson = serde_json::from_str(text).map_err(|e| {
        LoadError::parse(
            file,
            e.line(),
            format!("column {}", e.column()),
            strip_position(&e),
        )
    })?;
    let convert = |label: String, g: geojson::Geometry| {
        Geometry::<f64>::try_from(g)
            .map(|g| (label.clone(), g))
            .map_err(|e| LoadError::Invalid {
                file: file.into(),
                path: label,
                message: e.to_string(),
            })
    };
    let missing = |label: String| LoadError::Invalid {
        file: file.into(),
        path: label,
        message: "has no geometry".into(),
    };
    match doc {
        geojson::GeoJson::Geometry(g) => Ok(vec![convert("geometry".into(), g)?]),
        geojson::GeoJson::Feature(f) => {
            let g = f.geometry.ok_or_else(|| missing("geometry".into()))?;
            Ok(vec![convert("geometry".into(), g)?])
        }
        geojson::GeoJson::FeatureCollection(fc) => fc
            .features
            .into_iter()
            .enumerate()
            .map(|(k, f)| {
                let label = format!("features[{k}].geometry");
                let g = f.geometry.ok_or_else(|| missing(label.clone()))?;
                convert(label, g)
            })
            .collect(),
    }
}

/// The geometries of a WKT text: one or more, one after another (one a line is the common
/// layout of a WKT file), each labelled `geometry` when it is alone and `geometry[K]` (0-based)
/// otherwise. A geometry that does not parse, and text after the last one, is an error at its
/// line.
fn read_wkt(text: &str, file: &str) -> Result<Vec<(String, Geometry)>, LoadError> {
    let chunks = wkt_chunks(text);
    let label = |k: usize| match chunks.len() {
        1 => "geometry".to_string(),
        _ => format!("geometry[{k}]"),
    };
    let mut out = Vec::with_capacity(chunks.len());
    for (k, (line, chunk)) in chunks.iter().enumerate() {
        let at = |message: String| LoadError::parse(file, *line, label(k), message);
        let wkt = wkt::Wkt::<f64>::from_str(chunk).map_err(|e| at(e.to_string()))?;
        let g = Geometry::<f64>::try_from(wkt).map_err(|e| at(e.to_string()))?;
        out.push((label(k), g));
    }
    Ok(out)
}

/// Cuts a WKT text into its geometries' texts, each with its first line (1-based): a geometry
/// ends where its outermost `)` closes, or at the word `EMPTY` before any `(`. What follows the
/// last one, if not blank, is a chunk of its own (which then fails to parse, at its line): the
/// `wkt` crate reads one geometry and would ignore it.
fn wkt_chunks(text: &str) -> Vec<(usize, &str)> {
    let mut chunks = Vec::new();
    let (mut line, mut start, mut depth, mut opened) = (1, None::<(usize, usize)>, 0usize, false);
    let bytes = text.as_bytes();
    for (i, &b) in bytes.iter().enumerate() {
        if start.is_none() && !b.is_ascii_whitespace() {
            start = Some((i, line));
        }
        match b {
            b'\n' => line += 1,
            b'(' => (depth, opened) = (depth + 1, true),
            b')' => depth = depth.saturating_sub(1),
            _ => {}
        }
        let Some((from, first)) = start else {
            continue;
        };
        let closed = opened && depth == 0 && b == b')';
        let empty =
            !opened && i + 1 >= from + 5 && bytes[i + 1 - 5..=i].eq_ignore_ascii_case(b"EMPTY");
        let word_ends = bytes.get(i + 1).is_none_or(|c| !c.is_ascii_alphanumeric());
        if closed || (empty && word_ends) {
            chunks.push((first, &text[from..=i]));
            (start, opened) = (None, false);
        }
    }
    if let Some((from, first)) = start {
        chunks.push((first, text[from..].trim_end()));
    }
    chunks
}

/// Appends the polygons of `g` to `out`, each labelled by its path; any other geometry is an
/// error `(label, message)`.
fn flatten(
    g: Geometry,
    label: &str,
    out: &mut Vec<(String, Polygon)>,
) -> Result<(), (String, String)> {
    match g {
        Geometry::Polygon(p) => out.push((label.to_string(), p)),
        Geometry::MultiPolygon(mp) => {
            for (k, p) in mp.0.into_iter().enumerate() {
                out.push((format!("{label}[{k}]"), p));
            }
        }
        Geometry::GeometryCollection(gc) => {
            for (k, g) in gc.0.into_iter().enumerate() {
                flatten(g, &format!("{label}[{k}]"), out)?;
            }
        }
        other => {
            let kind = match other {
                Geometry::Point(_) => "a Point",
                Geometry::MultiPoint(_) => "a MultiPoint",
                Geometry::Line(_) | Geometry::LineString(_) => "a LineString",
                Geometry::MultiLineString(_) => "a MultiLineString",
                _ => "not a polygon",
            };
            let msg = format!("is {kind}; only Polygon and MultiPolygon become obstacles");
            return Err((label.to_string(), msg));
        }
    }
    Ok(())
}

/// A ring's vertices (the closing vertex is dropped by [`Obstacle::with_holes`]).
fn points(ring: &LineString) -> Vec<Point> {
    ring.0.iter().map(|c| Point::new(c.x, c.y)).collect()
}

/// The bounding box of the rings' vertices plus `margin` (5% of its longer side by default).
fn bounding_box(rings: &[LabelledRings], margin: Option<f64>) -> [f64; 4] {
    let mut b = [
        f64::INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NEG_INFINITY,
    ];
    for (_, outer, _) in rings {
        for p in outer {
            b = [b[0].min(p.x), b[1].min(p.y), b[2].max(p.x), b[3].max(p.y)];
        }
    }
    let m = margin.unwrap_or(0.05 * (b[2] - b[0]).max(b[3] - b[1]));
    [b[0] - m, b[1] - m, b[2] + m, b[3] + m]
}

/// A serde_json error's message without its ` at line L column C` suffix.
fn strip_position(e: &serde_json::Error) -> String {
    let full = e.to_string();
    let suffix = format!(" at line {} column {}", e.line(), e.column());
    full.strip_suffix(&suffix).unwrap_or(&full).to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn import_text(name: &str, text: &str, opts: &ImportOptions) -> Result<Imported, String> {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join(name);
        std::fs::write(&p, text).unwrap();
        import(&p, opts).map_err(|e| {
            e.to_string()
                .replace(&dir.path().display().to_string(), "D")
        })
    }

    const SQUARE_WITH_HOLE: &str = r#"{"type": "FeatureCollection", "features": [
      {"type": "Feature", "properties": {}, "geometry": {"type": "Polygon", "coordinates": [
        [[10, 10], [20, 10], [20, 20], [10, 20], [10, 10]],
        [[12, 12], [12, 18], [18, 18], [18, 12], [12, 12]]]}},
      {"type": "Feature", "properties": {}, "geometry": {"type": "MultiPolygon", "coordinates": [
        [[[30, 10], [32, 10], [32, 12], [30, 10]]]]}}]}"#;

    #[test]
    fn geojson_polygons_with_holes_and_a_margin() {
        let imp = import_text("w.geojson", SQUARE_WITH_HOLE, &ImportOptions::default()).unwrap();
        assert_eq!(imp.format, "geojson");
        assert_eq!(imp.world.obstacles().len(), 2);
        assert_eq!(imp.world.obstacles()[0].holes().len(), 1);
        // Box [10, 32] x [10, 20], margin 5% of 22 = 1.1.
        assert!((imp.offset[0] - 8.9).abs() < 1e-12 && (imp.offset[1] - 8.9).abs() < 1e-12);
        assert!((imp.world.width() - 24.2).abs() < 1e-9);
        // The hole is free space, the ring around it is not.
        assert!(imp.world.is_free(Point::new(15.0 - 8.9, 15.0 - 8.9)));
        assert!(!imp.world.is_free(Point::new(11.0 - 8.9, 15.0 - 8.9)));
    }

    #[test]
    fn wkt_with_a_given_workspace() {
        let opts = ImportOptions {
            workspace: Some([0.0, 0.0, 10.0, 5.0]),
            resolution: Some(0.5),
            ..ImportOptions::default()
        };
        let text = "MULTIPOLYGON(((1 1,3 1,3 3,1 3,1 1)),((5 1,6 1,6 2,5 1)))";
        let imp = import_text("w.wkt", text, &opts).unwrap();
        assert_eq!(imp.format, "wkt");
        assert_eq!((imp.world.width(), imp.world.height()), (10.0, 5.0));
        assert_eq!(imp.world.obstacles().len(), 2);
        assert_eq!(imp.world.cell_size(), 0.5);
    }

    #[test]
    fn bad_polygon_files_name_the_feature() {
        let line = r#"{"type": "Feature", "properties": {}, "geometry": {"type": "LineString", "coordinates": [[0, 0], [1, 1]]}}"#;
        let e = import_text("l.geojson", line, &ImportOptions::default()).unwrap_err();
        assert_eq!(
            e,
            "D/l.geojson: geometry: is a LineString; only Polygon and MultiPolygon become obstacles"
        );
        let bow = "POLYGON((0 0,2 2,2 0,0 2,0 0))";
        let e = import_text("b.wkt", bow, &ImportOptions::default()).unwrap_err();
        assert!(e.starts_with("D/b.wkt: geometry: "), "{e}");
        let e = import_text("s.geojson", "{\"type\": ", &ImportOptions::default()).unwrap_err();
        assert!(e.starts_with("D/s.geojson:1: column"), "{e}");
        let e = import_text("x.wkt", "POLYGON((0 0,", &ImportOptions::default()).unwrap_err();
        assert!(e.starts_with("D/x.wkt:1: geometry: "), "{e}");
    }

    #[test]
    fn a_wkt_file_of_several_geometries_keeps_them_all_and_refuses_trailing_text() {
        let opts = ImportOptions::default();
        let text = "POLYGON((1 1,3 1,3 3,1 3,1 1))\n\nMULTIPOLYGON(((5 5,6 5,6 \
                    6,5 5)),\n((7 7,8 7,8 8,7 7)))\n";
        let imp = import_text("m.wkt", text, &opts).unwrap();
        assert_eq!(imp.world.obstacles().len(), 3);
        let garbage = "POLYGON((1 1,3 1,3 3,1 3,1 1))\n\n  trailing words\n";
        let e = import_text("g.wkt", garbage, &opts).unwrap_err();
        assert!(e.starts_with("D/g.wkt:3: geometry[1]: "), "{e}");
        let bad = "POLYGON((1 1,3 1,3 3,1 3,1 1))\nPOLYGON((5 5,6 5,6 6,5 5)";
        let e = import_text("b.wkt", bad, &opts).unwrap_err();
        assert!(e.starts_with("D/b.wkt:2: geometry[1]: "), "{e}");
        let chunks = wkt_chunks("POINT EMPTY POLYGON((0 0,1 0,0 1,0 0))");
        assert_eq!(chunks.len(), 2, "{chunks:?}");
        assert_eq!(wkt_chunks("MULTIPOLYGON EMPTYX").len(), 1);
        let accented = "POLYGON((1 1,3 1,3 3,1 1))\nhé EMPTY é";
        assert_eq!(
            wkt_chunks(accented).len(),
            3,
            "byte-wise, at char boundaries"
        );
        let e = import_text("u.wkt", accented, &opts).unwrap_err();
        assert!(e.starts_with("D/u.wkt:2: geometry[1]: "), "{e}");
    }
}
