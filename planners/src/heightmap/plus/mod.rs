//! `heightmap+`: our variant of the height-map method, not the paper's. It keeps the paper's
//! model (the rasterised three-dimensional-like map, its regions and the segment check of
//! Operation 1, shared with [`crate::heightmap::faithful`]) and replaces the greedy choice of one
//! inferior corner per region by a cost-aware search over the same ingredients:
//!
//! 1. **Corner search** ([`search`]): a best-first search on `g + h` (`h` the Euclidean distance
//!    to the goal) whose nodes are the start, the goal and the corner points of the regions met.
//!    The corner points of a region are its convex boundary corners: the grid vertices with
//!    exactly one blocked cell around them, that cell in the region. They include the region's
//!    hull corners (the paper's corner points) and the inner corners of concave regions, the
//!    only way out of a U-shaped trap. The graph is built lazily: a node's only successor at
//!    first is the goal; a segment that is found blocked generates, from its first end, the
//!    corner points of the first region it meets, on both sides of the line. A corner is
//!    generated only where a shortest path could bend at it (the segment towards it does not
//!    run on into its blocked cell, and the turn there wraps round that cell), and a segment is
//!    checked only when the search takes it (lazy edge evaluation), so the first time the goal
//!    is taken its path is the shortest over the corners generated.
//! 2. **String pulling** ([`tighten`]): a waypoint whose neighbours see each other is dropped,
//!    and the passes repeat until none can be dropped.
//! 3. **Local optimisation** ([`tighten`]): each waypoint slides to a convex corner of the cell
//!    it stands on or beside when that shortens the path and both new segments are clear; then
//!    string pulling runs again. A corner-search path is already taut, so this mostly acts on
//!    the fallback's paths, which bend at cell centres.
//! 4. **Fallback** ([`grid_search`]): when the corner search runs out of candidates or out of
//!    its budget ([`CHECK_BUDGET`] segment checks), an 8-connected A* over the free cells
//!    (no corner cutting) gives a path through cell centres, which steps 2 and 3 then shorten.
//!    It is counted in `fallbacks`. Every segment of the result passes the segment check, so a
//!    fallback path is as valid in the exact world as any other.
//!
//! So `heightmap+` is complete on the raster: when start and goal are connected on the grid it
//! returns a path; otherwise `NoPath` as in `heightmap`. Its only failure is `cancelled` (the
//! search polls the harness's flag once per node taken from the queue, the fallback once per
//! cell).
//!
//! Counters: `segment_checks` (segment checks: search, string pulling, sliding),
//! `cells_walked` (cells read by them), `obstacles_handled` (distinct regions whose corner
//! points were generated), `corner_points` (corner points generated), `expansions` (corner
//! points closed by the corner search, plus cells closed by the fallback), `fallbacks` (1 when the
//! grid search gave the path, else 0).

mod grid_search;
mod search;
mod tighten;

use crate::cancel;
use crate::heightmap::faithful::PreparedHeightMap;
use crate::heightmap::model::{Marks, Model, Scan};
use crate::heightmap::region_hull::boundary_corners;
use crate::planner::{Counters, Outcome, Planner, Prepared, QueryResult};
use scenarios::{Point, World};

/// How many segment checks the corner search may make before the fallback takes over.
pub const CHECK_BUDGET: u64 = 50_000;

/// The robust height-map variant, named `heightmap+`.
#[derive(Debug, Clone, Copy, Default)]
pub struct HeightMapPlusPlanner;

impl Planner for HeightMapPlusPlanner {
    fn name(&self) -> &'static str {
        "heightmap+"
    }

    fn prepare(&self, world: &World) -> Box<dyn Prepared> {
        Box::new(PreparedHeightMapPlus::new(world))
    }
}

/// `heightmap+` prepared for one world; its buffers are reused by every query.
#[derive(Debug, Clone)]
pub struct PreparedHeightMapPlus {
    /// The faithful planner's model (the one both planners use).
    faithful: PreparedHeightMap,
    /// Convex boundary corners (world units) grouped by region, and each region's range.
    corners: Vec<Point>,
    ranges: Vec<(u32, u32)>,
    scan: Scan,
    handled: Marks,
    search: search::Search,
    grid: grid_search::GridSearch,
}

impl PreparedHeightMapPlus {
    /// Models `world` and lists every region's convex boundary corners.
    pub fn new(world: &World) -> Self {
        let faithful = PreparedHeightMap::new(world);
        let (corners, ranges) = boundary_corners(&faithful.model().hm);
        PreparedHeightMapPlus {
            faithful,
            corners,
            ranges,
            scan: Scan::default(),
            handled: Marks::default(),
            search: search::Search::default(),
            grid: grid_search::GridSearch::default(),
        }
    }

    fn model(&self) -> &Model {
        self.faithful.model()
    }

    /// True when the segment `a -> b` (world units) passes the model's segment check, the test
    /// every segment of a returned path passes. Counts nothing.
    pub fn sees(&mut self, a: Point, b: Point) -> bool {
        let mut k = Counters::default();
        self.scan.check(self.faithful.model(), a, b, false, &mut k)
    }

    /// Plans `start -> goal` (connected on the grid): the corner search, else the fallback,
    /// then tightening. `None` only when cancelled.
    fn plan(&mut self, start: Point, goal: Point, k: &mut Counters) -> Option<Vec<Point>> {
        self.handled.reset(self.model().hm.regions().len());
        let found = {
            let ctx = search::Context {
                model: self.faithful.model(),
                corners: &self.corners,
                ranges: &self.ranges,
            };
            self.search
                .run(&ctx, &mut self.scan, &mut self.handled, start, goal, k)
        };
        let mut path = match found {
            search::Found::Path(path) => path,
            search::Found::Cancelled => return None,
            search::Found::Nothing => {
                k.fallbacks += 1;
                self.grid.run(self.faithful.model(), start, goal, k)?
            }
        };
        tighten::tighten(self.faithful.model(), &mut self.scan, &mut path, k);
        Some(path)
    }
}

impl Prepared for PreparedHeightMapPlus {
    fn query(&mut self, start: Point, goal: Point) -> QueryResult {
        let mut counters = Counters::default();
        if !self.model().connected(start, goal) {
            return QueryResult {
                outcome: Outcome::NoPath,
                counters,
            };
        }
        let outcome = match self.plan(start, goal, &mut counters) {
            Some(path) => Outcome::Path(path),
            None => Outcome::Failed(cancel::CANCELLED),
        };
        counters.obstacles_handled = self.handled.count();
        cancel::checked(QueryResult { outcome, counters })
    }
}
