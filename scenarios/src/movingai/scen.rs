//! MovingAI `.scen` files: an optional `version 1` (or `version 1.0`) header, then one row per
//! query, `bucket map width height sx sy gx gy optimal`, tab separated (or, in a row without a
//! tab, space separated). Blank lines are skipped. A file with only a header holds no entries;
//! an empty file is an error. Start and goal must lie inside the width and height the row gives,
//! read as corners (`0..=W`, `0..=H`: any-angle files name cell corners); that a cell-centre
//! row names a cell (`x < W`, `y < H`) and whether the sizes match the map itself is for the
//! caller to check.

use std::path::Path;

use crate::load_error::{LoadError, read_text};

/// One `.scen` row, in file coordinates (y down).
#[derive(Debug, Clone, PartialEq)]
pub struct ScenEntry {
    /// The 1-based line of the row in its file.
    pub line: usize,
    /// The difficulty bucket.
    pub bucket: usize,
    /// The map file name as written.
    pub map: String,
    /// The map width the row states.
    pub map_width: usize,
    /// The map height the row states.
    pub map_height: usize,
    /// Start cell `(x, y)`, or corner for any-angle rows.
    pub start: (usize, usize),
    /// Goal cell `(x, y)`, or corner for any-angle rows.
    pub goal: (usize, usize),
    /// The optimal length the file states (octile, or any-angle for corner rows; finite, at
    /// least 0).
    pub optimal: f64,
}

/// Reads and parses the `.scen` file at `path`; errors name the path as given.
pub fn read_scen(path: &Path) -> Result<Vec<ScenEntry>, LoadError> {
    let text = read_text(path)?;
    parse_scen(&text, &path.display().to_string())
}

/// Parses the text of a `.scen` file; `file_name` is only used in error messages.
pub fn parse_scen(text: &str, file_name: &str) -> Result<Vec<ScenEntry>, LoadError> {
    if text.trim().is_empty() {
        return Err(LoadError::parse(file_name, 1, "header", "file is empty"));
    }
    let mut entries = Vec::new();
    let mut first = true;
    for (k, raw) in text.lines().enumerate() {
        let (line, text) = (k + 1, raw.trim());
        if text.is_empty() {
            continue;
        }
        let err = |field: &str, msg: String| LoadError::parse(file_name, line, field, msg);
        if std::mem::take(&mut first) && text.starts_with("version") {
            let version = text["version".len()..].trim();
            if version != "1" && version != "1.0" {
                return Err(err("version", format!("unsupported version `{version}`")));
            }
            continue;
        }
        entries.push(parse_row(text, line).map_err(|(field, msg)| err(field, msg))?);
    }
    Ok(entries)
}

/// The fields of a row, in order.
const FIELDS: [&str; 9] = [
    "bucket", "map", "width", "height", "sx", "sy", "gx", "gy", "optimal",
];

fn parse_row(text: &str, line: usize) -> Result<ScenEntry, (&'static str, String)> {
    let fields: Vec<&str> = if text.contains('\t') {
        text.split('\t').map(str::trim).collect()
    } else {
        text.split_whitespace().collect()
    };
    if fields.len() != FIELDS.len() {
        let msg = format!("expected {} fields, found {}", FIELDS.len(), fields.len());
        return Err(("row", msg));
    }
    let int = |k: usize| -> Result<usize, (&'static str, String)> {
        fields[k].parse::<usize>().map_err(|_| {
            (
                FIELDS[k],
                format!("{:?} is not a non-negative integer", fields[k]),
            )
        })
    };
    let bucket = int(0)?;
    if fields[1].is_empty() {
        return Err(("map", "is empty".into()));
    }
    let (width, height) = (int(2)?, int(3)?);
    for k in [2, 3] {
        if int(k)? == 0 {
            return Err((FIELDS[k], "must be positive".into()));
        }
    }
    let mut coords = [0usize; 4];
    for (c, k) in coords.iter_mut().zip(4..8) {
        *c = int(k)?;
        let (limit, name) = if k % 2 == 0 {
            (width, "width")
        } else {
            (height, "height")
        };
        if *c > limit {
            return Err((
                FIELDS[k],
                format!("{c} is outside the map {name} {limit} (corners run from 0 to {limit})"),
            ));
        }
    }
    let optimal = match fields[8].parse::<f64>() {
        Ok(v) if v.is_finite() && v >= 0.0 => v,
        Ok(_) => {
            return Err((
                "optimal",
                format!("{:?} is not a finite length >= 0", fields[8]),
            ));
        }
        Err(_) => return Err(("optimal", format!("{:?} is not a number", fields[8]))),
    };
    Ok(ScenEntry {
        line,
        bucket,
        map: fields[1].to_string(),
        map_width: width,
        map_height: height,
        start: (coords[0], coords[1]),
        goal: (coords[2], coords[3]),
        optimal,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tabs_keep_spaces_inside_map_names() {
        let e = parse_scen("1\tmy map.map\t3\t2\t0\t1\t2\t0\t2.5\n", "s.scen").unwrap();
        assert_eq!(e[0].map, "my map.map");
        assert_eq!((e[0].start, e[0].goal, e[0].optimal), ((0, 1), (2, 0), 2.5));
    }

    #[test]
    fn version_is_only_a_header_on_the_first_row() {
        let err = parse_scen("1 m 3 2 0 1 2 0 2\nversion 1\n", "s.scen").unwrap_err();
        assert_eq!(err.to_string(), "s.scen:2: row: expected 9 fields, found 2");
    }
}
