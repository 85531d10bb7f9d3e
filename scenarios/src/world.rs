//! The world of a scenario: a rectangular workspace `[0, W] x [0, H]` with polygon obstacles and
//! a grid cell size, plus the start/goal queries asked in it. Everything is validated when it is
//! built, so planners can trust what they are given.

use crate::math::{Location, Point, short};
use crate::obstacle::{Obstacle, PolygonError};

/// The largest grid (columns x rows) a world may ask for.
pub const MAX_GRID_CELLS: u64 = 100_000_000;

/// The range of a workspace side, `[MIN_SIDE, MAX_COORDINATE]`, and the largest magnitude of an
/// obstacle vertex coordinate: the exact predicates, the planners' integer costs and the
/// validator's tolerance (`1e-9 x max(W, H)`) stay far from overflow and underflow inside it.
pub const MAX_COORDINATE: f64 = 1e12;
/// See [`MAX_COORDINATE`].
pub const MIN_SIDE: f64 = 1e-6;

/// The default limit of [`check_memory`], MiB.
pub const DEFAULT_MAX_MEMORY_MB: u64 = 2048;

/// Bytes a run of every planner allocates per grid cell (peak RSS of `run` on an empty
/// 2000 x 2000 world, cell 1: 112 MB, about 25 bytes a cell, rounded up).
pub const BYTES_PER_CELL: u64 = 32;

/// Bytes allocated per grid row and per grid column (run lists, per-line indexes: a 4e6 x 1
/// strip peaked at 342 MB, about 58 bytes a column beyond its cells, rounded up).
pub const BYTES_PER_LINE: u64 = 64;

/// Bytes allocated per obstacle vertex (visibility graph, triangulation, edge buckets: 3000
/// circles with 72253 vertices on 1000 x 1000 peaked 105 MB above the empty world, about 1450
/// bytes a vertex, rounded up).
pub const BYTES_PER_VERTEX: u64 = 2048;

/// Why a world or a scenario was rejected.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum WorldError {
    /// Width or height is not a positive finite number.
    #[error("workspace {field} must be a positive finite number, got {}", short(*.value))]
    Workspace {
        /// `width` or `height`.
        field: &'static str,
        /// The value given.
        value: f64,
    },
    /// The cell size is not a positive finite number.
    #[error("cell_size must be a positive finite number, got {}", short(*.0))]
    CellSize(f64),
    /// An obstacle is no larger than the validation tolerance.
    #[error(
        "obstacle {index}: is {size:e} across, not more than the validation tolerance {tol:e} \
         (1e-9 x the larger workspace side)"
    )]
    ObstacleTooSmall {
        /// The obstacle's index.
        index: usize,
        /// The longer side of its bounding box.
        size: f64,
        /// The tolerance.
        tol: f64,
    },
    /// The planners would need more memory than the limit for this world.
    #[error(
        "the world needs about {needed_mb} MiB (a {cols} x {rows} grid, {vertices} obstacle \
         vertices), more than the limit of {limit_mb} MiB; raise it with --max-memory MB (config \
         field max_memory_mb)"
    )]
    TooMuchMemory {
        /// The estimate, MiB.
        needed_mb: u64,
        /// Grid columns.
        cols: u64,
        /// Grid rows.
        rows: u64,
        /// Obstacle vertices.
        vertices: u64,
        /// The limit, MiB.
        limit_mb: u64,
    },
    /// The grid the cell size asks for is too large.
    #[error(
        "cell_size {} makes a {cols} x {rows} grid, more than the limit of {limit} cells",
        short(*.cell_size)
    )]
    GridTooLarge {
        /// The cell size.
        cell_size: f64,
        /// Columns.
        cols: u64,
        /// Rows.
        rows: u64,
        /// [`MAX_GRID_CELLS`].
        limit: u64,
    },
    /// A workspace side or an obstacle vertex coordinate is outside the range the geometry
    /// holds ([`MAX_COORDINATE`], [`MIN_SIDE`]).
    #[error("{field}: {}", out_of_range(.detail, *.value, .range))]
    OutOfRange {
        /// `width`, `height` or `obstacles[K]`.
        field: String,
        /// What of it (`vertex J coordinate `), or empty.
        detail: String,
        /// The value given.
        value: f64,
        /// The range, as text.
        range: &'static str,
    },
    /// An obstacle is not a valid polygon.
    #[error("obstacle {index}: {source}")]
    Obstacle {
        /// The obstacle's index.
        index: usize,
        /// What is wrong with it.
        source: PolygonError,
    },
    /// A query's start or goal is unusable.
    #[error("query {index}: {endpoint} ({}, {}) {problem}", short(*.x), short(*.y))]
    Query {
        /// The query's index.
        index: usize,
        /// `start` or `goal`.
        endpoint: &'static str,
        /// Its x.
        x: f64,
        /// Its y.
        y: f64,
        /// What is wrong.
        problem: String,
    },
    /// The scenario id breaks the id rules of [`crate::files::check_id`].
    #[error("id: {0}")]
    Id(String),
}

/// A workspace with obstacles and the cell size its grid planners use.
#[derive(Debug, Clone, PartialEq)]
pub struct World {
    width: f64,
    height: f64,
    cell_size: f64,
    obstacles: Vec<Obstacle>,
    /// Each obstacle's bounding box, in the same order (derived from `obstacles`).
    boxes: Vec<(Point, Point)>,
}

/// The message of [`WorldError::OutOfRange`] after its field.
pub fn out_of_range(detail: &str, value: f64, range: &str) -> String {
    format!(
        "{detail}{} is outside the supported range {range}",
        short(value)
    )
}

impl World {
    /// Builds a world. `width` and `height` must lie in `[MIN_SIDE, MAX_COORDINATE]`, every
    /// obstacle vertex coordinate within `MAX_COORDINATE` of 0, `cell_size` must be positive
    /// and finite, and the grid (`ceil(W / c) x ceil(H / c)` cells) at most
    /// [`MAX_GRID_CELLS`]. Obstacles may overlap each other and reach past the border (files
    /// are held to more, see [`World::check_obstacle_sizes`]).
    pub fn new(
        width: f64,
        height: f64,
        cell_size: f64,
        obstacles: Vec<Obstacle>,
    ) -> Result<Self, WorldError> {
        for (field, value) in [("width", width), ("height", height)] {
            if !(value.is_finite() && value > 0.0) {
                return Err(WorldError::Workspace { field, value });
            }
        }
        for (field, value) in [("width", width), ("height", height)] {
            if !(MIN_SIDE..=MAX_COORDINATE).contains(&value) {
                let (field, detail) = (field.to_string(), String::new());
                let range = "1e-6 to 1e12";
                return Err(WorldError::OutOfRange {
                    field,
                    detail,
                    value,
                    range,
                });
            }
        }
        if !(cell_size.is_finite() && cell_size > 0.0) {
            return Err(WorldError::CellSize(cell_size));
        }
        for (index, ob) in obstacles.iter().enumerate() {
            let far = ob
                .rings()
                .flatten()
                .enumerate()
                .find(|(_, v)| v.x.abs().max(v.y.abs()) > MAX_COORDINATE);
            if let Some((vertex, v)) = far {
                let field = format!("obstacles[{index}]");
                let detail = format!("vertex {vertex} coordinate ");
                let value = if v.x.abs() > MAX_COORDINATE { v.x } else { v.y };
                let range = "-1e12 to 1e12";
                return Err(WorldError::OutOfRange {
                    field,
                    detail,
                    value,
                    range,
                });
            }
        }
        let (cols, rows) = (
            grid_extent(width, cell_size),
            grid_extent(height, cell_size),
        );
        if cols.saturating_mul(rows) > MAX_GRID_CELLS {
            return Err(WorldError::GridTooLarge {
                cell_size,
                cols,
                rows,
                limit: MAX_GRID_CELLS,
            });
        }
        let boxes = obstacles.iter().map(Obstacle::bbox).collect();
        Ok(World {
            width,
            height,
            cell_size,
            obstacles,
            boxes,
        })
    }

    /// Builds a world from raw vertex rings, validating each obstacle and naming the bad one.
    pub fn from_rings(
        width: f64,
        height: f64,
        cell_size: f64,
        rings: Vec<(Vec<Point>, Vec<Vec<Point>>)>,
    ) -> Result<Self, WorldError> {
        let obstacles = rings
            .into_iter()
            .enumerate()
            .map(|(index, (outer, holes))| {
                Obstacle::with_holes(outer, holes)
                    .map_err(|source| WorldError::Obstacle { index, source })
            })
            .collect::<Result<Vec<_>, _>>()?;
        World::new(width, height, cell_size, obstacles)
    }

    /// Refuses an obstacle no larger (the longer side of its bounding box) than the validator's
    /// tolerance, 1e-9 x max(W, H): paths round it cannot be told apart from paths through it,
    /// so the exact reference's own path would be judged `invalid`. Scenario files are checked
    /// on load; worlds built in code (planner tests of tiny features) may skip it.
    pub fn check_obstacle_sizes(&self) -> Result<(), WorldError> {
        let tol = self.width.max(self.height) / 1e9;
        for (index, ob) in self.obstacles.iter().enumerate() {
            let (lo, hi) = ob.bbox();
            let size = (hi.x - lo.x).max(hi.y - lo.y);
            if size <= tol {
                return Err(WorldError::ObstacleTooSmall { index, size, tol });
            }
        }
        Ok(())
    }

    /// Workspace width W.
    pub fn width(&self) -> f64 {
        self.width
    }

    /// Workspace height H.
    pub fn height(&self) -> f64 {
        self.height
    }

    /// Grid cell size c.
    pub fn cell_size(&self) -> f64 {
        self.cell_size
    }

    /// The obstacles.
    pub fn obstacles(&self) -> &[Obstacle] {
        &self.obstacles
    }

    /// Grid columns and rows: `(ceil(W / c), ceil(H / c))`.
    pub fn grid_dims(&self) -> (usize, usize) {
        (
            grid_extent(self.width, self.cell_size) as usize,
            grid_extent(self.height, self.cell_size) as usize,
        )
    }

    /// True when `p` lies in the closed workspace rectangle.
    pub fn in_workspace(&self, p: Point) -> bool {
        p.x >= 0.0 && p.x <= self.width && p.y >= 0.0 && p.y <= self.height
    }

    /// Each obstacle's bounding box `(min, max)`, in the order of [`World::obstacles`].
    pub fn boxes(&self) -> &[(Point, Point)] {
        &self.boxes
    }

    /// The index of the first obstacle whose interior strictly contains `p`, if any. An
    /// interior point lies strictly inside the obstacle's bounding box, so only the obstacles
    /// whose boxes hold `p` so are located; the box test has no short-circuit branches, as it
    /// is rarely true and unpredictable.
    pub fn obstacle_containing(&self, p: Point) -> Option<usize> {
        self.obstacles
            .iter()
            .zip(&self.boxes)
            .position(|(ob, (lo, hi))| {
                ((lo.x < p.x) & (p.x < hi.x) & (lo.y < p.y) & (p.y < hi.y))
                    && ob.locate(p) == Location::Inside
            })
    }

    /// True when `p` is in the workspace and in no obstacle's interior (boundaries are free).
    pub fn is_free(&self, p: Point) -> bool {
        self.in_workspace(p) && self.obstacle_containing(p).is_none()
    }

    /// Checks a query endpoint, returning what is wrong with it.
    pub fn check_endpoint(&self, p: Point) -> Result<(), String> {
        if !p.x.is_finite() || !p.y.is_finite() {
            return Err("is not finite".into());
        }
        if !self.in_workspace(p) {
            return Err(format!(
                "lies outside the workspace [0, {}] x [0, {}]",
                short(self.width),
                short(self.height)
            ));
        }
        match self.obstacle_containing(p) {
            Some(k) => Err(format!("lies inside obstacle {k}")),
            None => Ok(()),
        }
    }
}

/// The memory the planners are estimated to need for `world`, bytes: per grid cell, per grid row
/// and column, and per obstacle vertex (saturating).
pub fn memory_estimate(world: &World) -> u64 {
    let cols = grid_extent(world.width, world.cell_size);
    let rows = grid_extent(world.height, world.cell_size);
    let vertices: u64 = world
        .obstacles
        .iter()
        .map(|o| o.rings().map(|r| r.len() as u64).sum::<u64>())
        .sum();
    cols.saturating_mul(rows)
        .saturating_mul(BYTES_PER_CELL)
        .saturating_add(cols.saturating_add(rows).saturating_mul(BYTES_PER_LINE))
        .saturating_add(vertices.saturating_mul(BYTES_PER_VERTEX))
}

/// Refuses a world whose [`memory_estimate`] exceeds `limit_mb` MiB, with an error saying how
/// large it is and how to raise the limit.
pub fn check_memory(world: &World, limit_mb: u64) -> Result<(), WorldError> {
    let needed = memory_estimate(world);
    if needed <= limit_mb.saturating_mul(1 << 20) {
        return Ok(());
    }
    let vertices = world
        .obstacles
        .iter()
        .map(|o| o.rings().map(|r| r.len() as u64).sum::<u64>())
        .sum();
    Err(WorldError::TooMuchMemory {
        needed_mb: needed.div_ceil(1 << 20),
        cols: grid_extent(world.width, world.cell_size),
        rows: grid_extent(world.height, world.cell_size),
        vertices,
        limit_mb,
    })
}

fn grid_extent(length: f64, cell_size: f64) -> u64 {
    let cells = (length / cell_size - 1e-9).ceil();
    if cells.is_finite() && cells < u64::MAX as f64 {
        (cells as u64).max(1)
    } else {
        u64::MAX
    }
}

/// One start/goal pair.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Query {
    /// Where the robot starts.
    pub start: Point,
    /// Where it must go.
    pub goal: Point,
}

/// Free-form facts about where a scenario came from (an imported map's source file, origin,
/// yaw...), kept in the scenario file's `metadata` object; planners never read it.
pub type Metadata = serde_json::Map<String, serde_json::Value>;

/// A world, its queries, and where it came from.
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    /// A stable identifier, unique within a sweep (file-name safe).
    pub id: String,
    /// The generator family (or `file`, `movingai`).
    pub family: String,
    /// The seed the generator used (0 when not generated).
    pub seed: u64,
    /// The world.
    pub world: World,
    /// The queries.
    pub queries: Vec<Query>,
    /// Where it came from, beyond family and seed (empty for generated scenarios).
    pub metadata: Metadata,
}

impl Scenario {
    /// Builds a scenario, checking the id against [`crate::files::check_id`] (output files are
    /// named after it) and every query: start and goal finite, inside the workspace and in no
    /// obstacle's interior (on an obstacle's boundary is allowed).
    pub fn new(
        id: impl Into<String>,
        family: impl Into<String>,
        seed: u64,
        world: World,
        queries: Vec<Query>,
    ) -> Result<Self, WorldError> {
        let id = id.into();
        crate::files::check_id(&id).map_err(WorldError::Id)?;
        for (index, q) in queries.iter().enumerate() {
            for (endpoint, p) in [("start", q.start), ("goal", q.goal)] {
                world
                    .check_endpoint(p)
                    .map_err(|problem| WorldError::Query {
                        index,
                        endpoint,
                        x: p.x,
                        y: p.y,
                        problem,
                    })?;
            }
        }
        Ok(Scenario {
            id,
            family: family.into(),
            seed,
            world,
            queries,
            metadata: Metadata::new(),
        })
    }

    /// The scenario with `metadata` as its metadata.
    pub fn with_metadata(mut self, metadata: Metadata) -> Self {
        self.metadata = metadata;
        self
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square_world() -> World {
        let ob = Obstacle::rectangle(4., 4., 6., 6.).unwrap();
        World::new(10., 10., 1., vec![ob]).unwrap()
    }

    /// Overlapping squares, a frame with a hole and points on a lattice through their corners
    /// and edges: the box filter finds the same first obstacle as locating every obstacle.
    #[test]
    fn obstacle_containing_equals_locating_every_obstacle() {
        let frame = Obstacle::with_holes(
            vec![
                Point::new(1., 1.),
                Point::new(9., 1.),
                Point::new(9., 9.),
                Point::new(1., 9.),
            ],
            vec![vec![
                Point::new(3., 3.),
                Point::new(7., 3.),
                Point::new(7., 7.),
                Point::new(3., 7.),
            ]],
        )
        .unwrap();
        let obstacles = vec![
            Obstacle::rectangle(4., 4., 6., 6.).unwrap(),
            frame,
            Obstacle::rectangle(0., 5., 2., 10.).unwrap(),
            Obstacle::rectangle(5., 5., 8., 8.).unwrap(),
        ];
        let world = World::new(10., 10., 1., obstacles.clone()).unwrap();
        for i in -1..=42 {
            for j in -1..=42 {
                let p = Point::new(i as f64 * 0.25, j as f64 * 0.25);
                let plain = obstacles
                    .iter()
                    .position(|ob| ob.locate(p) == Location::Inside);
                assert_eq!(world.obstacle_containing(p), plain, "{p}");
            }
        }
        assert_eq!(world.obstacle_containing(Point::new(f64::NAN, 5.0)), None);
    }

    #[test]
    fn non_positive_cell_size_is_rejected() {
        for c in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            let err = World::new(10., 10., c, vec![]).unwrap_err();
            assert!(matches!(err, WorldError::CellSize(_)), "{err}");
        }
    }

    #[test]
    fn huge_grid_is_rejected() {
        let err = World::new(1e6, 1e6, 0.01, vec![]).unwrap_err();
        assert!(
            err.to_string().contains("limit of 100000000 cells"),
            "{err}"
        );
    }

    #[test]
    fn sides_and_vertices_beyond_the_supported_range_are_rejected() {
        let err = World::new(1e300, 10., 1e299, vec![])
            .unwrap_err()
            .to_string();
        assert_eq!(
            err,
            "width: 1e300 is outside the supported range 1e-6 to 1e12"
        );
        let err = World::new(10., 1e-7, 1e-8, vec![]).unwrap_err().to_string();
        assert!(err.starts_with("height: 1e-7 is outside"), "{err}");
        let far = Obstacle::rectangle(1., 1., 2e12, 2.).unwrap();
        let near = Obstacle::rectangle(1., 1., 2., 2.).unwrap();
        let err = World::new(10., 10., 1., vec![near, far])
            .unwrap_err()
            .to_string();
        assert_eq!(
            err,
            "obstacles[1]: vertex 1 coordinate 2000000000000 is outside the supported range -1e12 to \
             1e12"
        );
        assert!(World::new(1e12, 1e12, 1e9, vec![]).is_ok());
    }

    #[test]
    fn huge_and_tiny_numbers_print_in_e_notation() {
        let err = World::new(-1e300, 10., 1., vec![]).unwrap_err().to_string();
        assert_eq!(
            err,
            "workspace width must be a positive finite number, got -1e300"
        );
        let err = World::new(10., 10., 1e-300, vec![])
            .unwrap_err()
            .to_string();
        assert!(err.starts_with("cell_size 1e-300 makes a"), "{err}");
        let q = Query {
            start: Point::new(1e300, 1.),
            goal: Point::new(5., 9.),
        };
        let err = Scenario::new("s", "t", 0, square_world(), vec![q]).unwrap_err();
        assert!(
            err.to_string()
                .starts_with("query 0: start (1e300, 1) lies outside"),
            "{err}"
        );
    }

    #[test]
    fn bad_workspace_is_rejected() {
        let err = World::new(-1., 10., 1., vec![]).unwrap_err();
        assert_eq!(
            err.to_string(),
            "workspace width must be a positive finite number, got -1"
        );
    }

    #[test]
    fn obstacles_within_the_validation_tolerance_are_refused() {
        let dot = Obstacle::rectangle(5., 5., 5. + 1e-9, 5. + 1e-9).unwrap();
        let world = World::new(10., 10., 1., vec![dot]).unwrap();
        let err = world.check_obstacle_sizes().unwrap_err().to_string();
        assert!(err.starts_with("obstacle 0: is "), "{err}");
        assert!(err.contains("validation tolerance 1e-8"), "{err}");
        let small_but_fine = Obstacle::rectangle(5., 5., 5. + 1e-6, 5. + 1e-6).unwrap();
        let world = World::new(10., 10., 1., vec![small_but_fine]).unwrap();
        assert!(world.check_obstacle_sizes().is_ok());
    }

    #[test]
    fn memory_is_bounded_by_the_estimate_not_only_the_cell_count() {
        let strip = World::new(1e8, 1., 1., vec![]).unwrap();
        let err = check_memory(&strip, DEFAULT_MAX_MEMORY_MB)
            .unwrap_err()
            .to_string();
        assert!(err.contains("a 100000000 x 1 grid"), "{err}");
        assert!(
            err.contains("limit of 2048 MiB; raise it with --max-memory"),
            "{err}"
        );
        let square = World::new(1e4, 1e4, 1., vec![]).unwrap();
        assert!(check_memory(&square, DEFAULT_MAX_MEMORY_MB).is_err());
        assert!(check_memory(&square, 100_000).is_ok());
        let small = World::new(1000., 1000., 1., vec![]).unwrap();
        assert!(check_memory(&small, DEFAULT_MAX_MEMORY_MB).is_ok());
    }

    #[test]
    fn grid_dims_round_up() {
        let w = World::new(10.5, 10., 1., vec![]).unwrap();
        assert_eq!(w.grid_dims(), (11, 10));
    }

    #[test]
    fn obstacle_error_names_the_index() {
        let ok = vec![Point::new(0., 0.), Point::new(1., 0.), Point::new(1., 1.)];
        let bad = vec![Point::new(0., 0.), Point::new(1., 0.)];
        let err = World::from_rings(10., 10., 1., vec![(ok, vec![]), (bad, vec![])]).unwrap_err();
        assert_eq!(
            err.to_string(),
            "obstacle 1: outer boundary: has 2 distinct vertices, at least 3 are needed"
        );
    }

    #[test]
    fn query_inside_obstacle_is_rejected() {
        let q = Query {
            start: Point::new(1., 1.),
            goal: Point::new(5., 5.),
        };
        let err = Scenario::new("s", "t", 0, square_world(), vec![q]).unwrap_err();
        assert_eq!(
            err.to_string(),
            "query 0: goal (5, 5) lies inside obstacle 0"
        );
    }

    #[test]
    fn query_outside_workspace_is_rejected() {
        let q = Query {
            start: Point::new(-1., 1.),
            goal: Point::new(5., 9.),
        };
        let err = Scenario::new("s", "t", 0, square_world(), vec![q]).unwrap_err();
        assert!(
            err.to_string()
                .starts_with("query 0: start (-1, 1) lies outside")
        );
    }

    #[test]
    fn query_on_obstacle_edge_is_allowed() {
        let q = Query {
            start: Point::new(4., 5.),
            goal: Point::new(9., 9.),
        };
        assert!(Scenario::new("s", "t", 0, square_world(), vec![q]).is_ok());
    }
}
