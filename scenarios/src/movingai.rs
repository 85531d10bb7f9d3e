//! MovingAI `.map` and `.scen` benchmark files (<https://movingai.com/benchmarks/formats.html>).
//!
//! `.map`: the header lines `type octile`, `height H`, `width W` (in any order) and `map`, then
//! `H` rows of exactly `W` characters. `.`, `G` and `S` are passable; `@`, `O`, `T` and `W` are
//! blocked; any other character is an error naming its line and column. Windows line endings,
//! trailing whitespace and blank lines after the last row are tolerated; nothing else is.
//!
//! File coordinates have `(0, 0)` at the top-left cell, x to the right and y down. The world is
//! y up, so file cell `(x, y)` is grid cell `(x, H - 1 - y)` with cell size 1 ([`to_grid`]),
//! a cell's centre is [`cell_centre`] and a cell corner (as used by any-angle benchmarks,
//! integer `(x, y)` = top-left corner of cell `(x, y)`) is [`corner_point`].
//!
//! Decisions the format leaves open: maps of more than [`MAX_GRID_CELLS`] cells are rejected (a
//! world could not hold them); `type` must be `octile`.
//!
//! [`to_grid`]: MovingAiMap::to_grid

mod scen;

use std::path::Path;

pub use scen::{ScenEntry, parse_scen, read_scen};

use crate::contour::trace_contours;
use crate::grid::Grid;
use crate::load_error::{LoadError, read_text};
use crate::math::Point;
use crate::world::{MAX_GRID_CELLS, World};

/// A parsed MovingAI `.map`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MovingAiMap {
    /// Columns (`width W` in the header).
    pub width: usize,
    /// Rows (`height H` in the header).
    pub height: usize,
    /// Row-major, file order (row 0 is the top row); `true` is passable.
    passable: Vec<bool>,
}

impl MovingAiMap {
    /// Reads and parses the `.map` file at `path`; errors name the path as given.
    pub fn read(path: &Path) -> Result<Self, LoadError> {
        let text = read_text(path)?;
        Self::parse(&text, &path.display().to_string())
    }

    /// Parses the text of a `.map` file; `file_name` is only used in error messages.
    pub fn parse(text: &str, file_name: &str) -> Result<Self, LoadError> {
        let err =
            |line: usize, field: &str, msg: String| LoadError::parse(file_name, line, field, msg);
        if text.trim().is_empty() {
            return Err(err(1, "header", "file is empty".into()));
        }
        let mut lines = text
            .lines()
            .map(str::trim_end)
            .enumerate()
            .map(|(k, l)| (k + 1, l));
        let (width, height, map_line) = parse_header(&mut lines, file_name)?;
        let mut passable = Vec::with_capacity(width.saturating_mul(height).min(text.len()));
        for row in 0..height {
            let Some((line, text)) = lines.next() else {
                let msg = format!("expected {height} rows, found {row}");
                return Err(err(map_line + row + 1, "map", msg));
            };
            parse_row(text, width, &mut passable).map_err(|(field, msg)| err(line, &field, msg))?;
        }
        if let Some((line, _)) = lines.find(|(_, l)| !l.is_empty()) {
            return Err(err(
                line,
                "map",
                format!("unexpected text after the {height} rows"),
            ));
        }
        Ok(MovingAiMap {
            width,
            height,
            passable,
        })
    }

    /// True when file cell `(x, y)` (y down) is passable; cells outside the map are not.
    pub fn is_passable(&self, x: usize, y: usize) -> bool {
        x < self.width && y < self.height && self.passable[y * self.width + x]
    }

    /// The occupancy grid, cell size 1: file cell `(x, y)` becomes grid cell `(x, H - 1 - y)`.
    pub fn to_grid(&self) -> Grid {
        let mut grid = Grid::new(self.width, self.height, 1.0);
        for y in 0..self.height {
            for x in 0..self.width {
                grid.set_blocked(x, self.height - 1 - y, !self.is_passable(x, y));
            }
        }
        grid
    }

    /// The world `[0, W] x [0, H]`, cell size 1, whose obstacles are the traced outlines of the
    /// blocked cells ([`trace_contours`]); rasterising it gives back [`to_grid`](Self::to_grid).
    pub fn to_world(&self) -> World {
        let obstacles = trace_contours(&self.to_grid());
        World::new(self.width as f64, self.height as f64, 1.0, obstacles)
            .expect("parse bounds the map to MAX_GRID_CELLS cells")
    }
}

/// The world point at the centre of file cell `(x, y)` of a map `map_height` rows tall:
/// `(x + 0.5, H - y - 0.5)`.
pub fn cell_centre(map_height: usize, x: usize, y: usize) -> Point {
    Point::new(x as f64 + 0.5, map_height as f64 - y as f64 - 0.5)
}

/// The world point of file corner `(x, y)` (integer `(x, y)` is the top-left corner of cell
/// `(x, y)`, y down) of a map `map_height` rows tall: `(x, H - y)`.
pub fn corner_point(map_height: usize, x: f64, y: f64) -> Point {
    Point::new(x, map_height as f64 - y)
}

type Lines<'a> = dyn Iterator<Item = (usize, &'a str)> + 'a;

/// Reads the header up to and including the `map` line; returns `(width, height, map line)`.
fn parse_header(lines: &mut Lines<'_>, file: &str) -> Result<(usize, usize, usize), LoadError> {
    let err = |line: usize, field: &str, msg: String| LoadError::parse(file, line, field, msg);
    let (mut width, mut height, mut kind) = (None, None, None);
    let mut map_line = None;
    let mut last = 0;
    for (line, text) in &mut *lines {
        last = line;
        let mut words = text.split_whitespace();
        let key = words.next().unwrap_or("");
        let value = words.next();
        let slot = match key {
            "map" if value.is_none() => {
                map_line = Some(line);
                break;
            }
            "type" => &mut kind,
            "height" => &mut height,
            "width" => &mut width,
            _ => {
                let msg = format!("expected `type`, `height`, `width` or `map`, got `{text}`");
                return Err(err(line, "header", msg));
            }
        };
        let (Some(value), None) = (value, words.next()) else {
            return Err(err(
                line,
                key,
                format!("expected `{key} VALUE`, got `{text}`"),
            ));
        };
        if slot.replace((line, value.to_string())).is_some() {
            return Err(err(line, key, "given twice".into()));
        }
    }
    let Some(map_line) = map_line else {
        return Err(err(last + 1, "header", "missing the `map` line".into()));
    };
    let missing = |name: &str| err(map_line, "header", format!("missing `{name}` before `map`"));
    let (tl, kind) = kind.ok_or_else(|| missing("type"))?;
    if kind != "octile" {
        return Err(err(tl, "type", format!("expected `octile`, got `{kind}`")));
    }
    let dim = |slot: Option<(usize, String)>, name: &str| -> Result<usize, LoadError> {
        let (line, value) = slot.ok_or_else(|| missing(name))?;
        match value.parse::<usize>() {
            Ok(v) if v > 0 => Ok(v),
            _ => Err(err(
                line,
                name,
                format!("\"{value}\" is not a positive integer"),
            )),
        }
    };
    let (height, width) = (dim(height, "height")?, dim(width, "width")?);
    if (width as u64).saturating_mul(height as u64) > MAX_GRID_CELLS {
        let msg = format!("{width} x {height} cells is more than the limit of {MAX_GRID_CELLS}");
        return Err(err(map_line, "header", msg));
    }
    Ok((width, height, map_line))
}

/// Appends one map row to `passable`, or returns `(field, message)`.
fn parse_row(text: &str, width: usize, passable: &mut Vec<bool>) -> Result<(), (String, String)> {
    let mut count = 0;
    for (k, ch) in text.chars().enumerate() {
        let free = match ch {
            '.' | 'G' | 'S' => true,
            '@' | 'O' | 'T' | 'W' => false,
            _ => {
                let msg =
                    format!("{ch:?} is not a map character (passable: . G S; blocked: @ O T W)");
                return Err((format!("column {}", k + 1), msg));
            }
        };
        if k < width {
            passable.push(free);
        }
        count += 1;
    }
    if count != width {
        return Err((
            "row".into(),
            format!("expected {width} characters, found {count}"),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn file_points_flip_y() {
        assert_eq!(cell_centre(10, 0, 0), Point::new(0.5, 9.5));
        assert_eq!(cell_centre(10, 3, 9), Point::new(3.5, 0.5));
        assert_eq!(corner_point(10, 2.0, 10.0), Point::new(2.0, 0.0));
    }

    #[test]
    fn blank_header_line_is_an_error() {
        let err = MovingAiMap::parse("\ntype octile\n", "m.map").unwrap_err();
        assert_eq!(
            err.to_string(),
            "m.map:1: header: expected `type`, `height`, `width` or `map`, got ``"
        );
    }
}
