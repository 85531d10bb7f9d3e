//! The input of the free-space triangulation ([`crate::visgraph::mesh`]): the distinct obstacle
//! vertices, crossing points and workspace corners sorted by `(x, y)`, the obstacle edges (cut
//! at their crossings) as constraints between them, and the directed obstacle edges (interior
//! on the left) that tell material triangles from free ones.
//!
//! A crossing point without exact `f64` coordinates is rounded. Its slack (the bound of
//! [`crossing_point`] on its distance from the true point) bounds how far the mesh's material
//! boundary moves near it: the boundary pieces from it run to exact vertices, so they leave
//! the true edges only in thin triangles whose short side joins the true and the rounded
//! point, and a segment can cross such a triangle only through both of the true and rounded
//! edges (blocked in either world) or by passing within the slack of the rounded point.

use scenarios::{Point, World};

/// Where the obstacle rings pass through one vertex.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct RingCorner {
    /// How many ring positions lie at the vertex (`0` for a workspace corner or a crossing
    /// point that is no obstacle vertex; saturates).
    pub rings: u8,
    /// The previous vertex along the (last such) ring.
    pub prev: Point,
    /// The next vertex along it.
    pub next: Point,
}

/// The triangulation input of one world.
#[derive(Debug, Clone)]
pub struct MeshInput {
    /// The distinct vertices sorted by `(x, y)` (obstacle vertices and workspace corners).
    pub points: Vec<Point>,
    /// Undirected constraint edges `[i, j]`, `i < j`, distinct.
    pub constraints: Vec<[usize; 2]>,
    /// Directed obstacle edges `(a, b)`, the obstacle's interior on their left, grouped by `a`
    /// (in ring order within a group).
    pub directed: Vec<(u32, u32)>,
    /// Where each vertex's edges start in `directed`.
    starts: Vec<u32>,
    /// The ring positions at each vertex (none at a crossing point).
    pub corners: Vec<RingCorner>,
    /// True when two obstacle edges cross: each is then cut at the crossing point, a vertex of
    /// its own.
    pub split: bool,
}

/// The proper crossings of the `edges` (vertex pairs into `points`), decided by exact
/// orientation signs, as pairs of edge indices; only the first one found when `first_only`. `ranges[k]` are obstacle `k`'s edges and
/// `boxes[k]` its bounding box: the edges of one obstacle cannot cross (its rings are simple
/// and nested), so only pairs of obstacles whose boxes overlap are compared (a sweep in x over
/// the boxes), and edges sharing a vertex (the same coordinate bits, the vertices the input
/// merges) are skipped.
fn crossings(
    points: &[Point],
    edges: &[(u32, u32)],
    ranges: &[(usize, usize)],
    boxes: &[(Point, Point)],
    first_only: bool,
) -> Vec<(usize, usize)> {
    let mut by_x: Vec<usize> = (0..boxes.len()).collect();
    by_x.sort_unstable_by(|&i, &j| boxes[i].0.x.total_cmp(&boxes[j].0.x));
    let mut active: Vec<usize> = Vec::new();
    let mut found = Vec::new();
    for &i in &by_x {
        let (lo, hi) = boxes[i];
        active.retain(|&j| boxes[j].1.x >= lo.x);
        for &j in &active {
            let (lo2, hi2) = boxes[j];
            if hi.y >= lo2.y && hi2.y >= lo.y {
                let pair = (ranges[i], ranges[j]);
                edges_cross(points, edges, pair, (boxes[i], boxes[j]), &mut found);
                if first_only && !found.is_empty() {
                    return found;
                }
            }
        }
        active.push(i);
    }
    found
}

/// Appends to `found` the pairs `(e, f)` of an edge of `first` and an edge of `second` that
/// cross properly (ranges into `edges`; `boxes` the two obstacles' boxes). An edge can meet
/// the other obstacle only within its box, so each side's edges outside the other's box are
/// left out first: a big obstacle holding many small ones in its holes is then not compared
/// edge by edge with each of them.
fn edges_cross(
    points: &[Point],
    edges: &[(u32, u32)],
    (first, second): ((usize, usize), (usize, usize)),
    (first_box, second_box): ((Point, Point), (Point, Point)),
    found: &mut Vec<(usize, usize)>,
) {
    let p = |v: u32| points[v as usize];
    let same =
        |u: Point, v: Point| u.x.to_bits() == v.x.to_bits() && u.y.to_bits() == v.y.to_bits();
    let within = |(lo, hi): (Point, Point)| {
        move |&e: &usize| {
            let (pa, pb) = (p(edges[e].0), p(edges[e].1));
            pa.x.max(pb.x) >= lo.x
                && pa.x.min(pb.x) <= hi.x
                && pa.y.max(pb.y) >= lo.y
                && pa.y.min(pb.y) <= hi.y
        }
    };
    let near_second: Vec<usize> = (first.0..first.1).filter(within(second_box)).collect();
    if near_second.is_empty() {
        return;
    }
    let near_first: Vec<usize> = (second.0..second.1).filter(within(first_box)).collect();
    for &e in &near_second {
        for &f in &near_first {
            let (pa, pb) = (p(edges[e].0), p(edges[e].1));
            let (pc, pd) = (p(edges[f].0), p(edges[f].1));
            // Edges with disjoint boxes cannot meet.
            let apart = |u: f64, v: f64, w: f64, z: f64| u.max(v) < w.min(z) || w.max(z) < u.min(v);
            if apart(pa.x, pb.x, pc.x, pd.x) || apart(pa.y, pb.y, pc.y, pd.y) {
                continue;
            }
            if same(pa, pc) || same(pa, pd) || same(pb, pc) || same(pb, pd) {
                continue;
            }
            if exact_orient(pa, pb, pc) * exact_orient(pa, pb, pd) < 0.0
                && exact_orient(pc, pd, pa) * exact_orient(pc, pd, pb) < 0.0
            {
                found.push((e, f));
            }
        }
    }
}

/// The point where the segments `a b` and `c d` (crossing properly) meet, with a bound of its
/// distance from the true crossing: `0` when the pair of `f64` coordinates lies exactly on both
/// lines (exact orientation signs), as an axis-parallel segment's constant coordinate makes it
/// for the crossings of axis-parallel edges (warehouse shelves, grid maps). Otherwise the
/// rounded intersection and `2 (d1 + d2) / sin(angle)` (`d1`, `d2` its distances from the two
/// lines, the angle between them), padded. `None` when that point is not finite or lies
/// outside either segment's box.
fn crossing_point(a: Point, b: Point, c: Point, d: Point) -> Option<(Point, f64)> {
    let (r, s) = (b - a, d - c);
    let x = if r.x == 0.0 && s.y == 0.0 {
        Point::new(a.x, c.y)
    } else if r.y == 0.0 && s.x == 0.0 {
        Point::new(c.x, a.y)
    } else if r.x == 0.0 {
        Point::new(a.x, c.y + (a.x - c.x) * s.y / s.x)
    } else if r.y == 0.0 {
        Point::new(c.x + (a.y - c.y) * s.x / s.y, a.y)
    } else if s.x == 0.0 {
        Point::new(c.x, a.y + (c.x - a.x) * r.y / r.x)
    } else if s.y == 0.0 {
        Point::new(a.x + (c.y - a.y) * r.x / r.y, c.y)
    } else {
        a + r * ((c - a).perp(&s) / r.perp(&s))
    };
    let in_box = |p: Point, q: Point| {
        x.x >= p.x.min(q.x) && x.x <= p.x.max(q.x) && x.y >= p.y.min(q.y) && x.y <= p.y.max(q.y)
    };
    if !(x.x.is_finite() && x.y.is_finite() && in_box(a, b) && in_box(c, d)) {
        return None;
    }
    let (o1, o2) = (exact_orient(a, b, x), exact_orient(c, d, x));
    if o1 == 0.0 && o2 == 0.0 {
        return Some((x, 0.0));
    }
    let (lr, ls) = (r.norm(), s.norm());
    let sin = (r.perp(&s) / (lr * ls)).abs();
    let off = o1.abs() / lr + o2.abs() / ls;
    let slack = 2.0 * off / sin * (1.0 + 1e-6) + 4.0 * f64::EPSILON * x.x.abs().max(x.y.abs());
    slack.is_finite().then_some((x, slack))
}

/// False when an obstacle vertex other than an edge's own ends lies within twice the slack of
/// one of the `cut` edges (edge index, slack of a rounded crossing on it; sorted and deduplicated
/// here): the rounded pieces of the edge could then pass on its other side. `vertices` are the
/// vertex occurrences, `ranges[k]` obstacle `k`'s (and its edges') and `boxes[k]` its box.
fn edges_clear(
    vertices: &[Point],
    edges: &[(u32, u32)],
    ranges: &[(usize, usize)],
    boxes: &[(Point, Point)],
    cut: &mut Vec<(usize, f64)>,
) -> bool {
    cut.sort_unstable_by(|a, b| a.0.cmp(&b.0).then(b.1.total_cmp(&a.1)));
    cut.dedup_by_key(|c| c.0);
    cut.iter().all(|&(e, slack)| {
        let (a, b) = (vertices[edges[e].0 as usize], vertices[edges[e].1 as usize]);
        let reach = 2.0 * slack;
        let lo = Point::new(a.x.min(b.x) - reach, a.y.min(b.y) - reach);
        let hi = Point::new(a.x.max(b.x) + reach, a.y.max(b.y) + reach);
        let outside = |p: Point, q: Point| p.x > hi.x || q.x < lo.x || p.y > hi.y || q.y < lo.y;
        let len = (b - a).norm();
        (boxes.iter().zip(ranges)).all(|(&(blo, bhi), &(from, to))| {
            outside(blo, bhi)
                || vertices[from..to].iter().all(|&v| {
                    v == a || v == b || outside(v, v) || exact_orient(a, b, v).abs() / len > reach
                })
        })
    })
}

/// True when no point of `points` (sorted by `(x, y)`) other than `x` itself lies within
/// `radius` of `x`.
fn alone(points: &[Point], x: Point, radius: f64) -> bool {
    let from = points.partition_point(|p| p.x < x.x - radius);
    points[from..]
        .iter()
        .take_while(|p| p.x <= x.x + radius)
        .all(|&p| p == x || (p - x).norm() >= radius)
}

/// How far, in slacks of a rounded crossing point ([`crossing_point`]), every other vertex
/// must be from it: 16 over the expansion's margin ([`crate::visgraph::tea::MARGIN`]).
const ROUNDED_REACH: f64 = 16.0 / crate::visgraph::tea::MARGIN;

/// The exact sign of `orient(a, b, c)` (adaptive arithmetic).
fn exact_orient(a: Point, b: Point, c: Point) -> f64 {
    let q = |p: Point| robust::Coord { x: p.x, y: p.y };
    robust::orient2d(q(a), q(b), q(c))
}

/// `pairs` grouped by their first element (a counting sort, stable): the group of `a` is
/// `grouped[starts[a]..starts[a + 1]]`. Contract: every first element is below `n`.
fn group_by_first(
    n: usize,
    pairs: impl Iterator<Item = (u32, u32)> + Clone,
) -> (Vec<u32>, Vec<(u32, u32)>) {
    let mut starts = vec![0u32; n + 1];
    for (a, _) in pairs.clone() {
        starts[a as usize + 1] += 1;
    }
    for k in 0..n {
        starts[k + 1] += starts[k];
    }
    let mut next = starts[..n].to_vec();
    let mut grouped = vec![(0, 0); starts[n] as usize];
    for (a, b) in pairs {
        let slot = &mut next[a as usize];
        grouped[*slot as usize] = (a, b);
        *slot += 1;
    }
    (starts, grouped)
}

/// The index of `p` in `points`, which are sorted by `(x, y)` (`f64::total_cmp`), if it is
/// there.
pub fn index_of(points: &[Point], p: Point) -> Option<u32> {
    points
        .binary_search_by(|q| q.x.total_cmp(&p.x).then(q.y.total_cmp(&p.y)))
        .ok()
        .map(|k| k as u32)
}

/// `f64::total_cmp` as an unsigned integer key.
fn key(v: f64) -> u64 {
    let bits = v.to_bits() as i64;
    ((bits ^ (((bits >> 63) as u64) >> 1) as i64) as u64) ^ (1 << 63)
}

impl MeshInput {
    /// The input of `world`, or `None` when an obstacle vertex lies outside the workspace, or
    /// two obstacle edges cross (decided exactly) and `cut` is false. With `cut`, each
    /// crossing edge is cut at its crossing points ([`crossing_point`]: exact where a pair of
    /// `f64` coordinates is, else rounded, and then `None` when another vertex lies near one).
    pub fn new(world: &World, cut: bool) -> Option<MeshInput> {
        let (w, h) = (world.width(), world.height());
        let mut occ: Vec<Point> = Vec::new();
        let mut rings: Vec<(usize, usize)> = Vec::new();
        // Each obstacle's occurrences are `occ[ranges[k].0..ranges[k].1]`, and its edges have
        // the same indices.
        let mut ranges: Vec<(usize, usize)> = Vec::new();
        for ob in world.obstacles() {
            let first = occ.len();
            for ring in ob.rings() {
                rings.push((occ.len(), ring.len()));
                occ.extend_from_slice(ring);
            }
            ranges.push((first, occ.len()));
        }
        if !occ.iter().all(|&p| world.in_workspace(p)) {
            return None;
        }
        // Crossings are found on the vertex occurrences, before merging them, so a world the
        // mesh cannot describe costs no sort. Each becomes a vertex occurrence after the
        // rings' and cuts both its edges (edge `e` starts at occurrence `e`).
        let occ_edges: Vec<(u32, u32)> = (rings.iter())
            .flat_map(|&(start, len)| {
                (0..len).map(move |k| ((start + k) as u32, (start + (k + 1) % len) as u32))
            })
            .collect();
        let crossed = crossings(&occ, &occ_edges, &ranges, world.boxes(), !cut);
        if !cut && !crossed.is_empty() {
            return None;
        }
        let mut cuts: Vec<(u32, u32)> = Vec::with_capacity(2 * crossed.len());
        // Rounded crossings: (occurrence, slack), and (edge, slack) for both their edges.
        let mut rounded: Vec<(usize, f64)> = Vec::new();
        let mut rounded_edges: Vec<(usize, f64)> = Vec::new();
        let vertices = occ.len();
        for &(e, f) in &crossed {
            let ((a, b), (c, d)) = (occ_edges[e], occ_edges[f]);
            let at = |v: u32| occ[v as usize];
            let (x, slack) = crossing_point(at(a), at(b), at(c), at(d))?;
            if slack > 0.0 {
                rounded.push((occ.len(), slack));
                rounded_edges.extend([(e, slack), (f, slack)]);
            }
            cuts.extend([(e as u32, occ.len() as u32), (f as u32, occ.len() as u32)]);
            occ.push(x);
        }
        let clear = |cut: &mut Vec<(usize, f64)>| {
            edges_clear(&occ[..vertices], &occ_edges, &ranges, world.boxes(), cut)
        };
        if !rounded_edges.is_empty() && !clear(&mut rounded_edges) {
            return None;
        }
        cuts.sort_unstable();
        occ.extend([(0.0, 0.0), (w, 0.0), (w, h), (0.0, h)].map(|(x, y)| Point::new(x, y)));
        let mut order: Vec<(u64, u64, u32)> = occ
            .iter()
            .enumerate()
            .map(|(k, p)| (key(p.x), key(p.y), k as u32))
            .collect();
        order.sort_unstable();
        let mut id = vec![0u32; occ.len()];
        let mut points: Vec<Point> = Vec::with_capacity(occ.len());
        for (k, &(kx, ky, o)) in order.iter().enumerate() {
            if k == 0 || (kx, ky) != (order[k - 1].0, order[k - 1].1) {
                points.push(occ[o as usize]);
            }
            id[o as usize] = points.len() as u32 - 1;
        }
        // A rounded crossing point moves the mesh's material boundary by up to its slack. Seen
        // from any other vertex that is far below the expansion's angular margin when no
        // vertex lies within `ROUNDED_REACH` slacks of it; a sight line that passes within the
        // slack of it then lies within the margin of the cone boundary through it, and the
        // expansion checks it exactly.
        // No obstacle vertex may coincide with one either.
        let mut is_vertex = vec![false; points.len()];
        for &v in &id[..vertices] {
            is_vertex[v as usize] = true;
        }
        let far = |&(o, slack): &(usize, f64)| {
            !is_vertex[id[o] as usize] && alone(&points, occ[o], ROUNDED_REACH * slack)
        };
        if !rounded.iter().all(far) {
            return None;
        }
        let mut edges = Vec::with_capacity(occ.len() + cuts.len());
        let mut corners = vec![RingCorner::default(); points.len()];
        let mut on_edge = Vec::new();
        for &(start, len) in &rings {
            for k in 0..len {
                let (a, b) = (start + k, start + (k + 1) % len);
                let c = &mut corners[id[a] as usize];
                c.rings = c.rings.saturating_add(1);
                c.prev = occ[start + (k + len - 1) % len];
                c.next = occ[b];
                // The edge's pieces between its crossings, in order from `a` to `b`.
                let from = cuts.partition_point(|&(e, _)| (e as usize) < a);
                let to = cuts.partition_point(|&(e, _)| (e as usize) <= a);
                on_edge.clear();
                on_edge.extend(cuts[from..to].iter().map(|&(_, o)| o));
                // Along the edge's dominant axis, in which its points are strictly monotone.
                let dir = occ[b] - occ[a];
                let along = |o: &u32| {
                    let q = occ[*o as usize];
                    if dir.x.abs() >= dir.y.abs() {
                        q.x * dir.x.signum()
                    } else {
                        q.y * dir.y.signum()
                    }
                };
                on_edge.sort_unstable_by(|u, v| along(u).total_cmp(&along(v)));
                let mut last = id[a];
                for &o in on_edge.iter().chain([b as u32].iter()) {
                    if id[o as usize] != last {
                        edges.push((last, id[o as usize]));
                        last = id[o as usize];
                    }
                }
            }
        }
        let (starts, directed) = group_by_first(points.len(), edges.iter().copied());
        // Sorted by `(i, j)`: grouped by `i`, each (short) group sorted by `j`.
        let undirected = edges.iter().map(|&(a, b)| (a.min(b), a.max(b)));
        let (firsts, mut lower) = group_by_first(points.len(), undirected);
        let mut constraints: Vec<[usize; 2]> = Vec::with_capacity(lower.len());
        for w in firsts.windows(2) {
            let group = &mut lower[w[0] as usize..w[1] as usize];
            group.sort_unstable();
            constraints.extend(group.iter().map(|&(i, j)| [i as usize, j as usize]));
        }
        constraints.dedup();
        Some(MeshInput {
            points,
            constraints,
            directed,
            starts,
            corners,
            split: !crossed.is_empty(),
        })
    }

    /// True when `a -> b` is an obstacle edge (its obstacle's interior on the left).
    pub fn is_obstacle_edge(&self, a: u32, b: u32) -> bool {
        let a = a as usize;
        self.directed[self.starts[a] as usize..self.starts[a + 1] as usize]
            .iter()
            .any(|&(_, x)| x == b)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use scenarios::Obstacle;

    #[test]
    fn key_orders_like_total_cmp() {
        let vals = [-3.5, -0.0, 0.0, 1e-300, 2.0, 1e300, -1e-300];
        for a in vals {
            for b in vals {
                assert_eq!(key(a).cmp(&key(b)), a.total_cmp(&b), "{a} {b}");
            }
        }
    }

    #[test]
    fn constraints_are_the_sorted_distinct_edges_and_directed_edges_grouped() {
        use scenarios::generators::{Family, GenParams, generate};
        for fam in Family::ALL {
            let mut p = GenParams::new(fam, 30, 3);
            p.queries = 0;
            let Ok(sc) = generate(&p) else { continue };
            let Some(input) = MeshInput::new(&sc.world, false) else {
                continue;
            };
            let mut want: Vec<[usize; 2]> = input
                .directed
                .iter()
                .map(|&(a, b)| [a.min(b) as usize, a.max(b) as usize])
                .collect();
            want.sort_unstable();
            want.dedup();
            assert_eq!(input.constraints, want, "{}", sc.id);
            for (k, w) in input.starts.windows(2).enumerate() {
                let group = &input.directed[w[0] as usize..w[1] as usize];
                assert!(group.iter().all(|&(a, _)| a as usize == k), "{}", sc.id);
            }
            assert_eq!(
                input.starts.last().map(|&s| s as usize),
                Some(input.directed.len())
            );
        }
    }

    #[test]
    fn shared_vertices_are_merged_and_edges_directed() {
        let world = World::new(
            10.0,
            10.0,
            1.0,
            vec![
                Obstacle::rectangle(2., 2., 5., 5.).unwrap(),
                Obstacle::rectangle(5., 5., 8., 8.).unwrap(),
            ],
        )
        .unwrap();
        let input = MeshInput::new(&world, false).unwrap();
        assert_eq!(input.points.len(), 7 + 4);
        assert!(
            input
                .points
                .windows(2)
                .all(|w| (w[0].x, w[0].y) < (w[1].x, w[1].y))
        );
        assert_eq!(input.constraints.len(), 8);
        let at = |x, y| {
            input
                .points
                .iter()
                .position(|&p| p == Point::new(x, y))
                .unwrap() as u32
        };
        assert!(input.is_obstacle_edge(at(2., 2.), at(5., 2.)));
        assert!(!input.is_obstacle_edge(at(5., 2.), at(2., 2.)));
    }

    /// A frame (a square with a square hole) holding small squares in its hole: those inside
    /// it, touching the hole's side along an edge or at a corner, give a mesh; one crossing the
    /// hole's side does not, whether the edges it crosses lie near the frame's box's border or
    /// not.
    #[test]
    fn obstacles_in_a_hole_cross_only_where_they_cross_its_side() {
        let frame = Obstacle::with_holes(
            vec![
                Point::new(1., 1.),
                Point::new(19., 1.),
                Point::new(19., 19.),
                Point::new(1., 19.),
            ],
            vec![vec![
                Point::new(4., 4.),
                Point::new(16., 4.),
                Point::new(16., 16.),
                Point::new(4., 16.),
            ]],
        )
        .unwrap();
        let meshes = |inner: Vec<Obstacle>| {
            let mut obstacles = vec![frame.clone()];
            obstacles.extend(inner);
            MeshInput::new(&World::new(20.0, 20.0, 1.0, obstacles).unwrap(), false).is_some()
        };
        let square = |x: f64, y: f64| Obstacle::rectangle(x, y, x + 2., y + 2.).unwrap();
        assert!(meshes(vec![square(6., 6.), square(10., 10.)]));
        assert!(meshes(vec![square(4., 6.), square(14., 14.)]));
        assert!(!meshes(vec![square(6., 6.), square(15., 8.)]));
        assert!(!meshes(vec![square(3., 8.)]));
    }

    #[test]
    fn crossing_points_are_exact_or_rounded_with_their_slack() {
        let p = Point::new;
        let (x, slack) = crossing_point(p(2., 4.), p(6., 4.), p(5., 1.), p(5., 9.)).unwrap();
        assert_eq!((x, slack), (p(5., 4.), 0.0));
        let (x, slack) = crossing_point(p(5., 1.), p(8., 5.), p(6., 0.), p(6., 6.)).unwrap();
        assert_eq!(x.x, 6.0);
        assert!(slack > 0.0 && slack < 1e-13, "{slack}");
        assert!((x.y - 7.0 / 3.0).abs() <= slack);
        let (_, slack) = crossing_point(p(0., 0.), p(3., 1.), p(0., 1.), p(7., 0.)).unwrap();
        assert!(slack > 0.0 && slack < 1e-13, "{slack}");
        let pts = [p(0., 0.), p(1., 1.), p(1., 1.5), p(3., 0.)];
        assert!(alone(&pts, p(1., 1.), 0.4));
        assert!(!alone(&pts, p(1., 1.), 0.6));
    }
}
