//! A constrained triangulation of a point set in an axis-aligned rectangle, for the
//! free-space mesh of `visgraph` ([`crate::visgraph::mesh`]): incremental Delaunay insertion
//! with Lawson flips, points taken in Morton order from the last triangle found, then every
//! constraint edge recovered by flipping the edges that cross it (Sloan's method). Orientation
//! signs come from the exact adaptive predicate of the `robust` crate, so the result is a
//! valid triangulation for any input; an edge is flipped for Delaunay only when the in-circle
//! test is clear in floating point, so the triangulation is Delaunay up to near-cocircular
//! ties before the constraints are recovered.
//!
//! A constraint through another input point is split there; two crossing constraints cannot
//! both be edges, and the triangulation then reports failure (`None`).

use robust::{Coord, orient2d};
use scenarios::Point;

use crate::cancel::Poll;

/// "No triangle" (outside the rectangle).
pub const OUT: u32 = u32::MAX;

/// Triangles (counter-clockwise vertex triples) and their neighbours: `nbr[t][k]` lies across
/// edge `k`, from vertex `k` to vertex `k + 1`.
#[derive(Debug, Clone, Default)]
pub struct Cdt {
    /// Vertex triples.
    pub tris: Vec<[u32; 3]>,
    /// Neighbour triples ([`OUT`] on the rectangle's border).
    pub nbr: Vec<[u32; 3]>,
    /// A triangle at each vertex.
    vtri: Vec<u32>,
    /// `fixed[t][k]`: edge `k` of triangle `t` is a constraint.
    pub fixed: Vec<[bool; 3]>,
    /// True when some constraint ran through another point and was split there.
    pub split: bool,
}

fn orient(a: Point, b: Point, c: Point) -> f64 {
    let p = |p: Point| Coord { x: p.x, y: p.y };
    orient2d(p(a), p(b), p(c))
}

/// `k + 1` and `k + 2` modulo 3.
const N1: [usize; 3] = [1, 2, 0];
const N2: [usize; 3] = [2, 0, 1];

impl Cdt {
    /// Triangulates `points` inside the rectangle whose corners are `corners` (indices into
    /// `points`, counter-clockwise from the lower left), with the edges `constraints`. Every
    /// point must lie in the closed rectangle and all must be distinct. `None` when two
    /// constraints cross, or when the thread's cancellation flag is set ([`crate::cancel`],
    /// polled every [`Poll::EVERY`] insertions and recoveries).
    pub fn new(points: &[Point], corners: [u32; 4], constraints: &[[usize; 2]]) -> Option<Cdt> {
        let [a, b, c, d] = corners;
        // `n` points in a rectangle give at most `2 n - 6` triangles (Euler, four hull points).
        let faces = 2 * points.len();
        fn with<T>(first: [T; 2], faces: usize) -> Vec<T> {
            let mut v = Vec::with_capacity(faces);
            v.extend(first);
            v
        }
        let mut cdt = Cdt {
            tris: with([[a, b, c], [a, c, d]], faces),
            nbr: with([[OUT, OUT, 1], [0, OUT, OUT]], faces),
            vtri: vec![OUT; points.len()],
            fixed: with([[false; 3]; 2], faces),
            split: false,
        };
        for v in [a, b, c] {
            cdt.vtri[v as usize] = 0;
        }
        cdt.vtri[d as usize] = 1;
        let mut order: Vec<(u64, u32)> = (0..points.len() as u32)
            .filter(|v| !corners.contains(v))
            .map(|v| (morton(points[v as usize], points[c as usize]), v))
            .collect();
        order.sort_unstable();
        let mut last = 0;
        let mut poll = Poll::new();
        let mut stack = Vec::new();
        for &(_, v) in &order {
            if poll.stop() {
                return None;
            }
            last = cdt.insert(points, v, last, &mut stack);
        }
        for &[i, j] in constraints {
            if poll.stop() {
                return None;
            }
            cdt.recover(points, i as u32, j as u32)?;
        }
        Some(cdt)
    }

    /// Inserts point `v`, starting the search at triangle `from`; returns a triangle at `v`.
    /// `stack` is a reusable buffer for the edges to legalise.
    fn insert(&mut self, pts: &[Point], v: u32, from: u32, stack: &mut Vec<(usize, usize)>) -> u32 {
        let p = pts[v as usize];
        let mut t = from as usize;
        let mut turn = 0;
        let on_edge = 'walk: loop {
            let tri = self.tris[t];
            let mut zero = None;
            for s in 0..3 {
                let k = (s + turn) % 3;
                let o = orient(pts[tri[k] as usize], pts[tri[N1[k]] as usize], p);
                if o < 0.0 {
                    t = self.nbr[t][k] as usize;
                    turn += 1;
                    continue 'walk;
                }
                if o == 0.0 {
                    zero = Some(k);
                }
            }
            break zero;
        };
        stack.clear();
        match on_edge {
            None => self.split_triangle(t, v, stack),
            Some(k) => self.split_edge(t, k, v, stack),
        }
        while let Some((t, k)) = stack.pop() {
            self.legalize(pts, t, k, stack);
        }
        self.vtri[v as usize]
    }

    /// Sets the neighbour of `x` that was `old` to `new` (nothing for [`OUT`]).
    fn relink(&mut self, x: u32, old: u32, new: u32) {
        if x != OUT {
            let slot = self.nbr[x as usize].iter_mut().find(|n| **n == old);
            *slot.expect("neighbours point back") = new;
        }
    }

    /// Writes triangle `t` and records it at its vertices.
    #[inline(always)]
    fn set(&mut self, t: usize, tri: [u32; 3], nbr: [u32; 3]) {
        self.set_fixed(t, tri, nbr, [false; 3]);
    }

    /// [`Cdt::set`] with the constraint flags of the three edges.
    #[inline(always)]
    fn set_fixed(&mut self, t: usize, tri: [u32; 3], nbr: [u32; 3], fixed: [bool; 3]) {
        if t == self.tris.len() {
            self.tris.push(tri);
            self.nbr.push(nbr);
            self.fixed.push(fixed);
        } else {
            self.tris[t] = tri;
            self.nbr[t] = nbr;
            self.fixed[t] = fixed;
        }
        for v in tri {
            self.vtri[v as usize] = t as u32;
        }
    }

    /// Splits triangle `t` at the interior point `v` into three.
    fn split_triangle(&mut self, t: usize, v: u32, stack: &mut Vec<(usize, usize)>) {
        let [x, y, z] = self.tris[t];
        let [nxy, nyz, nzx] = self.nbr[t];
        let (t2, t3) = (self.tris.len(), self.tris.len() + 1);
        self.set(t, [v, x, y], [t3 as u32, nxy, t2 as u32]);
        self.set(t2, [v, y, z], [t as u32, nyz, t3 as u32]);
        self.set(t3, [v, z, x], [t2 as u32, nzx, t as u32]);
        self.relink(nyz, t as u32, t2 as u32);
        self.relink(nzx, t as u32, t3 as u32);
        stack.extend([(t, 1), (t2, 1), (t3, 1)]);
    }

    /// Splits edge `k` of triangle `t` at the point `v` on it (and the triangle across).
    fn split_edge(&mut self, t: usize, k: usize, v: u32, stack: &mut Vec<(usize, usize)>) {
        let tri = self.tris[t];
        let (x, y, z) = (tri[k], tri[N1[k]], tri[N2[k]]);
        let (nyz, nzx) = (self.nbr[t][N1[k]], self.nbr[t][N2[k]]);
        let u = self.nbr[t][k];
        let tb = self.tris.len();
        if u == OUT {
            self.set(t, [v, y, z], [OUT, nyz, tb as u32]);
            self.set(tb, [v, z, x], [t as u32, nzx, OUT]);
            self.relink(nzx, t as u32, tb as u32);
            stack.extend([(t, 1), (tb, 1)]);
            return;
        }
        let u = u as usize;
        let m = (0..3)
            .find(|&m| self.nbr[u][m] == t as u32)
            .expect("shared edge");
        let w = self.tris[u][N2[m]];
        let (nxw, nwy) = (self.nbr[u][N1[m]], self.nbr[u][N2[m]]);
        let ub = tb + 1;
        self.set(t, [v, y, z], [ub as u32, nyz, tb as u32]);
        self.set(tb, [v, z, x], [t as u32, nzx, u as u32]);
        self.set(u, [v, x, w], [tb as u32, nxw, ub as u32]);
        self.set(ub, [v, w, y], [u as u32, nwy, t as u32]);
        self.relink(nzx, t as u32, tb as u32);
        self.relink(nwy, u as u32, ub as u32);
        stack.extend([(t, 1), (tb, 1), (u, 1), (ub, 1)]);
    }

    /// Flips edge `k` of triangle `t` (its quadrilateral must be strictly convex). Afterwards
    /// `t` is `[a, b, d]` and the triangle across is `[a, d, c]`, where `t` was `[a, b, c]`
    /// with the edge `b c` and `d` was opposite it; returns that triangle's index.
    fn flip(&mut self, t: usize, k: usize) -> usize {
        let tri = self.tris[t];
        let (a, b, c) = (tri[N2[k]], tri[k], tri[N1[k]]);
        let (nab, nca) = (self.nbr[t][N2[k]], self.nbr[t][N1[k]]);
        let u = self.nbr[t][k] as usize;
        let m = (0..3)
            .find(|&m| self.nbr[u][m] == t as u32)
            .expect("shared edge");
        let d = self.tris[u][N2[m]];
        let (nbd, ndc) = (self.nbr[u][N1[m]], self.nbr[u][N2[m]]);
        let (ft, fu) = (self.fixed[t], self.fixed[u]);
        let (fab, fca, fbd, fdc) = (ft[N2[k]], ft[N1[k]], fu[N1[m]], fu[N2[m]]);
        // `set_fixed` of both triangles, written out: neither is new, and of the vertex
        // records only these four change (`b` is in `t` alone, the others last in `u`).
        (self.tris[t], self.nbr[t]) = ([a, b, d], [nab, nbd, u as u32]);
        self.fixed[t] = [fab, fbd, false];
        (self.tris[u], self.nbr[u]) = ([a, d, c], [t as u32, ndc, nca]);
        self.fixed[u] = [false, fdc, fca];
        self.vtri[b as usize] = t as u32;
        for v in [a, d, c] {
            self.vtri[v as usize] = u as u32;
        }
        self.relink(nbd, u as u32, t as u32);
        self.relink(nca, t as u32, u as u32);
        u
    }

    /// Restores the Delaunay property across edge `k` of `t`, opposite its new vertex `0`.
    fn legalize(&mut self, pts: &[Point], t: usize, k: usize, stack: &mut Vec<(usize, usize)>) {
        let u = self.nbr[t][k];
        if u == OUT {
            return;
        }
        let u = u as usize;
        let m = (0..3)
            .find(|&m| self.nbr[u][m] == t as u32)
            .expect("shared edge");
        let d = pts[self.tris[u][N2[m]] as usize];
        let [a, b, e] = self.tris[t].map(|v| pts[v as usize]);
        if clearly_in_circle(a, b, e, d) {
            let u = self.flip(t, k);
            stack.extend([(t, 1), (u, 1)]);
        }
    }
}

/// True when `d` lies clearly inside the circle through the counter-clockwise `a, b, c`: the
/// first, floating-point stage of Shewchuk's in-circle test with its error bound. Near-zero
/// cases (cocircular points, such as a rectangle's corners) count as outside: the edge then
/// stays unflipped, which keeps the triangulation valid and only makes it less Delaunay, and
/// spares the exact stages.
fn clearly_in_circle(a: Point, b: Point, c: Point, d: Point) -> bool {
    const ERR: f64 = (10.0 + 96.0 * f64::EPSILON / 2.0) * f64::EPSILON / 2.0;
    let (adx, ady) = (a.x - d.x, a.y - d.y);
    let (bdx, bdy) = (b.x - d.x, b.y - d.y);
    let (cdx, cdy) = (c.x - d.x, c.y - d.y);
    let (bc, cb) = (bdx * cdy, cdx * bdy);
    let (ca, ac) = (cdx * ady, adx * cdy);
    let (ab, ba) = (adx * bdy, bdx * ady);
    let (la, lb, lc) = (
        adx * adx + ady * ady,
        bdx * bdx + bdy * bdy,
        cdx * cdx + cdy * cdy,
    );
    let det = la * (bc - cb) + lb * (ca - ac) + lc * (ab - ba);
    let permanent =
        (bc.abs() + cb.abs()) * la + (ca.abs() + ac.abs()) * lb + (ab.abs() + ba.abs()) * lc;
    det > ERR * permanent
}

/// Why a segment's crossed edges cannot simply be flipped away.
enum Stop {
    /// It runs through this vertex.
    Vertex(u32),
    /// It crosses a constraint.
    Constraint,
}

/// Where a segment from a vertex leaves it.
enum Leave {
    /// The segment is an edge.
    Edge,
    /// It runs along the edge to this vertex, which lies on it.
    Through(u32),
    /// It crosses edge `k` of triangle `t` (at the vertex) first.
    Cross(usize, usize),
}

impl Cdt {
    /// Makes the segment between points `a` and `b` a chain of edges and records them as
    /// constraints; `None` when it crosses a constraint already recovered.
    fn recover(&mut self, pts: &[Point], a: u32, b: u32) -> Option<()> {
        let mut a = a;
        while a != b {
            if let Some((t, k)) = self.edge_between(a, b) {
                self.fix_edge(t, k);
                a = b;
                continue;
            }
            let next = match self.leave(pts, a, b) {
                Leave::Edge => b,
                Leave::Through(v) => {
                    self.split = true;
                    v
                }
                Leave::Cross(t, k) => match self.crossings(pts, a, b, t, k) {
                    Err(Stop::Vertex(v)) => {
                        self.split = true;
                        self.recover(pts, a, v)?;
                        a = v;
                        continue;
                    }
                    Err(Stop::Constraint) => return None,
                    Ok(crossed) => {
                        self.flip_out(pts, a, b, crossed);
                        b
                    }
                },
            };
            self.fix(a, next);
            a = next;
        }
        Some(())
    }

    /// Records the edge between `a` and `b` as a constraint, on both its sides.
    fn fix(&mut self, a: u32, b: u32) {
        for (r, l) in [(a, b), (b, a)] {
            if let Some((t, k)) = self.find_edge(r, l) {
                self.fixed[t][k] = true;
            }
        }
    }

    /// The triangle at vertex `a` whose angle holds the direction to `b`, walking round `a`.
    fn leave(&self, pts: &[Point], a: u32, b: u32) -> Leave {
        let (pa, pb) = (pts[a as usize], pts[b as usize]);
        let ahead = |v: u32| (pts[v as usize] - pa).dot(&(pb - pa)) > 0.0;
        let mut found = None;
        self.round(a, |t, i| {
            let tri = self.tris[t];
            let (x, y) = (tri[N1[i]], tri[N2[i]]);
            let (ox, oy) = (
                orient(pa, pb, pts[x as usize]),
                orient(pa, pb, pts[y as usize]),
            );
            found = if x == b || y == b {
                Some(Leave::Edge)
            } else if ox == 0.0 && ahead(x) {
                Some(Leave::Through(x))
            } else if oy == 0.0 && ahead(y) {
                Some(Leave::Through(y))
            } else if ox < 0.0 && oy > 0.0 {
                Some(Leave::Cross(t, N1[i]))
            } else {
                None
            };
            found.is_some()
        });
        found.expect("a segment inside the rectangle leaves its start through some triangle")
    }

    /// The edges `(right, left)` that segment `a b` crosses, from edge `k` of triangle `t` at
    /// `a` on; an error when it runs through a vertex or crosses a constraint on the way.
    fn crossings(
        &self,
        pts: &[Point],
        a: u32,
        b: u32,
        t: usize,
        k: usize,
    ) -> Result<Vec<(u32, u32)>, Stop> {
        let (pa, pb) = (pts[a as usize], pts[b as usize]);
        let (mut t, mut k) = (t, k);
        let mut out = Vec::new();
        loop {
            if self.fixed[t][k] {
                return Err(Stop::Constraint);
            }
            let (r, l) = (self.tris[t][k], self.tris[t][N1[k]]);
            out.push((r, l));
            let u = self.nbr[t][k] as usize;
            let m = (0..3)
                .find(|&m| self.nbr[u][m] == t as u32)
                .expect("shared edge");
            let w = self.tris[u][N2[m]];
            if w == b {
                return Ok(out);
            }
            let ow = orient(pa, pb, pts[w as usize]);
            if ow == 0.0 {
                return Err(Stop::Vertex(w));
            }
            // In `u` the edge is l -> r; leave through r -> w when w is left, else w -> l.
            k = if ow > 0.0 { N1[m] } else { N2[m] };
            t = u;
        }
    }

    /// Flips the `crossed` edges away until segment `a b` is an edge (Sloan's method: an edge
    /// whose quadrilateral is not strictly convex waits until its neighbours have moved).
    fn flip_out(&mut self, pts: &[Point], a: u32, b: u32, crossed: Vec<(u32, u32)>) {
        let (pa, pb) = (pts[a as usize], pts[b as usize]);
        let mut queue: std::collections::VecDeque<(u32, u32)> = crossed.into();
        while let Some((r, l)) = queue.pop_front() {
            let (t, k) = self.find_edge(r, l).expect("a crossed edge is an edge");
            let u = self.nbr[t][k] as usize;
            let m = (0..3)
                .find(|&m| self.nbr[u][m] == t as u32)
                .expect("shared edge");
            let (c, d) = (self.tris[t][N2[k]], self.tris[u][N2[m]]);
            let (pc, pd) = (pts[c as usize], pts[d as usize]);
            let convex = orient(pc, pd, pts[r as usize]) * orient(pc, pd, pts[l as usize]) < 0.0;
            if !convex {
                queue.push_back((r, l));
                continue;
            }
            self.flip(t, k);
            if c != a && c != b && d != a && d != b {
                let (oc, od) = (orient(pa, pb, pc), orient(pa, pb, pd));
                if oc * od < 0.0 {
                    queue.push_back(if oc < 0.0 { (c, d) } else { (d, c) });
                }
            }
        }
    }

    /// An edge `k` of a triangle `t` that joins `a` and `b`, in either direction, if there is
    /// one (a walk round `a` comparing vertex ids).
    fn edge_between(&self, a: u32, b: u32) -> Option<(usize, usize)> {
        let (t, i) = self.round(a, |t, i| {
            let tri = self.tris[t];
            tri[N1[i]] == b || tri[N2[i]] == b
        })?;
        Some((t, if self.tris[t][N1[i]] == b { i } else { N2[i] }))
    }

    /// Records edge `k` of triangle `t` as a constraint, on both its sides: what
    /// [`Cdt::fix`] does for its two vertices, without searching for the edge.
    fn fix_edge(&mut self, t: usize, k: usize) {
        self.fixed[t][k] = true;
        let u = self.nbr[t][k];
        if u != OUT {
            let (r, l) = (self.tris[t][k], self.tris[t][N1[k]]);
            let n = self.tris[u as usize];
            let m = (0..3).find(|&m| n[m] == l && n[N1[m]] == r);
            self.fixed[u as usize][m.expect("neighbours share the edge")] = true;
        }
    }

    /// The triangle and local index of the directed edge `r -> l`, if there is one.
    fn find_edge(&self, r: u32, l: u32) -> Option<(usize, usize)> {
        self.round(r, |t, i| self.tris[t][N1[i]] == l)
    }

    /// Visits the triangles round vertex `a` (counter-clockwise from the one recorded at it,
    /// then clockwise when the border stops the walk), each with `a`'s local index, until
    /// `visit` says stop; returns where it stopped.
    fn round(&self, a: u32, mut visit: impl FnMut(usize, usize) -> bool) -> Option<(usize, usize)> {
        let start = self.vtri[a as usize] as usize;
        for ccw in [true, false] {
            let mut t = start;
            for _ in 0..self.tris.len() {
                let i = (0..3)
                    .find(|&i| self.tris[t][i] == a)
                    .expect("the triangle holds a");
                if visit(t, i) {
                    return Some((t, i));
                }
                // Counter-clockwise across edge (a - 1) -> a, clockwise across a -> (a + 1).
                let next = if ccw {
                    self.nbr[t][N2[i]]
                } else {
                    self.nbr[t][i]
                };
                if next == OUT || next as usize == start {
                    break;
                }
                t = next as usize;
            }
        }
        None
    }
}

/// A Morton (Z-order) key of `p` in the rectangle from the origin to `top`, for insertion
/// order.
fn morton(p: Point, top: Point) -> u64 {
    let q = |v: f64, m: f64| ((v / m).clamp(0.0, 1.0) * 65535.0) as u64;
    let spread = |mut x: u64| {
        x = (x | (x << 8)) & 0x00FF_00FF;
        x = (x | (x << 4)) & 0x0F0F_0F0F;
        x = (x | (x << 2)) & 0x3333_3333;
        (x | (x << 1)) & 0x5555_5555
    };
    spread(q(p.x, top.x.max(f64::MIN_POSITIVE))) | spread(q(p.y, top.y.max(f64::MIN_POSITIVE))) << 1
}
