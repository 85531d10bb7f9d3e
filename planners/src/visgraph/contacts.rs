//! The contacts of one segment with the obstacle edges, for [`crate::visgraph::visibility`]: classifying
//! an edge against the segment (proper crossing, or contacts at edge vertices and segment ends
//! with the boundary rays there), and applying the passage and departure rules of
//! [`crate::visgraph::sectors`] at every contact point.

use scenarios::{Point, Vector, math::orient};

use crate::visgraph::edge_grid::Edge;
use crate::visgraph::passage::PassageMemo;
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
    record_contacts(e, p, q, [oa, ob, op, oq], contacts, collinear);
    true
}

/// Records the contacts of edge `e` with segment `p q` (edge vertices on the segment, segment
/// ends on the edge) with their rays, and keeps the edge in `collinear` when it overlaps the
/// segment. `o` holds `[orient(p, q, a), orient(p, q, b), orient(a, b, p), orient(a, b, q)]`.
/// Contract: the edge neither misses the segment on one side nor crosses it properly (the
/// tests [`classify`] makes first).
pub fn record_contacts(
    e: &Edge,
    p: Point,
    q: Point,
    [oa, ob, op, oq]: [f64; 4],
    contacts: &mut Vec<(Point, Ray)>,
    collinear: &mut Vec<Edge>,
) {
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
}

/// `f64::total_cmp` as an unsigned integer key (the same order).
fn total_key(v: f64) -> u64 {
    let bits = v.to_bits() as i64;
    ((bits ^ (((bits >> 63) as u64) >> 1) as i64) as u64) ^ (1 << 63)
}

/// Applies the passage rule at every contact strictly inside `p q` and the departure rule at
/// the two ends. The contacts are visited in the order of a stable sort by point (`(x, y)`,
/// `f64::total_cmp`) and obstacle; `order` is a reusable buffer for that sort (an unstable
/// sort of integer keys that carry each contact's index, so it needs no scratch allocation).
/// `memo`, given only for an axis-parallel segment whose coordinates are in the memo's range
/// (with its direction class, see [`crate::visgraph::passage`]), holds the passage verdicts
/// of earlier such segments at the same points and direction and receives the new ones.
pub fn contacts_allow(
    contacts: &[(Point, Ray)],
    collinear: &[Edge],
    rays: &mut Vec<Ray>,
    order: &mut Vec<(u64, u64, u64)>,
    (p, q): (Point, Point),
    mut memo: Option<(&mut PassageMemo, u8)>,
) -> bool {
    if contacts.is_empty() {
        return true;
    }
    order.clear();
    order.extend(contacts.iter().enumerate().map(|(k, (x, r))| {
        (
            total_key(x.x),
            total_key(x.y),
            (u64::from(r.obstacle) << 32) | k as u64,
        )
    }));
    order.sort_unstable();
    let d = q - p;
    let at = |o: &(u64, u64, u64)| contacts[(o.2 & 0xffff_ffff) as usize];
    // The collinear edges' boxes, `[min x, max x, min y, max y]` as `within_box` takes them.
    let boxes: Vec<[f64; 4]> = (collinear.iter())
        .map(|e| {
            [
                e.a.x.min(e.b.x),
                e.a.x.max(e.b.x),
                e.a.y.min(e.b.y),
                e.a.y.max(e.b.y),
            ]
        })
        .collect();
    for group in order.chunk_by(|a, b| at(a).0 == at(b).0) {
        let x = at(&group[0]).0;
        let interior = x != p && x != q;
        if let Some((m, class)) = memo.as_ref().filter(|_| interior) {
            match m.get(x, *class) {
                Some(true) => return false,
                Some(false) => continue,
                None => {}
            }
        }
        rays.clear();
        rays.extend(group.iter().map(|o| at(o).1));
        if !collinear.is_empty() {
            let before = rays.len();
            // `for_rays` yields nothing at a point outside the edge's box.
            let inside = |b: &[f64; 4]| x.x >= b[0] && x.x <= b[1] && x.y >= b[2] && x.y <= b[3];
            for (e, _) in collinear.iter().zip(&boxes).filter(|(_, b)| inside(b)) {
                for_rays(e, x, |r| rays.push(r));
            }
            // A stable sort of rays already in obstacle order would leave them as they are.
            if rays.len() > before || !rays.is_sorted_by_key(|r| r.obstacle) {
                rays.sort_by_key(|r| r.obstacle);
            }
        }
        let blocked = if x == p {
            blocks_departure(rays, d)
        } else if x == q {
            blocks_departure(rays, -d)
        } else {
            blocks_passage(rays, d)
        };
        if let Some((m, class)) = memo.as_mut().filter(|_| interior) {
            m.set(x, *class, blocked);
        }
        if blocked {
            return false;
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn total_key_orders_like_total_cmp() {
        let vals = [-3.5, -0.0, 0.0, 1e-300, 2.0, 1e300, -1e-300, f64::INFINITY];
        for a in vals {
            for b in vals {
                assert_eq!(total_key(a).cmp(&total_key(b)), a.total_cmp(&b), "{a} {b}");
            }
        }
    }
}
