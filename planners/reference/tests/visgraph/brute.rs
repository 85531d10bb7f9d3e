//! An independent brute force of the free-space rule, for checking `visgraph`: dense segment
//! checks (every piece between edge contacts probed at its midpoint), sampled local material
//! around contact points, and Dijkstra over the complete graph of all free vertices, with
//! states (previous node, node) so that a path may not pass a waypoint through a zero-width gap.

use std::collections::{HashMap, HashSet};
use std::f64::consts::{PI, TAU};

use scenarios::math::{on_segment, orient, segments_cross_properly};
use scenarios::{Point, Vector, World};

/// How far from a point its local material is probed.
const RHO: f64 = 1e-6;

/// The brute-force reference over one world.
pub struct Brute<'a> {
    world: &'a World,
    edges: Vec<(Point, Point)>,
}

fn angle(v: Vector) -> f64 {
    v.y.atan2(v.x).rem_euclid(TAU)
}

/// True when two angles name the same direction (within rounding).
fn near(a: f64, b: f64) -> bool {
    ccw(a, b) < 1e-12 || ccw(b, a) < 1e-12
}

/// Counter-clockwise angular distance from `a` to `b`, in `[0, 2 pi)`.
fn ccw(a: f64, b: f64) -> f64 {
    (b - a).rem_euclid(TAU)
}

impl<'a> Brute<'a> {
    /// Collects every obstacle edge of `world`.
    pub fn new(world: &'a World) -> Self {
        let edges = world.obstacles().iter().flat_map(|o| o.edges()).collect();
        Brute { world, edges }
    }

    fn material(&self, p: Point) -> bool {
        !self.world.is_free(p)
    }

    /// Material farther than the validator's tolerance `1e-9 max(W, H)` from every edge (a
    /// midpoint computed in floating point may fall a rounding error inside its own edge).
    fn deep_material(&self, p: Point) -> bool {
        let tol = 1e-9 * self.world.width().max(self.world.height());
        let near = |&(a, b): &(Point, Point)| {
            let ab: Vector = b - a;
            let t = ((p - a).dot(&ab) / ab.norm_squared()).clamp(0.0, 1.0);
            (a + ab * t - p).norm() <= tol
        };
        self.material(p) && !self.edges.iter().any(near)
    }

    /// The angles of every boundary ray at `x` (obstacle edges and workspace border).
    fn boundary_angles(&self, x: Point) -> Vec<f64> {
        let mut out = Vec::new();
        for &(a, b) in &self.edges {
            if x == a {
                out.push(angle(b - a));
            } else if x == b {
                out.push(angle(a - b));
            } else if on_segment(x, a, b) {
                out.extend([angle(b - a), angle(a - b)]);
            }
        }
        let (w, h) = (self.world.width(), self.world.height());
        if x.x == 0.0 || x.x == w {
            out.extend([PI / 2.0, 1.5 * PI]);
        }
        if x.y == 0.0 || x.y == h {
            out.extend([0.0, PI]);
        }
        out
    }

    /// Arcs `(start, length, material)` around `x`, split at its boundary rays and `extra`.
    fn arcs(&self, x: Point, extra: &[f64]) -> Vec<(f64, f64, bool)> {
        let mut crit = self.boundary_angles(x);
        crit.extend_from_slice(extra);
        crit.sort_by(f64::total_cmp);
        crit.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
        if crit.len() > 1 && crit[0] + TAU - crit[crit.len() - 1] < 1e-12 {
            crit.pop();
        }
        if crit.is_empty() {
            crit.push(0.0);
        }
        let n = crit.len();
        (0..n)
            .map(|k| {
                let (s, e) = (crit[k], crit[(k + 1) % n]);
                let len = if n == 1 { TAU } else { ccw(s, e) };
                let m = s + len / 2.0;
                let probe = x + Vector::new(m.cos(), m.sin()) * RHO;
                (s, len, self.material(probe))
            })
            .collect()
    }

    /// Material strictly on both sides of the line through `x` with direction angle `t`.
    fn passage_blocked(&self, x: Point, t: f64) -> bool {
        let back = (t + PI).rem_euclid(TAU);
        let arcs = self.arcs(x, &[t, back]);
        let left = arcs.iter().any(|a| a.2 && ccw(t, a.0 + a.1 / 2.0) < PI);
        let right = arcs.iter().any(|a| a.2 && ccw(t, a.0 + a.1 / 2.0) > PI);
        left && right
    }

    /// Material just counter-clockwise and just clockwise of direction `t` at `x`.
    fn departure_blocked(&self, x: Point, t: f64) -> bool {
        let arcs = self.arcs(x, &[t]);
        let after = arcs.iter().any(|a| a.2 && near(t, a.0));
        let before = arcs.iter().any(|a| a.2 && near(t, a.0 + a.1));
        after && before
    }

    /// The free-space rule for the segment `p q` (both free points).
    pub fn segment_free(&self, p: Point, q: Point) -> bool {
        if p == q {
            return true;
        }
        let d = q - p;
        let len2 = d.norm_squared();
        // Contact parameters with their exact points (vertices are used as they are, so the
        // rules are applied at the true contact, not at a rounded re-computation of it).
        let mut ts: Vec<(f64, Point)> = vec![(0.0, p), (1.0, q)];
        for &(a, b) in &self.edges {
            for v in [a, b] {
                if on_segment(v, p, q) {
                    ts.push(((v - p).dot(&d) / len2, v));
                }
            }
            let (oa, ob) = (orient(p, q, a), orient(p, q, b));
            if segments_cross_properly(p, q, a, b) {
                let x = a + (b - a) * (oa / (oa - ob));
                ts.push((((x - p).dot(&d) / len2).clamp(0.0, 1.0), x));
            }
        }
        ts.sort_by(|x, y| x.0.total_cmp(&y.0));
        ts.dedup_by(|x, y| x.1 == y.1);
        let th = angle(d);
        for w in ts.windows(2) {
            let mid = Point::from((w[0].1.coords + w[1].1.coords) / 2.0);
            if self.deep_material(mid) || self.passage_blocked(mid, th) {
                return false;
            }
        }
        for &(_, x) in &ts[1..ts.len() - 1] {
            if self.passage_blocked(x, th) {
                return false;
            }
        }
        !self.departure_blocked(p, th) && !self.departure_blocked(q, angle(-d))
    }

    /// A path may bend at waypoint `x` (from `a`, on to `b`) only with material on one side.
    pub fn waypoint_ok(&self, a: Point, x: Point, b: Point) -> bool {
        let (ta, tb) = (angle(a - x), angle(b - x));
        let arcs = self.arcs(x, &[ta, tb]);
        let span = ccw(ta, tb);
        let one = arcs.iter().any(|c| c.2 && ccw(ta, c.0 + c.1 / 2.0) < span);
        let two = arcs.iter().any(|c| c.2 && ccw(ta, c.0 + c.1 / 2.0) > span);
        !(one && two)
    }

    /// The shortest valid path length from `s` to `g`, `None` when there is none.
    pub fn shortest(&self, s: Point, g: Point) -> Option<f64> {
        let mut pts = vec![s, g];
        for o in self.world.obstacles() {
            for r in o.rings() {
                pts.extend(r.iter().copied().filter(|&v| self.world.is_free(v)));
            }
        }
        let mut uniq: Vec<Point> = Vec::new();
        for p in pts {
            if !uniq.contains(&p) {
                uniq.push(p);
            }
        }
        let n = uniq.len();
        let mut vis = vec![vec![false; n]; n];
        for i in 0..n {
            for j in i + 1..n {
                let f = self.segment_free(uniq[i], uniq[j]);
                vis[i][j] = f;
                vis[j][i] = f;
            }
        }
        let dist = |i: usize, j: usize| (uniq[j] - uniq[i]).norm();
        let mut best: HashMap<(usize, usize), f64> = HashMap::new();
        let mut done: HashSet<(usize, usize)> = HashSet::new();
        for (j, _) in vis[0].iter().enumerate().filter(|(_, f)| **f) {
            best.insert((0, j), dist(0, j));
        }
        loop {
            let next = best
                .iter()
                .filter(|(k, _)| !done.contains(k))
                .min_by(|a, b| a.1.total_cmp(b.1))
                .map(|(k, v)| (*k, *v));
            let ((u, v), c) = next?;
            if v == 1 {
                return Some(c);
            }
            done.insert((u, v));
            for w in 1..n {
                if w == u || !vis[v][w] || !self.waypoint_ok(uniq[u], uniq[v], uniq[w]) {
                    continue;
                }
                let nc = c + dist(v, w);
                let e = best.entry((v, w)).or_insert(f64::INFINITY);
                if nc < *e {
                    *e = nc;
                }
            }
        }
    }

    /// Checks a returned path: ends, every segment, every waypoint; returns its length.
    pub fn validate(&self, path: &[Point], s: Point, g: Point) -> Result<f64, String> {
        if path.len() < 2 || path[0] != s || path[path.len() - 1] != g {
            return Err(format!("path does not join start and goal: {path:?}"));
        }
        for w in path.windows(2) {
            if !self.segment_free(w[0], w[1]) {
                return Err(format!("segment {:?} -> {:?} is not free", w[0], w[1]));
            }
        }
        for w in path.windows(3) {
            if !self.waypoint_ok(w[0], w[1], w[2]) {
                return Err(format!("waypoint {:?} passes a gap", w[1]));
            }
        }
        Ok(path.windows(2).map(|w| (w[1] - w[0]).norm()).sum())
    }
}
