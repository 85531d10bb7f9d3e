//! A uniform grid over the obstacle edges of one world, built once per world, so the validator
//! visits only the edges near a path piece instead of every vertex of the map.
//!
//! Each edge is listed in every cell its bounding box overlaps. A box query returns every edge
//! whose bounding box overlaps the box (and possibly a few more): the caller then applies its
//! exact predicates to those, so filtering never changes a verdict. Point location casts the
//! same `+x` ray as [`scenarios::math::locate_in_ring`], along the one row of cells holding the
//! point, with the same crossing and on-boundary tests, so it gives the same answer.

use scenarios::math::on_segment;
use scenarios::{Obstacle, Point, Vector};

/// One obstacle edge `a -> b` (interior to its left) with the vertex before `a` in its ring.
#[derive(Debug, Clone, Copy)]
pub struct Edge {
    /// The obstacle's index in the world.
    pub obstacle: usize,
    /// The ring: 0 for the outer one, `1 + h` for hole `h`.
    pub ring: usize,
    /// The vertex before `a` in the ring.
    pub prev: Point,
    /// The edge's start.
    pub a: Point,
    /// The edge's end (the vertex after `a`).
    pub b: Point,
}

/// The grid of a world's obstacle edges.
pub struct EdgeIndex {
    /// Every edge, by obstacle, then ring, then position in the ring.
    edges: Vec<Edge>,
    /// The grid's lower-left corner.
    lo: Point,
    /// A cell's width and height.
    cell: (f64, f64),
    cols: usize,
    rows: usize,
    /// The last column and row, `cols - 1` and `rows - 1`, as `f64`.
    last: (f64, f64),
    /// Cell `c`'s edge ids are `items[starts[c]..starts[c + 1]]`, row-major cells.
    starts: Vec<usize>,
    items: Vec<u32>,
    /// Row `r`'s edge ids, ascending and each once, are
    /// `row_items[row_starts[r]..row_starts[r + 1]]`.
    row_starts: Vec<usize>,
    row_items: Vec<u32>,
    /// Per cell: true when no edge is listed in it and no obstacle holds it. Every edge is
    /// listed in the cells its box grown by `pad` overlaps, so a point of such a cell is
    /// farther than `pad` from every edge's box: no rounding can decide the ray test at it, and
    /// the test gives the same answer everywhere in the cell (no obstacle).
    free: Vec<bool>,
    /// Per row `r`, the number of cells that are not free among its first `c`, at
    /// `blocked[r * (cols + 1) + c]`: a run of cells of a row is free when two entries agree.
    blocked: Vec<u32>,
    /// How far beyond its box an edge is listed: a billionth of the grid's extent.
    pad: f64,
}

/// The largest number of cells along one side of the grid.
const MAX_SIDE: usize = 2048;

impl EdgeIndex {
    /// Indexes the edges of `obstacles` (a world's, in its order) over the box `lo..hi` (the
    /// workspace) and every obstacle vertex, grown a little, in cells at most `fine` wide (or
    /// as fine as [`MAX_SIDE`] cells a side allow).
    pub fn new(obstacles: &[Obstacle], lo: Point, hi: Point, fine: f64) -> EdgeIndex {
        let edges = collect_edges(obstacles);
        let (lo, hi) = edges.iter().fold((lo, hi), |(lo, hi), e| {
            (
                Point::new(lo.x.min(e.a.x), lo.y.min(e.a.y)),
                Point::new(hi.x.max(e.a.x), hi.y.max(e.a.y)),
            )
        });
        // Grown by a thousandth, so points a tolerance outside the workspace fall in cells.
        let grow = 1e-3 * (hi.x - lo.x).max(hi.y - lo.y);
        let (lo, hi) = (lo - Vector::new(grow, grow), hi + Vector::new(grow, grow));
        let (w, h) = (
            (hi.x - lo.x).max(f64::MIN_POSITIVE),
            (hi.y - lo.y).max(f64::MIN_POSITIVE),
        );
        // Square cells, about two per edge, and at most `fine` wide: a path a grid half-cell
        // from a wall then samples mostly cells the wall is not listed in.
        let side = (w * h / (2 * edges.len().max(1)) as f64).sqrt().min(fine);
        let count = |extent: f64| ((extent / side).ceil() as usize).clamp(1, MAX_SIDE);
        let (cols, rows) = (count(w), count(h));
        let mut index = EdgeIndex {
            edges,
            lo,
            cell: (w / cols as f64, h / rows as f64),
            cols,
            rows,
            last: ((cols - 1) as f64, (rows - 1) as f64),
            starts: Vec::new(),
            items: Vec::new(),
            row_starts: Vec::new(),
            row_items: Vec::new(),
            free: Vec::new(),
            blocked: Vec::new(),
            pad: 1e-9 * w.max(h),
        };
        index.fill();
        index.fill_rows();
        index.fill_free();
        index
    }

    /// Lists every edge once in each row its padded box overlaps.
    fn fill_rows(&mut self) {
        let mut rows: Vec<Vec<u32>> = vec![Vec::new(); self.rows];
        for (id, e) in self.edges.iter().enumerate() {
            let (_, _, r0, r1) = self.cell_range(box_of(e.a, e.b, self.pad));
            for row in &mut rows[r0..=r1] {
                row.push(id as u32);
            }
        }
        let mut starts = vec![0];
        for r in &rows {
            starts.push(starts[starts.len() - 1] + r.len());
        }
        self.row_starts = starts;
        self.row_items = rows.concat();
    }

    /// Marks the cells without edges that no obstacle holds (tested at their centres).
    fn fill_free(&mut self) {
        let mut out = Vec::new();
        let mut free = vec![false; self.cols * self.rows];
        for r in 0..self.rows {
            // Neighbouring empty cells of a row share their answer: no edge passes between
            // their centres.
            let mut run: Option<bool> = None;
            for c in 0..self.cols {
                let k = r * self.cols + c;
                if self.starts[k] != self.starts[k + 1] {
                    run = None;
                    continue;
                }
                let answer = *run.get_or_insert_with(|| {
                    let centre = Point::new(
                        self.lo.x + (c as f64 + 0.5) * self.cell.0,
                        self.lo.y + (r as f64 + 0.5) * self.cell.1,
                    );
                    self.scan_row(centre, &mut out);
                    out.is_empty()
                });
                free[k] = answer;
            }
        }
        let mut blocked = Vec::with_capacity(self.rows * (self.cols + 1));
        for row in free.chunks(self.cols) {
            blocked.push(0);
            for &f in row {
                blocked.push(blocked[blocked.len() - 1] + u32::from(!f));
            }
        }
        self.free = free;
        self.blocked = blocked;
    }

    /// Lists every edge in the cells its bounding box overlaps (counting pass, then filling).
    fn fill(&mut self) {
        let mut counts = vec![0usize; self.cols * self.rows + 1];
        for e in &self.edges {
            let (c0, c1, r0, r1) = self.cell_range(box_of(e.a, e.b, self.pad));
            for r in r0..=r1 {
                for c in c0..=c1 {
                    counts[r * self.cols + c + 1] += 1;
                }
            }
        }
        for k in 1..counts.len() {
            counts[k] += counts[k - 1];
        }
        let mut next = counts.clone();
        let mut items = vec![0u32; counts[counts.len() - 1]];
        for (id, e) in self.edges.iter().enumerate() {
            let (c0, c1, r0, r1) = self.cell_range(box_of(e.a, e.b, self.pad));
            for r in r0..=r1 {
                for c in c0..=c1 {
                    let slot = &mut next[r * self.cols + c];
                    items[*slot] = id as u32;
                    *slot += 1;
                }
            }
        }
        self.starts = counts;
        self.items = items;
    }

    /// The edge with id `id` (an id a query returned).
    pub fn edge(&self, id: u32) -> &Edge {
        &self.edges[id as usize]
    }

    fn col(&self, x: f64) -> usize {
        cell_of((x - self.lo.x) / self.cell.0, self.last.0)
    }

    fn row(&self, y: f64) -> usize {
        cell_of((y - self.lo.y) / self.cell.1, self.last.1)
    }

    /// The cells `(col0, col1, row0, row1)`, inclusive, the box `(lo, hi)` overlaps.
    fn cell_range(&self, (lo, hi): (Point, Point)) -> (usize, usize, usize, usize) {
        (
            self.col(lo.x),
            self.col(hi.x),
            self.row(lo.y),
            self.row(hi.y),
        )
    }

    /// Sets `out` to the ids, ascending and each once, of the edges listed in the cells the box
    /// `lo..hi` overlaps: every edge whose bounding box overlaps the box is among them.
    pub fn near(&self, lo: Point, hi: Point, out: &mut Vec<u32>) {
        out.clear();
        let (c0, c1, r0, r1) = self.cell_range((lo, hi));
        if c0 == c1 && r0 == r1 {
            // One cell lists its edges ascending, each once.
            let k = r0 * self.cols + c0;
            out.extend_from_slice(&self.items[self.starts[k]..self.starts[k + 1]]);
            return;
        }
        for r in r0..=r1 {
            let (from, to) = (
                self.starts[r * self.cols + c0],
                self.starts[r * self.cols + c1 + 1],
            );
            out.extend_from_slice(&self.items[from..to]);
        }
        out.sort_unstable();
        out.dedup();
    }

    /// True when every cell the box `lo..hi` overlaps is free: no edge is listed in it and no
    /// obstacle holds it, so no edge's box meets the box and [`EdgeIndex::inside`] finds no
    /// obstacle at any point of it.
    pub fn free_box(&self, lo: Point, hi: Point) -> bool {
        let (c0, c1, r0, r1) = self.cell_range((lo, hi));
        let width = self.cols + 1;
        (r0..=r1).all(|r| self.blocked[r * width + c0] == self.blocked[r * width + c1 + 1])
    }

    /// Sets `out` to the obstacles, ascending, that hold `p` strictly inside
    /// ([`Obstacle::locate`] says [`scenarios::math::Location::Inside`]).
    pub fn inside(&self, p: Point, out: &mut Vec<usize>) {
        out.clear();
        if self.free[self.row(p.y) * self.cols + self.col(p.x)] {
            return;
        }
        self.scan_row(p, out);
    }

    /// [`EdgeIndex::inside`] by the ray test against every edge of `p`'s row: an edge the ray
    /// from `p` crosses, or one through `p`, has `p.y` in its box, so it is listed there.
    fn scan_row(&self, p: Point, out: &mut Vec<usize>) {
        out.clear();
        let r = self.row(p.y);
        let ids = &self.row_items[self.row_starts[r]..self.row_starts[r + 1]];
        // Per ring, in edge order: on its boundary, and the parity of the crossings.
        let mut k = 0;
        while k < ids.len() {
            let obstacle = self.edges[ids[k] as usize].obstacle;
            let mut inside = false;
            let mut decided = false;
            while k < ids.len() && self.edges[ids[k] as usize].obstacle == obstacle {
                let ring = self.edges[ids[k] as usize].ring;
                let (mut boundary, mut odd) = (false, false);
                while k < ids.len() && {
                    let e = &self.edges[ids[k] as usize];
                    e.obstacle == obstacle && e.ring == ring
                } {
                    let e = &self.edges[ids[k] as usize];
                    boundary |= on_segment(p, e.a, e.b);
                    odd ^= crosses(p, e.a, e.b);
                    k += 1;
                }
                if decided {
                    continue;
                }
                // As `Obstacle::locate`: the outer ring first, then each hole.
                if ring == 0 {
                    inside = !boundary && odd;
                    decided = !inside;
                } else if boundary || odd {
                    inside = false;
                    decided = true;
                }
            }
            if inside {
                out.push(obstacle);
            }
        }
    }
}

/// The cell, of those up to `last` (a whole number below [`MAX_SIDE`]), holding the offset `t`
/// (in cell widths from the grid's corner): its floor clamped to `0..=last`, 0 for NaN.
/// Truncation is the floor of a value at or above 0, and avoids the library call `f64::floor`
/// makes on baseline x86-64.
fn cell_of(t: f64, last: f64) -> usize {
    if t >= 0.0 {
        (if t < last { t } else { last }) as u32 as usize
    } else {
        0
    }
}

/// True when the `+x` ray from `p` crosses the edge `a b`: the test of
/// [`scenarios::math::locate_in_ring`], operation for operation.
fn crosses(p: Point, a: Point, b: Point) -> bool {
    if (a.y > p.y) != (b.y > p.y) {
        let x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
        return x > p.x;
    }
    false
}

/// The box of the segment `a b` grown by `margin` on every side.
pub fn box_of(a: Point, b: Point, margin: f64) -> (Point, Point) {
    (
        Point::new(a.x.min(b.x) - margin, a.y.min(b.y) - margin),
        Point::new(a.x.max(b.x) + margin, a.y.max(b.y) + margin),
    )
}

fn collect_edges(obstacles: &[Obstacle]) -> Vec<Edge> {
    let mut edges = Vec::new();
    for (obstacle, ob) in obstacles.iter().enumerate() {
        for (ring, r) in ob.rings().enumerate() {
            let n = r.len();
            for k in 0..n {
                edges.push(Edge {
                    obstacle,
                    ring,
                    prev: r[(k + n - 1) % n],
                    a: r[k],
                    b: r[(k + 1) % n],
                });
            }
        }
    }
    edges
}

#[cfg(test)]
mod tests {
    use super::*;
    use scenarios::math::Location;

    fn square_with_hole() -> Obstacle {
        let p = Point::new;
        let outer = vec![p(1., 1.), p(9., 1.), p(9., 9.), p(1., 9.)];
        let hole = vec![p(3., 3.), p(3., 7.), p(7., 7.), p(7., 3.)];
        Obstacle::with_holes(outer, vec![hole]).unwrap()
    }

    #[test]
    fn inside_agrees_with_locate_on_a_lattice() {
        let obstacles = vec![
            square_with_hole(),
            Obstacle::rectangle(4., 4., 6., 6.).unwrap(),
            Obstacle::rectangle(9., 2., 12., 5.).unwrap(),
        ];
        let index = EdgeIndex::new(&obstacles, Point::new(0., 0.), Point::new(12., 10.), 1.0);
        let mut out = Vec::new();
        for i in -4..=52 {
            for j in -4..=44 {
                let p = Point::new(i as f64 * 0.25, j as f64 * 0.25);
                index.inside(p, &mut out);
                let want: Vec<usize> = (0..obstacles.len())
                    .filter(|&k| obstacles[k].locate(p) == Location::Inside)
                    .collect();
                assert_eq!(out, want, "at {p}");
            }
        }
    }

    #[test]
    fn near_lists_every_edge_whose_box_meets_the_query() {
        let obstacles = vec![square_with_hole()];
        let index = EdgeIndex::new(&obstacles, Point::new(0., 0.), Point::new(10., 10.), 1.0);
        let mut out = Vec::new();
        index.near(Point::new(2.5, 2.5), Point::new(3.5, 3.5), &mut out);
        let rings: Vec<usize> = out.iter().map(|&id| index.edge(id).ring).collect();
        assert!(rings.contains(&1), "{rings:?}");
        let touching = out
            .iter()
            .filter(|&&id| {
                let e = index.edge(id);
                let (lo, hi) = box_of(e.a, e.b, 0.0);
                lo.x <= 3.5 && hi.x >= 2.5 && lo.y <= 3.5 && hi.y >= 2.5
            })
            .count();
        assert_eq!(touching, 2);
    }
}
