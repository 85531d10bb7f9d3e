//! Caches of blocking edges for the segment checks of [`crate::visgraph`]: [`Blockers`], the
//! few edges that most recently blocked a segment from one fixed end (the current node of the
//! build, the start or the goal of a query), and [`FarBlocker`], the edge that last blocked a
//! segment ending at a node, kept per node by the build.
//!
//! Both only ever answer "blocked" on a proper crossing, evaluated with the `orient` values of
//! [`scenarios::math::segments_cross_properly`]; the segment predicate of
//! [`crate::visgraph::visibility`] finds that crossing too (its walk visits every edge near the segment),
//! so a cache hit never changes a verdict.

use scenarios::Point;
use scenarios::math::orient;

use crate::visgraph::edge_grid::Edge;

/// How many recent blocking edges the build tries before a full segment check.
const BLOCKERS: usize = 4;

/// The edges that most recently blocked a segment from a fixed end point `o` (the current
/// node in the build, the start or the goal in a query), most recent first, each with
/// `orient(a, b, o)`: the proper-crossing test of [`scenarios::math::segments_cross_properly`]
/// with the same values, in an order that rejects a miss after one `orient`.
#[derive(Debug, Clone, Default)]
pub struct Blockers {
    edges: Vec<(Point, Point, f64)>,
}

impl Blockers {
    /// Forgets every edge.
    pub fn clear(&mut self) {
        self.edges.clear();
    }

    /// Remembers edge `e` (which a segment from the fixed end `o` crossed), dropping the oldest.
    pub fn insert(&mut self, e: &Edge, o: Point) {
        if self.edges.len() == BLOCKERS {
            self.edges.pop();
        }
        self.edges.insert(0, (e.a, e.b, orient(e.a, e.b, o)));
    }

    /// True when `p q` properly crosses a remembered edge (it is then blocked); `other` is the
    /// end that is not the fixed one.
    pub fn blocks(&mut self, p: Point, q: Point, other: Point) -> bool {
        for k in 0..self.edges.len() {
            let (a, b, d) = self.edges[k];
            if d * orient(a, b, other) < 0.0 && orient(p, q, a) * orient(p, q, b) < 0.0 {
                // Move to the front by hand: `rotate_right` is an out-of-line call.
                for m in (0..k).rev() {
                    self.edges[m + 1] = self.edges[m];
                }
                self.edges[0] = (a, b, d);
                return true;
            }
        }
        false
    }
}

/// The edge that most recently blocked a segment ending at a node `o` from a lower node, with
/// `orient(a, b, o)`: later segments ending at `o` from nearby directions often cross it too.
#[derive(Debug, Clone, Copy)]
pub struct FarBlocker {
    /// The edge.
    pub edge: Edge,
    d: f64,
}

impl Default for FarBlocker {
    fn default() -> Self {
        let o = Point::origin();
        FarBlocker {
            edge: Edge {
                a: o,
                b: o,
                obstacle: 0,
            },
            d: 0.0,
        }
    }
}

impl FarBlocker {
    /// Remembers `edge`, which a segment ending at `o` crossed properly.
    pub fn new(edge: Edge, o: Point) -> Self {
        FarBlocker {
            edge,
            d: orient(edge.a, edge.b, o),
        }
    }

    /// True when `p o` properly crosses the edge (the values of
    /// [`scenarios::math::segments_cross_properly`]); never for the default (`d == 0`).
    pub fn blocks(&self, p: Point, o: Point) -> bool {
        let (a, b) = (self.edge.a, self.edge.b);
        (orient(a, b, p) * self.d < 0.0) & (orient(p, o, a) * orient(p, o, b) < 0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blockers_keep_the_most_recent_edges() {
        let edge = |x: f64| Edge {
            a: Point::new(x, -1.0),
            b: Point::new(x, 1.0),
            obstacle: 0,
        };
        let o = Point::new(0.0, 0.0);
        let mut b = Blockers::default();
        for k in 1..=BLOCKERS + 1 {
            b.insert(&edge(k as f64), o);
        }
        let q = Point::new(1.5, 0.0);
        assert!(!b.blocks(o, q, q), "the edge at x = 1 was dropped");
        let q = Point::new(2.5, 0.5);
        assert!(b.blocks(o, q, q));
        b.clear();
        assert!(!b.blocks(o, q, q));
    }

    #[test]
    fn far_blocker_is_the_proper_crossing_test() {
        let e = Edge {
            a: Point::new(5.0, -1.0),
            b: Point::new(5.0, 1.0),
            obstacle: 0,
        };
        let o = Point::new(10.0, 0.0);
        let far = FarBlocker::new(e, o);
        assert!(far.blocks(Point::new(0.0, 0.5), o));
        assert!(
            !far.blocks(Point::new(0.0, 3.0), o),
            "passes above the edge"
        );
        assert!(!far.blocks(Point::new(5.0, 1.0), o), "ends on the edge");
        assert!(!FarBlocker::default().blocks(Point::new(0.0, 0.0), o));
    }
}
