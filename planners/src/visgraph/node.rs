//! The nodes of `visgraph`'s graph: the convex vertices of the free space, each with its
//! material hull, and the bitangent test at a node.

use scenarios::{Point, Vector, World, math::Location};

use crate::cancel::Poll;
use crate::visgraph::sectors::{Ray, convex_hull_sector, strictly_inside};
use crate::visgraph::visibility::Visibility;

/// A graph node: a convex vertex of the free space and its material hull `(c1, c2)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Node {
    /// Where it is.
    pub pos: Point,
    /// Material lies within the sector from `c1` counter-clockwise to `c2` (narrower than pi).
    pub hull: (Vector, Vector),
}

impl Node {
    /// True when the line through this node with direction `r` keeps the material on one side
    /// (the bitangent condition at this end).
    pub fn is_tangent(&self, r: Vector) -> bool {
        let (c1, c2) = self.hull;
        !strictly_inside(c1, c2, r) && !strictly_inside(c1, c2, -r)
    }
}

/// The convex free-space vertices of `world`, deduplicated, in a stable order.
pub fn convex_nodes(world: &World, vis: &mut Visibility) -> Vec<Node> {
    let mut points: Vec<Point> = world
        .obstacles()
        .iter()
        .flat_map(|ob| ob.rings().flat_map(|r| r.iter().copied()))
        .filter(|&p| world.in_workspace(p))
        .collect();
    // Points equal under `total_cmp` are bitwise identical, so an unstable sort gives the
    // stable one's sequence.
    points.sort_unstable_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    points.dedup();
    let boxes: Vec<(Point, Point)> = world.obstacles().iter().map(|o| o.bbox()).collect();
    // A sweep in x instead of testing every box per point: `active` holds exactly the boxes
    // with `lo.x < p.x < hi.x` (the points come in increasing x), the ones `inside_any` keeps.
    let mut by_left: Vec<usize> = (0..boxes.len()).collect();
    by_left.sort_by(|&a, &b| boxes[a].0.x.total_cmp(&boxes[b].0.x));
    let (mut active, mut next): (Vec<usize>, usize) = (Vec::new(), 0);
    let mut rays: Vec<Ray> = Vec::new();
    let mut nodes = Vec::new();
    let mut poll = Poll::new();
    for p in points {
        if poll.stop() {
            break;
        }
        while next < by_left.len() && boxes[by_left[next]].0.x < p.x {
            active.push(by_left[next]);
            next += 1;
        }
        active.retain(|&k| boxes[k].1.x > p.x);
        let inside = active.iter().any(|&k| {
            let (lo, hi) = boxes[k];
            p.y > lo.y && p.y < hi.y && world.obstacles()[k].locate(p) == Location::Inside
        });
        if inside {
            continue;
        }
        vis.rays_at(p, &mut rays);
        if let Some(hull) = convex_hull_sector(&rays) {
            nodes.push(Node { pos: p, hull });
        }
    }
    nodes
}
