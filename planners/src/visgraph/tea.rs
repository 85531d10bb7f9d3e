//! The graph build of [`crate::visgraph`] by triangular expansion: from every node, the
//! visibility region is swept through the free-space triangulation ([`crate::visgraph::mesh`]),
//! so the work per node is the number of triangles it sees, not the number of nodes.
//!
//! From node `p`, each free triangle `(p, a, b)` opens a window, the cone from ray `p a`
//! counter-clockwise to ray `p b`, and the expansion crosses passable edges into the next
//! triangle, narrowing the cone at every vertex it meets. A vertex strictly inside a cone is
//! visible from `p`: the segment to it crosses only passable edges.
//!
//! Every verdict equals the pairwise build's ([`crate::visgraph::build`]):
//! - Cones are tested with a relative angular margin [`MARGIN`] (far above rounding error):
//!   a vertex farther than the margin inside a cone is *seen* (the segment is free, with no
//!   other vertex near it); one within the margin of a boundary, or a neighbour of `p` in the
//!   triangulation, is *unsure* and gets the exact segment check; cones are expanded with the
//!   margin added, so a vertex that is never reached is robustly hidden (blocked).
//! - Only pairs bitangent at both ends ([`crate::visgraph::Node::is_tangent`], computed from the
//!   lower index as the pairwise build does) become edges, and the pairs of a node are emitted
//!   in the pairwise build's order, so the graph's rows are identical.
//! - A world the mesh cannot describe exactly, or an expansion that runs away (more triangle
//!   visits than [`VISIT_LIMIT`] per triangle), falls back to the pairwise build.

use scenarios::{Point, Vector, World};

use crate::cancel::{self, Poll};
use crate::visgraph::Node;
use crate::visgraph::build::{pseudo_angle, sector_of};
use crate::visgraph::mesh::{Mesh, NONE};
use crate::visgraph::sectors::convex_hull_sector;
use crate::visgraph::visibility::{Sight, Visibility};

/// The relative angular margin (radians, as a sine) inside which a cone test is unsure.
pub const MARGIN: f64 = 1e-9;

/// Triangle visits allowed per node, per triangle of the mesh, before the build gives up.
pub const VISIT_LIMIT: usize = 4;

/// What the expansion from one node found about a vertex (a larger value is a stronger
/// verdict): not reached, ...
const HIDDEN: u8 = 0;
/// ... a neighbour in the triangulation, decided by [`Expansion::along_edge`] on demand, ...
const STAR: u8 = 1;
/// ... reached within the margin of a cone boundary, ...
const UNSURE: u8 = 2;
/// ... or clearly inside a cone.
const VISIBLE: u8 = 3;

/// A cone boundary: a direction from the node and its squared length times `MARGIN`.
#[derive(Debug, Clone, Copy)]
struct Dir {
    v: Vector,
    n2: f64,
}

impl Dir {
    fn new(v: Vector) -> Self {
        Dir {
            v,
            n2: MARGIN * v.norm_squared(),
        }
    }

    /// `1` when `w` is clearly counter-clockwise of this direction, `-1` clearly clockwise,
    /// `0` within the margin (`w2` is `w`'s own `n2`, see [`Dir::new`]).
    fn side(&self, w: Vector, w2: f64) -> i8 {
        let o = cross(self.v, w);
        if o * o <= self.n2 * w2 {
            0
        } else if o > 0.0 {
            1
        } else {
            -1
        }
    }
}

/// Reusable state of the expansion from one node.
struct Expansion<'m> {
    mesh: &'m Mesh,
    p: Point,
    /// One more than the node index of each mesh vertex (`0` for other vertices).
    rank: Vec<u32>,
    /// One more than the current node's index: only vertices of higher rank are recorded.
    current: u32,
    seen: Vec<u8>,
    /// For a [`STAR`] vertex: the triangle and edge joining it to the node.
    star_edge: Vec<(u32, u8)>,
    /// The recorded vertices, in the order first reached: `reached[..count]`.
    reached: Vec<u32>,
    count: usize,
    /// Cones waiting to be expanded: `(link, right boundary, left boundary, clean)`.
    stack: Vec<(u32, Dir, Dir, bool)>,
    visits: usize,
    limit: usize,
}

impl<'m> Expansion<'m> {
    fn new(mesh: &'m Mesh, rank: Vec<u32>) -> Self {
        Expansion {
            mesh,
            p: Point::origin(),
            rank,
            current: 0,
            seen: vec![HIDDEN; mesh.points.len()],
            star_edge: vec![(0, 0); mesh.points.len()],
            reached: vec![0; mesh.points.len()],
            count: 0,
            stack: Vec::new(),
            visits: 0,
            limit: 0,
        }
    }

    /// Records what was found about vertex `v` (a visible verdict overrides the others).
    /// Branch-free: `how` may be [`HIDDEN`] (nothing found).
    fn mark(&mut self, v: u32, how: u8) {
        let (rank, seen, reached) = (&self.rank, &mut self.seen, &mut self.reached);
        self.count = mark(rank, self.current, seen, reached, self.count, v, how);
    }

    /// Sweeps, from vertex `from`, the part of its visibility region within the cones
    /// `sectors` (each narrower than pi); false when it ran away (over `limit` visits).
    fn run(&mut self, from: u32, sectors: &[(Vector, Vector)], limit: usize) -> bool {
        for &v in &self.reached[..self.count] {
            self.seen[v as usize] = HIDDEN;
        }
        self.count = 0;
        self.current = self.rank[from as usize];
        self.p = self.mesh.points[from as usize];
        self.visits = 0;
        self.limit = limit;
        for &(t, k) in self.mesh.star(from) {
            let tri = self.mesh.tris[t as usize];
            let (a, b) = (tri[(k as usize + 1) % 3], tri[(k as usize + 2) % 3]);
            let k = k as usize;
            self.mark(a, STAR);
            self.star_edge[a as usize] = (t, k as u8);
            self.mark(b, STAR);
            self.star_edge[b as usize] = (t, PREV[k] as u8);
            let link = self.mesh.cells[t as usize].links[(k + 1) % 3];
            if link == NONE {
                continue;
            }
            let face = (self.pos(a), self.pos(b));
            for &s in sectors {
                if let Some((r, l, exact)) = intersect_within_margin(face, s) {
                    self.cross(link, Dir::new(r), Dir::new(l), exact);
                }
            }
        }
        self.visits <= limit
    }

    /// The verdict on the segment from the node to its neighbour `far` in the triangulation,
    /// along edge `k` of triangle `t` (from [`Expansion::star_edge`]): visible when the triangles on both sides are free, or one is free and the
    /// other material (the edge is an obstacle side), with both opposite vertices clearly off
    /// the segment's line; unsure otherwise (the workspace border, two material sides, a
    /// vertex near the line).
    fn along_edge(&self, far: u32) -> u8 {
        let (t, k) = self.star_edge[far as usize];
        let (t, k) = (t, k as usize);
        let m = self.mesh;
        let tri = m.tris[t as usize];
        let far = Dir::new(self.pos(far));
        let u = m.nbr[t as usize][k];
        if u == 0 || (m.free[u as usize] && m.across[t as usize][k] == NONE) {
            return UNSURE;
        }
        let x = tri[(k + 2) % 3];
        let y = m.tris[u as usize][(m.back[t as usize][k] as usize + 2) % 3];
        let clear = |v: u32| {
            let d = Dir::new(self.pos(v));
            far.side(d.v, d.n2) != 0
        };
        if clear(x) && clear(y) {
            VISIBLE
        } else {
            UNSURE
        }
    }

    /// Vertex `v` relative to the node.
    fn pos(&self, v: u32) -> Vector {
        self.mesh.points[v as usize] - self.p
    }

    /// Expands the triangle of `link` (see [`crate::visgraph::mesh::Cell::links`]) and
    /// everything beyond it within the cone from `r` counter-clockwise to `l`, unless the cone
    /// is clearly empty. One branch of every split continues in the loop, the other waits on
    /// the stack.
    ///
    /// A cone is *clean* while every boundary it took was a vertex clearly inside the cone
    /// before (so it only narrowed, as the exact expansion's would). A vertex within the margin
    /// of a boundary still becomes one, so that nothing visible is missed, but the cones it
    /// bounds are no longer clean, and nothing found in them counts as visible: a chain of
    /// such boundaries could drift outwards by up to the margin each.
    ///
    /// `clean` says whether the cone starts clean: a cone widened by the margin
    /// ([`intersect_within_margin`]) does not, so everything found in it gets the exact check.
    ///
    /// Not inlined, and the state it reads in locals: inlined into the per-node loop, it
    /// kept its cone and the node in memory for want of registers.
    #[inline(never)]
    fn cross(&mut self, link: u32, r: Dir, l: Dir, clean: bool) {
        if r.side(l.v, l.n2) < 0 {
            return;
        }
        let Expansion {
            mesh: m,
            p,
            rank,
            current,
            seen,
            reached,
            count,
            stack,
            visits,
            limit,
            ..
        } = self;
        let (p, current, limit) = (*p, *current, *limit);
        let (rank, seen, reached) = (&rank[..], &mut seen[..], &mut reached[..]);
        let (cells, tris) = (&m.cells[..], &m.tris[..]);
        let (mut n, mut found) = (*visits, *count);
        let (mut link, mut r, mut l, mut clean) = (link, r, l, clean);
        loop {
            n += 1;
            if n > limit {
                stack.clear();
                break;
            }
            let (t, e) = ((link >> 2) as usize, (link & 3) as usize);
            let (ka, kc) = (NEXT4[e], PREV4[e]);
            let cell = &cells[t];
            let dc = Dir::new(cell.corners[kc] - p);
            let (sr, sl) = (r.side(dc.v, dc.n2), l.side(dc.v, dc.n2));
            let (in_r, in_l) = (sr >= 0, sl <= 0);
            if in_r && in_l {
                let clearly = (clean & (sr > 0) & (sl < 0)) as u8;
                found = mark(
                    rank,
                    current,
                    seen,
                    reached,
                    found,
                    tris[t][kc],
                    UNSURE + clearly,
                );
            }
            let links = cell.links;
            // Through edge a -> c (the cone ends at c unless c lies clearly beyond l), and
            // through edge c -> b (it starts at c unless c lies clearly before r).
            let left_a = if in_l { dc } else { l };
            let right_b = if in_r { dc } else { r };
            let (clean_a, clean_b) = (clean && sl != 0, clean && sr != 0);
            // Both sub-cones are non-empty by construction: `r .. c` when `c` is not clearly
            // before `r` (sr >= 0), `c .. l` when not clearly beyond `l` (sl <= 0; the margin
            // test is symmetric), and `r .. l` itself (checked on entry).
            let go_a = in_r && links[ka] != NONE;
            let go_b = in_l && links[kc] != NONE;
            match (go_a, go_b) {
                (true, true) => {
                    stack.push((links[kc], right_b, l, clean_b));
                    (link, l, clean) = (links[ka], left_a, clean_a);
                }
                (true, false) => (link, l, clean) = (links[ka], left_a, clean_a),
                (false, true) => (link, r, clean) = (links[kc], right_b, clean_b),
                (false, false) => match stack.pop() {
                    Some(next) => (link, r, l, clean) = next,
                    None => break,
                },
            }
        }
        (*visits, *count) = (n, found);
    }
}

/// [`Expansion::mark`] on the expansion's parts: records `how` for vertex `v` and returns
/// the new count of `reached` vertices (`count` before).
#[inline(always)]
fn mark(
    rank: &[u32],
    current: u32,
    seen: &mut [u8],
    reached: &mut [u32],
    count: usize,
    v: u32,
    how: u8,
) -> usize {
    let how = how * (rank[v as usize] > current) as u8;
    let slot = &mut seen[v as usize];
    let old = *slot;
    *slot = old.max(how);
    reached[count] = v;
    count + (old == HIDDEN && how != HIDDEN) as usize
}

/// The next and previous corner of a triangle.
const PREV: [usize; 3] = [2, 0, 1];
/// [`NEXT`] and [`PREV`] indexed by a link's two low bits (never `3`), without a bounds check.
const NEXT4: [usize; 4] = [1, 2, 0, 0];
const PREV4: [usize; 4] = [2, 0, 1, 0];

/// `u x v`.
fn cross(u: Vector, v: Vector) -> f64 {
    u.x * v.y - u.y * v.x
}

/// True when `x` lies in the closed cone from `r` counter-clockwise to `l` (at most pi wide).
fn in_cone((r, l): (Vector, Vector), x: Vector) -> bool {
    cross(r, x) >= 0.0 && cross(x, l) >= 0.0
}

/// [`intersect`] of a star triangle's face `a` and an edge sector `b`, except that a boundary
/// of either within the margin ([`MARGIN`]) outside the other counts as inside it. The sector
/// only prunes (every vertex reached is tested for bitangency), but a sight line along a
/// face boundary, within the margin of the sector's boundary, must still be followed: the
/// exact test may drop the degenerate cone round it, and with it a vertex straight beyond
/// the face's far vertex. The exact intersection is taken when there is one (`true`); the
/// widened cone otherwise (`false`), which may be narrower than the margin or inverted by up
/// to it: [`Expansion::cross`] takes it (it tests its ends with the margin) as not clean, so
/// what it finds gets the exact check.
fn intersect_within_margin(
    a: (Vector, Vector),
    b: (Vector, Vector),
) -> Option<(Vector, Vector, bool)> {
    if let Some((start, end)) = intersect(a, b) {
        return Some((start, end, true));
    }
    let near = |u: Vector, v: Vector| cross(u, v) >= -MARGIN * u.norm() * v.norm();
    let within = |(r, l): (Vector, Vector), x: Vector| near(r, x) && near(x, l);
    // An end of the face inside the sector, else the sector's within the margin of the face,
    // else the face's within the margin of the sector.
    let end_of = |x: Vector, y: Vector| {
        if in_cone(b, x) {
            Some(x)
        } else if within(a, y) {
            Some(y)
        } else if within(b, x) {
            Some(x)
        } else {
            None
        }
    };
    Some((end_of(a.0, b.0)?, end_of(a.1, b.1)?, false))
}

/// The intersection of two cones, each at most pi wide and together narrower than two pi.
fn intersect(a: (Vector, Vector), b: (Vector, Vector)) -> Option<(Vector, Vector)> {
    let start = if in_cone(b, a.0) {
        a.0
    } else if in_cone(a, b.0) {
        b.0
    } else {
        return None;
    };
    let end = if in_cone(b, a.1) {
        a.1
    } else if in_cone(a, b.1) {
        b.1
    } else {
        return None;
    };
    Some((start, end))
}

/// The directions a graph edge from `node` to a higher-indexed node can take: bitangent at the
/// node (outside the material hull and its mirror, boundaries included) and towards larger
/// `(x, y)` (nodes are sorted by `(x, y)`, so `pos_j - pos_i` of a higher index `j` has
/// `x > 0`, or `x == 0` and `y > 0`: the closed right half-plane). At most two cones, each
/// narrower than pi.
fn edge_sectors(node: &Node, out: &mut Vec<(Vector, Vector)>) {
    out.clear();
    let (c1, c2) = node.hull;
    let right_half = (Vector::new(0.0, -1.0), Vector::new(0.0, 1.0));
    for s in [(c2, -c1), (-c2, c1)] {
        if let Some(c) = intersect(s, right_half) {
            out.push(c);
        }
    }
}

/// The convex vertices of a world its mesh describes, as [`crate::visgraph::node::convex_nodes`]
/// finds them but without its point location and, at a vertex where one ring passes and
/// nothing else, without its edge search: the material hull is then the vertex's own corner.
/// Contract: `mesh` is `world`'s and has no split edge (`!mesh.split`), so no vertex lies on
/// another obstacle's edge.
pub fn mesh_nodes(world: &World, mesh: &Mesh, vis: &mut Visibility) -> Vec<Node> {
    let (w, h) = (world.width(), world.height());
    let mut rays = Vec::new();
    let mut nodes = Vec::new();
    let mut poll = Poll::new();
    for (v, c) in mesh.corners_of.iter().enumerate() {
        if poll.stop() {
            break;
        }
        // A vertex without free triangles round it lies inside an obstacle (or is sealed
        // all round): never a node.
        if c.rings == 0 || mesh.star(v as u32).is_empty() {
            continue;
        }
        let p = mesh.points[v];
        let on_border = p.x == 0.0 || p.y == 0.0 || p.x == w || p.y == h;
        let hull = if c.rings == 1 && !on_border {
            corner_hull(p, c.prev, c.next)
        } else {
            vis.rays_at(p, &mut rays);
            convex_hull_sector(&rays)
        };
        if let Some(hull) = hull {
            nodes.push(Node { pos: p, hull });
        }
    }
    nodes
}

/// The material hull of a polygon corner `p` between `prev` and `next` (interior on the left
/// of `prev -> p -> next`), as [`convex_hull_sector`] gives it for the corner's two rays:
/// `(next - p, prev - p)` when the corner is convex.
pub fn corner_hull(p: Point, prev: Point, next: Point) -> Option<(Vector, Vector)> {
    let (out, back) = (next - p, prev - p);
    (cross(out, back) > 0.0).then_some((out, back))
}

/// `a.is_tangent(r) && b.is_tangent(r)` ([`Node::is_tangent`]) with the same products but
/// without a branch per test: the verdicts are unpredictable.
fn bitangent(a: &Node, b: &Node, r: Vector) -> bool {
    let inside = |(c1, c2): (Vector, Vector)| {
        let (s1, s2) = (cross(c1, r), cross(r, c2));
        // `r` strictly inside the sector, or `-r` (the products of `-r` are `-s1`, `-s2`).
        ((s1 > 0.0) & (s2 > 0.0)) | ((s1 < 0.0) & (s2 < 0.0))
    };
    !(inside(a.hull) | inside(b.hull))
}

/// The graph's undirected edges `(i, j, length)` with `i < j`, in the order of the pairwise
/// build, or `None` when a node is no mesh vertex or an expansion ran away. When the thread's
/// cancellation flag is set ([`crate::cancel`], polled once per node) the edges are incomplete.
/// [`tea_rows`] gives the same graph as compressed rows.
pub fn tea_pairs(
    nodes: &[Node],
    mesh: &Mesh,
    vis: &mut Visibility,
) -> Option<Vec<(u32, u32, f64)>> {
    let found = expand_all(nodes, mesh, vis)?;
    let mut pairs = Vec::with_capacity(found.higher.len());
    for (i, node) in nodes.iter().enumerate() {
        let pa = node.pos;
        pairs.extend(
            (found.row(i).iter()).map(|&j| (i as u32, j, (nodes[j as usize].pos - pa).norm())),
        );
    }
    Some(pairs)
}

/// [`crate::visgraph::build::compress`] of [`tea_pairs`], without the list of pairs: row `k`
/// holds the lower neighbours `i` in increasing order, then `k`'s own higher neighbours in the
/// pairwise build's order (the order in which the pairs list puts them), each with its
/// length. `None` as for [`tea_pairs`].
///
/// The mesh is dropped before the rows are allocated, so that they can take its memory.
pub fn tea_rows(nodes: &[Node], mesh: Mesh, vis: &mut Visibility) -> Option<Rows> {
    let found = expand_all(nodes, &mesh, vis)?;
    drop(mesh);
    let n = nodes.len();
    let mut offsets = vec![0u32; n + 1];
    for &j in &found.higher {
        offsets[j as usize + 1] += 1;
    }
    for k in 0..n {
        offsets[k + 1] += offsets[k] + (found.starts[k + 1] - found.starts[k]);
    }
    // `next[k]`: the next free slot of row `k`. Row `i`'s lower neighbours all come from
    // rows before it, so when row `i` is reached its own part starts at `next[i]`.
    let mut next = offsets[..n].to_vec();
    let mut targets = vec![(0u32, 0.0); offsets[n] as usize];
    for (i, node) in nodes.iter().enumerate() {
        let pa = node.pos;
        for (slot, &j) in (next[i] as usize..).zip(found.row(i)) {
            let c = (nodes[j as usize].pos - pa).norm();
            targets[slot] = (j, c);
            let back = &mut next[j as usize];
            targets[*back as usize] = (i as u32, c);
            *back += 1;
        }
    }
    Some((offsets, targets))
}

/// Compressed rows `(offsets, targets)`: row `k` is `targets[offsets[k]..offsets[k + 1]]` of
/// (neighbour, length).
pub type Rows = (Vec<u32>, Vec<(u32, f64)>);

/// The higher neighbours of every node, `higher[starts[i]..starts[i + 1]]` for node `i`, in
/// the pairwise build's order.
struct Found {
    starts: Vec<u32>,
    higher: Vec<u32>,
}

impl Found {
    fn row(&self, i: usize) -> &[u32] {
        &self.higher[self.starts[i] as usize..self.starts[i + 1] as usize]
    }
}

/// Expands from every node in turn; `None` when a node is no mesh vertex or an expansion ran
/// away. A cancelled build leaves the remaining rows empty.
fn expand_all(nodes: &[Node], mesh: &Mesh, vis: &mut Visibility) -> Option<Found> {
    // Nodes and mesh vertices are both sorted by (x, y): match them in one pass.
    let mut rank = vec![0u32; mesh.points.len()];
    let mut vertex_of = Vec::with_capacity(nodes.len());
    let mut v = 0;
    for (i, n) in nodes.iter().enumerate() {
        while v < mesh.points.len() && mesh.points[v] != n.pos {
            v += 1;
        }
        if v == mesh.points.len() {
            return None;
        }
        rank[v] = i as u32 + 1;
        vertex_of.push(v as u32);
    }
    let limit = VISIT_LIMIT * mesh.tris.len() + 64;
    let mut x = Expansion::new(mesh, rank);
    let mut starts = Vec::with_capacity(nodes.len() + 1);
    starts.push(0u32);
    let mut higher: Vec<u32> = Vec::with_capacity(16 * nodes.len());
    // Sort keys: the sector of the direction, then the node index.
    let mut row: Vec<u64> = Vec::new();
    let mut sectors = Vec::new();
    // The exact checks of unsure vertices remember passage verdicts along axes, as the
    // pairwise build's do (rows of collinear shelf edges repeat them).
    vis.record_passages(true);
    for (i, node) in nodes.iter().enumerate() {
        if cancel::requested() {
            break;
        }
        edge_sectors(node, &mut sectors);
        if !x.run(vertex_of[i], &sectors, limit) {
            vis.record_passages(false);
            return None;
        }
        row.clear();
        let pa = node.pos;
        for &v in &x.reached[..x.count] {
            let j = x.rank[v as usize] - 1;
            let pb = nodes[j as usize].pos;
            let r = pb - pa;
            if !bitangent(node, &nodes[j as usize], r) {
                continue;
            }
            let mut how = x.seen[v as usize];
            if how == STAR {
                how = x.along_edge(v);
            }
            if how == VISIBLE || vis.check_tangent(pa, pb, true, true) == Sight::Free {
                row.push(u64::from(sector_of(pseudo_angle(r.x, r.y))) << 32 | u64::from(j));
            }
        }
        row.sort_unstable();
        higher.extend(row.iter().map(|&key| key as u32));
        starts.push(higher.len() as u32);
    }
    vis.record_passages(false);
    starts.resize(nodes.len() + 1, higher.len() as u32);
    Some(Found { starts, higher })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::visgraph::sectors::Ray;

    #[test]
    fn corner_hull_is_the_hull_sector_of_the_two_rays() {
        let mut st = 7u64;
        let mut r = || {
            st = st
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((st >> 11) as f64 / (1u64 << 53) as f64) * 20.0 - 10.0
        };
        for _ in 0..20000 {
            let (p, prev, next) = (
                Point::new(r(), r()),
                Point::new(r(), r()),
                Point::new(r(), r()),
            );
            let out = Ray {
                dir: next - p,
                obstacle: 3,
                ccw_material: true,
            };
            let back = Ray {
                dir: prev - p,
                obstacle: 3,
                ccw_material: false,
            };
            for rays in [[out, back], [back, out]] {
                assert_eq!(corner_hull(p, prev, next), convex_hull_sector(&rays));
            }
        }
    }

    #[test]
    fn tea_rows_are_the_compressed_pairs() {
        use crate::visgraph::build::compress;
        use crate::visgraph::node::convex_nodes;
        use scenarios::generators::{Family, GenParams, generate};
        let mut compared = 0;
        // Every family, and more of the separated rectangles (the peers' reference map's
        // family, which the mesh always describes).
        let worlds = (Family::ALL.into_iter().flat_map(|f| [(f, 0), (f, 1)]))
            .chain((2..8).map(|seed| (Family::SeparatedRectangles, seed)));
        for (fam, seed) in worlds {
            let mut p = GenParams::new(fam, 40, seed);
            p.queries = 0;
            let Ok(sc) = generate(&p) else { continue };
            let Some(mesh) = Mesh::new(&sc.world) else {
                continue;
            };
            let mut vis = Visibility::new(&sc.world);
            let nodes = convex_nodes(&sc.world, &mut vis);
            let Some(pairs) = tea_pairs(&nodes, &mesh, &mut vis) else {
                continue;
            };
            let rows = tea_rows(&nodes, mesh, &mut vis).expect("as tea_pairs");
            assert!(rows == compress(nodes.len(), &pairs), "{}", sc.id);
            compared += !pairs.is_empty() as usize;
        }
        assert!(compared >= 8, "only {compared} worlds compared");
    }

    #[test]
    fn bitangent_is_is_tangent_at_both_ends() {
        let mut st = 11u64;
        let mut r = || {
            st = st
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            // Small integers too, so that zero products (boundary directions) occur.
            let v = ((st >> 11) as f64 / (1u64 << 53) as f64) * 8.0 - 4.0;
            if st >> 63 == 1 { v.round() } else { v }
        };
        for _ in 0..50000 {
            let mut node = || Node {
                pos: Point::origin(),
                hull: (Vector::new(r(), r()), Vector::new(r(), r())),
            };
            let (a, b) = (node(), node());
            let d = Vector::new(r(), r());
            assert_eq!(bitangent(&a, &b, d), a.is_tangent(d) && b.is_tangent(d));
        }
    }

    #[test]
    fn edge_sectors_hold_only_bitangent_directions_to_the_right() {
        let node = Node {
            pos: Point::new(0.0, 0.0),
            hull: (Vector::new(1.0, 0.0), Vector::new(0.0, 1.0)),
        };
        let mut sectors = Vec::new();
        edge_sectors(&node, &mut sectors);
        for k in 0..360 {
            let a = (k as f64 + 0.5).to_radians();
            let d = Vector::new(a.cos(), a.sin());
            let inside = sectors.iter().any(|&s| in_cone(s, d));
            assert_eq!(inside, node.is_tangent(d) && d.x > 0.0, "{k}");
        }
    }
}
