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

/// The convex free-space vertices of `world`, deduplicated, in a stable order (increasing `x`,
/// then `y`, under `f64::total_cmp`).
///
/// A vertex of an obstacle lies on that obstacle's boundary, so the interior test skips the
/// obstacles that own it ([`scenarios::Obstacle::locate`] is then `Boundary`, never `Inside`) and only
/// locates it against the other obstacles whose box holds it strictly.
pub fn convex_nodes(world: &World, vis: &mut Visibility) -> Vec<Node> {
    let vertices = sorted_vertices(world);
    let boxes = world.boxes();
    // A sweep in x instead of testing every box per point: `active` holds exactly the boxes
    // with `lo.x < p.x < hi.x` (the points come in increasing x), the ones `inside_any` keeps.
    let mut by_left: Vec<usize> = (0..boxes.len()).collect();
    by_left.sort_by(|&a, &b| boxes[a].0.x.total_cmp(&boxes[b].0.x));
    let (mut active, mut next): (Vec<usize>, usize) = (Vec::new(), 0);
    let mut rays: Vec<Ray> = Vec::new();
    let mut nodes = Vec::new();
    let mut poll = Poll::new();
    let mut start = 0;
    while start < vertices.len() {
        let p = vertices[start].0;
        // The run of entries equal to `p` (`==`, as a dedup would merge them), one per owner.
        let end = start + vertices[start..].iter().take_while(|v| v.0 == p).count();
        let owners = &vertices[start..end];
        start = end;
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
            p.y > lo.y
                && p.y < hi.y
                && !owners.iter().any(|v| v.1 == k as u32)
                && world.obstacles()[k].locate(p) == Location::Inside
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

/// Every vertex of `world`'s obstacles in the closed workspace with the index of its obstacle,
/// sorted by `f64::total_cmp` of `x`, then of `y`, then by obstacle. The sort runs on integer
/// keys that order like `total_cmp` (its own bit transform), much cheaper than comparing floats.
fn sorted_vertices(world: &World) -> Vec<(Point, u32)> {
    let mut keys: Vec<(i64, i64, u32)> = world
        .obstacles()
        .iter()
        .enumerate()
        .flat_map(|(k, ob)| ob.rings().flat_map(move |r| r.iter().map(move |&p| (p, k))))
        .filter(|&(p, _)| world.in_workspace(p))
        .map(|(p, k)| (total_key(p.x), total_key(p.y), k as u32))
        .collect();
    keys.sort_unstable();
    keys.dedup();
    keys.into_iter()
        .map(|(x, y, k)| (Point::new(from_total_key(x), from_total_key(y)), k))
        .collect()
}

/// An integer that orders like `f64::total_cmp` (the transform `total_cmp` itself applies:
/// negative values get their magnitude bits flipped).
fn total_key(v: f64) -> i64 {
    let bits = v.to_bits() as i64;
    bits ^ (((bits >> 63) as u64) >> 1) as i64
}

/// The value whose [`total_key`] is `key` (the transform is its own inverse).
fn from_total_key(key: i64) -> f64 {
    f64::from_bits((key ^ (((key >> 63) as u64) >> 1) as i64) as u64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn total_key_orders_like_total_cmp_and_inverts() {
        let vals = [
            f64::NEG_INFINITY,
            -1e300,
            -2.5,
            -f64::MIN_POSITIVE,
            -1e-320,
            -0.0,
            0.0,
            1e-320,
            1.0,
            1.0 + f64::EPSILON,
            7e200,
            f64::INFINITY,
        ];
        for &a in &vals {
            assert_eq!(from_total_key(total_key(a)).to_bits(), a.to_bits());
            for &b in &vals {
                assert_eq!(total_key(a).cmp(&total_key(b)), a.total_cmp(&b), "{a} {b}");
            }
        }
    }
}
