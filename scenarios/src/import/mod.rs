//! Importing maps made elsewhere: ROS `map_server` occupancy grids ([`ros`]), plain images
//! ([`image`]) and polygon files in GeoJSON or WKT ([`polygons`]), plus the random or given
//! start/goal pairs asked on them ([`queries`]).
//!
//! The format is chosen by the file's extension ([`import_map`]): `.yaml`/`.yml` is a ROS map,
//! `.png`/`.pgm` a plain image, `.geojson`/`.json` GeoJSON and `.wkt` WKT.
//!
//! Frames: a world is always `[0, W] x [0, H]` with y up. An imported world keeps the map's
//! units (metres for ROS maps and for images given `--resolution`) and is shifted so that the
//! map's lower-left corner is `(0, 0)`; [`Imported::offset`] is what to add to a world point to
//! get the map's own frame back (for a ROS map without yaw, the YAML's `origin`), and it is
//! kept in the scenario's metadata as `offset`.
//!
//! Occupied cells of a raster become obstacles through [`trace_contours`], as MovingAI maps do,
//! so rasterising the world gives the occupancy grid back exactly.

pub mod image;
pub mod polygons;
pub mod queries;
pub mod ros;

use std::path::Path;

use serde_json::json;

use crate::contour::trace_contours;
use crate::grid::Grid;
use crate::load_error::LoadError;
use crate::math::Point;
use crate::obstacle::Obstacle;
use crate::world::{Metadata, World};

/// The largest image side, pixels, an import decodes; a header claiming more is refused before
/// any pixel is read.
pub const MAX_IMAGE_SIDE: u32 = 20_000;

/// The largest image, pixels (width x height), an import decodes: the world's own grid limit.
pub const MAX_IMAGE_PIXELS: u64 = crate::world::MAX_GRID_CELLS;

/// What unknown cells of a ROS map become.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Unknown {
    /// Obstacles (the default: a planner may not plan through space nobody has seen).
    #[default]
    Occupied,
    /// Free space.
    Free,
}

impl Unknown {
    /// Parses `free` or `occupied`.
    pub fn from_name(name: &str) -> Option<Unknown> {
        match name {
            "occupied" => Some(Unknown::Occupied),
            "free" => Some(Unknown::Free),
            _ => None,
        }
    }

    /// `occupied` or `free`.
    pub fn name(self) -> &'static str {
        match self {
            Unknown::Occupied => "occupied",
            Unknown::Free => "free",
        }
    }
}

/// How a map is turned into a world. Each field applies to the formats its doc names.
#[derive(Debug, Clone, PartialEq)]
pub struct ImportOptions {
    /// ROS maps: what unknown cells become.
    pub unknown: Unknown,
    /// ROS maps: rotate the world by the origin's yaw (otherwise the yaw is only recorded).
    pub apply_yaw: bool,
    /// Plain images: a pixel whose brightness (0 black to 1 white) is below this is occupied.
    pub threshold: f64,
    /// Plain images: the side of a pixel in world units; polygon files: the grid cell size
    /// (default: the longer workspace side / [`polygons::DEFAULT_CELLS`]).
    pub resolution: Option<f64>,
    /// Polygon files: the workspace `[x0, y0, x1, y1]` in the file's coordinates (default: the
    /// bounding box of the polygons plus `margin` on every side).
    pub workspace: Option<[f64; 4]>,
    /// Polygon files: the margin around the bounding box (default: 5% of its longer side).
    pub margin: Option<f64>,
}

impl Default for ImportOptions {
    fn default() -> Self {
        ImportOptions {
            unknown: Unknown::Occupied,
            apply_yaw: false,
            threshold: 0.5,
            resolution: None,
            workspace: None,
            margin: None,
        }
    }
}

/// An imported world with where it came from.
#[derive(Debug, Clone, PartialEq)]
pub struct Imported {
    /// The map's name: the file stem.
    pub name: String,
    /// The format: `ros`, `image`, `geojson` or `wkt`.
    pub format: &'static str,
    /// The world.
    pub world: World,
    /// Map frame = world point + `offset`.
    pub offset: [f64; 2],
    /// What the scenario's metadata records (source, format, offset, origin, yaw...).
    pub metadata: Metadata,
}

/// Imports the map at `path`, its format chosen by the extension; errors name the file (the
/// YAML or its image) and the field at fault.
pub fn import_map(path: &Path, opts: &ImportOptions) -> Result<Imported, LoadError> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .unwrap_or_default();
    let mut imported = match ext.as_str() {
        "yaml" | "yml" => ros::import(path, opts)?,
        "png" | "pgm" => image::import_plain(path, opts)?,
        "geojson" | "json" | "wkt" => polygons::import(path, opts)?,
        _ => {
            return Err(LoadError::Invalid {
                file: path.display().to_string(),
                path: "extension".into(),
                message: format!(
                    "`.{ext}` is not a map format pathbench imports (.yaml/.yml ROS map, \
                     .png/.pgm image, .geojson/.json GeoJSON, .wkt WKT)"
                ),
            });
        }
    };
    let source = path.file_name().map(|s| s.to_string_lossy().into_owned());
    let mut meta = Metadata::new();
    meta.insert("map".into(), json!(imported.name));
    meta.insert("format".into(), json!(imported.format));
    meta.insert("source".into(), json!(source.unwrap_or_default()));
    meta.insert("offset".into(), json!(imported.offset));
    meta.append(&mut imported.metadata);
    imported.metadata = meta;
    Ok(imported)
}

/// The map name of `path`: its file stem (`map` when it has none).
pub fn map_name(path: &Path) -> String {
    path.file_stem()
        .map_or("map".into(), |s| s.to_string_lossy().into_owned())
}

/// The world of an occupancy raster: `occupied` is row-major in image order (row 0 is the top
/// row), `cols x rows` pixels of side `cell` (positive, finite). Image row `r` becomes grid row
/// `rows - 1 - r`; the obstacles are the traced outlines of the occupied cells. `file` names
/// the source in the error when the grid is too large for a world.
pub(crate) fn raster_world(
    occupied: &[bool],
    cols: usize,
    rows: usize,
    cell: f64,
    file: &str,
) -> Result<World, LoadError> {
    let mut grid = Grid::new(cols, rows, cell);
    for (k, &occ) in occupied.iter().enumerate() {
        if occ {
            grid.set_blocked(k % cols, rows - 1 - k / cols, true);
        }
    }
    let obstacles = trace_contours(&grid);
    World::new(cols as f64 * cell, rows as f64 * cell, cell, obstacles).map_err(|e| {
        LoadError::Invalid {
            file: file.into(),
            path: "resolution".into(),
            message: e.to_string(),
        }
    })
}

/// `world` rotated by `yaw` radians about its origin and shifted back into the positive
/// quadrant: the workspace becomes the rotated rectangle's bounding box, and the four corner
/// triangles between the two (space the map never covered) become obstacles. Returns the world
/// and the shift `s`: a rotated point `R p` is the world point `R p - s`.
pub(crate) fn rotate_world(world: &World, yaw: f64) -> Result<(World, [f64; 2]), String> {
    let (sin, cos) = yaw.sin_cos();
    let rot = |p: Point| Point::new(cos * p.x - sin * p.y, sin * p.x + cos * p.y);
    let (w, h) = (world.width(), world.height());
    let corners = [
        rot(Point::new(0.0, 0.0)),
        rot(Point::new(w, 0.0)),
        rot(Point::new(w, h)),
        rot(Point::new(0.0, h)),
    ];
    let lo = Point::new(
        corners.iter().map(|p| p.x).fold(f64::INFINITY, f64::min),
        corners.iter().map(|p| p.y).fold(f64::INFINITY, f64::min),
    );
    let hi = Point::new(
        corners
            .iter()
            .map(|p| p.x)
            .fold(f64::NEG_INFINITY, f64::max),
        corners
            .iter()
            .map(|p| p.y)
            .fold(f64::NEG_INFINITY, f64::max),
    );
    let shift = |p: Point| Point::new(p.x - lo.x, p.y - lo.y);
    let move_ring =
        |ring: &[Point]| -> Vec<Point> { ring.iter().map(|&p| shift(rot(p))).collect() };
    let mut obstacles = Vec::with_capacity(world.obstacles().len() + 4);
    for ob in world.obstacles() {
        let holes = ob.holes().iter().map(|h| move_ring(h)).collect();
        obstacles.push(Obstacle::from_rings_unchecked(move_ring(ob.outer()), holes));
    }
    let (bw, bh) = (hi.x - lo.x, hi.y - lo.y);
    let tol = bw.max(bh) * 1e-6;
    for k in 0..4 {
        let (a, b) = (shift(corners[k]), shift(corners[(k + 1) % 4]));
        if (b.y - a.y).abs() < tol || (b.x - a.x).abs() < tol {
            continue; // an edge along the bounding box leaves no gap
        }
        // The bounding-box corner on the outer (right-hand) side of the map edge a -> b.
        let c = Point::new(
            if b.y > a.y { bw } else { 0.0 },
            if b.x > a.x { 0.0 } else { bh },
        );
        if let Ok(tri) = Obstacle::new(vec![a, c, b]) {
            let (l, u) = tri.bbox();
            if (u.x - l.x).min(u.y - l.y) > tol {
                obstacles.push(tri);
            }
        }
    }
    let rotated = World::new(bw, bh, world.cell_size(), obstacles).map_err(|e| e.to_string())?;
    Ok((rotated, [lo.x, lo.y]))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rasterise;

    #[test]
    fn raster_world_rasterises_back_to_its_cells() {
        // 3 x 2 image, top row: # . #, bottom row: . . #
        let occ = [true, false, true, false, false, true];
        let world = raster_world(&occ, 3, 2, 0.5, "t.pgm").unwrap();
        assert_eq!((world.width(), world.height()), (1.5, 1.0));
        let g = rasterise(&world);
        assert!(g.is_blocked(0, 1) && !g.is_blocked(1, 1) && g.is_blocked(2, 1));
        assert!(!g.is_blocked(0, 0) && !g.is_blocked(1, 0) && g.is_blocked(2, 0));
    }

    #[test]
    fn rotating_by_a_quarter_turn_swaps_the_sides() {
        let ob = Obstacle::rectangle(1.0, 1.0, 2.0, 2.0).unwrap();
        let world = World::new(4.0, 2.0, 0.5, vec![ob]).unwrap();
        let (r, shift) = rotate_world(&world, std::f64::consts::FRAC_PI_2).unwrap();
        assert!((r.width() - 2.0).abs() < 1e-12 && (r.height() - 4.0).abs() < 1e-12);
        assert!((shift[0] + 2.0).abs() < 1e-12 && shift[1].abs() < 1e-12);
        // No corner triangles at a quarter turn: the rotated map fills its bounding box.
        assert_eq!(r.obstacles().len(), 1);
        for ob in r.obstacles() {
            Obstacle::with_holes(ob.outer().to_vec(), ob.holes().to_vec()).unwrap();
        }
    }

    #[test]
    fn rotating_by_an_odd_angle_blocks_the_corners() {
        let world = World::new(4.0, 2.0, 0.5, vec![]).unwrap();
        let (r, _) = rotate_world(&world, 0.3).unwrap();
        assert_eq!(r.obstacles().len(), 4);
        // The centre of the map stays free, the bounding box's corners do not.
        assert!(r.is_free(Point::new(r.width() / 2.0, r.height() / 2.0)));
        assert!(!r.is_free(Point::new(0.01, 0.01)));
        assert!(!r.is_free(Point::new(r.width() - 0.01, r.height() - 0.01)));
    }
}
