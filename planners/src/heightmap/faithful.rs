//! `heightmap`: the paper's planner on the three-dimensional-like map (Sec. 3, Fig. 11), kept
//! faithful; improvements live in [`crate::heightmap::plus`].
//!
//! `prepare` is the paper's environment modelling: rasterise, label regions, heights, highest
//! points, corner points ([`crate::heightmap::map`]) and free-space components
//! ([`crate::heightmap::model`]). `query(S, G)`:
//! 1. If S or G lies in no free cell, or their free cells lie in different free-space
//!    components, the answer is `NoPath` (proven for the grid model). The paper is silent on
//!    unreachable goals; this check keeps the method's own failures apart from true dead ends.
//! 2. Initial planning (Definition 1, Eq. 1): the segment S G, checked by a supercover walk
//!    (Operation 1). Clear: it is the path (Case 1).
//! 3. Otherwise every region the segment meets, in the order met (Fig. 11 "find all corner
//!    points of the obstacles intersecting with the path"): the inferior side is the side of the
//!    line away from the region's highest point (Definition 2, Eq. 2; a corner with
//!    `orient(corner) x orient(highest) <= 0` is on it); of its corner points the one farthest
//!    from the line (Operation 3, point-to-line distance) is chosen. Ties (within tolerance)
//!    go to the corner met first along the line (smaller projection), then hull order. If the
//!    highest point lies on the line, the inferior side is the side with fewer of the region's
//!    cells.
//! 4. Basic planning (Definition 3): the segment is replaced by A, the chosen corners in order,
//!    B; every sub-segment is checked and, if it still meets obstacles, planned again the same
//!    way (Case 3), depth first, so waypoints come out in path order.
//!
//! Named failures (`Outcome::Failed`), never a partial path:
//! - `no_inferior_corner`: no corner point lies strictly on the inferior side (a corner on the
//!   line itself has distance 0 and would give back the same segment).
//! - `corner_in_region`: the chosen corner is a corner of no free cell. Regions are 8-connected,
//!   so another region can never share a corner; this is a corner buried in blocked cells and
//!   the grid border.
//! - `repeated_waypoint`: the chosen corner is already on the path being built (or is S or G).
//!   Going on would, in most such cases, make the method loop; in the others it would end in a
//!   path that doubles back on itself. Every corner
//!   is used at most once per query, which also bounds the work (at most one pass per corner
//!   point of the map).
//! - `depth_limit`: Case 3 nested more than [`DEPTH_LIMIT`] times.
//! - `leaves_grid`: a segment meets only the outside of the grid (cannot happen for valid
//!   queries; kept so the planner never loops on bad input).
//! - `cancelled`: the harness's cancellation flag ([`crate::cancel`]) was set; the loop over
//!   segments polls it once per segment. Prepare (rasterising, labelling) is linear in the
//!   cells and not polled.
//!
//! Counters: `segment_checks` (Operation 1 walks), `cells_walked` (cells read by them),
//! `obstacles_handled` (distinct regions dealt with, Fig. 15), `corner_points` (corner points
//! tested with Eq. 2 and Operation 3, Table II), `expansions` (corner points inserted into the
//! path by basic planning).

use crate::cancel;
use crate::heightmap::model::{Marks, Model, Scan, peak_side};
use crate::planner::{Counters, Outcome, Planner, Prepared, QueryResult};
use scenarios::math::orient;
use scenarios::{Point, World};

/// How deeply Case 3 may nest before the query fails with `depth_limit`.
pub const DEPTH_LIMIT: u32 = 64;

/// The faithful height-map planner, named `heightmap`.
#[derive(Debug, Clone, Copy, Default)]
pub struct HeightMapPlanner;

impl Planner for HeightMapPlanner {
    fn name(&self) -> &'static str {
        "heightmap"
    }

    fn prepare(&self, world: &World) -> Box<dyn Prepared> {
        Box::new(PreparedHeightMap::new(world))
    }
}

/// `heightmap` prepared for one world; its buffers are reused by every query.
#[derive(Debug, Clone)]
pub struct PreparedHeightMap {
    pub(crate) model: Model,
    scan: Scan,
    handled: Marks,
    used: Marks,
    stack: Vec<(Point, Point, u32)>,
    chosen: Vec<Point>,
    path: Vec<Point>,
}

impl PreparedHeightMap {
    /// Models `world` (the paper's environment modelling).
    pub fn new(world: &World) -> Self {
        PreparedHeightMap {
            model: Model::new(world),
            scan: Scan::default(),
            handled: Marks::default(),
            used: Marks::default(),
            stack: Vec::new(),
            chosen: Vec::new(),
            path: Vec::new(),
        }
    }

    /// The environment model.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The faithful method from `s` to `g` without the connectivity check: the path on
    /// success, the named failure otherwise; `handled()` then tells the regions dealt with.
    pub fn plan_path(
        &mut self,
        s: Point,
        g: Point,
        k: &mut Counters,
    ) -> Result<&[Point], &'static str> {
        self.plan(s, g, k).map(|()| self.path.as_slice())
    }

    /// The regions dealt with by the last plan.
    pub fn handled(&self) -> &Marks {
        &self.handled
    }

    fn plan(&mut self, s: Point, g: Point, k: &mut Counters) -> Result<(), &'static str> {
        self.handled.reset(self.model.hm.regions().len());
        self.used.reset(self.model.hm.corner_count());
        self.stack.clear();
        self.path.clear();
        self.path.push(s);
        self.stack.push((s, g, 0));
        while let Some((a, b, depth)) = self.stack.pop() {
            if cancel::requested() {
                return Err(cancel::CANCELLED);
            }
            if self.scan.check(&self.model, a, b, true, k) {
                self.path.push(b);
                continue;
            }
            if self.scan.met.is_empty() {
                return Err("leaves_grid");
            }
            if depth >= DEPTH_LIMIT {
                return Err("depth_limit");
            }
            self.chosen.clear();
            for n in 0..self.scan.met.len() {
                let r = self.scan.met[n] as usize;
                self.handled.mark(r);
                let (idx, corner) = farthest_inferior(&self.model, r, a, b, k)?;
                if !self.model.corner_is_free(corner) {
                    return Err("corner_in_region");
                }
                if corner == s || corner == g || !self.used.mark(idx) {
                    return Err("repeated_waypoint");
                }
                self.chosen.push(corner);
            }
            k.expansions += self.chosen.len() as u64;
            let mut next = b;
            for &c in self.chosen.iter().rev() {
                self.stack.push((c, next, depth + 1));
                next = c;
            }
            self.stack.push((a, next, depth + 1));
        }
        Ok(())
    }
}

/// Operation 3 on the inferior side (Eq. 2) of region `r` for the line `a -> b`: the global
/// corner index and point of the corner farthest from the line, counting every corner tested.
fn farthest_inferior(
    m: &Model,
    r: usize,
    a: Point,
    b: Point,
    k: &mut Counters,
) -> Result<(usize, Point), &'static str> {
    let peak = peak_side(m, r, a, b);
    let dir = b - a;
    let eps = m.tol * dir.norm();
    let (first, corners) = m.hm.corner_range(r);
    k.corner_points += corners.len() as u64;
    let mut best: Option<(usize, f64, f64)> = None;
    for (n, &v) in corners.iter().enumerate() {
        let o = orient(a, b, v);
        if o * peak > 0.0 {
            continue;
        }
        let (d, t) = (o.abs(), (v - a).dot(&dir));
        let better = match best {
            None => true,
            Some((_, bd, bt)) => d > bd + eps || (d >= bd - eps && t < bt),
        };
        if better {
            best = Some((n, d, t));
        }
    }
    match best {
        Some((n, d, _)) if d > eps => Ok((first + n, corners[n])),
        _ => Err("no_inferior_corner"),
    }
}

impl Prepared for PreparedHeightMap {
    fn query(&mut self, start: Point, goal: Point) -> QueryResult {
        let mut counters = Counters::default();
        if !self.model.connected(start, goal) {
            return QueryResult {
                outcome: Outcome::NoPath,
                counters,
            };
        }
        let result = self.plan(start, goal, &mut counters);
        counters.obstacles_handled = self.handled.count();
        let outcome = match result {
            Ok(()) => Outcome::Path(self.path.clone()),
            Err(reason) => Outcome::Failed(reason),
        };
        cancel::checked(QueryResult { outcome, counters })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use scenarios::Obstacle;

    fn model(obstacles: Vec<Obstacle>) -> Model {
        Model::new(&World::new(40.0, 40.0, 1.0, obstacles).unwrap())
    }

    #[test]
    fn farthest_inferior_corner_and_ties() {
        let m = model(vec![Obstacle::rectangle(15.0, 10.0, 25.0, 22.0).unwrap()]);
        let mut k = Counters::default();
        // Peak (20, 16) above the line y = 14: the lower corners tie; the one met first wins.
        let (a, b) = (Point::new(5.0, 14.0), Point::new(35.0, 14.0));
        let (_, c) = farthest_inferior(&m, 0, a, b, &mut k).unwrap();
        assert_eq!(c, Point::new(15.0, 10.0));
        let (_, c) = farthest_inferior(&m, 0, b, a, &mut k).unwrap();
        assert_eq!(c, Point::new(25.0, 10.0));
        assert_eq!(k.corner_points, 8);
        // A line along the bottom edge has no corner strictly below it.
        let (a, b) = (Point::new(5.0, 10.0), Point::new(35.0, 10.0));
        assert_eq!(
            farthest_inferior(&m, 0, a, b, &mut k),
            Err("no_inferior_corner")
        );
    }

    #[test]
    fn queries_repeat_identically() {
        let w = World::new(
            40.0,
            40.0,
            1.0,
            vec![Obstacle::rectangle(15.0, 10.0, 25.0, 22.0).unwrap()],
        )
        .unwrap();
        let mut p = HeightMapPlanner.prepare(&w);
        let (s, g) = (Point::new(5.0, 14.0), Point::new(35.0, 17.0));
        let first = p.query(s, g);
        assert!(matches!(first.outcome, Outcome::Path(_)));
        assert_eq!(p.query(s, g), first);
        assert_eq!(HeightMapPlanner.name(), "heightmap");
    }
}
