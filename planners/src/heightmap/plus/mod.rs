//! `heightmap+`: our variant of the height-map method, not the paper's. It keeps the paper's
//! model (the rasterised three-dimensional-like map and its regions, shared with
//! [`crate::heightmap::faithful`]) as an index, and takes the exact polygon geometry for the rest:
//!
//! 1. **Corners** ([`corners`]): the corner points are the exact vertices of the world's
//!    obstacles that are convex corners of free space (`visgraph`'s node rule), filed in
//!    `prepare` under the regions whose cells hold them, and every obstacle's vertices under the
//!    obstacle. They replace the paper's raster hull corners, which lie outside the true
//!    polygons and lengthen every detour.
//! 2. **Segment test** ([`segments`]): Operation 1's raster walk first, stopping at the first
//!    blocked cell; the raster is conservative, so a segment it clears is free. Otherwise the
//!    exact predicate of [`crate::visgraph::visibility`] decides, and names the obstacle whose
//!    edge the segment crosses first.
//! 3. **Corner search** ([`search`]): best-first on `g + h` (`h` the Euclidean distance to the
//!    goal) whose nodes are the start, the goal and the corners generated. The graph is built
//!    lazily: a node's first successor is the goal; a segment found blocked generates, from its
//!    first end, the corners of the region of the obstacle it runs into first (of every
//!    obstacle it touches when it is blocked at a contact point), and a corner closed generates
//!    the vertices of its own obstacle that a path may go on to round it. A corner is
//!    generated only where a shortest path could bend at it (the edge is tangent to the
//!    material at both corner ends and turns round it); one that the path cannot reach round
//!    its generating corner is offered from that corner's parent instead, as the straight
//!    line past it may be taut. Each corner is two search nodes, one per way round it
//!    (material on the left or on the right of the path), since that decides where a taut path
//!    may turn next. A segment is checked only when the search takes it (lazy edge
//!    evaluation), so the first time the goal is taken its path is the shortest over the
//!    corners generated. That lazy pass may miss the region a shortest path bends round: a
//!    node generates only the regions its blocked segments run into first. So a second, eager
//!    pass follows, in which every node closed generates every region found so far (a
//!    visibility graph over the corners discovered, edges checked lazily), queuing only
//!    entries shorter than the first path (without a bound when the lazy pass ran dry); the
//!    shorter path is kept. It is exact over the regions found, and a region no segment runs
//!    into is never found.
//! 4. **String pulling** ([`tighten`]): a waypoint whose neighbours see each other is dropped,
//!    and the passes repeat until none can be dropped.
//! 5. **Fallback** ([`grid_search`]): when neither pass finds a path, or the lazy pass runs out
//!    of its budget ([`CHECK_BUDGET`] segment checks; the eager pass is then not run), an
//!    8-connected A* over the free cells (no corner cutting) gives a path through cell
//!    centres; it is string-pulled, each waypoint slides to a nearby raster corner where that
//!    is shorter, and string pulling runs again.
//!    It is counted in `fallbacks`. Its segments pass the raster walk, so it is valid in the
//!    exact world.
//!
//! So `heightmap+` is complete on the raster: when start and goal are connected on the grid it
//! returns a path (the exact free space contains the raster's); otherwise `NoPath` as in
//! `heightmap`. Its only failure is `cancelled` (the search polls the harness's flag once per
//! node taken from the queue, the fallback once per cell). It is not exact: the search may miss a
//! region, the fallback's paths keep the grid's way round, and the budget ends a search early.
//!
//! The search's per-query memos (edge verdicts, `(node, region)` pairs) hash packed pairs
//! with [`pairs`].
//!
//! `prepare` adds to the faithful model the exact predicate's edge index and the corner tables;
//! both are linear in the number of obstacle vertices (plus the vertices' local ray scans).
//!
//! Counters: `segment_checks` (segment tests: search, string pulling, sliding),
//! `cells_walked` (cells read by their raster walks), `obstacles_handled` (distinct regions whose
//! corners were generated), `corner_points` (corners considered for generation), `expansions`
//! (corners closed by the corner search, plus cells closed by the fallback), `fallbacks` (1 when
//! the grid search gave the path, else 0).

mod corners;
mod grid_search;
mod pairs;
mod search;
mod segments;
mod tangents;
mod tighten;

use crate::cancel;
use crate::heightmap::faithful::PreparedHeightMap;
use crate::heightmap::model::{Marks, Model};
use crate::planner::{Counters, Outcome, Planner, Prepared, QueryResult};
use scenarios::{Point, World};

use corners::Corners;
use segments::{Ends, Segments};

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
    /// The exact free-space vertices, filed by region.
    corners: Corners,
    seg: Segments,
    handled: Marks,
    search: search::Search,
    grid: grid_search::GridSearch,
}

impl PreparedHeightMapPlus {
    /// Models `world`, indexes its obstacle edges and files its free-space vertices by region.
    pub fn new(world: &World) -> Self {
        let faithful = PreparedHeightMap::new(world);
        let mut seg = Segments::new(world);
        let corners = Corners::new(world, faithful.model(), seg.visibility());
        PreparedHeightMapPlus {
            faithful,
            corners,
            seg,
            handled: Marks::default(),
            search: search::Search::default(),
            grid: grid_search::GridSearch::default(),
        }
    }

    fn model(&self) -> &Model {
        self.faithful.model()
    }

    /// True when the segment `a -> b` (world units, both free points) passes the segment test
    /// (raster walk, then the exact predicate), the test every segment of a returned path
    /// passes. Counts nothing.
    pub fn sees(&mut self, a: Point, b: Point) -> bool {
        let mut k = Counters::default();
        self.seg
            .clear(self.faithful.model(), a, b, Ends::default(), &mut k)
    }

    /// Plans `start -> goal` (connected on the grid): the corner search, else the fallback,
    /// then tightening. `None` only when cancelled.
    fn plan(&mut self, start: Point, goal: Point, k: &mut Counters) -> Option<Vec<Point>> {
        self.handled.reset(self.model().hm.regions().len());
        let found = {
            let ctx = search::Context {
                model: self.faithful.model(),
                corners: &self.corners,
            };
            self.search
                .run(&ctx, &mut self.seg, &mut self.handled, start, goal, k)
        };
        let model = self.faithful.model();
        let mut path = match found {
            search::Found::Path(path) => path,
            search::Found::Cancelled => return None,
            search::Found::Nothing => {
                k.fallbacks += 1;
                let mut path = self.grid.run(model, start, goal, k)?;
                tighten::tighten(model, &mut self.seg, &mut path, k);
                path
            }
        };
        tighten::pull(model, &mut self.seg, &mut path, k);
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
