//! The per-row work of [`super::rasterise_obstacle`]: which row bands an edge meets, the
//! x-extent of its piece in each and its middle-line crossing, and the exact column range a
//! closed x-interval blocks.

use crate::grid::Grid;
use crate::math::Point;
use crate::obstacle::Obstacle;

/// Where [`edge_rows`] puts what it finds in a row `j`: an edge piece's x-extent `[a, b]`, or a
/// middle-line crossing `x`.
pub(super) trait Sink {
    fn span(&mut self, j: usize, a: f64, b: f64);
    fn cross(&mut self, j: usize, x: f64);
}

/// Widens each row's hull (rows from `j0`).
pub(super) struct Hulls<'a> {
    pub(super) hulls: &'a mut [(f64, f64)],
    pub(super) j0: usize,
}

impl Sink for Hulls<'_> {
    fn span(&mut self, j: usize, a: f64, b: f64) {
        let h = &mut self.hulls[j - self.j0];
        h.0 = if a < h.0 { a } else { h.0 };
        h.1 = if b > h.1 { b } else { h.1 };
    }

    /// Nothing: a crossing lies on the edge piece inside the band, and the rounded `x_at` is
    /// monotone in `y`, so its x is already inside that piece's span.
    fn cross(&mut self, _: usize, _: f64) {}
}

/// Fills each span at once and keeps the crossings for sorting.
pub(super) struct Spans<'a> {
    pub(super) grid: &'a mut Grid,
    pub(super) crossings: &'a mut Vec<(u32, f64)>,
}

impl Sink for Spans<'_> {
    fn span(&mut self, j: usize, a: f64, b: f64) {
        block_columns(self.grid, j, a, b);
    }

    fn cross(&mut self, j: usize, x: f64) {
        self.crossings.push((j as u32, x));
    }
}

/// [`edge_rows`] for every edge of every ring of `ob`.
pub(super) fn for_each_edge(ob: &Obstacle, c: f64, rows: (usize, usize), sink: &mut impl Sink) {
    for ring in ob.rings() {
        let mut a = ring[ring.len() - 1];
        for &b in ring {
            edge_rows(a, b, c, rows, sink);
            a = b;
        }
    }
}

/// True when the ring's y-coordinates rise and fall once around it (so every horizontal line
/// crosses it at most twice under the half-open crossing rule).
pub(super) fn y_monotone(ring: &[Point]) -> bool {
    let (mut first, mut last, mut turns) = (0i8, 0i8, 0);
    let mut a = ring[ring.len() - 1];
    for &b in ring {
        let s = if b.y > a.y { 1 } else { -i8::from(b.y < a.y) };
        if s != 0 {
            turns += i32::from(last != 0 && s != last);
            first = if first == 0 { s } else { first };
            last = s;
        }
        a = b;
    }
    turns + i32::from(first != last) <= 2
}

/// The edge `a -> b` in the row bands `j0..j1` (cell side `c`) it meets (`yhi > j c` and
/// `ylo < (j + 1) c`): hands `sink` the x-extent of its part inside each band and the x
/// of its crossing with each band's middle line (half-open: one endpoint above, one not).
fn edge_rows(a: Point, b: Point, c: f64, (j0, j1): (usize, usize), sink: &mut impl Sink) {
    let (ylo, yhi) = (a.y.min(b.y), a.y.max(b.y));
    let clamp = |f: f64, lo: usize| {
        if f <= lo as f64 {
            lo
        } else if f >= j1 as f64 {
            j1
        } else {
            f as usize
        }
    };
    // First row with ylo < (j + 1) c, then first row from there with !(yhi > j c): the
    // truncated quotients are within a step (two for the end) of them, as in `block_columns`.
    let mut ja = clamp(ylo / c, j0);
    if ja > j0 && ylo < ja as f64 * c {
        ja -= 1;
    } else if ja < j1 && ylo >= (ja + 1) as f64 * c {
        ja += 1;
    }
    let mut jb = clamp(yhi / c, ja);
    if jb > ja && yhi <= (jb - 1) as f64 * c {
        jb -= 1;
    } else {
        for _ in 0..2 {
            if jb < j1 && yhi > jb as f64 * c {
                jb += 1;
            }
        }
    }
    debug_assert!(ja == j0 || ylo >= ja as f64 * c);
    debug_assert!(ja == j1 || ylo < (ja + 1) as f64 * c);
    debug_assert!(jb == ja || yhi > (jb - 1) as f64 * c);
    debug_assert!(jb == j1 || yhi <= jb as f64 * c);
    if a.y == b.y {
        for j in ja..jb {
            sink.span(j, a.x.min(b.x), a.x.max(b.x));
        }
        return;
    }
    let x_at = |y: f64| a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y);
    // A band's top is the next band's bottom (the same product), so each boundary's x is
    // computed once; a vertical edge's x_at is a.x (+ 0, the same cells).
    let vertical = a.x == b.x;
    let mut xa = if vertical {
        a.x + 0.0
    } else {
        x_at(ylo.max(ja as f64 * c))
    };
    for j in ja..jb {
        let (y0, y1) = (j as f64 * c, (j + 1) as f64 * c);
        let xb = if vertical { xa } else { x_at(yhi.min(y1)) };
        sink.span(j, xa.min(xb), xa.max(xb));
        let mid = 0.5 * (y0 + y1);
        if (a.y > mid) != (b.y > mid) {
            sink.cross(j, if vertical { xa } else { x_at(mid) });
        }
        xa = xb;
    }
}

/// Blocks the cells `i` of row `j` with `i c < b` and `a < (i + 1) c`, from `floor(a / c)` on
/// (`a <= b`): the columns whose open x-interval overlaps the closed interval `[a, b]`; a
/// zero-width interval strictly inside a column blocks that column. Both tests are monotone in
/// `i`, so the cells form one range, filled at once.
///
/// The range ends come from `a / c` and `b / c` truncated (`as usize` saturates, so the start is
/// `floor(a / c).max(0)`), moved by the exact tests: a quotient and a product are each within
/// half an ulp, so for indices below 2^50 the start moves at most one step and the end, first
/// index with `!(e c < b)`, lies within two steps above `b / c` truncated. No loop, no libm call.
pub(super) fn block_columns(grid: &mut Grid, j: usize, a: f64, b: f64) {
    let (c, cols) = (grid.cell_size(), grid.cols());
    let mut s = (a / c) as usize;
    if s < cols && a >= (s + 1) as f64 * c {
        s += 1;
    }
    let s = s.min(cols);
    let mut e = ((b / c) as usize).clamp(s, cols);
    if e < cols && (e as f64) * c < b {
        e += 1;
        if e < cols && (e as f64) * c < b {
            e += 1;
        }
    }
    debug_assert!(s == cols || a < (s + 1) as f64 * c);
    debug_assert!(e == s || (e - 1) as f64 * c < b);
    debug_assert!(e == cols || (e as f64) * c >= b);
    if s < e {
        grid.block_row_span(j, s, e);
    }
}
