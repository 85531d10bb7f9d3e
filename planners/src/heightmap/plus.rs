//! `heightmap+`: the height-map method with what it needs to stop failing, beside the faithful
//! [`crate::heightmap::faithful`] (same model, same segment check, same counters).
//!
//! Changes, each aimed at one of the faithful planner's named failures:
//! 0. **The faithful method first.** The query runs the paper's method unchanged
//!    ([`crate::heightmap::faithful`]); when it finds a path, that path is shortened (3. below) and
//!    returned, so `heightmap+` is never longer than `heightmap` where `heightmap` succeeds. Only
//!    when it fails does the search below run (its work counted on top).
//! 1. **More corner points, in the paper's order of preference.** When the segment from the
//!    current waypoint `A` to the goal `G` is blocked, the candidates are the corner points of
//!    the regions it meets, region by region in the order met; within a region: its hull corners
//!    on the inferior side (Eq. 2), farthest from the line first (Operation 3), so the first try
//!    is the faithful choice; then its hull corners on the superior side, farthest first; then
//!    its other convex boundary corners (grid vertices with exactly one blocked cell around
//!    them, that cell in the region), inferior side first, farthest first. The last group holds
//!    the inner corners of concave regions, the only way out of a U-shaped trap.
//! 2. **Only visible corners, and search instead of giving up.** A candidate `c` is taken only
//!    when `A -> c` is clear; the method then continues from `c` towards `G`. If that fails, the
//!    next candidate is tried (depth-first search). Every corner point is visited at most once
//!    per query, so a query makes at most one visit per corner point of the map and always
//!    terminates; a segment-check budget ([`CHECK_BUDGET`]) bounds the work on huge maps.
//! 3. **Shortening.** The path found is pulled tight greedily: from each kept waypoint, later
//!    waypoints are skipped while the kept one still sees them.
//!
//! 4. **Fallback.** When no corner of the regions met leads on, the corners of every other
//!    region are tried, nearest to the goal first. With it the search is a depth-first search
//!    over the visibility graph of convex corners, complete within the budget.
//!
//! Failures: `no_corner` (every candidate spent or blocked), `depth_limit` (the search failed
//! and some branch was cut at [`DEPTH_LIMIT`] waypoints deep; a cut branch counts as a dead
//! end and the search goes on), `budget`, `leaves_grid` and `cancelled` (as in `heightmap`; the
//! search polls the flag once per candidate tried). `NoPath` as in
//! `heightmap`. Counters as in `heightmap`, with `expansions` = corner points visited and
//! `segment_checks` including the visibility tests and the shortening pass.

use crate::cancel;
use crate::heightmap::faithful::PreparedHeightMap;
use crate::heightmap::model::{Marks, Scan, peak_side};
use crate::heightmap::region_hull::boundary_corners;
use crate::planner::{Counters, Outcome, Planner, Prepared, QueryResult};
use scenarios::math::orient;
use scenarios::{Point, World};

/// How many waypoints deep the search may go before it fails with `depth_limit`.
pub const DEPTH_LIMIT: u32 = 256;

/// The rank that puts fallback candidates after every region met.
const FALLBACK: u32 = 1 << 20;

/// How many segment checks one query may make before it fails with `budget`.
pub const CHECK_BUDGET: u64 = 100_000;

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

/// A corner candidate: preference class, distance from the line, projection, point, id.
type Candidate = (u32, f64, f64, Point, usize);

/// `heightmap+` prepared for one world.
#[derive(Debug, Clone)]
pub struct PreparedHeightMapPlus {
    /// The faithful planner, tried first; its model is the one both use.
    faithful: PreparedHeightMap,
    /// Convex boundary corners (world units) grouped by region, and each region's range.
    boundary: Vec<Point>,
    ranges: Vec<(u32, u32)>,
    scan: Scan,
    handled: Marks,
    used: Marks,
    cands: Vec<Candidate>,
    met: Vec<u32>,
    path: Vec<Point>,
    too_deep: bool,
}

impl PreparedHeightMapPlus {
    /// Models `world` and lists every region's convex boundary corners.
    pub fn new(world: &World) -> Self {
        let faithful = PreparedHeightMap::new(world);
        let (boundary, ranges) = boundary_corners(&faithful.model().hm);
        PreparedHeightMapPlus {
            faithful,
            boundary,
            ranges,
            scan: Scan::default(),
            handled: Marks::default(),
            used: Marks::default(),
            cands: Vec::new(),
            met: Vec::new(),
            path: Vec::new(),
            too_deep: false,
        }
    }

    /// Depth-first search from waypoint `a` towards the goal `g`: appends the waypoints after
    /// `a` (ending with `g`) to `self.path`, or fails leaving `self.path` as it found it.
    fn visit(
        &mut self,
        a: Point,
        g: Point,
        depth: u32,
        k: &mut Counters,
    ) -> Result<(), &'static str> {
        if self.scan.check(&self.faithful.model, a, g, true, k) {
            self.path.push(g);
            return Ok(());
        }
        if self.scan.met.is_empty() {
            return Err("leaves_grid");
        }
        if depth >= DEPTH_LIMIT {
            self.too_deep = true;
            return Err("no_corner");
        }
        let base = self.cands.len();
        let mbase = self.met.len();
        self.met.extend_from_slice(&self.scan.met);
        for rank in 0..self.met.len() - mbase {
            let r = self.met[mbase + rank] as usize;
            self.handled.mark(r);
            self.push_candidates(rank as u32, r, a, g, false, k);
        }
        let mut result = self.try_candidates(base, a, g, depth, k);
        if result == Err("no_corner") {
            // Fallback: the corners of every other region, nearest to the goal first.
            self.cands.truncate(base);
            for r in 0..self.faithful.model.hm.regions().len() {
                if !self.met[mbase..].contains(&(r as u32)) {
                    self.push_candidates(FALLBACK, r, a, g, true, k);
                }
            }
            result = self.try_candidates(base, a, g, depth, k);
        }
        self.cands.truncate(base);
        self.met.truncate(mbase);
        result
    }

    /// Tries the candidates `self.cands[base..]` in order: the first one visible from `a` and
    /// not visited yet from which the search reaches `g`.
    fn try_candidates(
        &mut self,
        base: usize,
        a: Point,
        g: Point,
        depth: u32,
        k: &mut Counters,
    ) -> Result<(), &'static str> {
        for n in base..self.cands.len() {
            let (_, _, _, c, id) = self.cands[n];
            if k.segment_checks >= CHECK_BUDGET {
                return Err("budget");
            }
            if cancel::requested() {
                return Err(cancel::CANCELLED);
            }
            if c == a || self.used.is_marked(id) || !self.faithful.model.corner_is_free(c) {
                continue;
            }
            if !self.scan.check(&self.faithful.model, a, c, false, k) {
                continue;
            }
            self.used.mark(id);
            k.expansions += 1;
            self.path.push(c);
            match self.visit(c, g, depth + 1, k) {
                Ok(()) => return Ok(()),
                Err("no_corner") => {
                    self.path.pop();
                }
                Err(why) => {
                    self.path.pop();
                    return Err(why);
                }
            }
        }
        Err("no_corner")
    }

    /// Appends region `r`'s candidates for the line `a -> g`, keyed by the region's rank among
    /// the regions met, then preference class, distance (farthest first), projection.
    fn push_candidates(
        &mut self,
        rank: u32,
        r: usize,
        a: Point,
        g: Point,
        fallback: bool,
        k: &mut Counters,
    ) {
        // Fallback candidates ignore sides: nearest to the goal first.
        let peak = if fallback {
            0.0
        } else {
            peak_side(&self.faithful.model, r, a, g)
        };
        let dir = g - a;
        let base = self.cands.len();
        let (first, hull) = self.faithful.model.hm.corner_range(r);
        let (lo, hi) = self.ranges[r];
        let offset = self.faithful.model.hm.corner_count();
        let boundary = &self.boundary[lo as usize..hi as usize];
        let hull_ids = hull.iter().enumerate().map(|(n, &v)| (0u32, v, first + n));
        let extra = boundary
            .iter()
            .enumerate()
            .filter(|(_, v)| !hull.contains(v))
            .map(|(n, &v)| (2u32, v, offset + lo as usize + n));
        for (class, v, id) in hull_ids.chain(extra) {
            let o = orient(a, g, v);
            let superior = u32::from(o * peak > 0.0);
            let t = (v - a).dot(&dir);
            let key = if fallback { -(g - v).norm() } else { o.abs() };
            self.cands
                .push((rank * 4 + class + superior, key, t, v, id));
        }
        k.corner_points += (self.cands.len() - base) as u64;
        self.cands[base..].sort_by(|x, y| {
            x.0.cmp(&y.0)
                .then(y.1.total_cmp(&x.1))
                .then(x.2.total_cmp(&y.2))
                .then(x.4.cmp(&y.4))
        });
    }

    /// Pulls `self.path` tight: from each kept waypoint, skips later ones while still visible.
    fn shorten(&mut self, k: &mut Counters) {
        let n = self.path.len();
        let (mut keep, mut i) = (1, 0);
        while i + 1 < n {
            let mut j = i + 1;
            while j + 1 < n
                && self.scan.check(
                    &self.faithful.model,
                    self.path[i],
                    self.path[j + 1],
                    false,
                    k,
                )
            {
                j += 1;
            }
            self.path[keep] = self.path[j];
            keep += 1;
            i = j;
        }
        self.path.truncate(keep.min(n));
    }
}

impl Prepared for PreparedHeightMapPlus {
    fn query(&mut self, start: Point, goal: Point) -> QueryResult {
        let mut counters = Counters::default();
        if !self.faithful.model.connected(start, goal) {
            return QueryResult {
                outcome: Outcome::NoPath,
                counters,
            };
        }
        let faithful = self.faithful.plan_path(start, goal, &mut counters);
        if faithful == Err(cancel::CANCELLED) {
            return QueryResult {
                outcome: Outcome::Failed(cancel::CANCELLED),
                counters,
            };
        }
        if let Ok(path) = faithful {
            self.path.clear();
            self.path.extend_from_slice(path);
            counters.obstacles_handled = self.faithful.handled().count();
            self.shorten(&mut counters);
            return QueryResult {
                outcome: Outcome::Path(self.path.clone()),
                counters,
            };
        }
        let regions = self.faithful.model.hm.regions().len();
        self.handled.reset(regions);
        for r in (0..regions).filter(|&r| self.faithful.handled().is_marked(r)) {
            self.handled.mark(r);
        }
        self.used
            .reset(self.faithful.model.hm.corner_count() + self.boundary.len());
        self.path.clear();
        self.cands.clear();
        self.met.clear();
        self.too_deep = false;
        self.path.push(start);
        let result = self.visit(start, goal, 0, &mut counters);
        counters.obstacles_handled = self.handled.count();
        let outcome = match result {
            Ok(()) => {
                self.shorten(&mut counters);
                Outcome::Path(self.path.clone())
            }
            Err("no_corner") if self.too_deep => Outcome::Failed("depth_limit"),
            Err(reason) => Outcome::Failed(reason),
        };
        cancel::checked(QueryResult { outcome, counters })
    }
}
