//! The corner points of `heightmap+`: the free-space nodes, the exact vertices of the world's
//! obstacles that are convex corners of free space (`visgraph`'s node rule,
//! [`crate::visgraph::node::convex_nodes`]: in the closed workspace, in no obstacle's interior,
//! with a free sector wider than a half-plane around them), filed two ways:
//!
//! - **by raster region**: a node lies on its obstacle's boundary, so among the (up to four)
//!   cells whose closed square holds it at least one meets the obstacle's interior and is
//!   blocked; the node is filed under the region of every such cell. A region's nodes are what
//!   the search generates when a segment runs into one of the region's obstacles. Each
//!   obstacle knows its region. Each region also keeps the bounding box of its nodes, which
//!   bounds from below the distance from any point to any of them (the search skips a region
//!   whose every corner is beyond its bound), and its nodes' positions and sectors as a
//!   struct of arrays ([`super::tangents`]) for the search's tangent filter.
//! - **by obstacle**: every vertex of every obstacle, with its own obstacle's material sector
//!   at a convex vertex (a line through a reflex or straight vertex always enters its obstacle,
//!   so such a vertex is never a tangent point) and the node at it, if any. These are what a
//!   path may go on to round a corner's own obstacle.

use crate::heightmap::model::Model;
use crate::heightmap::supercover::Occupancy;
use crate::visgraph::node::{Node, convex_nodes};
use crate::visgraph::sectors::cross;
use crate::visgraph::visibility::Visibility;
use scenarios::{Point, Vector, World};

use super::pairs::PairHasher;
use super::tangents::{Block, Tangents, Turn};
use std::collections::HashMap;
use std::hash::BuildHasherDefault;

/// No node, or no region.
pub const NONE: u32 = u32::MAX;

/// One obstacle vertex.
#[derive(Debug, Clone, Copy)]
pub struct Vertex {
    /// Where it is.
    pub pos: Point,
    /// Its own obstacle's material lies within the sector from `.0` counter-clockwise to `.1`
    /// (narrower than pi) next to it; `None` at a reflex or straight vertex.
    pub own: Option<(Vector, Vector)>,
    /// The index of the free-space node at `pos` in [`Corners::nodes`], or [`NONE`].
    pub node: u32,
}

impl Vertex {
    /// True when the line through this vertex with direction `r` keeps its own obstacle on one
    /// side there (it is a tangent point of its obstacle for that line).
    pub fn is_own_tangent(&self, r: Vector) -> bool {
        self.own.is_some_and(|hull| {
            let own = Node {
                pos: self.pos,
                hull,
            };
            own.is_tangent(r)
        })
    }
}

/// The free-space nodes, and every obstacle's vertices.
#[derive(Debug, Clone, Default)]
pub struct Corners {
    /// Every free-space vertex, with its material hull, sorted by `x` then `y`.
    pub nodes: Vec<Node>,
    /// Every obstacle's vertices, obstacle after obstacle.
    pub vertices: Vec<Vertex>,
    /// Each obstacle's index range in `vertices`.
    pub ranges: Vec<(u32, u32)>,
    /// `(node, obstacle)` for every obstacle with a vertex at the node, sorted.
    owners: Vec<(u32, u32)>,
    /// Node indices grouped by raster region (a node is filed under the region of every
    /// blocked cell whose closed square holds it).
    region_nodes: Vec<u32>,
    /// Each region's index range in `region_nodes`.
    region_ranges: Vec<(u32, u32)>,
    /// Each region's nodes' bounding box, lowest corner first (empty, lowest above highest,
    /// for a region without nodes).
    region_boxes: Vec<(Point, Point)>,
    /// The nodes of `region_nodes`, in its order, for the tangent filter.
    region_tangents: Tangents,
    /// Each obstacle's region: that of a blocked cell at one of its vertices, or [`NONE`].
    pub region_of: Vec<u32>,
}

impl Corners {
    /// The vertices of `world`'s obstacles, with the free-space nodes found through the edge
    /// index `vis`.
    pub fn new(world: &World, m: &Model, vis: &mut Visibility) -> Self {
        let nodes = convex_nodes(world, vis);
        let (region_nodes, region_ranges) = file_by_region(&nodes, m);
        let region_boxes = (region_ranges.iter())
            .map(|&(lo, hi)| bounding_box(&nodes, &region_nodes[lo as usize..hi as usize]))
            .collect();
        let region_tangents = Tangents::new(&nodes, &region_nodes, &region_ranges);
        // Nodes by their coordinates' bits: equal under the nodes' `total_cmp` order exactly
        // when bitwise equal.
        let at_point: PointMap = (nodes.iter().enumerate())
            .map(|(i, n)| (bits(n.pos), i as u32))
            .collect();
        let obstacles = world.obstacles();
        let mut vertices = Vec::new();
        let mut ranges = Vec::with_capacity(obstacles.len());
        let mut owners = Vec::new();
        let mut region_of = Vec::with_capacity(obstacles.len());
        for (k, ob) in obstacles.iter().enumerate() {
            let lo = vertices.len() as u32;
            for ring in ob.rings() {
                for (i, &pos) in ring.iter().enumerate() {
                    let prev = ring[(i + ring.len() - 1) % ring.len()];
                    let next = ring[(i + 1) % ring.len()];
                    let (to_next, to_prev) = (next - pos, prev - pos);
                    let own = (cross(to_next, to_prev) > 0.0).then_some((to_next, to_prev));
                    let node = at_point.get(&bits(pos)).copied().unwrap_or(NONE);
                    if node != NONE {
                        owners.push((node, k as u32));
                    }
                    vertices.push(Vertex { pos, own, node });
                }
            }
            ranges.push((lo, vertices.len() as u32));
            let region = vertices[lo as usize..]
                .iter()
                .find_map(|v| regions_at(m, v.pos.x, v.pos.y).into_iter().flatten().next());
            region_of.push(region.map_or(NONE, |r| r as u32));
        }
        owners.sort_unstable();
        owners.dedup();
        Corners {
            nodes,
            vertices,
            ranges,
            owners,
            region_nodes,
            region_ranges,
            region_boxes,
            region_tangents,
            region_of,
        }
    }

    /// The obstacles with a vertex at node `n`.
    pub fn owners(&self, n: u32) -> impl Iterator<Item = u32> + '_ {
        let from = self.owners.partition_point(|&(m, _)| m < n);
        self.owners[from..]
            .iter()
            .take_while(move |&&(m, _)| m == n)
            .map(|&(_, k)| k)
    }

    /// The nodes filed under region `r`.
    pub fn of_region(&self, r: u32) -> &[u32] {
        let (lo, hi) = self.region_ranges[r as usize];
        &self.region_nodes[lo as usize..hi as usize]
    }

    /// Appends to `out` the nodes of block `b` (one of [`Corners::blocks`]) that an offer from `o` with the rule
    /// `turn` (`None` at the start) could pass the tangent tests for
    /// ([`Tangents::select`]), in filing order.
    pub fn tangent_from(&self, b: &Block, o: Point, turn: Option<Turn>, out: &mut Vec<u32>) {
        let ids = &self.region_nodes[b.lo..b.hi];
        self.region_tangents.select((b.lo, b.hi), ids, o, turn, out);
    }

    /// The blocks of region `r`'s nodes, and the index of the first among all blocks.
    pub fn blocks(&self, r: u32) -> (usize, &[Block]) {
        self.region_tangents.blocks(r as usize)
    }

    /// How many blocks all regions have together.
    pub fn block_count(&self) -> usize {
        self.region_tangents.block_count()
    }

    /// The nodes of block `b` (one of [`Corners::blocks`]).
    pub fn of_block(&self, b: &Block) -> &[u32] {
        &self.region_nodes[b.lo..b.hi]
    }

    /// The bounding box of the nodes filed under region `r`, lowest corner first; lowest above
    /// highest when the region has none.
    pub fn region_box(&self, r: u32) -> (Point, Point) {
        self.region_boxes[r as usize]
    }

    /// The vertices of obstacle `k`.
    pub fn of(&self, k: u32) -> &[Vertex] {
        let (lo, hi) = self.ranges[k as usize];
        &self.vertices[lo as usize..hi as usize]
    }
}

/// Files every node under the regions of the blocked cells whose closed square holds it:
/// the node indices grouped by region, and each region's range. Within a region the nodes
/// go in Morton (Z-curve) order of their cells, then by index, so that runs of consecutive
/// ones are compact (the blocks of [`super::tangents`]).
fn file_by_region(nodes: &[Node], m: &Model) -> (Vec<u32>, Vec<(u32, u32)>) {
    let mut pairs: Vec<(u32, u64, u32)> = Vec::with_capacity(nodes.len());
    let c = m.hm.cell_size();
    for (n, node) in nodes.iter().enumerate() {
        let z = morton(node.pos.x / c, node.pos.y / c);
        let mut found = [u32::MAX; 4];
        for (slot, r) in regions_at(m, node.pos.x, node.pos.y)
            .into_iter()
            .enumerate()
        {
            if let Some(r) = r
                && !found[..slot].contains(&(r as u32))
            {
                found[slot] = r as u32;
                pairs.push((r as u32, z, n as u32));
            }
        }
    }
    pairs.sort_unstable();
    let mut ranges = vec![(0u32, 0u32); m.hm.regions().len()];
    for (i, &(r, _, _)) in pairs.iter().enumerate() {
        let e = &mut ranges[r as usize];
        if e.1 == 0 {
            e.0 = i as u32;
        }
        e.1 = i as u32 + 1;
    }
    (pairs.into_iter().map(|p| p.2).collect(), ranges)
}

/// The Morton code of the cell holding the point `(x, y)` (cell units; coordinates clamped to
/// `0..2^32`): the bits of the column and row interleaved.
fn morton(x: f64, y: f64) -> u64 {
    let spread = |v: f64| {
        let mut b = u64::from(v.clamp(0.0, f64::from(u32::MAX)) as u32);
        b = (b | (b << 16)) & 0x0000_FFFF_0000_FFFF;
        b = (b | (b << 8)) & 0x00FF_00FF_00FF_00FF;
        b = (b | (b << 4)) & 0x0F0F_0F0F_0F0F_0F0F;
        b = (b | (b << 2)) & 0x3333_3333_3333_3333;
        (b | (b << 1)) & 0x5555_5555_5555_5555
    };
    spread(x) | (spread(y) << 1)
}

/// The bounding box of the nodes `of` (indices into `nodes`), lowest corner first; lowest at
/// `+inf` and highest at `-inf` when `of` is empty.
fn bounding_box(nodes: &[Node], of: &[u32]) -> (Point, Point) {
    let inf = f64::INFINITY;
    let mut b = (Point::new(inf, inf), Point::new(-inf, -inf));
    for &n in of {
        let p = nodes[n as usize].pos;
        b = (
            Point::new(b.0.x.min(p.x), b.0.y.min(p.y)),
            Point::new(b.1.x.max(p.x), b.1.y.max(p.y)),
        );
    }
    b
}

/// The regions of the blocked cells whose closed square holds the world point `(x, y)`.
fn regions_at(m: &Model, x: f64, y: f64) -> [Option<usize>; 4] {
    let c = m.hm.cell_size();
    let (fx, fy) = (x / c, y / c);
    let (ix, iy) = (fx.floor() as i64, fy.floor() as i64);
    let mut out = [None; 4];
    let mut n = 0;
    for j in [iy - 1, iy] {
        for i in [ix - 1, ix] {
            let holds =
                fx >= i as f64 && fx <= (i + 1) as f64 && fy >= j as f64 && fy <= (j + 1) as f64;
            if holds && m.hm.blocked(i, j) {
                out[n] = m.hm.region_at(i, j);
                n += 1;
            }
        }
    }
    out
}

/// A map from a point's coordinate bits ([`bits`]) to a node index.
type PointMap = HashMap<(u64, u64), u32, BuildHasherDefault<PairHasher>>;

/// The bits of `p`'s coordinates, the key of [`PointMap`].
fn bits(p: Point) -> (u64, u64) {
    (p.x.to_bits(), p.y.to_bits())
}

#[cfg(test)]
mod tests {
    use super::*;
    use scenarios::{Obstacle, World};

    fn square(x: f64, y: f64, s: f64) -> Obstacle {
        let p = Point::new;
        Obstacle::new(vec![p(x, y), p(x + s, y), p(x + s, y + s), p(x, y + s)]).unwrap()
    }

    #[test]
    fn overlapping_obstacles_share_a_region_and_a_covered_corner_is_no_node() {
        let world = World::new(
            20.0,
            20.0,
            1.0,
            vec![
                square(2.0, 2.0, 4.0),
                square(5.0, 5.0, 4.0),
                square(14.0, 14.0, 3.0),
            ],
        )
        .unwrap();
        let mut vis = Visibility::new(&world);
        let m = Model::new(&world);
        let c = Corners::new(&world, &m, &mut vis);
        let vertex_at =
            |x: f64, y: f64| *c.of(0).iter().find(|v| v.pos == Point::new(x, y)).unwrap();
        let inner = vertex_at(6.0, 6.0);
        assert_eq!(inner.node, NONE);
        assert_eq!(c.region_of[0], c.region_of[1]);
        assert_ne!(c.region_of[0], c.region_of[2]);
        let r = c.region_of[0];
        assert_eq!(
            c.of_region(r).len(),
            6,
            "two squares' corners, less the two covered"
        );
        assert_eq!(
            c.region_box(r),
            (Point::new(2.0, 2.0), Point::new(9.0, 9.0))
        );
        assert_eq!(morton(3.0, 5.0), 0b100111);
        let n = c.of(2)[0].node;
        assert_eq!(c.owners(n).collect::<Vec<_>>(), vec![2]);
        let outer = vertex_at(2.0, 2.0);
        assert_ne!(outer.node, NONE);
        assert!(outer.is_own_tangent(Vector::new(1.0, -1.0)));
        assert!(!outer.is_own_tangent(Vector::new(1.0, 1.0)));
    }
}
