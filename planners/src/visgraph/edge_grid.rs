//! A uniform grid over the workspace that buckets obstacle edges, so a segment check only tests
//! the edges near the segment (the spatial index of `visgraph`).
//!
//! Every edge is registered in each cell its bounding box overlaps, padded by a small margin, and
//! a segment visits the conservative supercover of cells it passes near (column by column), so
//! an edge that touches the segment is always among the candidates, even when the contact lies
//! exactly on a cell boundary.

use scenarios::Point;

/// One directed obstacle edge `a -> b`, the obstacle's interior on its left.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Edge {
    /// Start vertex.
    pub a: Point,
    /// End vertex.
    pub b: Point,
    /// Which obstacle (or border side) the edge belongs to; the material rule is per obstacle.
    pub obstacle: u32,
}

/// Edges bucketed by a uniform grid over `[0, W] x [0, H]` (compressed rows of edge indices).
#[derive(Debug, Clone)]
pub struct EdgeGrid {
    edges: Vec<Edge>,
    cell: f64,
    inv_cell: f64,
    pad: f64,
    cols: usize,
    rows: usize,
    offsets: Vec<u32>,
    items: Vec<u32>,
}

impl EdgeGrid {
    /// Buckets `edges` over the workspace `[0, width] x [0, height]` (both positive). Edges
    /// wholly outside the closed workspace are kept in [`EdgeGrid::edges`] but never returned
    /// by cell queries, since no segment inside the workspace can meet them.
    pub fn new(edges: Vec<Edge>, width: f64, height: f64) -> Self {
        let area = width * height;
        let target = (edges.len().max(1) as f64).clamp(1.0, 1_048_576.0);
        let cell = (area / target).sqrt().max(width.max(height) / 1024.0);
        let cols = ((width / cell).ceil() as usize).max(1);
        let rows = ((height / cell).ceil() as usize).max(1);
        let pad = 1e-9 * width.max(height);
        let mut grid = EdgeGrid {
            edges,
            cell,
            inv_cell: 1.0 / cell,
            pad,
            cols,
            rows,
            offsets: vec![0; cols * rows + 1],
            items: Vec::new(),
        };
        grid.fill();
        grid
    }

    fn fill(&mut self) {
        let mut counts = vec![0u32; self.cols * self.rows];
        let ranges: Vec<_> = self.edges.iter().map(|e| self.edge_cells(e)).collect();
        for (c0, c1, r0, r1) in ranges.iter().flatten().copied() {
            for r in r0..=r1 {
                for c in c0..=c1 {
                    counts[r * self.cols + c] += 1;
                }
            }
        }
        for (k, n) in counts.iter().enumerate() {
            self.offsets[k + 1] = self.offsets[k] + n;
        }
        let mut next: Vec<u32> = self.offsets[..counts.len()].to_vec();
        self.items = vec![0; self.offsets[counts.len()] as usize];
        for (id, range) in ranges.iter().enumerate() {
            let Some((c0, c1, r0, r1)) = *range else {
                continue;
            };
            for r in r0..=r1 {
                for c in c0..=c1 {
                    let slot = &mut next[r * self.cols + c];
                    self.items[*slot as usize] = id as u32;
                    *slot += 1;
                }
            }
        }
    }

    /// The cell block `(c0, c1, r0, r1)` an edge's padded box overlaps, or `None` when it lies
    /// wholly outside the workspace.
    fn edge_cells(&self, e: &Edge) -> Option<(usize, usize, usize, usize)> {
        let (w, h) = (self.cols as f64 * self.cell, self.rows as f64 * self.cell);
        let (x0, x1) = (e.a.x.min(e.b.x) - self.pad, e.a.x.max(e.b.x) + self.pad);
        let (y0, y1) = (e.a.y.min(e.b.y) - self.pad, e.a.y.max(e.b.y) + self.pad);
        if x1 < 0.0 || y1 < 0.0 || x0 > w || y0 > h {
            return None;
        }
        let (c0, c1) = self.span(x0, x1, self.cols);
        let (r0, r1) = self.span(y0, y1, self.rows);
        Some((c0, c1, r0, r1))
    }

    /// Cell indices covering `[lo, hi]` along one axis with `n` cells, clamped (the cast
    /// truncates, which is the floor for non-negative values; negatives and NaN clamp to 0).
    /// Casting to `i64` and clamping gives the same indices as a saturating `usize` cast with
    /// fewer instructions.
    #[inline]
    fn span(&self, lo: f64, hi: f64, n: usize) -> (usize, usize) {
        let top = n as i64 - 1;
        let clamp = |v: f64| ((v * self.inv_cell) as i64).clamp(0, top) as usize;
        (clamp(lo), clamp(hi))
    }

    /// All edges, indexed as the ids the cell queries return.
    pub fn edges(&self) -> &[Edge] {
        &self.edges
    }

    /// The number of edge slots a cell query can return ids below (for mark buffers).
    pub fn len(&self) -> usize {
        self.edges.len()
    }

    /// True when there are no edges.
    pub fn is_empty(&self) -> bool {
        self.edges.is_empty()
    }

    fn cell_items(&self, c: usize, r: usize) -> &[u32] {
        let k = r * self.cols + c;
        &self.items[self.offsets[k] as usize..self.offsets[k + 1] as usize]
    }

    /// Calls `visit` with the edge ids of every cell within the padding of point `p`.
    pub fn near_point(&self, p: Point, mut visit: impl FnMut(&[u32])) {
        let (c0, c1) = self.span(p.x - self.pad, p.x + self.pad, self.cols);
        let (r0, r1) = self.span(p.y - self.pad, p.y + self.pad, self.rows);
        for r in r0..=r1 {
            for c in c0..=c1 {
                visit(self.cell_items(c, r));
            }
        }
    }

    /// Calls `visit` with the edge ids of every cell the segment `p q` passes within the padding
    /// of, walking from `p`'s end towards `q`'s; stops early, returning false, when `visit` does.
    /// An id may be reported by several cells.
    pub fn along_segment(&self, p: Point, q: Point, mut visit: impl FnMut(&[u32]) -> bool) -> bool {
        let (xmin, xmax) = (lesser(p.x, q.x), greater(p.x, q.x));
        let (c0, c1) = self.span(xmin - self.pad, xmax + self.pad, self.cols);
        let (dx, dy) = (q.x - p.x, q.y - p.y);
        let slope = if dx == 0.0 { 0.0 } else { dy / dx };
        // A subnormal `dx` can make the slope infinite: such a segment is walked as vertical
        // (every row between its ends, a superset of the cells it passes), so below no value
        // is NaN and the one-compare `lesser`/`greater` equal `f64::min`/`max`.
        let vertical = dx == 0.0 || !slope.is_finite();
        let (forward, up) = (dx >= 0.0, dy >= 0.0);
        let (ymin, ymax) = (lesser(p.y, q.y), greater(p.y, q.y));
        for k in 0..=(c1 - c0) {
            let c = if forward { c0 + k } else { c1 - k };
            let (ylo, yhi) = if vertical {
                (ymin, ymax)
            } else {
                let lo = greater(c as f64 * self.cell - self.pad, xmin);
                let hi = lesser((c + 1) as f64 * self.cell + self.pad, xmax);
                let (ya, yb) = (p.y + slope * (lo - p.x), p.y + slope * (hi - p.x));
                (greater(lesser(ya, yb), ymin), lesser(greater(ya, yb), ymax))
            };
            let (r0, r1) = self.span(ylo - self.pad, yhi + self.pad, self.rows);
            let base = r0 * self.cols + c;
            for m in 0..=(r1 - r0) {
                let r = if up { m } else { r1 - r0 - m };
                let cell = base + r * self.cols;
                let ids = &self.items[self.offsets[cell] as usize..self.offsets[cell + 1] as usize];
                if !ids.is_empty() && !visit(ids) {
                    return false;
                }
            }
        }
        true
    }
}

/// The smaller of two numbers that are not NaN (one compare, unlike the NaN-aware `f64::min`).
#[inline]
fn lesser(a: f64, b: f64) -> f64 {
    if b < a { b } else { a }
}

/// The larger of two numbers that are not NaN.
#[inline]
fn greater(a: f64, b: f64) -> f64 {
    if b > a { b } else { a }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn edge(ax: f64, ay: f64, bx: f64, by: f64) -> Edge {
        Edge {
            a: Point::new(ax, ay),
            b: Point::new(bx, by),
            obstacle: 0,
        }
    }

    fn ids_along(g: &EdgeGrid, p: Point, q: Point) -> Vec<u32> {
        let mut out = Vec::new();
        g.along_segment(p, q, |ids| {
            out.extend_from_slice(ids);
            true
        });
        out.sort();
        out.dedup();
        out
    }

    #[test]
    fn segment_finds_edges_it_touches_and_skips_far_ones() {
        let edges: Vec<Edge> = (0..100)
            .map(|k| {
                let x = (k % 10) as f64 * 10.0 + 1.0;
                let y = (k / 10) as f64 * 10.0 + 1.0;
                edge(x, y, x + 2.0, y + 2.0)
            })
            .collect();
        let g = EdgeGrid::new(edges, 100.0, 100.0);
        let found = ids_along(&g, Point::new(0.0, 2.0), Point::new(100.0, 2.0));
        for k in 0..10 {
            assert!(found.contains(&k), "edge {k} missing");
        }
        assert!(!found.contains(&55));
    }

    #[test]
    fn contact_on_a_cell_boundary_is_found() {
        let g = EdgeGrid::new(vec![edge(50.0, 50.0, 50.0, 60.0); 64], 100.0, 100.0);
        let found = ids_along(&g, Point::new(10.0, 50.0), Point::new(50.0, 50.0));
        assert!(!found.is_empty());
        let mut near = Vec::new();
        g.near_point(Point::new(50.0, 60.0), |ids| near.extend_from_slice(ids));
        assert!(!near.is_empty());
    }
}
