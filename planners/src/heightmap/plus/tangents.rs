//! The tangent filter of `heightmap+`'s corner offers: the corners of a region stored as a
//! struct of arrays (position and material sector, one array per coordinate, in the region
//! filing order of [`super::corners`]), and a branch-free pass over them that keeps the
//! corners an offer from a given origin could pass the tangent tests for.
//!
//! The tests are those of the corner search's offer, with the same floating-point operations:
//! the offer direction `d = c - o` is not zero, the line along `d` is tangent at the corner
//! `c` (`d` and `-d` outside its material sector, [`crate::visgraph::node::Node::is_tangent`]),
//! and at an origin that is a corner, tangent there too and turning round its material. The
//! negated direction is tested by the signs of the same two cross products (negation is exact
//! in floating point), so one pair of products serves both. The filter keeps exactly the
//! corners those tests accept; the offer repeats them, so the filter only spares it the
//! corners it would refuse.

use crate::visgraph::node::Node;
use scenarios::{Point, Vector};

/// Corners' positions and material sectors, one array per coordinate.
#[derive(Debug, Clone, Default)]
pub struct Tangents {
    x: Vec<f64>,
    y: Vec<f64>,
    c1x: Vec<f64>,
    c1y: Vec<f64>,
    c2x: Vec<f64>,
    c2y: Vec<f64>,
}

/// The rule at an origin that is a corner: its material sector `(c1, c2)`, the direction `dir`
/// it was reached along, and `side`, the sign of `dir x d` a taut path's next direction `d`
/// must not be below.
#[derive(Debug, Clone, Copy)]
pub struct Turn {
    /// Material lies within the sector from `.0` counter-clockwise to `.1` at the origin.
    pub hull: (Vector, Vector),
    /// The direction the origin was reached along.
    pub dir: Vector,
    /// `1.0` when the material is on the left of the path, `-1.0` on the right.
    pub side: f64,
}

impl Tangents {
    /// The arrays of `nodes[i]` for every `i` in `order`, in that order.
    pub fn new(nodes: &[Node], order: &[u32]) -> Self {
        let mut t = Tangents::default();
        for &i in order {
            let n = &nodes[i as usize];
            t.x.push(n.pos.x);
            t.y.push(n.pos.y);
            t.c1x.push(n.hull.0.x);
            t.c1y.push(n.hull.0.y);
            t.c2x.push(n.hull.1.x);
            t.c2y.push(n.hull.1.y);
        }
        t
    }

    /// Appends to `out` the entries `ids[i - lo]` of the corners `i` in `lo..hi` (positions in
    /// the order given to [`Tangents::new`]; `ids` has `hi - lo` entries, none `u32::MAX`) that an offer from `o`
    /// with the rule `turn` (`None` at the start) could pass the tangent tests for.
    pub fn select(
        &self,
        (lo, hi): (usize, usize),
        ids: &[u32],
        o: Point,
        turn: Option<Turn>,
        out: &mut Vec<u32>,
    ) {
        // A zero sector and direction make the origin's tests accept every direction: their
        // cross products are zeros, neither positive nor negative.
        let zero = Vector::zeros();
        let t = turn.unwrap_or(Turn {
            hull: (zero, zero),
            dir: zero,
            side: 1.0,
        });
        let (oc1, oc2) = t.hull;
        let n = hi - lo;
        let x = &self.x[lo..hi];
        let (y, ids) = (&self.y[lo..hi][..n], &ids[..n]);
        let (c1x, c1y) = (&self.c1x[lo..hi][..n], &self.c1y[lo..hi][..n]);
        let (c2x, c2y) = (&self.c2x[lo..hi][..n], &self.c2y[lo..hi][..n]);
        let start = out.len();
        out.resize(start + n, 0);
        let slots = &mut out[start..][..n];
        // Every slot is written (the id, or `u32::MAX` when refused), without branches, so
        // that the loop vectorises; the refused slots are squeezed out after.
        for i in 0..n {
            let (dx, dy) = (x[i] - o.x, y[i] - o.y);
            let a = c1x[i] * dy - c1y[i] * dx;
            let b = dx * c2y[i] - dy * c2x[i];
            let at_corner = (a > 0.0) & (b > 0.0) | (a < 0.0) & (b < 0.0);
            let oa = oc1.x * dy - oc1.y * dx;
            let ob = dx * oc2.y - dy * oc2.x;
            let at_origin = (oa > 0.0) & (ob > 0.0) | (oa < 0.0) & (ob < 0.0);
            let wrong_way = (t.dir.x * dy - t.dir.y * dx) * t.side < 0.0;
            let still = (dx == 0.0) & (dy == 0.0);
            let refused = at_corner | at_origin | wrong_way | still;
            slots[i] = ids[i] | u32::from(refused).wrapping_neg();
        }
        let mut len = start;
        for i in start..start + n {
            if out[i] != u32::MAX {
                out[len] = out[i];
                len += 1;
            }
        }
        out.truncate(len);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::visgraph::sectors::cross;

    fn node(x: f64, y: f64, c1: (f64, f64), c2: (f64, f64)) -> Node {
        Node {
            pos: Point::new(x, y),
            hull: (Vector::new(c1.0, c1.1), Vector::new(c2.0, c2.1)),
        }
    }

    /// The offer's tests, written as the search writes them.
    fn accepts(c: &Node, o: Point, turn: Option<(Node, Vector, f64)>) -> bool {
        let d = c.pos - o;
        if (d.x == 0.0 && d.y == 0.0) || !c.is_tangent(d) {
            return false;
        }
        turn.is_none_or(|(at, dir, side)| at.is_tangent(d) && cross(dir, d) * side >= 0.0)
    }

    #[test]
    fn keeps_exactly_the_corners_the_offer_tests_accept() {
        // Corners of a unit-square grid of squares, with their material sectors pointing
        // every way, offered from points around and on them.
        let mut nodes = Vec::new();
        let dirs = [(1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0)];
        for i in 0..5 {
            for j in 0..5 {
                let k = (i + j) % 4;
                nodes.push(node(i as f64, j as f64, dirs[k], dirs[(k + 1) % 4]));
            }
        }
        let order: Vec<u32> = (0..nodes.len() as u32).rev().collect();
        let t = Tangents::new(&nodes, &order);
        let ids: Vec<u32> = order.iter().map(|&i| i + 100).collect();
        let origins = [(-1.0, -1.0), (2.0, 2.0), (2.5, 0.5), (0.0, 3.0), (7.0, 1.0)];
        let turns = [
            None,
            Some((nodes[7], Vector::new(1.0, 0.5), 1.0)),
            Some((nodes[12], Vector::new(-0.3, 1.0), -1.0)),
        ];
        let mut kept_some = false;
        for &(x, y) in &origins {
            let o = Point::new(x, y);
            for turn in turns {
                let rule = turn.map(|(at, dir, side)| Turn {
                    hull: at.hull,
                    dir,
                    side,
                });
                let mut out = vec![7];
                t.select((0, order.len()), &ids, o, rule, &mut out);
                let want: Vec<u32> = std::iter::once(7)
                    .chain(
                        (order.iter())
                            .filter(|&&i| accepts(&nodes[i as usize], o, turn))
                            .map(|&i| i + 100),
                    )
                    .collect();
                assert_eq!(out, want, "from {o:?} with {turn:?}");
                kept_some |= out.len() > 1;
            }
        }
        assert!(kept_some);
    }

    #[test]
    fn a_sub_range_maps_to_its_ids() {
        let nodes = [
            node(0.0, 0.0, (1.0, 0.0), (0.0, 1.0)),
            node(5.0, 0.0, (0.0, 1.0), (-1.0, 0.0)),
            node(5.0, 5.0, (-1.0, 0.0), (0.0, -1.0)),
        ];
        let t = Tangents::new(&nodes, &[0, 1, 2]);
        let mut out = Vec::new();
        // From beyond the square's top-right corner, (5, 0) is tangent and (5, 5), seen along
        // the diagonal into the square, is not.
        t.select((1, 3), &[41, 42], Point::new(9.0, 9.0), None, &mut out);
        assert_eq!(out, vec![41]);
    }
}
