//! The segment test of `heightmap+`: the raster's segment check (Operation 1's walk) first,
//! and the exact polygon predicate of [`crate::visgraph::visibility`] only when the raster
//! says blocked.
//!
//! The raster is conservative (a cell is blocked when its open square meets an obstacle's
//! interior), so a segment the walk finds clear is free in the exact world; the walk stops at
//! the first blocked cell, and the exact predicate then decides the segment, naming the
//! obstacle whose edge it crosses first: the corner search generates that obstacle's region.

use crate::heightmap::model::{Model, Scan};
use crate::planner::Counters;
use crate::visgraph::visibility::{Sight, Visibility};
use scenarios::math::segments_intersect;
use scenarios::{Point, World};

/// Reusable state of the two-stage segment test.
#[derive(Debug, Clone)]
pub struct Segments {
    /// The raster walk.
    scan: Scan,
    vis: Visibility,
    /// How many obstacles the world has (edge owners from here on are the border).
    obstacles: u32,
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

/// The outcome of the two-stage segment test.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Verdict {
    /// The segment lies in the exact free space.
    Clear,
    /// It crosses an edge of this obstacle properly (the crossing found first along the
    /// segment, to the edge index's cell order).
    Crossing(u32),
    /// It is blocked at a contact point (it enters material at a vertex, or passes a
    /// zero-width gap).
    Blocked,
}

impl Segments {
    /// Indexes `world`'s obstacle edges for the exact predicate.
    pub fn new(world: &World) -> Self {
        Segments {
            scan: Scan::default(),
            vis: Visibility::new(world),
            obstacles: world.obstacles().len() as u32,
        }
    }

    /// The exact predicate's edge index (shared with the node scan of `prepare`).
    pub fn visibility(&mut self) -> &mut Visibility {
        &mut self.vis
    }

    /// True when the segment `a -> b` lies in the exact free space. Contract: `a` and `b` are
    /// free points. Counts one segment check and the cells walked (up to the first blocked
    /// cell).
    pub fn clear(&mut self, m: &Model, a: Point, b: Point, ends: Ends, k: &mut Counters) -> bool {
        self.test(m, a, b, ends, k) == Verdict::Clear
    }

    /// Appends to `out` the obstacles (not the border) with an edge that meets the closed
    /// segment `a b`, each once: those a segment blocked at a contact point may be blocked by.
    pub fn touching(&self, a: Point, b: Point, out: &mut Vec<u32>) {
        let obstacles = self.obstacles;
        let edges = self.vis.grid().edges();
        self.vis.grid().along_segment(a, b, |ids| {
            for &id in ids {
                let e = &edges[id as usize];
                if e.obstacle < obstacles
                    && !out.contains(&e.obstacle)
                    && segments_intersect(a, b, e.a, e.b)
                {
                    out.push(e.obstacle);
                }
            }
            true
        });
    }

    /// The verdict of [`Segments::clear`] on `a -> b` (same contract and counts), naming where
    /// the segment first crosses an obstacle edge when the exact test found a proper crossing.
    pub fn test(&mut self, m: &Model, a: Point, b: Point, ends: Ends, k: &mut Counters) -> Verdict {
        if self.scan.check(m, a, b, false, k) {
            return Verdict::Clear;
        }
        match self.vis.check_tangent(a, b, ends.a_tangent, ends.b_tangent) {
            Sight::Free => Verdict::Clear,
            Sight::Crossed(id) => Verdict::Crossing(self.vis.grid().edges()[id as usize].obstacle),
            Sight::Touched => Verdict::Blocked,
        }
    }
}
