//! The supercover walk of a segment over an occupancy grid: every cell the segment passes
//! through, in the order it passes them, so a segment check never clips a blocked cell's corner.
//!
//! Coordinates are in cell units (world / cell size): cell `(i, j)` is the square
//! `[i, i+1] x [j, j+1]`. A segment **meets** a blocked cell when
//! 1. its relative interior enters the cell's open interior, or
//! 2. it runs (for a positive length) along a grid edge whose two cells are both blocked, or
//! 3. its relative interior passes through a grid vertex where two diagonally opposite cells, one
//!    on each side of the segment, are both blocked (a pinch, a zero-width gap).
//!
//! Running along a blocked cell's edge with a free cell on the other side, or touching a blocked
//! cell's corner, is allowed. Cells outside the grid count as blocked (so running along the
//! border beside a blocked cell meets it), and a segment with an endpoint outside the grid meets
//! the outside at once. Coordinates within `1e-9 x max(cols, rows)` of a grid line are snapped
//! onto it, so waypoints computed as `i * c` in world units land exactly on their corners.

mod rounding;

use rounding::{ceil_i, floor_i, is_integer, round};

/// What a walk did.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct WalkStats {
    /// Cells whose state the walk read (entered cells, both cells beside an edge run, both cells
    /// of a pinch test).
    pub cells: u64,
    /// True when the visitor asked to stop.
    pub stopped: bool,
}

/// A grid seen by the walk: its size and which cells are blocked.
pub trait Occupancy {
    /// Columns and rows.
    fn dims(&self) -> (usize, usize);
    /// True when cell `(i, j)` is blocked; cells outside the grid must answer true.
    fn blocked(&self, i: i64, j: i64) -> bool;
}

/// Walks the segment `a -> b` (cell units) and calls `visit(i, j)` for every blocked cell it
/// meets, in travel order (a cell may be reported more than once; outside cells are reported
/// with their out-of-range indices, an endpoint outside the grid as `(-1, -1)`). `visit` returns
/// false to stop the walk. Non-finite input counts as outside.
pub fn walk<G: Occupancy, V: FnMut(i64, i64) -> bool>(
    grid: &G,
    a: (f64, f64),
    b: (f64, f64),
    mut visit: V,
) -> WalkStats {
    let (cols, rows) = grid.dims();
    let eps = 1e-9 * cols.max(rows).max(1) as f64;
    let snap = |v: f64| {
        let r = round(v);
        if (v - r).abs() < eps { r } else { v }
    };
    let (x0, y0, x1, y1) = (snap(a.0), snap(a.1), snap(b.0), snap(b.1));
    let inside = |x: f64, y: f64| x >= 0.0 && y >= 0.0 && x <= cols as f64 && y <= rows as f64;
    let mut w = Walker {
        grid,
        visit: &mut visit,
        stats: WalkStats::default(),
    };
    if !(inside(x0, y0) && inside(x1, y1)) {
        w.stats.stopped = !(w.visit)(-1, -1);
        return w.stats;
    }
    if x0 == x1 && y0 == y1 {
        return w.stats;
    }
    if x0 == x1 {
        w.axis_run(x0, y0, y1, |u, v| (u, v));
    } else if y0 == y1 {
        w.axis_run(y0, x0, x1, |u, v| (v, u));
    } else {
        w.general(x0, y0, x1, y1, &snap);
    }
    w.stats
}

struct Walker<'a, G, V> {
    grid: &'a G,
    visit: &'a mut V,
    stats: WalkStats,
}

impl<G: Occupancy, V: FnMut(i64, i64) -> bool> Walker<'_, G, V> {
    /// Reads cell `(i, j)`; reports it when blocked. Returns false when the walk must stop.
    fn probe(&mut self, i: i64, j: i64) -> bool {
        self.stats.cells += 1;
        if self.grid.blocked(i, j) && !(self.visit)(i, j) {
            self.stats.stopped = true;
            return false;
        }
        true
    }

    /// Reads both cells; reports both when both are blocked.
    fn probe_pair(&mut self, p: (i64, i64), q: (i64, i64)) -> bool {
        self.stats.cells += 2;
        if self.grid.blocked(p.0, p.1) && self.grid.blocked(q.0, q.1) {
            for c in [p, q] {
                if !(self.visit)(c.0, c.1) {
                    self.stats.stopped = true;
                    return false;
                }
            }
        }
        true
    }

    /// A segment with constant first coordinate `u` from `v0` to `v1` in a frame where
    /// `to_ij(u, v)` gives the cell indices (identity for vertical segments, swapped for
    /// horizontal ones).
    fn axis_run(&mut self, u: f64, v0: f64, v1: f64, to_ij: impl Fn(i64, i64) -> (i64, i64)) {
        let (lo, hi) = (v0.min(v1), v0.max(v1));
        let (first, last) = (floor_i(lo), ceil_i(hi) - 1);
        let up = v1 > v0;
        let on_line = is_integer(u);
        let k = floor_i(u);
        for step in 0..=(last - first) {
            let m = if up { first + step } else { last - step };
            // The vertex between this unit piece and the previous one, strictly inside.
            let vert = if up { m } else { m + 1 };
            if on_line && step > 0 && (vert as f64) > lo && (vert as f64) < hi {
                let ok = self.probe_pair(to_ij(k - 1, vert - 1), to_ij(k, vert))
                    && self.probe_pair(to_ij(k - 1, vert), to_ij(k, vert - 1));
                if !ok {
                    return;
                }
            }
            let ok = if on_line {
                self.probe_pair(to_ij(k - 1, m), to_ij(k, m))
            } else {
                let (i, j) = to_ij(k, m);
                self.probe(i, j)
            };
            if !ok {
                return;
            }
        }
    }

    /// A segment neither vertical nor horizontal: column strips in travel order, the rows the
    /// segment crosses in each, and a pinch test where it crosses a strip border on a vertex.
    fn general(&mut self, x0: f64, y0: f64, x1: f64, y1: f64, snap: &impl Fn(f64) -> f64) {
        let (dx, dy) = (x1 - x0, y1 - y0);
        let y_at = |x: f64| {
            if x == x0 {
                y0
            } else if x == x1 {
                y1
            } else {
                snap(y0 + (x - x0) * dy / dx)
            }
        };
        let (xmin, xmax) = (x0.min(x1), x0.max(x1));
        let (first, last) = (floor_i(xmin), ceil_i(xmax) - 1);
        let right = dx > 0.0;
        let same_sign = (dx > 0.0) == (dy > 0.0);
        // y where the segment enters the strip: the previous strip's exit (the same x).
        let mut y_in = y_at(if right { xmin } else { xmax });
        for step in 0..=(last - first) {
            let i = if right { first + step } else { last - step };
            let (xa, xb) = ((i as f64).max(xmin), ((i + 1) as f64).min(xmax));
            let y_out = y_at(if right { xb } else { xa });
            if step > 0 {
                // The strip border k = i (right) or i + 1 (left), where y is y_in.
                let k = if right { i } else { i + 1 };
                if is_integer(y_in) {
                    let m = y_in as i64;
                    let (p, q) = if same_sign {
                        ((k - 1, m), (k, m - 1))
                    } else {
                        ((k - 1, m - 1), (k, m))
                    };
                    if !self.probe_pair(p, q) {
                        return;
                    }
                }
            }
            let (lo, hi) = (y_in.min(y_out), y_in.max(y_out));
            y_in = y_out;
            let (r0, r1) = (floor_i(lo), ceil_i(hi) - 1);
            for s in 0..=(r1 - r0).max(-1) {
                let j = if dy > 0.0 { r0 + s } else { r1 - s };
                if !self.probe(i, j) {
                    return;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Cells(usize, usize, Vec<(i64, i64)>);

    impl Occupancy for Cells {
        fn dims(&self) -> (usize, usize) {
            (self.0, self.1)
        }
        fn blocked(&self, i: i64, j: i64) -> bool {
            i < 0 || j < 0 || i >= self.0 as i64 || j >= self.1 as i64 || self.2.contains(&(i, j))
        }
    }

    fn met(g: &Cells, a: (f64, f64), b: (f64, f64)) -> Vec<(i64, i64)> {
        let mut out = Vec::new();
        walk(g, a, b, |i, j| {
            out.push((i, j));
            true
        });
        out
    }

    #[test]
    fn enters_cells_in_order() {
        let g = Cells(10, 10, vec![(2, 1), (5, 2)]);
        assert_eq!(met(&g, (0.5, 0.5), (8.5, 4.0)), vec![(2, 1), (5, 2)]);
        assert_eq!(met(&g, (8.5, 4.0), (0.5, 0.5)), vec![(5, 2), (2, 1)]);
    }

    #[test]
    fn corner_touch_and_edge_run_are_allowed() {
        let g = Cells(10, 10, vec![(3, 3)]);
        assert!(met(&g, (2.0, 2.0), (3.0, 3.0)).is_empty());
        assert!(met(&g, (1.0, 3.0), (6.0, 3.0)).is_empty());
        assert!(met(&g, (4.0, 1.0), (4.0, 8.0)).is_empty());
        assert!(met(&g, (2.0, 6.0), (6.0, 2.0)).is_empty());
        assert_eq!(met(&g, (2.0, 5.0), (5.0, 2.0)), vec![(3, 3)]);
        assert_eq!(met(&g, (2.5, 2.5), (4.5, 4.5)), vec![(3, 3)]);
    }

    #[test]
    fn pinch_and_double_edge_meet() {
        let g = Cells(10, 10, vec![(3, 4), (4, 3)]);
        assert_eq!(met(&g, (2.0, 2.0), (6.0, 6.0)), vec![(3, 4), (4, 3)]);
        assert_eq!(met(&g, (4.0, 1.0), (4.0, 8.0)), vec![(3, 4), (4, 3)]);
        let wall = Cells(10, 10, vec![(3, 4), (4, 4)]);
        assert!(met(&wall, (1.0, 4.0), (8.0, 4.0)).is_empty());
        assert_eq!(met(&wall, (4.0, 5.0), (4.0, 3.0)), vec![(3, 4), (4, 4)]);
    }

    #[test]
    fn border_rules() {
        let g = Cells(10, 10, vec![(0, 5)]);
        assert!(met(&g, (0.0, 0.0), (0.0, 4.0)).is_empty());
        assert!(met(&g, (0.0, 0.0), (0.0, 9.0)).contains(&(0, 5)));
        assert_eq!(met(&g, (-0.5, 0.0), (1.0, 1.0)), vec![(-1, -1)]);
        assert!(met(&g, (10.0, 10.0), (0.0, 0.0)).is_empty());
    }

    #[test]
    fn stops_and_counts() {
        let g = Cells(10, 10, vec![(2, 0), (4, 0)]);
        let mut n = 0;
        let s = walk(&g, (0.5, 0.5), (9.5, 0.5), |_, _| {
            n += 1;
            false
        });
        assert!(s.stopped);
        assert_eq!((n, s.cells), (1, 3));
        let s = walk(&g, (0.5, 1.5), (9.5, 1.5), |_, _| false);
        assert_eq!((s.stopped, s.cells), (false, 10));
    }
}
