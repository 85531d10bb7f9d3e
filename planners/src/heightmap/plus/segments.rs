//! The segment test of `heightmap+`: the raster's segment check (Operation 1's walk) first,
//! and the exact polygon predicate of [`crate::visgraph::visibility`] only when the raster
//! says blocked.
//!
//! The raster is conservative (a cell is blocked when its open square meets an obstacle's
//! interior), so a segment the walk finds clear is free in the exact world; a segment it finds
//! blocked meets, in the regions the walk lists, every obstacle it could enter, and the exact
//! predicate then decides it. The regions listed are what the corner search generates corners
//! from.

use crate::heightmap::model::{Model, Scan};
use crate::planner::Counters;
use crate::visgraph::visibility::{Sight, Visibility};
use scenarios::{Point, World};

/// Reusable state of the two-stage segment test.
#[derive(Debug, Clone)]
pub struct Segments {
    /// The raster walk; after [`Segments::clear`] its `met` lists the regions met in order.
    pub scan: Scan,
    vis: Visibility,
}

/// What is known about a segment's ends: whether each is a free-space vertex (a node) and the
/// segment is tangent to the material there, which lets the exact test skip its contact
/// analysis at that end.
#[derive(Debug, Clone, Copy, Default)]
pub struct Ends {
    /// The first end is a node and the segment is tangent there.
    pub a_tangent: bool,
    /// The second end is a node and the segment is tangent there.
    pub b_tangent: bool,
}

impl Segments {
    /// Indexes `world`'s obstacle edges for the exact predicate.
    pub fn new(world: &World) -> Self {
        Segments {
            scan: Scan::default(),
            vis: Visibility::new(world),
        }
    }

    /// The exact predicate's edge index (shared with the node scan of `prepare`).
    pub fn visibility(&mut self) -> &mut Visibility {
        &mut self.vis
    }

    /// True when the segment `a -> b` lies in the exact free space. Contract: `a` and `b` are
    /// free points. The raster walk runs over the whole segment, so `scan.met` then lists every
    /// region it meets (empty when the raster alone cleared it). Counts one segment check and
    /// the cells walked.
    pub fn clear(&mut self, m: &Model, a: Point, b: Point, ends: Ends, k: &mut Counters) -> bool {
        if self.scan.check(m, a, b, true, k) {
            return true;
        }
        let sight = self.vis.check_tangent(a, b, ends.a_tangent, ends.b_tangent);
        sight == Sight::Free
    }
}
