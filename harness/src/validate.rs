//! Exact validation of a returned path in the polygon world (docs/design.md "World conventions").
//!
//! A path is valid when it starts at the query's start and ends at its goal, every waypoint is
//! finite and in the workspace, no point of it lies deeper than the tolerance inside an
//! obstacle's interior, and it passes through no zero-width gap: at no point of the path does
//! obstacle material (any obstacle's interior, or the outside of the workspace) lie on both sides
//! of the path.
//!
//! Tolerance: scaled to the planner's declared [`Precision`] and the world's coordinate scale
//! `max(W, H)`: `1e-9 x max(W, H)` for `f64` planners, and
//! [`F32_TOLERANCE_FACTOR`] `x f32::EPSILON x max(W, H)` for planners that round their geometry
//! to `f32` (a rounded corner moves by up to half an `f32` ulp in each coordinate, which is not
//! a collision). The zero-width-gap test then also allows a side of the path to overlap
//! material by the angle the tolerance subtends over the path's arm (an arm along an edge
//! between two rounded vertices is off the edge's direction by about that much).
//! [`Validator::penetration`] measures how deep a path actually goes, whatever
//! the verdict.
//!
//! The checks use parry2d-f64: segment-segment intersection to split each path segment where it
//! meets obstacle boundaries, and point-to-polyline distance for the depth of a piece inside an
//! obstacle. Between two consecutive boundary contacts a piece is wholly inside or outside each
//! obstacle, so sampling it decides; at each contact (and at each waypoint) the angular sectors
//! of material around the point decide the zero-width-gap rule.
//!
//! Spatial filter: the validator of a world indexes its obstacle edges once in a uniform grid
//! ([`edge_index`]); each test visits only the edges listed near the point or segment it
//! asks about, then applies the same exact predicates as it would to every edge, so the filter
//! changes no verdict, contact or distance, only the work. A segment whose box, grown by the
//! margin, lies in cells that list no edge and that no obstacle holds (most of a grid
//! planner's path) meets no boundary and no obstacle: the check passes it and the penetration
//! adds no depth without splitting it, and the gap test at its ends looks no edge up (away from
//! the workspace's border, where nothing else is material, it is not run at all). A check
//! can hand its segments' free-cell flags to the caller ([`Validator::check_keeping`]), and a
//! penetration of the same path takes them instead of testing the cells again
//! ([`Validator::penetration_given`]; the runner asks for both of every path).
//!
//! The clearances ([`clearance`], [`mean_clearance`]) take their candidate obstacles from a
//! grid of cells that lists, per cell, the obstacles and the outline segments that can be
//! nearest to one of its points and a lower bound of the distance ([`nearest_grid`]). They
//! take the least of parry's per-segment distances over a cell's candidate segments (the same
//! primitive, arguments and pose parry's outline queries minimise over), and fall back to
//! parry's outline queries on the candidate obstacles where the two could differ in the last
//! bit: within the grid's slack of a boundary (parry signs the distance of a point on a
//! segment) and at near-ties (the rounding of parry's box bounds could prune the nearest
//! segment). Every value is the one a visit of every obstacle gives.
//!
//! Budget: [`Validator::work`] bounds the work of a check up front as segments x obstacle
//! vertices (what an unfiltered check visits); over [`WORK_BUDGET`] the path is neither checked
//! ([`Validator::check_within_budget`] says so) nor measured.

mod edge_index;
mod nearest_grid;

use std::f64::consts::{PI, TAU};
use std::sync::{Arc, OnceLock};

use parry2d_f64::math::{Pose, Vector};
use parry2d_f64::query::PointQuery;
use parry2d_f64::shape::{Polyline, SegmentPointLocation};
use parry2d_f64::utils::{SegmentsIntersection, segments_intersection2d};
use planners::Precision;
use scenarios::{Obstacle, Point, World};

use edge_index::{EdgeIndex, box_of};
use nearest_grid::NearestGrid;

/// How many (path segment, obstacle vertex) pairs one path check or clearance measurement may
/// visit: about a few seconds of work. A path over it is recorded as `timeout`, not checked.
pub const WORK_BUDGET: u64 = 1_000_000_000;

/// Why [`Validator::check_within_budget`] did not accept a path.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Checked {
    /// The path is invalid: what is wrong and where.
    Invalid(String),
    /// The path was not checked: its work is over [`WORK_BUDGET`] (the message says by how much).
    OverBudget(String),
}

/// The exact validator of one world, built once and used for every path in it.
pub struct Validator<'w> {
    world: &'w World,
    outlines: Arc<Vec<Polyline>>,
    /// The world's obstacle boxes ([`World::boxes`]).
    boxes: &'w [(Point, Point)],
    /// The obstacle edges by place, shared by the validators of one world.
    index: Arc<EdgeIndex>,
    /// The candidates for the nearest obstacle by place, built on the first clearance asked
    /// and shared like `index`.
    nearest: Arc<OnceLock<NearestGrid>>,
    tol: f64,
    /// The obstacle vertices, all rings.
    vertices: u64,
    precision: Precision,
}

/// How many `f32` epsilons of the world's coordinate scale an `f32` planner's path may stray
/// into an obstacle or out of the workspace. Rounding a point to `f32` moves it by at most
/// `sqrt(2) / 2 x f32::EPSILON x max(W, H)` (half an ulp in each coordinate); 4 leaves room for
/// the planner's own `f32` side tests deciding, a rounding away, which side of a corner a
/// segment passes, and stays far below any real corner cut (0.5 mm on a 1 km world).
pub const F32_TOLERANCE_FACTOR: f64 = 4.0;

/// The tolerance, in world units, at which a planner computing in `precision` is judged in
/// `world`: `1e-9 x max(W, H)` for [`Precision::F64`], `F32_TOLERANCE_FACTOR x f32::EPSILON x
/// max(W, H)` for [`Precision::F32`].
pub fn tolerance_for(world: &World, precision: Precision) -> f64 {
    let scale = world.width().max(world.height());
    match precision {
        Precision::F64 => 1e-9 * scale,
        Precision::F32 => F32_TOLERANCE_FACTOR * f64::from(f32::EPSILON) * scale,
    }
}

impl<'w> Validator<'w> {
    /// Prepares the validator for `world`, judging at the `f64` tolerance.
    pub fn new(world: &'w World) -> Self {
        Self::with_precision(world, Precision::F64)
    }

    /// Prepares the validator for `world`, judging paths of a planner computing in `precision`
    /// at [`tolerance_for`] that precision.
    pub fn with_precision(world: &'w World, precision: Precision) -> Self {
        let outlines = world.obstacles().iter().map(outline).collect();
        let corner = Point::new(world.width(), world.height());
        let index = EdgeIndex::new(
            world.obstacles(),
            Point::origin(),
            corner,
            world.cell_size() / 3.0,
        );
        Validator {
            world,
            outlines: Arc::new(outlines),
            boxes: world.boxes(),
            index: Arc::new(index),
            nearest: Arc::new(OnceLock::new()),
            tol: tolerance_for(world, precision),
            precision,
            vertices: world
                .obstacles()
                .iter()
                .map(|ob| ob.rings().map(|r| r.len() as u64).sum::<u64>())
                .sum(),
        }
    }

    /// The validator of the same world judging at `precision`, sharing this one's outlines and
    /// edge index (built once per world).
    pub fn at_precision(&self, precision: Precision) -> Validator<'w> {
        Validator {
            world: self.world,
            outlines: self.outlines.clone(),
            boxes: self.boxes,
            index: self.index.clone(),
            nearest: self.nearest.clone(),
            tol: tolerance_for(self.world, precision),
            vertices: self.vertices,
            precision,
        }
    }

    /// The work of checking `path` (or measuring its clearance): its segments (at least 1)
    /// times the world's obstacle vertices.
    pub fn work(&self, path: &[Point]) -> u64 {
        let segments = path.len().saturating_sub(1).max(1) as u64;
        segments.saturating_mul(self.vertices)
    }

    /// `Err` with the reason when `path`'s [`Validator::work`] is over [`WORK_BUDGET`].
    pub fn within_budget(&self, path: &[Point]) -> Result<(), String> {
        let work = self.work(path);
        if work <= WORK_BUDGET {
            return Ok(());
        }
        Err(format!(
            "path not validated: {} segments x obstacle vertices = {work} pairs, over the \
             validation budget of {WORK_BUDGET}",
            path.len().saturating_sub(1)
        ))
    }

    /// [`Validator::check`] when `path` is within the work budget.
    pub fn check_within_budget(
        &self,
        path: &[Point],
        start: Point,
        goal: Point,
    ) -> Result<(), Checked> {
        self.check_within_budget_keeping(path, start, goal, &mut Vec::new())
    }

    /// [`Validator::check_keeping`] when `path` is within the work budget (`free` is left
    /// empty when it is not).
    pub fn check_within_budget_keeping(
        &self,
        path: &[Point],
        start: Point,
        goal: Point,
        free: &mut Vec<bool>,
    ) -> Result<(), Checked> {
        free.clear();
        self.within_budget(path).map_err(Checked::OverBudget)?;
        self.check_keeping(path, start, goal, free)
            .map_err(Checked::Invalid)
    }

    /// The world it judges paths in.
    pub fn world(&self) -> &'w World {
        self.world
    }

    /// The tolerance used, in world units ([`tolerance_for`]).
    pub fn tolerance(&self) -> f64 {
        self.tol
    }

    /// Checks `path` for the query `start -> goal`; `Err` says what is wrong and where.
    pub fn check(&self, path: &[Point], start: Point, goal: Point) -> Result<(), String> {
        self.check_keeping(path, start, goal, &mut Vec::new())
    }

    /// [`Validator::check`], leaving in `free` (cleared first), for each segment it reached in
    /// order, whether the segment lies in free cells: every segment's flag when it returns
    /// `Ok`, for [`Validator::penetration_given`].
    pub fn check_keeping(
        &self,
        path: &[Point],
        start: Point,
        goal: Point,
        free: &mut Vec<bool>,
    ) -> Result<(), String> {
        free.clear();
        let (Some(&first), Some(&last)) = (path.first(), path.last()) else {
            return Err("the path has no waypoints".into());
        };
        if (first - start).norm() > self.tol {
            return Err(format!(
                "starts at {} instead of {}",
                fmt(first),
                fmt(start)
            ));
        }
        if (last - goal).norm() > self.tol {
            return Err(format!("ends at {} instead of {}", fmt(last), fmt(goal)));
        }
        for (k, &p) in path.iter().enumerate() {
            self.check_waypoint(k, p)?;
        }
        let mut scratch = Scratch::default();
        for pair in path.windows(2) {
            free.push(self.in_free_cells(pair[0], pair[1]));
            if !free[free.len() - 1] {
                self.check_segment(pair[0], pair[1], &mut scratch)?;
            }
        }
        for k in 1..path.len().saturating_sub(1) {
            // A waypoint ending a segment in free cells has no edge listed near it: only the
            // outside of the workspace can be material around it.
            let free_end = free[k - 1] || free[k];
            if free_end && !self.near_border(path[k]) {
                continue;
            }
            scratch.edges_near = !free_end;
            self.check_turn(path, k, &mut scratch)?;
        }
        Ok(())
    }

    /// Checks that `path` does not turn through a zero-width gap at interior waypoint `k`.
    fn check_turn(&self, path: &[Point], k: usize, scratch: &mut Scratch) -> Result<(), String> {
        let (prev, here, next) = (path[k - 1], path[k], path[k + 1]);
        if (here - prev).norm() > 0.0
            && (next - here).norm() > 0.0
            && self.gap_at(here, prev, next, scratch)
        {
            return Err(format!(
                "turns through a zero-width gap at waypoint {k} {}",
                fmt(here)
            ));
        }
        Ok(())
    }

    fn check_waypoint(&self, k: usize, p: Point) -> Result<(), String> {
        if !p.x.is_finite() || !p.y.is_finite() {
            return Err(format!("waypoint {k} is not finite"));
        }
        let (w, h) = (self.world.width(), self.world.height());
        if p.x < -self.tol || p.y < -self.tol || p.x > w + self.tol || p.y > h + self.tol {
            return Err(format!("waypoint {k} {} leaves the workspace", fmt(p)));
        }
        Ok(())
    }

    /// Checks the segment `a -> b` (not in free cells: [`Validator::in_free_cells`]).
    fn check_segment(&self, a: Point, b: Point, scratch: &mut Scratch) -> Result<(), String> {
        let mut params = std::mem::take(&mut scratch.params);
        let verdict = self.check_split_segment(a, b, &mut params, scratch);
        scratch.params = params;
        verdict
    }

    /// [`Validator::check_segment`] with `params` as the scratch space of its split.
    fn check_split_segment(
        &self,
        a: Point,
        b: Point,
        params: &mut Vec<f64>,
        scratch: &mut Scratch,
    ) -> Result<(), String> {
        if !self.split(a, b, &mut scratch.ids, params) {
            return Ok(());
        }
        for piece in params.windows(2) {
            self.check_piece(a, b, piece[0], piece[1], &mut scratch.held)?;
        }
        for &s in &params[1..params.len() - 1] {
            let x = a + (b - a) * s;
            if self.gap_at(x, a, b, scratch) {
                return Err(format!("passes a zero-width gap at {}", fmt(x)));
            }
        }
        Ok(())
    }

    /// True when the segment `a b`, grown by the margin, lies in cells of the edge index that
    /// list no edge and that no obstacle holds ([`EdgeIndex::free_box`]). Its split then finds
    /// no contact, every point [`Validator::check_piece`] or [`Validator::piece_depth`] samples
    /// (within a rounding of the segment) lies in those cells and so in no obstacle: the
    /// segment passes the check and adds no depth.
    fn in_free_cells(&self, a: Point, b: Point) -> bool {
        let (lo, hi) = box_of(a, b, self.margin());
        self.index.free_box(lo, hi)
    }

    /// Sets `params` to the sorted parameters along `a -> b` of its ends and of its contacts
    /// with obstacle boundaries, merged within the tolerance; false (and `params` unspecified)
    /// for a segment of zero length or within the tolerance of a point. `ids` is scratch space.
    ///
    /// The sort and the merge make `params` a function of the set of contacts: an edge the
    /// index lists twice adds the same parameters twice, and each copy merges into the first.
    fn split(&self, a: Point, b: Point, ids: &mut Vec<u32>, params: &mut Vec<f64>) -> bool {
        let len = (b - a).norm();
        if len == 0.0 {
            return false;
        }
        params.clear();
        params.extend([0.0, 1.0]);
        let (lo, hi) = box_of(a, b, self.margin());
        self.index.near(lo, hi, ids);
        for &id in ids.iter() {
            let e = self.index.edge(id);
            if self.segment_near_box(a, b, e.obstacle) {
                edge_contacts(a, b, e.a, e.b, self.tol, params);
            }
        }
        if params.len() > 2 {
            params.sort_by(f64::total_cmp);
        }
        params.dedup_by(|x, y| (*x - *y).abs() * len <= self.tol);
        // A segment within the tolerance of a point: its ends are checked as waypoints.
        params.len() >= 2
    }

    /// How deep `path` goes into material: the largest distance, over the points of the path,
    /// from a point inside an obstacle's interior to that obstacle's boundary, or from a point
    /// outside the workspace to the workspace; 0 for a path in the closed free space (or with no
    /// waypoints). Measured whatever the tolerance; the depth inside an obstacle is maximised
    /// along each piece between boundary contacts by sampling and a golden-section refinement.
    pub fn penetration(&self, path: &[Point]) -> f64 {
        self.penetration_given(path, &[])
    }

    /// [`Validator::penetration`], taking the free-cell flags of `path`'s first `known.len()`
    /// segments from `known` (as [`Validator::check_keeping`] leaves them for the same path)
    /// and testing the cells of the others.
    pub fn penetration_given(&self, path: &[Point], known: &[bool]) -> f64 {
        let mut depth = path
            .iter()
            .map(|&p| self.outside_depth(p))
            .fold(0.0, f64::max);
        let mut scratch = Scratch::default();
        for (k, pair) in path.windows(2).enumerate() {
            let (a, b) = (pair[0], pair[1]);
            let free = known
                .get(k)
                .copied()
                .unwrap_or_else(|| self.in_free_cells(a, b));
            if free || !self.split(a, b, &mut scratch.ids, &mut scratch.params) {
                continue;
            }
            for piece in scratch.params.windows(2) {
                let d = self.piece_depth(a, b, piece[0], piece[1], &mut scratch.held);
                depth = depth.max(d);
            }
        }
        depth
    }

    /// How far `p` lies outside the workspace rectangle (0 inside it). Along a segment this is
    /// largest at an end, so the waypoints decide it for the whole path.
    fn outside_depth(&self, p: Point) -> f64 {
        let (w, h) = (self.world.width(), self.world.height());
        (-p.x).max(-p.y).max(p.x - w).max(p.y - h).max(0.0)
    }

    /// The largest depth inside an obstacle of the open piece `s0 < s1` of `a -> b`, which
    /// meets no boundary, so its midpoint tells which obstacles hold it.
    fn piece_depth(&self, a: Point, b: Point, s0: f64, s1: f64, held: &mut Vec<usize>) -> f64 {
        let at = |s: f64| a + (b - a) * s;
        let mid = at(0.5 * (s0 + s1));
        let mut depth: f64 = 0.0;
        self.index.inside(mid, held);
        for &k in held.iter() {
            let (lo, hi) = self.boxes[k];
            if mid.x < lo.x || mid.x > hi.x || mid.y < lo.y || mid.y > hi.y {
                continue;
            }
            let inside = |s: f64| {
                let m = at(s);
                self.outlines[k].distance_to_local_point(Vector::new(m.x, m.y), false)
            };
            depth = depth.max(max_on(inside, s0, s1));
        }
        depth
    }

    /// How far beyond the tolerance an edge index query reaches: twice the tolerance, so an
    /// edge a rounding away from the tolerance is still tested (the exact test decides).
    fn margin(&self) -> f64 {
        2.0 * self.tol
    }

    /// The nearest-obstacle grid of the world ([`nearest_grid`]), built on first use: cells
    /// as wide as a raster cell, its slack the `f64` margin (whatever this validator's
    /// precision, so validators sharing it agree).
    fn nearest(&self) -> &NearestGrid {
        self.nearest.get_or_init(|| {
            let corner = Point::new(self.world.width(), self.world.height());
            let slack = 2.0 * tolerance_for(self.world, Precision::F64);
            NearestGrid::new(
                &self.outlines,
                self.boxes,
                (Point::origin(), corner),
                NEAREST_CELLS_PER_SIDE * self.world.cell_size(),
                slack,
            )
        })
    }

    fn segment_near_box(&self, a: Point, b: Point, k: usize) -> bool {
        let (lo, hi) = self.boxes[k];
        let t = self.tol;
        a.x.max(b.x) >= lo.x - t
            && a.x.min(b.x) <= hi.x + t
            && a.y.max(b.y) >= lo.y - t
            && a.y.min(b.y) <= hi.y + t
    }

    /// The open piece between parameters `s0 < s1` meets no boundary, so a few samples decide
    /// whether it lies inside an obstacle deeper than the tolerance.
    fn check_piece(
        &self,
        a: Point,
        b: Point,
        s0: f64,
        s1: f64,
        held: &mut Vec<usize>,
    ) -> Result<(), String> {
        for f in [0.5, 0.25, 0.75] {
            let m = a + (b - a) * (s0 + f * (s1 - s0));
            self.index.inside(m, held);
            for &k in held.iter() {
                let depth = self.outlines[k].distance_to_local_point(Vector::new(m.x, m.y), false);
                if depth > self.tol {
                    return Err(format!(
                        "enters obstacle {k} at {} (depth {depth:.3e})",
                        fmt(m)
                    ));
                }
            }
        }
        Ok(())
    }

    /// True when material lies on both sides of the path passing through `x`, arriving from
    /// `from` and leaving towards `to`.
    /// No material sector around `x` means no gap, whatever the arms' angles.
    fn gap_at(&self, x: Point, from: Point, to: Point, scratch: &mut Scratch) -> bool {
        let edges_near = std::mem::replace(&mut scratch.edges_near, true);
        self.material_sectors(x, edges_near, &mut scratch.ids, &mut scratch.sectors);
        let sectors = &scratch.sectors;
        if sectors.is_empty() {
            return false;
        }
        let back = angle(from - x);
        let fwd = angle(to - x);
        // Side one: counter-clockwise from `fwd` to `back`; side two: from `back` to `fwd`.
        let side_one = (fwd, ccw_span(fwd, back));
        let side_two = (back, ccw_span(back, fwd));
        let sliver = self.sliver(x, from, to);
        let touches = |side: (f64, f64)| sectors.iter().any(|&s| arcs_overlap(s, side, sliver));
        touches(side_one) && touches(side_two)
    }

    /// True when `x` lies within the tolerance of the workspace's border, where
    /// [`Validator::material_sectors`] finds the outside of the workspace around it.
    fn near_border(&self, x: Point) -> bool {
        let (w, h) = (self.world.width(), self.world.height());
        x.x <= self.tol || x.x >= w - self.tol || x.y <= self.tol || x.y >= h - self.tol
    }

    /// The angle by which a side of the path at `x` (arms towards `from` and `to`) may overlap
    /// a material sector without counting. `f64` paths: [`ARC_SLIVER`], as exact geometry
    /// leaves. Coarser paths: also the angle the tolerance subtends over the shorter arm (an arm
    /// running along an obstacle's edge from a rounded vertex to another is off the edge's
    /// direction by about that much), at most [`MAX_ROUNDING_ANGLE`].
    fn sliver(&self, x: Point, from: Point, to: Point) -> f64 {
        match self.precision {
            Precision::F64 => ARC_SLIVER,
            Precision::F32 => {
                let arm = (from - x).norm().min((to - x).norm());
                (self.tol / arm).clamp(ARC_SLIVER, MAX_ROUNDING_ANGLE)
            }
        }
    }

    /// The angular sectors `(start, span)` of material around `x`: obstacle interiors whose
    /// boundary passes within the tolerance of `x`, and the outside of the workspace, in
    /// `sectors`; `ids` is scratch space. `edges_near` false says the edge index lists no edge
    /// in the cells of `x`'s box grown by the margin, so none is looked up.
    fn material_sectors(
        &self,
        x: Point,
        edges_near: bool,
        ids: &mut Vec<u32>,
        sectors: &mut Vec<(f64, f64)>,
    ) {
        sectors.clear();
        if edges_near {
            let (near_lo, near_hi) = box_of(x, x, self.margin());
            self.index.near(near_lo, near_hi, ids);
        } else {
            ids.clear();
        }
        for &id in ids.iter() {
            let e = self.index.edge(id);
            let (lo, hi) = self.boxes[e.obstacle];
            if x.x < lo.x - self.tol
                || x.x > hi.x + self.tol
                || x.y < lo.y - self.tol
                || x.y > hi.y + self.tol
            {
                continue;
            }
            vertex_sectors(e.prev, e.a, e.b, x, self.tol, sectors);
        }
        let (w, h) = (self.world.width(), self.world.height());
        if x.x <= self.tol {
            sectors.push((PI / 2.0, PI));
        }
        if x.x >= w - self.tol {
            sectors.push((-PI / 2.0, PI));
        }
        if x.y <= self.tol {
            sectors.push((PI, PI));
        }
        if x.y >= h - self.tol {
            sectors.push((0.0, PI));
        }
    }
}

/// The largest value of `f` on `[s0, s1]`: the best of seven evenly spaced samples, refined by
/// a golden-section search between its neighbours (exact for the concave depth profile of a
/// piece crossing a convex obstacle, and never below the best sample otherwise).
fn max_on(f: impl Fn(f64) -> f64, s0: f64, s1: f64) -> f64 {
    const SAMPLES: usize = 8;
    let step = (s1 - s0) / SAMPLES as f64;
    let (best_k, best) = (1..SAMPLES).map(|k| (k, f(s0 + step * k as f64))).fold(
        (1, f64::NEG_INFINITY),
        |acc, kv| if kv.1 > acc.1 { kv } else { acc },
    );
    let (mut lo, mut hi) = (
        s0 + step * (best_k - 1) as f64,
        s0 + step * (best_k + 1) as f64,
    );
    let ratio = (5f64.sqrt() - 1.0) / 2.0;
    let (mut x1, mut x2) = (hi - ratio * (hi - lo), lo + ratio * (hi - lo));
    let (mut f1, mut f2) = (f(x1), f(x2));
    for _ in 0..40 {
        if f1 < f2 {
            lo = x1;
            (x1, f1) = (x2, f2);
            x2 = lo + ratio * (hi - lo);
            f2 = f(x2);
        } else {
            hi = x2;
            (x2, f2) = (x1, f1);
            x1 = hi - ratio * (hi - lo);
            f1 = f(x1);
        }
    }
    best.max(f1).max(f2)
}

fn outline(ob: &Obstacle) -> Polyline {
    let mut vertices = Vec::new();
    let mut indices = Vec::new();
    for ring in ob.rings() {
        let base = vertices.len() as u32;
        let n = ring.len() as u32;
        vertices.extend(ring.iter().map(|p| Vector::new(p.x, p.y)));
        indices.extend((0..n).map(|k| [base + k, base + (k + 1) % n]));
    }
    Polyline::new(vertices, Some(indices))
}

/// The reusable buffers of one path's check or penetration walk.
struct Scratch {
    /// Edge ids from the edge index.
    ids: Vec<u32>,
    /// A segment's split parameters.
    params: Vec<f64>,
    /// The obstacles holding a point.
    held: Vec<usize>,
    /// The material sectors around a point.
    sectors: Vec<(f64, f64)>,
    /// False when the next [`Validator::gap_at`] may skip the edge lookup (no edge is listed
    /// near its point); it sets it back to true.
    edges_near: bool,
}

impl Default for Scratch {
    fn default() -> Self {
        Scratch {
            ids: Vec::new(),
            params: Vec::new(),
            held: Vec::new(),
            sectors: Vec::new(),
            edges_near: true,
        }
    }
}

/// Appends the parameters along `a -> b` where it meets the obstacle edge `c d`.
fn edge_contacts(a: Point, b: Point, c: Point, d: Point, tol: f64, params: &mut Vec<f64>) {
    let v = |p: Point| Vector::new(p.x, p.y);
    let param = |loc: SegmentPointLocation| match loc {
        SegmentPointLocation::OnVertex(0) => 0.0,
        SegmentPointLocation::OnVertex(_) => 1.0,
        SegmentPointLocation::OnEdge([_, s]) => s,
    };
    match segments_intersection2d(v(a), v(b), v(c), v(d), tol * 1e-3) {
        Some(SegmentsIntersection::Point { loc1, .. }) => params.push(param(loc1)),
        Some(SegmentsIntersection::Segment {
            first_loc1,
            second_loc1,
            ..
        }) => {
            params.push(param(first_loc1));
            params.push(param(second_loc1));
        }
        None => {}
    }
    // Vertices grazing the segment within the tolerance are contacts too.
    for p in [c, d] {
        if let Some(s) = near_param(a, b, p, tol) {
            params.push(s);
        }
    }
}

fn near_param(a: Point, b: Point, p: Point, tol: f64) -> Option<f64> {
    let ab = b - a;
    let s = ((p - a).dot(&ab) / ab.norm_squared()).clamp(0.0, 1.0);
    ((a + ab * s - p).norm() <= tol).then_some(s)
}

/// The interior sectors around `x` of the ring vertex `v` (between `prev` and `next`) and its
/// edge `v -> next`: at the vertex, the sector left of its two edges; on the edge, the
/// half-plane to its left.
fn vertex_sectors(
    prev: Point,
    v: Point,
    next: Point,
    x: Point,
    tol: f64,
    out: &mut Vec<(f64, f64)>,
) {
    if (v - x).norm() <= tol {
        let start = angle(next - v);
        out.push((start, ccw_span(start, angle(prev - v))));
    } else {
        let (a, b) = (v, next);
        if (a - x).norm() > tol && (b - x).norm() > tol && near_param(a, b, x, tol).is_some() {
            let start = angle(b - a);
            out.push((start, PI));
        }
    }
}

fn angle(d: scenarios::Vector) -> f64 {
    d.y.atan2(d.x)
}

/// The counter-clockwise angle from `from` to `to`, in `[0, 2 pi)`.
fn ccw_span(from: f64, to: f64) -> f64 {
    (to - from).rem_euclid(TAU)
}

/// The angle, radians, by which two arcs of exact geometry may overlap without counting.
const ARC_SLIVER: f64 = 1e-9;

/// The largest angle, radians, put down to rounding in the zero-width-gap test of a path coarser
/// than `f64` (about 2.9 degrees). The angle the tolerance subtends over the shorter arm reaches
/// it only for an arm shorter than 20 tolerances: a path that turns at a corner rounded to
/// `f32` and leaves along the next edge crosses that edge a few tolerances past the corner, off
/// its direction by far more than the 1e-3 an earlier cap allowed (0.031 rad on a traced ROS
/// map, where that cap recorded 8 of 20 optimal polyanya paths as passing a gap). A real pinch
/// leaves far more material on both sides: 90 degrees for two grid cells touching at a corner,
/// 45 for a map rotated by 45 degrees.
const MAX_ROUNDING_ANGLE: f64 = 0.05;

/// True when two arcs `(start, span)` overlap by more than `sliver` radians.
fn arcs_overlap(a: (f64, f64), b: (f64, f64), sliver: f64) -> bool {
    let overlap_from = |p: (f64, f64), q: (f64, f64)| {
        // How far q extends beyond p's start, measured inside p.
        let offset = ccw_span(p.0, q.0);
        if offset < p.1 {
            (p.1 - offset).min(q.1)
        } else {
            0.0
        }
    };
    overlap_from(a, b).max(overlap_from(b, a)) > sliver
}

fn fmt(p: Point) -> String {
    format!("({}, {})", p.x, p.y)
}

/// The smallest distance from the path to any obstacle's boundary or the workspace border, or
/// `None` for an empty path.
pub fn clearance(world: &World, validator: &Validator<'_>, path: &[Point]) -> Option<f64> {
    let first = path.first()?;
    let mut best = border_distance(world, *first);
    let mut candidates = Vec::new();
    let grid = validator.nearest();
    let pose = outline_query_pose();
    for pair in path.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        best = best
            .min(border_distance(world, a))
            .min(border_distance(world, b));
        let seg = segment(a, b);
        let (seg_lo, seg_hi) = box_of(a, b, 0.0);
        match grid.floor(seg_lo, seg_hi, MAX_PIECE_CELLS) {
            // No point of the segment comes nearer than the cells' floor to an obstacle.
            Some((floor, _)) if floor > best + validator.margin() => {}
            Some((_, cells)) => {
                let reach = best + 2.0 * grid.slack();
                if let Some(d) = segment_clearance_by_edges(grid, &pose, &seg, cells, reach) {
                    best = best.min(d);
                    continue;
                }
                grid.candidates_in(cells, &mut candidates);
                for &k in &candidates {
                    best = segment_clearance(validator, &seg, (seg_lo, seg_hi), k as usize, best);
                }
            }
            None => {
                for k in 0..validator.outlines.len() {
                    best = segment_clearance(validator, &seg, (seg_lo, seg_hi), k, best);
                }
            }
        }
    }
    if path.len() == 1 {
        for outline in validator.outlines.iter() {
            best = best.min(outline.distance_to_local_point(Vector::new(first.x, first.y), false));
        }
    }
    Some(best)
}

/// The distance from the path segment `seg` to the nearest outline segment listed in the grid
/// cells `cells`, as parry's segment-to-outline query computes it per outline segment (the
/// same segment-segment distance, the outline's segment first, at the pose that query passes).
/// `None` where it could differ from the outlines' value: a cell not complete, or another
/// distance within the slack above the least ([`LeastApart`]).
///
/// `reach` (the path's clearance so far plus twice the slack) prunes: an outline segment whose
/// box is farther than `reach` from `seg`'s box is skipped, and the value is infinite when all
/// are. Its distance is above the clearance so far plus the slack (the two boxes' gap bounds it
/// from below, up to a rounding far below the slack), so it is neither a least that lowers the
/// clearance nor within the slack of one; a least at or above the clearance so far, which the
/// pruning may change, lowers nothing either (nor does anything when the clearance so far is
/// negative, a waypoint outside the workspace: distances are not). The same holds, with the
/// least so far plus twice the slack for `reach`, for the least itself and its near ties: the
/// cell lists' bound ([`nearest_grid::CellEdges`]) and the box gap prune by the smaller of the two.
fn segment_clearance_by_edges(
    grid: &NearestGrid,
    pose: &Pose,
    seg: &parry2d_f64::shape::Segment,
    cells: [usize; 4],
    reach: f64,
) -> Option<f64> {
    let (seg_lo, seg_hi) = (seg.a.min(seg.b), seg.a.max(seg.b));
    let (r, slack) = (grid.half_diagonal(), grid.slack());
    let mut nearest = LeastApart::default();
    let mut pruned = false;
    let complete = grid.edges_in(cells, |cell| {
        for (&id, &near) in cell.ids.iter().zip(cell.near) {
            // This edge and the rest of the cell's are farther from the cell's points than
            // `reach`, or than the least so far plus twice the slack.
            let bound = (nearest.least + 2.0 * slack).min(reach);
            if near - r > bound {
                pruned = true;
                break;
            }
            // So is this edge, by the gap between its box and the segment's.
            let edge = grid.segment(id);
            let (lo, hi) = (edge.a.min(edge.b), edge.a.max(edge.b));
            let gap = (lo - seg_hi).max(seg_lo - hi).max(Vector::ZERO);
            if gap.length_squared() > bound * bound {
                pruned = true;
                continue;
            }
            nearest.push(parry2d_f64::query::details::distance_segment_segment(
                pose, edge, seg,
            ));
        }
    });
    if !complete {
        return None;
    }
    if pruned && nearest.is_empty() {
        return Some(f64::INFINITY);
    }
    nearest.least(grid.slack())
}

/// The pose at which parry's segment-to-outline query measures each outline segment against
/// the path segment (both shapes at the identity).
fn outline_query_pose() -> Pose {
    Pose::IDENTITY.inv_mul(&Pose::IDENTITY).inverse()
}

/// How many raster cells wide a cell of the nearest-obstacle grid is.
const NEAREST_CELLS_PER_SIDE: f64 = 2.0;

/// The most grid cells a segment's box may overlap for [`clearance`] to take its candidates
/// from the nearest-obstacle grid; a larger box visits every obstacle.
const MAX_PIECE_CELLS: usize = 16;

/// The least of `best` and the distance from the segment `seg` (box `seg_box`) to obstacle `k`.
/// The gap between the two boxes bounds the distance from below; the margin covers the
/// rounding of the exact distance, so a skipped outline could not lower `best`.
fn segment_clearance(
    validator: &Validator<'_>,
    seg: &parry2d_f64::shape::Segment,
    (seg_lo, seg_hi): (Point, Point),
    k: usize,
    best: f64,
) -> f64 {
    let (lo, hi) = validator.boxes[k];
    let dx = (lo.x - seg_hi.x).max(seg_lo.x - hi.x).max(0.0);
    let dy = (lo.y - seg_hi.y).max(seg_lo.y - hi.y).max(0.0);
    if dx.hypot(dy) > best + validator.margin() {
        return best;
    }
    let outline = &validator.outlines[k];
    match parry2d_f64::query::distance(&Pose::IDENTITY, seg, &Pose::IDENTITY, outline) {
        Ok(d) => best.min(d.distance),
        Err(_) => best,
    }
}

/// The slack of [`check_radius`], relative to the radius.
pub const RADIUS_SLACK: f64 = 1e-9;

/// `Err` with a reason starting `clearance_below_radius` when `path` comes nearer than the
/// robot radius `r` (less [`RADIUS_SLACK`] `x r`) to an obstacle of `world` or to its border,
/// measured by [`clearance`]; a point robot (`r = 0`) always passes. Call it on a path within
/// the validator's work budget.
pub fn check_radius(
    world: &World,
    validator: &Validator<'_>,
    path: &[Point],
    r: f64,
) -> Result<(), String> {
    if r <= 0.0 {
        return Ok(());
    }
    match clearance(world, validator, path) {
        Some(c) if c < r * (1.0 - RADIUS_SLACK) => Err(format!(
            "clearance_below_radius: clearance {c:.6e} is below the robot radius {r}"
        )),
        _ => Ok(()),
    }
}

/// The points along one path its mean clearance is sampled at.
pub const CLEARANCE_SAMPLES: usize = 256;

/// The mean distance from `path` to the obstacles and the workspace border: the clearance at
/// the midpoints of [`CLEARANCE_SAMPLES`] pieces of equal length, so it weighs every part of the
/// path by its length. `None` for an empty path. Obstacles whose bounding box is farther than
/// the best distance so far are skipped (their outline cannot be nearer).
pub fn mean_clearance(world: &World, validator: &Validator<'_>, path: &[Point]) -> Option<f64> {
    let first = *path.first()?;
    let total = crate::metrics::path_length(path);
    if total == 0.0 {
        return Some(point_clearance(world, validator, first));
    }
    let mut sum = 0.0;
    let grid = validator.nearest();
    for_each_sample(path, total, |p| {
        sum += point_clearance_in(world, validator, grid, p);
    });
    Some(sum / CLEARANCE_SAMPLES as f64)
}

/// Hands `visit` the midpoints of the [`CLEARANCE_SAMPLES`] pieces of equal length of `path`
/// (at least 2 waypoints; `total` its length, above 0), in order along the path.
fn for_each_sample(path: &[Point], total: f64, mut visit: impl FnMut(Point)) {
    let (mut seg, mut start) = (0, 0.0);
    // The length of segment `seg`, measured once per segment.
    let mut len = (path[1] - path[0]).norm();
    for k in 0..CLEARANCE_SAMPLES {
        let at = (k as f64 + 0.5) / CLEARANCE_SAMPLES as f64 * total;
        loop {
            if start + len >= at || seg + 2 == path.len() {
                let t = if len > 0.0 {
                    ((at - start) / len).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                visit(path[seg] + (path[seg + 1] - path[seg]) * t);
                break;
            }
            start += len;
            seg += 1;
            len = (path[seg + 1] - path[seg]).norm();
        }
    }
}

/// The distance from `p` to the nearest obstacle outline or the workspace border.
///
/// Through the candidate edges of `p`'s cell ([`NearestGrid::edges`]): the least of the
/// border's distance and the per-segment distances parry's outline query takes its minimum of
/// ([`nearest_grid::point_segment_distance`]), so the value is the outline query's bit for bit.
/// It falls back to [`point_clearance_by_outlines`] where that could differ: outside the grid or
/// in an incomplete cell, within the slack of a boundary (where parry signs the distance of a
/// point on a segment), and when another segment lies within the slack of the nearest (where
/// the rounding of parry's box bounds could prune the nearest one).
fn point_clearance(world: &World, validator: &Validator<'_>, p: Point) -> f64 {
    point_clearance_in(world, validator, validator.nearest(), p)
}

/// [`point_clearance`] with the validator's nearest-obstacle grid `grid`.
fn point_clearance_in(
    world: &World,
    validator: &Validator<'_>,
    grid: &NearestGrid,
    p: Point,
) -> f64 {
    let Some(cell) = grid.edges(p).filter(|_| p.x.is_finite() && p.y.is_finite()) else {
        return point_clearance_by_outlines(world, validator, p);
    };
    let q = Vector::new(p.x, p.y);
    let slack = grid.slack();
    let off_centre = (p - cell.centre).norm();
    let mut nearest = LeastApart::default();
    for (&id, &near) in cell.ids.iter().zip(cell.near) {
        // `d_e(p) >= d_e(centre) - |p - centre|`: this edge and the rest of the cell's are
        // farther from `p` than the least so far plus the slack, so they change neither the
        // least nor whether another lies within the slack of it.
        if near - off_centre > nearest.least + 2.0 * slack {
            break;
        }
        nearest.push(nearest_grid::point_segment_distance(grid.segment(id), q));
    }
    match nearest.least(slack) {
        Some(d) if d > grid.slack() => border_distance(world, p).min(d),
        _ => point_clearance_by_outlines(world, validator, p),
    }
}

/// The least of a stream of distances and the least one above it, in one pass: whatever the
/// order of the stream, the two are its least value and its least value above that.
struct LeastApart {
    least: f64,
    next: f64,
}

impl Default for LeastApart {
    fn default() -> Self {
        LeastApart {
            least: f64::INFINITY,
            next: f64::INFINITY,
        }
    }
}

impl LeastApart {
    fn push(&mut self, d: f64) {
        if d < self.least {
            (self.least, self.next) = (d, self.least);
        } else if d > self.least && d < self.next {
            self.next = d;
        }
    }

    /// True when no finite distance was pushed.
    fn is_empty(&self) -> bool {
        self.least == f64::INFINITY
    }

    /// The least distance (infinite for none), or `None` when another lies above it by at most
    /// `slack`.
    fn least(&self, slack: f64) -> Option<f64> {
        (self.next > self.least + slack).then_some(self.least)
    }
}

/// [`point_clearance`] by the outlines: it visits the candidates of `p`'s cell of the
/// nearest-obstacle grid (every obstacle outside the grid) in ascending order with the same
/// skipping rule as a visit of every obstacle: the obstacles left out are farther, by more
/// than the grid's slack, than one visited, so they cannot change the value.
fn point_clearance_by_outlines(world: &World, validator: &Validator<'_>, p: Point) -> f64 {
    let mut best = border_distance(world, p);
    let mut visit = |k: usize| {
        let (lo, hi) = validator.boxes[k];
        let dx = (lo.x - p.x).max(p.x - hi.x).max(0.0);
        let dy = (lo.y - p.y).max(p.y - hi.y).max(0.0);
        if dx.hypot(dy) < best {
            let d = validator.outlines[k].distance_to_local_point(Vector::new(p.x, p.y), false);
            best = best.min(d);
        }
    };
    match validator.nearest().candidates(p) {
        Some(ks) => ks.iter().for_each(|&k| visit(k as usize)),
        None => (0..validator.outlines.len()).for_each(visit),
    }
    best
}

fn segment(a: Point, b: Point) -> parry2d_f64::shape::Segment {
    parry2d_f64::shape::Segment::new(Vector::new(a.x, a.y), Vector::new(b.x, b.y))
}

fn border_distance(world: &World, p: Point) -> f64 {
    p.x.min(p.y)
        .min(world.width() - p.x)
        .min(world.height() - p.y)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y)
    }

    fn world(obs: Vec<Obstacle>) -> World {
        World::new(10., 10., 1., obs).unwrap()
    }

    fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Obstacle {
        Obstacle::rectangle(x0, y0, x1, y1).unwrap()
    }

    #[test]
    fn straight_line_in_empty_world_is_valid() {
        let w = world(vec![]);
        let v = Validator::new(&w);
        assert_eq!(
            v.check(&[p(1., 1.), p(9., 9.)], p(1., 1.), p(9., 9.)),
            Ok(())
        );
    }

    #[test]
    fn crossing_an_obstacle_is_invalid() {
        let w = world(vec![rect(4., 4., 6., 6.)]);
        let v = Validator::new(&w);
        let err = v
            .check(&[p(1., 5.), p(9., 5.)], p(1., 5.), p(9., 5.))
            .unwrap_err();
        assert!(err.starts_with("enters obstacle 0"), "{err}");
    }

    #[test]
    fn running_along_an_edge_and_touching_a_corner_is_valid() {
        let w = world(vec![rect(4., 4., 6., 6.)]);
        let v = Validator::new(&w);
        assert_eq!(
            v.check(&[p(1., 4.), p(9., 4.)], p(1., 4.), p(9., 4.)),
            Ok(())
        );
        assert_eq!(
            v.check(&[p(1., 4.), p(6., 4.), p(9., 9.)], p(1., 4.), p(9., 9.)),
            Ok(())
        );
        assert_eq!(
            v.check(&[p(2., 8.), p(8., 2.)], p(2., 8.), p(8., 2.)),
            Err("enters obstacle 0 at (5, 5) (depth 1.000e0)".into())
        );
        assert!(
            v.check(&[p(3., 7.), p(7., 3.)], p(3., 7.), p(7., 3.))
                .is_err()
        );
        assert_eq!(
            v.check(&[p(4., 8.), p(4., 6.), p(2., 4.)], p(4., 8.), p(2., 4.)),
            Ok(())
        );
    }

    #[test]
    fn pinch_between_touching_squares_is_a_gap() {
        let w = world(vec![rect(2., 2., 4., 4.), rect(4., 4., 6., 6.)]);
        let v = Validator::new(&w);
        let err = v
            .check(&[p(2., 6.), p(6., 2.)], p(2., 6.), p(6., 2.))
            .unwrap_err();
        assert!(
            err.starts_with("passes a zero-width gap at (4, 4)"),
            "{err}"
        );
        // Turning at the pinch point from one free quadrant into the other is a gap too.
        let err = v
            .check(&[p(3., 6.), p(4., 4.), p(6., 3.)], p(3., 6.), p(6., 3.))
            .unwrap_err();
        assert!(err.contains("zero-width gap at waypoint 1"), "{err}");
        // Bending round the pinch point on one side is fine.
        assert_eq!(
            v.check(&[p(3., 6.), p(4., 4.), p(3., 4.5)], p(3., 6.), p(3., 4.5)),
            Ok(())
        );
    }

    #[test]
    fn shared_edge_between_obstacles_is_a_gap() {
        let w = world(vec![rect(2., 2., 4., 4.), rect(2., 4., 4., 6.)]);
        let v = Validator::new(&w);
        assert!(
            v.check(&[p(1., 4.), p(5., 4.)], p(1., 4.), p(5., 4.))
                .is_err()
        );
    }

    #[test]
    fn obstacle_touching_the_border_seals_it() {
        let w = world(vec![rect(4., 0., 6., 3.)]);
        let v = Validator::new(&w);
        assert!(
            v.check(&[p(1., 0.), p(9., 0.)], p(1., 0.), p(9., 0.))
                .is_err()
        );
        assert_eq!(
            v.check(&[p(1., 3.), p(9., 3.)], p(1., 3.), p(9., 3.)),
            Ok(())
        );
    }

    #[test]
    fn wrong_endpoints_and_leaving_the_workspace() {
        let w = world(vec![]);
        let v = Validator::new(&w);
        assert!(
            v.check(&[p(1., 1.), p(9., 9.)], p(1., 2.), p(9., 9.))
                .unwrap_err()
                .starts_with("starts at")
        );
        assert!(
            v.check(&[p(1., 1.), p(11., 5.), p(9., 9.)], p(1., 1.), p(9., 9.))
                .unwrap_err()
                .contains("leaves the workspace")
        );
        assert!(v.check(&[], p(1., 1.), p(9., 9.)).is_err());
    }

    #[test]
    fn clearance_of_a_path() {
        let w = world(vec![rect(4., 4., 6., 6.)]);
        let v = Validator::new(&w);
        let c = clearance(&w, &v, &[p(2., 3.), p(8., 3.)]).unwrap();
        assert!((c - 1.0).abs() < 1e-12, "{c}");
    }

    #[test]
    fn mean_clearance_weighs_the_path_by_length() {
        // 10 x 10 world, no obstacle: along y = 5 the border is 5 away in the middle and
        // nearer at the ends (distance min(x, 10 - x)), mean over x in [1, 9] = 3.
        let w = world(vec![]);
        let v = Validator::new(&w);
        let m = mean_clearance(&w, &v, &[p(1., 5.), p(9., 5.)]).unwrap();
        assert!((m - 3.0).abs() < 1e-3, "{m}");
        // Under a square: 1 below it for x in [4, 6], farther elsewhere.
        let w = world(vec![rect(4., 4., 6., 6.)]);
        let v = Validator::new(&w);
        let path = [p(2., 3.), p(5., 3.), p(8., 3.)];
        let m = mean_clearance(&w, &v, &path).unwrap();
        let c = clearance(&w, &v, &path).unwrap();
        assert!(m > c && m < 3.0, "{m} {c}");
        assert_eq!(mean_clearance(&w, &v, &[p(1., 1.)]), Some(1.0));
    }

    #[test]
    fn f32_rounding_passes_where_a_corner_cut_fails() {
        let w = world(vec![rect(4., 4., 6., 6.)]);
        let (v64, v32) = (
            Validator::new(&w),
            Validator::with_precision(&w, Precision::F32),
        );
        assert_eq!(v64.tolerance(), 1e-9 * 10.0);
        assert!(v32.tolerance() > 1e-6 && v32.tolerance() < 1e-5);
        // Along the square's bottom edge, 1e-6 inside it: f32 rounding.
        let (a, b) = (p(1., 4. + 1e-6), p(9., 4. + 1e-6));
        assert_eq!(v32.check(&[a, b], a, b), Ok(()));
        let err = v64.check(&[a, b], a, b).unwrap_err();
        assert!(err.starts_with("enters obstacle 0"), "{err}");
        let depth = v32.penetration(&[a, b]);
        assert!((depth - 1e-6).abs() < 1e-12, "{depth}");
        // Across the lower-left corner, 1e-2 deep: a collision at either precision.
        let (a, b) = (p(2., 6.02), p(6.02, 2.));
        for v in [&v32, &v64] {
            let err = v.check(&[a, b], a, b).unwrap_err();
            assert!(err.starts_with("enters obstacle 0"), "{err}");
        }
        let depth = v32.penetration(&[a, b]);
        assert!((depth - 1e-2).abs() < 1e-9, "{depth}");
    }

    #[test]
    fn penetration_of_free_and_outside_paths() {
        let w = world(vec![rect(4., 4., 6., 6.)]);
        let v = Validator::new(&w);
        assert_eq!(v.penetration(&[p(1., 4.), p(6., 4.), p(9., 9.)]), 0.0);
        assert_eq!(v.penetration(&[]), 0.0);
        let out = [p(1., 1.), p(11., 5.), p(9., 9.)];
        assert!((v.penetration(&out) - 1.0).abs() < 1e-12);
        // Straight through the square's middle: depth 1 at its centre.
        let through = [p(1., 5.), p(9., 5.)];
        assert!((v.penetration(&through) - 1.0).abs() < 1e-9);
    }

    #[test]
    fn f32_turn_at_a_rounded_corner_is_not_a_gap_but_a_pinch_is() {
        let w = world(vec![rect(4., 4., 6., 6.)]);
        let (v64, v32) = (
            Validator::new(&w),
            Validator::with_precision(&w, Precision::F32),
        );
        // Along the bottom edge between its corners rounded up by about 1e-6, then away: the
        // arm is off the edge's direction by 3.5e-7 rad, into the corner's sector.
        let path = [p(4.0000003, 4.0000012), p(6.0000002, 4.0000005), p(9., 1.)];
        assert_eq!(v32.check(&path, path[0], path[2]), Ok(()));
        assert!(v64.check(&path, path[0], path[2]).is_err());
        let w = world(vec![rect(2., 2., 4., 4.), rect(4., 4., 6., 6.)]);
        let v32 = Validator::with_precision(&w, Precision::F32);
        let err = v32
            .check(&[p(2., 6.), p(6., 2.)], p(2., 6.), p(6., 2.))
            .unwrap_err();
        assert!(err.contains("zero-width gap"), "{err}");
        let through = [p(3., 6.), p(4., 4.), p(6., 3.)];
        assert!(v32.check(&through, through[0], through[2]).is_err());
    }

    /// An `f32` path turns at a corner rounded 2e-7 into the material and leaves at 0.033 rad
    /// to the next edge, crossing it 1.3 tolerances past the corner (as polyanya's paths do on
    /// traced ROS maps): rounding, not a gap.
    #[test]
    fn f32_arm_leaving_a_rounded_corner_steeply_is_not_a_gap() {
        let notched = Obstacle::new(vec![
            p(2., 2.),
            p(6., 2.),
            p(6., 4.),
            p(5., 4.),
            p(5., 5.),
            p(2., 5.),
        ]);
        let w = world(vec![notched.unwrap()]);
        let v32 = Validator::with_precision(&w, Precision::F32);
        let corner = p(5. + 1e-7, 5. - 2e-7);
        let far = p(1., corner.y + 4. * 0.033);
        let path = [p(6., 4.), corner, far];
        assert_eq!(v32.check(&path, path[0], path[2]), Ok(()));
        assert!(Validator::new(&w).check(&path, path[0], path[2]).is_err());
    }

    #[test]
    fn a_segment_shorter_than_the_tolerance_is_a_point() {
        let world = World::new(10.0, 10.0, 1.0, vec![]).unwrap();
        let v = Validator::new(&world);
        let (a, b) = (Point::new(1.0, 1.0), Point::new(5.0, 5.0));
        let path = [a, Point::new(1.0, 1.0 + 1e-12), b];
        assert_eq!(v.check(&path, a, b), Ok(()));
        assert_eq!(v.penetration(&path), 0.0);
    }

    /// Uniform draws in `[0, 1)` from an xorshift64 stream seeded with `state` (not 0).
    fn uniform(mut state: u64) -> impl FnMut() -> f64 {
        move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    /// Seeded random worlds of rectangles (overlapping, touching and apart) and random paths:
    /// the clearances through the nearest-obstacle grid equal, bit for bit, a visit of every
    /// obstacle with the same parry distances.
    #[test]
    fn clearances_equal_a_visit_of_every_obstacle() {
        let mut rand = uniform(0x9E37_79B9_7F4A_7C15u64);
        for case in 0..40 {
            let side = [10.0, 37.0, 100.0][case % 3];
            let mut obstacles = Vec::new();
            for _ in 0..(case % 13) * 4 {
                let (x, y) = ((rand() * side).floor(), (rand() * side).floor());
                let (w, h) = (1.0 + (rand() * 6.0).floor(), 1.0 + (rand() * 6.0).floor());
                obstacles.push(rect(x, y, (x + w).min(side), (y + h).min(side)));
            }
            obstacles.retain(|o| {
                let (lo, hi) = o.bbox();
                hi.x > lo.x && hi.y > lo.y
            });
            let w = World::new(side, side, 1.0, obstacles).unwrap();
            let v = Validator::new(&w);
            for _ in 0..20 {
                let n = 1 + (rand() * 30.0) as usize;
                let path: Vec<Point> = (0..n)
                    .map(|k| match k % 3 {
                        // Cell centres and corners, as grid planners return, and anywhere.
                        0 => p((rand() * side).floor() + 0.5, (rand() * side).floor() + 0.5),
                        1 => p((rand() * side).floor(), (rand() * side).floor()),
                        _ => p(rand() * side, rand() * side),
                    })
                    .collect();
                let got = clearance(&w, &v, &path).map(f64::to_bits);
                assert_eq!(got, every_clearance(&w, &v, &path).map(f64::to_bits));
                let got = mean_clearance(&w, &v, &path).map(f64::to_bits);
                let want = every_mean_clearance(&w, &v, &path).map(f64::to_bits);
                assert_eq!(got, want, "case {case}: {path:?}");
            }
        }
    }

    /// Seeded random MovingAI-like worlds (blocked cells traced into few big outlines with
    /// holes, plus triangles with slanted edges) and paths through cell centres and corners,
    /// outline vertices, points on outline edges, points inside obstacles and anywhere: the
    /// clearances through the candidate edges equal, bit for bit, a visit of every obstacle.
    #[test]
    fn clearances_on_big_outlines_equal_a_visit_of_every_obstacle() {
        let mut rand = uniform(0x2545_F491_4F6C_DD1Du64);
        for case in 0..24 {
            let side = [24usize, 40, 64][case % 3];
            let mut grid = scenarios::grid::Grid::new(side, side, 1.0);
            // Walls: random runs of blocked cells, which join into big components.
            for _ in 0..side {
                let (mut i, mut j) = ((rand() * side as f64) as i64, (rand() * side as f64) as i64);
                let (di, dj) = [(1, 0), (0, 1), (-1, 0), (0, -1)][(rand() * 4.0) as usize];
                for _ in 0..(rand() * side as f64 * 0.6) as usize {
                    if grid.in_bounds(i, j) {
                        grid.set_blocked(i as usize, j as usize, true);
                    }
                    (i, j) = (i + di, j + dj);
                }
            }
            let mut obstacles = scenarios::contour::trace_contours(&grid);
            let s = side as f64;
            for _ in 0..case % 5 {
                let tri: Vec<Point> = (0..3).map(|_| p(rand() * s, rand() * s)).collect();
                if let Ok(o) = Obstacle::new(tri) {
                    obstacles.push(o);
                }
            }
            let w = World::new(s, s, 1.0, obstacles).unwrap();
            let v = Validator::new(&w);
            let edges: Vec<(Point, Point)> = w.obstacles().iter().flat_map(|o| o.edges()).collect();
            let blocked: Vec<Point> = (0..side * side)
                .filter(|&k| grid.is_blocked((k % side) as i64, (k / side) as i64))
                .map(|k| p((k % side) as f64 + 0.5, (k / side) as f64 + 0.5))
                .collect();
            let mut pick = |kind: usize| -> Point {
                let any = |r: f64, n: usize| ((r * n as f64) as usize).min(n.max(1) - 1);
                match kind {
                    0 => p((rand() * s).floor() + 0.5, (rand() * s).floor() + 0.5),
                    1 => p((rand() * s).floor(), (rand() * s).floor()),
                    2 if !edges.is_empty() => edges[any(rand(), edges.len())].0,
                    3 if !edges.is_empty() => {
                        let (a, b) = edges[any(rand(), edges.len())];
                        a + (b - a) * rand()
                    }
                    4 if !blocked.is_empty() => blocked[any(rand(), blocked.len())],
                    _ => p(rand() * s, rand() * s),
                }
            };
            for _ in 0..40 {
                let n = 1 + (pick(6).x / s * 12.0) as usize;
                let path: Vec<Point> = (0..n)
                    .map(|_| {
                        let kind = (pick(6).y / s * 6.0) as usize;
                        pick(kind)
                    })
                    .collect();
                let got = clearance(&w, &v, &path).map(f64::to_bits);
                let want = every_clearance(&w, &v, &path).map(f64::to_bits);
                assert_eq!(got, want, "case {case}: {path:?}");
                let got = mean_clearance(&w, &v, &path).map(f64::to_bits);
                let want = every_mean_clearance(&w, &v, &path).map(f64::to_bits);
                assert_eq!(got, want, "case {case}: {path:?}");
                for &q in &path {
                    let got = point_clearance(&w, &v, q).to_bits();
                    let want = every_mean_clearance(&w, &v, &[q]).map(f64::to_bits);
                    assert_eq!(Some(got), want, "case {case}: {q:?}");
                }
            }
        }
    }

    /// Seeded random worlds (rectangles, traced blocked runs, triangles) and paths of 8-connected
    /// steps between cell centres, as grid planners return, some through obstacles, and random
    /// points: `check` and `penetration` equal, the penetration bit for bit, a walk that splits
    /// every segment ([`check_by_splits`], [`penetration_by_splits`]), so the free-cell shortcut
    /// changes no verdict, message or depth.
    #[test]
    fn check_and_penetration_equal_a_split_of_every_segment() {
        let mut rand = uniform(0x5851_F42D_4C95_7F2Du64);
        let (mut invalid, mut deep) = (0, 0);
        for case in 0..30 {
            let side = [16usize, 32, 48][case % 3];
            let s = side as f64;
            let mut grid = scenarios::grid::Grid::new(side, side, 1.0);
            for _ in 0..side / 2 {
                let (mut i, mut j) = ((rand() * s) as i64, (rand() * s) as i64);
                let (di, dj) = [(1, 0), (0, 1), (-1, 0), (0, -1)][(rand() * 4.0) as usize];
                for _ in 0..(rand() * s * 0.5) as usize {
                    if grid.in_bounds(i, j) {
                        grid.set_blocked(i as usize, j as usize, true);
                    }
                    (i, j) = (i + di, j + dj);
                }
            }
            let mut obstacles = scenarios::contour::trace_contours(&grid);
            for _ in 0..case % 4 {
                let tri: Vec<Point> = (0..3).map(|_| p(rand() * s, rand() * s)).collect();
                if let Ok(o) = Obstacle::new(tri) {
                    obstacles.push(o);
                }
            }
            let w = World::new(s, s, 1.0, obstacles).unwrap();
            for precision in [Precision::F64, Precision::F32] {
                let v = Validator::with_precision(&w, precision);
                for _ in 0..20 {
                    let path = if rand() < 0.8 {
                        let steps = 1 + (rand() * 40.0) as usize;
                        let (mut i, mut j) = ((rand() * s) as i64, (rand() * s) as i64);
                        let mut path = vec![p(i as f64 + 0.5, j as f64 + 0.5)];
                        for _ in 0..steps {
                            let (di, dj) =
                                [(1, 0), (1, 1), (0, 1), (-1, 1)][(rand() * 4.0) as usize];
                            let sign = if rand() < 0.5 { -1 } else { 1 };
                            let (ni, nj) = (i + sign * di, j + sign * dj);
                            if ni >= 0 && nj >= 0 && ni < side as i64 && nj < side as i64 {
                                (i, j) = (ni, nj);
                                path.push(p(i as f64 + 0.5, j as f64 + 0.5));
                            }
                        }
                        path
                    } else {
                        // Anywhere, every other waypoint on the workspace's border.
                        (0..2 + (rand() * 5.0) as usize)
                            .map(|k| {
                                let (t, side) = (rand() * s, (rand() * 8.0) as usize);
                                match side {
                                    _ if k % 2 == 1 => p(t, rand() * s),
                                    0 => p(0.0, t),
                                    1 => p(s, t),
                                    2 => p(t, 0.0),
                                    3 => p(t, s),
                                    _ => p(t, rand() * s),
                                }
                            })
                            .collect()
                    };
                    let (a, b) = (path[0], path[path.len() - 1]);
                    let got = v.check(&path, a, b);
                    assert_eq!(got, check_by_splits(&v, &path), "case {case}: {path:?}");
                    invalid += usize::from(got.is_err());
                    let depth = v.penetration(&path);
                    let want = penetration_by_splits(&v, &path);
                    assert_eq!(depth.to_bits(), want.to_bits(), "case {case}: {path:?}");
                    // With the free-cell flags the check kept, all of them or a part.
                    let mut free = Vec::new();
                    let kept = v.check_keeping(&path, a, b, &mut free);
                    assert_eq!(kept, got, "case {case}: {path:?}");
                    for known in [&free[..], &free[..free.len() / 2]] {
                        let again = v.penetration_given(&path, known);
                        assert_eq!(again.to_bits(), want.to_bits(), "case {case}: {path:?}");
                    }
                    deep += usize::from(depth > 0.0);
                }
            }
        }
        // Both verdicts and both kinds of depth were met.
        assert!(
            invalid > 50 && deep > 50,
            "{invalid} invalid, {deep} with depth"
        );
    }

    #[test]
    fn a_turn_on_the_border_in_free_cells_is_judged_as_without_them() {
        let w = world(vec![]);
        let v = Validator::new(&w);
        // Bent inwards by half the tolerance: the outside of the workspace lies on both sides.
        let bent = vec![p(0.0, 1.0), p(0.5 * v.tolerance(), 5.0), p(0.0, 9.0)];
        let straight = vec![p(0.0, 1.0), p(0.0, 5.0), p(0.0, 9.0)];
        for path in [bent, straight] {
            let got = v.check(&path, path[0], path[2]);
            assert_eq!(got, check_by_splits(&v, &path), "{path:?}");
        }
        let bent = [p(0.0, 1.0), p(0.5 * v.tolerance(), 5.0), p(0.0, 9.0)];
        assert!(v.check(&bent, bent[0], bent[2]).is_err());
    }

    /// [`Validator::check`] splitting every segment (no free-cell shortcut), from the
    /// waypoints to the turns in the same order.
    fn check_by_splits(v: &Validator<'_>, path: &[Point]) -> Result<(), String> {
        for (k, &q) in path.iter().enumerate() {
            v.check_waypoint(k, q)?;
        }
        let mut scratch = Scratch::default();
        for pair in path.windows(2) {
            let mut params = Vec::new();
            v.check_split_segment(pair[0], pair[1], &mut params, &mut scratch)?;
        }
        for k in 1..path.len().saturating_sub(1) {
            v.check_turn(path, k, &mut scratch)?;
        }
        Ok(())
    }

    /// [`Validator::penetration`] splitting every segment (no free-cell shortcut).
    fn penetration_by_splits(v: &Validator<'_>, path: &[Point]) -> f64 {
        let mut depth = path.iter().map(|&q| v.outside_depth(q)).fold(0.0, f64::max);
        let mut scratch = Scratch::default();
        for pair in path.windows(2) {
            let (a, b) = (pair[0], pair[1]);
            if !v.split(a, b, &mut scratch.ids, &mut scratch.params) {
                continue;
            }
            for piece in scratch.params.windows(2) {
                let d = v.piece_depth(a, b, piece[0], piece[1], &mut scratch.held);
                depth = depth.max(d);
            }
        }
        depth
    }

    /// [`clearance`] visiting every obstacle of every segment.
    fn every_clearance(world: &World, v: &Validator<'_>, path: &[Point]) -> Option<f64> {
        let first = path.first()?;
        let mut best = border_distance(world, *first);
        for pair in path.windows(2) {
            let (a, b) = (pair[0], pair[1]);
            best = best
                .min(border_distance(world, a))
                .min(border_distance(world, b));
            let seg = segment(a, b);
            for k in 0..v.outlines.len() {
                best = segment_clearance(v, &seg, box_of(a, b, 0.0), k, best);
            }
        }
        if path.len() == 1 {
            return clearance(world, v, path);
        }
        Some(best)
    }

    /// [`mean_clearance`] visiting every obstacle at every sample.
    fn every_mean_clearance(world: &World, v: &Validator<'_>, path: &[Point]) -> Option<f64> {
        let first = *path.first()?;
        let point = |q: Point| {
            let mut best = border_distance(world, q);
            for (outline, (lo, hi)) in v.outlines.iter().zip(v.boxes.iter()) {
                let dx = (lo.x - q.x).max(q.x - hi.x).max(0.0);
                let dy = (lo.y - q.y).max(q.y - hi.y).max(0.0);
                if dx.hypot(dy) >= best {
                    continue;
                }
                best = best.min(outline.distance_to_local_point(Vector::new(q.x, q.y), false));
            }
            best
        };
        let total = crate::metrics::path_length(path);
        if total == 0.0 {
            return Some(point(first));
        }
        let mut sum = 0.0;
        for_each_sample(path, total, |q| sum += point(q));
        Some(sum / CLEARANCE_SAMPLES as f64)
    }
}
