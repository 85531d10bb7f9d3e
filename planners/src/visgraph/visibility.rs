//! The segment-in-free-space predicate of the polygon world, and the boundary rays at a point.
//!
//! A segment `p q` is free iff (a) no point of it lies in an obstacle's open interior, (b) it
//! stays in the closed workspace, and (c) at no point does material (the obstacles' interiors
//! plus the outside of the workspace) lie locally on both open sides of it (docs/design.md: no
//! zero-width gaps). The outside of the workspace is modelled as four half-plane "obstacles"
//! (one long edge per side), so (b) and the border part of (c) need no special case.
//!
//! Method: every candidate edge from the [`EdgeGrid`] is classified with `orient` sign tests. A
//! proper crossing blocks at once. Otherwise all contacts lie at an edge vertex on the segment
//! or a segment end on an edge; the segment's open pieces between contacts then meet no
//! boundary, so each is wholly free or wholly inside, and deciding the rules of
//! [`crate::visgraph::sectors`] at every contact point decides the segment (`p` itself must be free).
//!
//! The passage rule's verdicts at contact points inside axis-parallel segments are remembered
//! ([`crate::visgraph::passage`]: they depend on the point and the direction only), so on rows
//! of collinear edges, where node pairs pass the same vertices again and again, each point is
//! analysed once per direction; a bitangent check whose inside contacts are all remembered
//! needs no contact records at all. The memo runs only while the pairwise graph is built
//! ([`Visibility::record_passages`]); queries check segments as they would without it.

use scenarios::math::{orient, segments_cross_properly};
use scenarios::{Point, World};

use crate::visgraph::contacts::{classify, contacts_allow, push_rays, record_contacts, within_box};
use crate::visgraph::edge_grid::{Edge, EdgeGrid};
use crate::visgraph::passage::{PassageMemo, axis_class, in_range};
use crate::visgraph::sectors::Ray;

/// The verdict on one segment.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Sight {
    /// The segment is free.
    Free,
    /// It crosses this edge (an index into [`EdgeGrid::edges`]) properly.
    Crossed(u32),
    /// It is blocked at a contact point (enters material there, or passes a zero-width gap).
    Touched,
}

/// Segment checks and point queries over one world's edges, with reusable buffers.
#[derive(Debug, Clone)]
pub struct Visibility {
    grid: EdgeGrid,
    marks: Vec<u32>,
    stamp: u32,
    contacts: Vec<(Point, Ray)>,
    collinear: Vec<Edge>,
    rays: Vec<Ray>,
    order: Vec<(u64, u64, u64)>,
    touched: Vec<u32>,
    /// Whether every edge coordinate is in the passage memo's range
    /// ([`crate::visgraph::passage::in_range`]), found on the first axis-parallel check that
    /// needs it (most worlds without such checks never pay for the scan).
    memo_ok: Option<bool>,
    passage: PassageMemo,
}

impl Visibility {
    /// Indexes the edges of every obstacle of `world` plus the four border half-planes.
    pub fn new(world: &World) -> Self {
        let (w, h) = (world.width(), world.height());
        let mut edges = Vec::new();
        for (k, ob) in world.obstacles().iter().enumerate() {
            edges.extend(ob.edges().map(|(a, b)| Edge {
                a,
                b,
                obstacle: k as u32,
            }));
        }
        let n = world.obstacles().len() as u32;
        let m = w.max(h);
        let p = Point::new;
        let border = [
            (p(w + m, 0.0), p(-m, 0.0)),
            (p(w, h + m), p(w, -m)),
            (p(-m, h), p(w + m, h)),
            (p(0.0, -m), p(0.0, h + m)),
        ];
        for (k, (a, b)) in border.into_iter().enumerate() {
            edges.push(Edge {
                a,
                b,
                obstacle: n + k as u32,
            });
        }
        let grid = EdgeGrid::new(edges, w, h);
        Visibility {
            memo_ok: None,
            passage: PassageMemo::new(grid.len()),
            marks: vec![0; grid.len()],
            grid,
            stamp: 0,
            contacts: Vec::new(),
            collinear: Vec::new(),
            rays: Vec::new(),
            order: Vec::new(),
            touched: Vec::new(),
        }
    }

    /// True when the passage memo is in use (recording, see [`Visibility::record_passages`])
    /// and exact for this world: every edge coordinate (the four border edges included) is in
    /// its range.
    fn memo_allowed(&mut self) -> bool {
        if !self.passage.recording() {
            return false;
        }
        let edges = self.grid.edges();
        *self.memo_ok.get_or_insert_with(|| {
            (edges.iter()).all(|e| [e.a.x, e.a.y, e.b.x, e.b.y].into_iter().all(in_range))
        })
    }

    /// Starts (`true`) or stops the passage memo ([`crate::visgraph::passage`]): while it
    /// runs, verdicts are recorded and remembered ones used. The pairwise graph build runs it;
    /// queries do not, so their work and heap are what they were without it.
    pub fn record_passages(&mut self, on: bool) {
        self.passage.record(on);
    }

    /// The edge index (obstacle edges then the four border edges).
    pub fn grid(&self) -> &EdgeGrid {
        &self.grid
    }

    fn next_stamp(&mut self) -> u32 {
        self.stamp = self.stamp.wrapping_add(1);
        if self.stamp == 0 {
            self.marks.fill(0);
            self.stamp = 1;
        }
        self.stamp
    }

    /// True when the segment `p q` is free. Contract: `p` and `q` are free points (in the
    /// closed workspace and in no obstacle's interior); a degenerate segment (`p == q`) is free.
    pub fn segment_is_free(&mut self, p: Point, q: Point) -> bool {
        self.check(p, q) == Sight::Free
    }

    /// True when the segment `p q` crosses edge `id` properly (then it is blocked, whatever
    /// else it meets): the cheap first test against a cached blocker.
    pub fn crosses(&self, id: u32, p: Point, q: Point) -> bool {
        let e = &self.grid.edges()[id as usize];
        segments_cross_properly(p, q, e.a, e.b)
    }

    /// Decides the segment `p q` (same contract as [`Visibility::segment_is_free`]), naming the
    /// edge it crosses properly when that is why it is blocked.
    pub fn check(&mut self, p: Point, q: Point) -> Sight {
        if p == q {
            return Sight::Free;
        }
        let mut crossed = u32::MAX;
        let stamp = self.next_stamp();
        let Visibility {
            grid,
            marks,
            contacts,
            collinear,
            ..
        } = self;
        contacts.clear();
        collinear.clear();
        let edges = grid.edges();
        let clear = grid.along_segment(p, q, |ids| {
            for &id in ids {
                let slot = &mut marks[id as usize];
                if *slot == stamp {
                    continue;
                }
                *slot = stamp;
                if !classify(&edges[id as usize], p, q, contacts, collinear) {
                    crossed = id;
                    return false;
                }
            }
            true
        });
        if !clear {
            Sight::Crossed(crossed)
        } else {
            self.contacts_verdict(p, q)
        }
    }

    /// The verdict of the contact rules on the contacts recorded for `p q`.
    fn contacts_verdict(&mut self, p: Point, q: Point) -> Sight {
        let class = axis_class(p, q).filter(|_| self.memo_allowed());
        let Visibility {
            contacts,
            collinear,
            rays,
            order,
            passage,
            ..
        } = self;
        let memo = class.map(|c| (passage, c));
        if contacts_allow(contacts, collinear, rays, order, (p, q), memo) {
            Sight::Free
        } else {
            Sight::Touched
        }
    }

    /// The verdict of [`Visibility::check`] on `p q`, faster when an end is a graph node and
    /// the segment is bitangent there (`p_node`, `q_node`): the departure rule can never block
    /// at such an end (all material there lies in a sector narrower than pi that the direction
    /// does not enter), so when every contact lies at such an end the segment is free unless an
    /// edge crosses it properly, and the contacts need no sorting or ray analysis. Any other
    /// contact (an edge vertex inside the segment, or an end that is not a node on an edge)
    /// gets the contact rules of [`Visibility::check`]. The walk keeps every edge that meets
    /// the segment, and only then are their contacts recorded as that check's walk records
    /// them (same edges, same order, same `orient` values), so the rules run without a second
    /// walk.
    pub fn check_tangent(&mut self, p: Point, q: Point, p_node: bool, q_node: bool) -> Sight {
        if p == q {
            return Sight::Free;
        }
        let stamp = self.next_stamp();
        let mut crossed = u32::MAX;
        let mut unsure = false;
        let Visibility {
            grid,
            marks,
            touched,
            ..
        } = self;
        touched.clear();
        let edges = grid.edges();
        let clear = grid.along_segment(p, q, |ids| {
            for &id in ids {
                let slot = &mut marks[id as usize];
                if *slot == stamp {
                    continue;
                }
                *slot = stamp;
                match touch(&edges[id as usize], p, q, p_node, q_node) {
                    Touch::Apart => {}
                    Touch::Crosses => {
                        crossed = id;
                        return false;
                    }
                    Touch::Contact(at_nodes) => {
                        touched.push(id);
                        unsure |= !at_nodes;
                    }
                }
            }
            true
        });
        if !clear {
            Sight::Crossed(crossed)
        } else if unsure {
            if let Some(sight) = self.remembered_verdict(p, q, p_node && q_node) {
                return sight;
            }
            let Visibility {
                grid,
                touched,
                contacts,
                collinear,
                ..
            } = self;
            contacts.clear();
            collinear.clear();
            for &id in touched.iter() {
                let e = &grid.edges()[id as usize];
                let o = [
                    orient(p, q, e.a),
                    orient(p, q, e.b),
                    orient(e.a, e.b, p),
                    orient(e.a, e.b, q),
                ];
                record_contacts(e, p, q, o, contacts, collinear);
            }
            self.contacts_verdict(p, q)
        } else {
            Sight::Free
        }
    }

    /// The verdict of the contact rules on the edges in `touched` without recording their
    /// contacts, when the passage memo decides it: `p q` is axis-parallel with coordinates in
    /// the memo's range, both ends are bitangent node ends (`node_ends`; the departure rule
    /// never blocks there, see [`Visibility::check_tangent`]), and the memo holds the verdict
    /// at every contact point inside the segment (the edge vertices on it other than the
    /// ends, found with [`record_contacts`]' tests). `Touched` as soon as one of them blocks,
    /// `Free` when none does, `None` when the memo cannot tell.
    fn remembered_verdict(&mut self, p: Point, q: Point, node_ends: bool) -> Option<Sight> {
        if !node_ends {
            return None;
        }
        let class = axis_class(p, q).filter(|_| self.memo_allowed())?;
        let edges = self.grid.edges();
        for &id in &self.touched {
            let e = &edges[id as usize];
            for (end, v) in [e.a, e.b].into_iter().enumerate() {
                let inside = orient(p, q, v) == 0.0 && within_box(v, p, q) && v != p && v != q;
                if inside && self.passage.get_end(id, end, v, class)? {
                    return Some(Sight::Touched);
                }
            }
        }
        Some(Sight::Free)
    }

    /// Appends to `out` the boundary rays of every edge (and border) through `x`, sorted by
    /// obstacle.
    pub fn rays_at(&mut self, x: Point, out: &mut Vec<Ray>) {
        out.clear();
        let stamp = self.next_stamp();
        let Visibility { grid, marks, .. } = self;
        let edges = grid.edges();
        grid.near_point(x, |ids| {
            for &id in ids {
                let slot = &mut marks[id as usize];
                if *slot != stamp {
                    *slot = stamp;
                    push_rays(&edges[id as usize], x, out);
                }
            }
        });
        out.sort_by_key(|r| r.obstacle);
    }
}

/// How an edge meets a segment, for [`Visibility::check_tangent`].
enum Touch {
    /// It misses the segment, wholly on one side of the other's line.
    Apart,
    /// A proper crossing.
    Crosses,
    /// Some contact (or a rounding-level near miss) to record, and whether every contact lies
    /// at a node end (where the departure rule cannot block).
    Contact(bool),
}

/// Classifies edge `e` against `p q` with the `orient` values [`classify`] uses.
#[inline]
fn touch(e: &Edge, p: Point, q: Point, p_node: bool, q_node: bool) -> Touch {
    let (oa, ob) = (orient(p, q, e.a), orient(p, q, e.b));
    // A positive product means both signs are strict and equal (the common miss, one branch).
    if oa * ob > 0.0 {
        return Touch::Apart;
    }
    if (oa > 0.0 && ob > 0.0) || (oa < 0.0 && ob < 0.0) {
        return Touch::Apart;
    }
    let (op, oq) = (orient(e.a, e.b, p), orient(e.a, e.b, q));
    if (op > 0.0 && oq > 0.0) || (op < 0.0 && oq < 0.0) {
        return Touch::Apart;
    }
    if oa * ob < 0.0 && op * oq < 0.0 {
        return Touch::Crosses;
    }
    // Some contact exists (or a rounding-level near miss): harmless only at a node end.
    let at_node = |x: Point| (p_node && x == p) || (q_node && x == q);
    let vertex_ok = |x: Point, o: f64| o != 0.0 || !within_box(x, p, q) || at_node(x);
    let end_ok = |x: Point, o: f64| o != 0.0 || !within_box(x, e.a, e.b) || at_node(x);
    let at_nodes = vertex_ok(e.a, oa) && vertex_ok(e.b, ob) && end_ok(p, op) && end_ok(q, oq);
    Touch::Contact(at_nodes)
}

#[cfg(test)]
mod tests {
    use super::*;
    use scenarios::Obstacle;

    fn vis(obstacles: Vec<Obstacle>) -> Visibility {
        Visibility::new(&World::new(10.0, 10.0, 1.0, obstacles).unwrap())
    }

    #[test]
    fn crossing_an_obstacle_names_the_edge() {
        let mut v = vis(vec![Obstacle::rectangle(4., 4., 6., 6.).unwrap()]);
        let (p, q) = (Point::new(0., 5.), Point::new(10., 5.));
        let Sight::Crossed(e) = v.check(p, q) else {
            panic!("expected a crossing");
        };
        assert!(v.crosses(e, p, q));
        assert!(v.segment_is_free(Point::new(0., 6.), Point::new(10., 6.)));
        assert!(v.segment_is_free(Point::new(4., 4.), Point::new(6., 4.)));
        assert!(!v.segment_is_free(Point::new(4., 4.), Point::new(6., 6.)));
    }

    #[test]
    fn border_contacts_seal() {
        let mut v = vis(vec![Obstacle::rectangle(4., 8., 6., 10.).unwrap()]);
        assert_eq!(
            v.check(Point::new(0., 10.), Point::new(10., 10.)),
            Sight::Touched
        );
        assert!(v.segment_is_free(Point::new(0., 0.), Point::new(10., 0.)));
        let mut v = vis(vec![
            Obstacle::new(vec![
                Point::new(5., 10.),
                Point::new(4., 8.),
                Point::new(6., 8.),
            ])
            .unwrap(),
        ]);
        assert_eq!(
            v.check(Point::new(0., 10.), Point::new(10., 10.)),
            Sight::Touched
        );
        assert!(v.segment_is_free(Point::new(0., 10.), Point::new(5., 10.)));
    }

    #[test]
    fn rays_at_a_shared_corner() {
        let mut v = vis(vec![
            Obstacle::rectangle(2., 2., 5., 5.).unwrap(),
            Obstacle::rectangle(5., 5., 8., 8.).unwrap(),
        ]);
        let mut rays = Vec::new();
        v.rays_at(Point::new(5., 5.), &mut rays);
        assert_eq!(rays.len(), 4);
        assert!(rays.windows(2).all(|w| w[0].obstacle <= w[1].obstacle));
        assert!(!v.segment_is_free(Point::new(3., 7.), Point::new(7., 3.)));
    }

    /// The contact rules as a plain loop (every recorded contact, a stable sort, every collinear
    /// edge at every contact point): the oracle of the buffered, sorted-key version.
    fn plain_contacts_allow(
        mut contacts: Vec<(Point, Ray)>,
        collinear: &[Edge],
        p: Point,
        q: Point,
    ) -> bool {
        use crate::visgraph::contacts::for_rays;
        use crate::visgraph::sectors::{blocks_departure, blocks_passage};
        contacts.sort_by(|(x, r), (y, s)| {
            x.x.total_cmp(&y.x)
                .then(x.y.total_cmp(&y.y))
                .then(r.obstacle.cmp(&s.obstacle))
        });
        let d = q - p;
        contacts.chunk_by(|a, b| a.0 == b.0).all(|group| {
            let x = group[0].0;
            let mut rays: Vec<Ray> = group.iter().map(|(_, r)| *r).collect();
            if !collinear.is_empty() {
                for e in collinear {
                    for_rays(e, x, |r| rays.push(r));
                }
                rays.sort_by_key(|r| r.obstacle);
            }
            let blocked = if x == p {
                blocks_departure(&rays, d)
            } else if x == q {
                blocks_departure(&rays, -d)
            } else {
                blocks_passage(&rays, d)
            };
            !blocked
        })
    }

    /// The segment predicate without the grid: every edge classified, then the plain rules.
    fn plain_free(v: &Visibility, p: Point, q: Point) -> bool {
        let (mut contacts, mut collinear) = (Vec::new(), Vec::new());
        p == q
            || (v
                .grid()
                .edges()
                .iter()
                .all(|e| classify(e, p, q, &mut contacts, &mut collinear))
                && plain_contacts_allow(contacts, &collinear, p, q))
    }

    /// Seeded worlds of overlapping integer rectangles and triangles, some past the border.
    fn overlapping_world(seed: u64) -> World {
        let mut st = seed;
        let mut r = |n: u64| {
            st = st
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((st >> 33) % n) as f64
        };
        let mut obstacles = Vec::new();
        for _ in 0..3 + r(8) as usize {
            let (x, y) = (r(13) - 1.0, r(13) - 1.0);
            let ob = if r(3) == 0.0 {
                let v = vec![
                    Point::new(x, y),
                    Point::new(r(13), r(13)),
                    Point::new(r(13), y),
                ];
                Obstacle::new(v).ok()
            } else {
                Obstacle::rectangle(x, y, x + 1.0 + r(6), y + 1.0 + r(6)).ok()
            };
            obstacles.extend(ob);
        }
        World::new(12.0, 12.0, 1.0, obstacles).unwrap()
    }

    /// Shelf blocks of four 6 x 2 rectangles overlapping by 1, `cols` x `rows` of them, a wall
    /// overlapping the middle column, and a block touching the border: rows of collinear
    /// edges and T-junctions, where the passage memo is hit.
    fn shelf_world(cols: usize, rows: usize) -> World {
        let mut obstacles = Vec::new();
        for row in 0..rows {
            for col in 0..cols {
                let (x0, y0) = (2.0 + 25.0 * col as f64, 1.0 + 5.0 * row as f64);
                for k in 0..4 {
                    let x = x0 + 5.0 * k as f64;
                    obstacles.push(Obstacle::rectangle(x, y0, x + 6.0, y0 + 2.0).unwrap());
                }
            }
        }
        let (w, h) = (25.0 * cols as f64 + 4.0, 5.0 * rows as f64 + 2.0);
        let mid = 2.0 + 25.0 * (cols / 2) as f64 + 7.0;
        obstacles.push(Obstacle::rectangle(mid, 2.0, mid + 2.0, h - 3.0).unwrap());
        obstacles.push(Obstacle::rectangle(w - 2.0, h - 2.0, w + 1.0, h).unwrap());
        World::new(w, h, 1.0, obstacles).unwrap()
    }

    #[test]
    fn checks_equal_the_plain_predicate_on_shelf_rows() {
        use crate::visgraph::node::convex_nodes;
        let world = shelf_world(3, 4);
        let mut v = Visibility::new(&world);
        assert!(!v.memo_allowed(), "the memo runs only while recording");
        v.record_passages(true);
        assert!(v.memo_allowed());
        let nodes = convex_nodes(&world, &mut v);
        let mut points: Vec<Point> = nodes.iter().map(|n| n.pos).collect();
        let (w, h) = (world.width() as i32, world.height() as i32);
        points.extend((0..=w).flat_map(|x| (0..=h).map(move |y| Point::new(x as f64, y as f64))));
        points.retain(|&p| world.is_free(p) && (p.x as i32 + p.y as i32) % 3 == 0);
        let (mut free, mut blocked) = (0, 0);
        for &a in &points {
            for &b in &points {
                let axis = a.x == b.x || a.y == b.y;
                if !axis && (a.x as i32 * 7 + b.y as i32) % 5 != 0 {
                    continue;
                }
                let plain = plain_free(&v, a, b);
                assert_eq!(v.segment_is_free(a, b), plain, "{a:?} {b:?}");
                (free, blocked) = (free + plain as u32, blocked + !plain as u32);
            }
        }
        for n in &nodes {
            for m in &nodes {
                let r = m.pos - n.pos;
                if n.pos != m.pos && n.is_tangent(r) && m.is_tangent(r) {
                    let full = plain_free(&v, n.pos, m.pos);
                    let fast = v.check_tangent(n.pos, m.pos, true, true) == Sight::Free;
                    assert_eq!(fast, full, "{:?} {:?}", n.pos, m.pos);
                }
            }
        }
        assert!(
            v.passage.verdicts.len() > 50,
            "{} memo points",
            v.passage.verdicts.len()
        );
        assert!(
            free > 1000 && blocked > 1000,
            "{free} free, {blocked} blocked"
        );
    }

    #[test]
    fn checks_equal_the_plain_predicate_on_overlapping_worlds() {
        use crate::visgraph::node::convex_nodes;
        let mut tangent_pairs = 0;
        for seed in 0..150 {
            let world = overlapping_world(seed);
            let mut v = Visibility::new(&world);
            v.record_passages(true);
            let nodes = convex_nodes(&world, &mut v);
            let mut points: Vec<Point> = nodes.iter().map(|n| n.pos).collect();
            points.extend((0..=24).map(|k| Point::new(k as f64 / 2.0, (k * 7 % 25) as f64 / 2.0)));
            points.retain(|&p| world.is_free(p));
            for &a in &points {
                for &b in &points {
                    let plain = plain_free(&v, a, b);
                    assert_eq!(v.segment_is_free(a, b), plain, "seed {seed}: {a:?} {b:?}");
                }
            }
            for (i, n) in nodes.iter().enumerate() {
                for m in &nodes[i + 1..] {
                    let r = m.pos - n.pos;
                    if n.is_tangent(r) && m.is_tangent(r) {
                        tangent_pairs += 1;
                        let full = v.check(n.pos, m.pos);
                        let fast = v.check_tangent(n.pos, m.pos, true, true);
                        assert_eq!(fast, full, "seed {seed}: {:?} {:?}", n.pos, m.pos);
                    }
                }
            }
        }
        assert!(tangent_pairs > 1000, "only {tangent_pairs} bitangent pairs");
    }
}
