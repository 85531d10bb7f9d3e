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
//!
//! The corners of a region come in [`Block`]s of at most [`BLOCK`] consecutive ones, each with
//! its bounding box (the caller files a region's corners in a space-filling-curve order, so a
//! block is compact). Two box tests let the search skip a block whole: the distance from the
//! origin to the box bounds every corner's distance from below
//! ([`Block::distance_below`]), and a box that lies wholly on the side a taut path cannot turn
//! to, or wholly inside the origin's material sector or its opposite, holds no corner the
//! origin's rule accepts ([`Block::refused_by`]). Both leave a relative
//! margin of `1e-9`, far above the rounding of the per-corner arithmetic, so a corner they
//! skip is one its own tests would refuse.

use crate::visgraph::node::Node;
use scenarios::{Point, Vector};

/// How many corners a block holds at most.
pub const BLOCK: usize = 16;

/// A run of consecutive corners (positions `lo..hi` in the filing order) and their bounding
/// box, lowest corner first.
#[derive(Debug, Clone, Copy)]
pub struct Block {
    /// The first corner's position.
    pub lo: usize,
    /// One past the last corner's position.
    pub hi: usize,
    /// The corners' bounding box, lowest corner first.
    pub bbox: (Point, Point),
}

/// Relative margin of the box tests (see the module doc).
const MARGIN: f64 = 1e-9;

impl Block {
    /// A lower bound of the distance from `o` to every corner of the block, as computed by
    /// `(c - o).norm()`: the distance to the box, shrunk by the relative margin.
    pub fn distance_below(&self, o: Point) -> f64 {
        let (lo, hi) = self.bbox;
        let gap = Vector::new(
            (lo.x - o.x).max(o.x - hi.x).max(0.0),
            (lo.y - o.y).max(o.y - hi.y).max(0.0),
        );
        gap.norm() * (1.0 - MARGIN)
    }

    /// True when the origin's rule `turn` refuses every corner `c` of the block, `d = c - o`:
    /// `cross(dir, d) * side < 0` for all of them (the path would turn the wrong way), or `d`
    /// strictly inside the origin's material sector for all of them, or strictly inside the
    /// opposite sector for all of them (the line is not tangent at the origin). Each is decided
    /// on the box with the margin.
    pub fn refused_by(&self, o: Point, turn: &Turn) -> bool {
        let (c1, c2) = turn.hull;
        let (_, turn_hi, turn_m) = self.cross_range(turn.dir * turn.side, o);
        let (a_lo, a_hi, a_m) = self.cross_range(c1, o);
        // `cross(d, c2) = -cross(c2, d)`.
        let (b_lo, b_hi, b_m) = self.cross_range(c2, o);
        turn_hi < -turn_m || (a_lo > a_m && b_hi < -b_m) || (a_hi < -a_m && b_lo > b_m)
    }

    /// The least and largest values over the box of `cross(u, c - o) = u.x (c.y - o.y) -
    /// u.y (c.x - o.x)` (linear in `c`, so taken at the box corners the coefficients' signs
    /// pick), and the margin: `MARGIN` times the largest magnitude of the terms.
    fn cross_range(&self, u: Vector, o: Point) -> (f64, f64, f64) {
        let (lo, hi) = self.bbox;
        let at = |cx: f64, cy: f64| u.x * (cy - o.y) - u.y * (cx - o.x);
        let (y_hi, y_lo) = if u.x > 0.0 {
            (hi.y, lo.y)
        } else {
            (lo.y, hi.y)
        };
        let (x_hi, x_lo) = if u.y > 0.0 {
            (lo.x, hi.x)
        } else {
            (hi.x, lo.x)
        };
        let reach_x = (lo.x - o.x).abs().max((hi.x - o.x).abs());
        let reach_y = (lo.y - o.y).abs().max((hi.y - o.y).abs());
        let margin = MARGIN * (u.x.abs() + u.y.abs()) * (reach_x + reach_y);
        (at(x_lo, y_lo), at(x_hi, y_hi), margin)
    }
}

/// Corners' positions and material sectors, one array per coordinate, and their blocks.
#[derive(Debug, Clone, Default)]
pub struct Tangents {
    x: Vec<f64>,
    y: Vec<f64>,
    c1x: Vec<f64>,
    c1y: Vec<f64>,
    c2x: Vec<f64>,
    c2y: Vec<f64>,
    blocks: Vec<Block>,
    /// Per group of [`Tangents::new`]: its index range in `blocks`.
    group_blocks: Vec<(u32, u32)>,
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
    /// The arrays of `nodes[i]` for every `i` in `order`, in that order, cut into blocks of at
    /// most [`BLOCK`] within each group of `groups` (index ranges into `order`, disjoint).
    pub fn new(nodes: &[Node], order: &[u32], groups: &[(u32, u32)]) -> Self {
        let with = || Vec::with_capacity(order.len());
        let mut t = Tangents {
            x: with(),
            y: with(),
            c1x: with(),
            c1y: with(),
            c2x: with(),
            c2y: with(),
            blocks: Vec::with_capacity(order.len() / BLOCK + groups.len()),
            group_blocks: Vec::with_capacity(groups.len()),
        };
        for &(lo, hi) in groups {
            let first = t.blocks.len() as u32;
            for start in (lo as usize..hi as usize).step_by(BLOCK) {
                let end = (start + BLOCK).min(hi as usize);
                let inf = f64::INFINITY;
                let mut bbox = (Point::new(inf, inf), Point::new(-inf, -inf));
                for &i in &order[start..end] {
                    let p = nodes[i as usize].pos;
                    bbox.0 = Point::new(bbox.0.x.min(p.x), bbox.0.y.min(p.y));
                    bbox.1 = Point::new(bbox.1.x.max(p.x), bbox.1.y.max(p.y));
                }
                t.blocks.push(Block {
                    lo: start,
                    hi: end,
                    bbox,
                });
            }
            t.group_blocks.push((first, t.blocks.len() as u32));
        }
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

    /// The blocks of group `g` (in [`Tangents::new`]'s order) and the index of the first of
    /// them among all blocks.
    pub fn blocks(&self, g: usize) -> (usize, &[Block]) {
        let (lo, hi) = self.group_blocks[g];
        (lo as usize, &self.blocks[lo as usize..hi as usize])
    }

    /// How many blocks there are in all.
    pub fn block_count(&self) -> usize {
        self.blocks.len()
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
        let t = Tangents::new(&nodes, &order, &[(0, order.len() as u32)]);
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
        let t = Tangents::new(&nodes, &[0, 1, 2], &[(0, 1), (1, 3)]);
        let (first, blocks) = t.blocks(1);
        assert_eq!(
            (first, blocks.len(), blocks[0].lo, blocks[0].hi),
            (1, 1, 1, 3)
        );
        assert_eq!(t.block_count(), 2);
        let mut out = Vec::new();
        // From beyond the square's top-right corner, (5, 0) is tangent and (5, 5), seen along
        // the diagonal into the square, is not.
        t.select((1, 3), &[41, 42], Point::new(9.0, 9.0), None, &mut out);
        assert_eq!(out, vec![41]);
    }

    #[test]
    fn the_box_tests_never_skip_a_corner_its_own_tests_accept() {
        let mut nodes = Vec::new();
        for i in 0..40 {
            let (x, y) = (f64::from(i % 7) * 1.3 + 10.0, f64::from(i / 7) * 0.9 - 3.0);
            nodes.push(node(x, y, (1.0, 0.0), (0.0, 1.0)));
        }
        let order: Vec<u32> = (0..40).collect();
        let t = Tangents::new(&nodes, &order, &[(0, 40)]);
        let (_, blocks) = t.blocks(0);
        assert_eq!(blocks.len(), 3);
        let mut skipped = 0;
        for (ox, oy) in [(0.0, 0.0), (12.0, -1.0), (30.0, 5.0), (13.9, 1.5)] {
            let o = Point::new(ox, oy);
            let rules = [
                ((1.0, 0.0, 1.0), ((0.0, 0.0), (0.0, 0.0))),
                ((0.3, -1.0, -1.0), ((1.0, 0.0), (0.0, 1.0))),
                ((-1.0, 0.2, 1.0), ((0.0, -1.0), (1.0, 0.1))),
                ((0.0, 1.0, 1.0), ((-1.0, -1.0), (1.0, -1.0))),
            ];
            for ((dx, dy, side), (c1, c2)) in rules {
                let dir = Vector::new(dx, dy);
                let hull = (Vector::new(c1.0, c1.1), Vector::new(c2.0, c2.1));
                let turn = Turn { hull, dir, side };
                let at = Node { pos: o, hull };
                for b in blocks {
                    let refused = |i: usize| {
                        let d = nodes[i].pos - o;
                        cross(dir, d) * side < 0.0 || !at.is_tangent(d)
                    };
                    if b.refused_by(o, &turn) {
                        skipped += 1;
                        assert!((b.lo..b.hi).all(refused));
                    }
                    let near = (b.lo..b.hi).map(|i| (nodes[i].pos - o).norm());
                    assert!(near.fold(f64::INFINITY, f64::min) >= b.distance_below(o));
                }
            }
        }
        assert!(skipped > 0);
    }
}
