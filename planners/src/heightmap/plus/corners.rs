//! The corner points of `heightmap+`: the exact free-space vertices of the world's obstacles
//! (`visgraph`'s node rule, [`crate::visgraph::node::convex_nodes`]: obstacle vertices in the
//! closed workspace, in no obstacle's interior, with a free sector wider than a half-plane
//! around them), each filed under the raster regions it belongs to.
//!
//! A vertex lies on its obstacle's boundary, so among the (up to four) cells whose closed square
//! holds it at least one meets the obstacle's interior and is blocked; the vertex is filed under
//! the region of every such blocked cell. A region's corners are then the vertices of the
//! obstacles (or obstacle parts) its cells cover, which is what the search generates when a
//! segment meets that region.

use crate::heightmap::model::Model;
use crate::heightmap::supercover::Occupancy;
use crate::visgraph::node::{Node, convex_nodes};
use crate::visgraph::visibility::Visibility;
use scenarios::World;

/// The free-space vertices and, per region, the indices of those filed under it.
#[derive(Debug, Clone, Default)]
pub struct Corners {
    /// Every free-space vertex, with its material hull.
    pub nodes: Vec<Node>,
    /// Node indices grouped by region.
    pub of_region: Vec<u32>,
    /// Each region's index range in `of_region`.
    pub ranges: Vec<(u32, u32)>,
}

impl Corners {
    /// The free-space vertices of `world` (whose model is `m`, edge index `vis`), filed by
    /// region.
    pub fn new(world: &World, m: &Model, vis: &mut Visibility) -> Self {
        let nodes = convex_nodes(world, vis);
        let mut pairs: Vec<(u32, u32)> = Vec::with_capacity(nodes.len());
        for (n, node) in nodes.iter().enumerate() {
            let mut found = [u32::MAX; 4];
            for (slot, r) in regions_at(m, node.pos.x, node.pos.y)
                .into_iter()
                .enumerate()
            {
                if let Some(r) = r
                    && !found[..slot].contains(&(r as u32))
                {
                    found[slot] = r as u32;
                    pairs.push((r as u32, n as u32));
                }
            }
        }
        pairs.sort_unstable();
        let mut ranges = vec![(0u32, 0u32); m.hm.regions().len()];
        for (i, &(r, _)) in pairs.iter().enumerate() {
            let e = &mut ranges[r as usize];
            if e.1 == 0 {
                e.0 = i as u32;
            }
            e.1 = i as u32 + 1;
        }
        Corners {
            nodes,
            of_region: pairs.into_iter().map(|p| p.1).collect(),
            ranges,
        }
    }

    /// The nodes filed under region `r`.
    pub fn of(&self, r: u32) -> &[u32] {
        let (lo, hi) = self.ranges[r as usize];
        &self.of_region[lo as usize..hi as usize]
    }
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
