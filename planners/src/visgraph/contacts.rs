//! The contacts of one segment with the obstacle edges, for [`crate::visgraph::visibility`]: classifying
//! an edge against the segment (proper crossing, or contacts at edge vertices and segment ends
//! with the boundary rays there), and applying the passage and departure rules of
//! [`crate::visgraph::sectors`] at every contact point.

use scenarios::{Point, Vector, math::orient};

use crate::visgraph::edge_grid::Edge;
use crate::visgraph::sectors::{Ray, blocks_departure, blocks_passage};

/// Rays of edge `e` at a point `x` on the closed edge (nothing when `x` is off it).
pub fn push_rays(e: &Edge, x: Point, out: &mut Vec<Ray>) {
    for_rays(e, x, |r| out.push(r));
}

/// Calls `f` with each ray of edge `e` at a point `x` on the closed edge.
pub fn for_rays(e: &Edge, x: Point, mut f: impl FnMut(Ray)) {
    let ray = |dir: Vector, ccw_material| Ray {
        dir,
        obstacle: e.obstacle,
        ccw_material,
    };
    if x == e.a {
        f(ray(e.b - e.a, true));
    } else if x == e.b {
        f(ray(e.a - e.b, false));
    } else if orient(e.a, e.b, x) == 0.0 && within_box(x, e.a, e.b) {
        f(ray(e.b - e.a, true));
        f(ray(e.a - e.b, false));
    }
}

/// True when `x` lies in the bounding box of `a b` (used after an exact collinearity test).
pub fn within_box(x: Point, a: Point, b: Point) -> bool {
    x.x >= a.x.min(b.x) && x.x <= a.x.max(b.x) && x.y >= a.y.min(b.y) && x.y <= a.y.max(b.y)
}

/// Classifies edge `e` against segment `p q`: false on a proper crossing, else records its
/// contacts (edge vertices on the segment, segment ends on the edge) with their rays, and keeps
/// an edge overlapping the segment in `collinear` (it passes through every contact inside the
/// overlap, not only its own).
pub fn classify(
    e: &Edge,
    p: Point,
    q: Point,
    contacts: &mut Vec<(Point, Ray)>,
    collinear: &mut Vec<Edge>,
) -> bool {
    let (oa, ob) = (orient(p, q, e.a), orient(p, q, e.b));
    if (oa > 0.0 && ob > 0.0) || (oa < 0.0 && ob < 0.0) {
        return true;
    }
    let (op, oq) = (orient(e.a, e.b, p), orient(e.a, e.b, q));
    if (op > 0.0 && oq > 0.0) || (op < 0.0 && oq < 0.0) {
        return true;
    }
    if oa * ob < 0.0 && op * oq < 0.0 {
        return false;
    }
    let before = contacts.len();
    let mut touch = |x: Point| for_rays(e, x, |r| contacts.push((x, r)));
    if oa == 0.0 && within_box(e.a, p, q) {
        touch(e.a);
    }
    if ob == 0.0 && within_box(e.b, p, q) {
        touch(e.b);
    }
    if op == 0.0 && within_box(p, e.a, e.b) {
        touch(p);
    }
    if oq == 0.0 && within_box(q, e.a, e.b) {
        touch(q);
    }
    if oa == 0.0 && ob == 0.0 && contacts.len() > before {
        collinear.push(*e);
    }
    true
}

/// Applies the passage rule at every contact strictly inside `p q` and the departure rule at
/// the two ends.
pub fn contacts_allow(
    contacts: &mut [(Point, Ray)],
    collinear: &[Edge],
    rays: &mut Vec<Ray>,
    p: Point,
    q: Point,
) -> bool {
    if contacts.is_empty() {
        return true;
    }
    contacts.sort_by(|(x, r), (y, s)| {
        x.x.total_cmp(&y.x)
            .then(x.y.total_cmp(&y.y))
            .then(r.obstacle.cmp(&s.obstacle))
    });
    let d = q - p;
    for group in contacts.chunk_by(|a, b| a.0 == b.0) {
        let x = group[0].0;
        rays.clear();
        rays.extend(group.iter().map(|(_, r)| *r));
        if !collinear.is_empty() {
            for e in collinear {
                for_rays(e, x, |r| rays.push(r));
            }
            rays.sort_by_key(|r| r.obstacle);
        }
        let blocked = if x == p {
            blocks_departure(rays, d)
        } else if x == q {
            blocks_departure(rays, -d)
        } else {
            blocks_passage(rays, d)
        };
        if blocked {
            return false;
        }
    }
    true
}
