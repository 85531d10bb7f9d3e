//! A uniform grid over the workspace that says, per cell, which obstacles can be the nearest one
//! to a point of the cell and how near any obstacle can come, so [`super::clearance`] and
//! [`super::mean_clearance`] measure distances to a few outlines instead of every obstacle.
//!
//! Each cell is a square of side `side` with centre `q` and half-diagonal `r`. For a point `p`
//! of the cell, `|d_k(p) - d_k(q)| <= r` for every obstacle `k` (distance is 1-Lipschitz), so:
//! - `floor = min_k d_k(q) - r` bounds from below the distance from any point of the cell to any
//!   obstacle;
//! - an obstacle with `d_k(q) > min_k d_k(q) + 2 r + slack` is farther than the nearest one from
//!   every point of the cell, by more than `slack`: it is not a candidate.
//!
//! Decisions: the distances are the validator's own (parry's point-to-outline distance), and
//! the `slack` (the validator's margin, `2e-9 x max(W, H)`) dwarfs their rounding, so a
//! distance to a non-candidate, or to any obstacle from a piece whose cell floor is above the
//! best so far plus the slack, can never be the least. The grid is built on first use, in at
//! most [`MAX_CELLS`] cells.
//!
//! Candidate edges: a cell also lists every outline segment `e` with
//! `d_e(q) <= min_k d_k(q) + 2 r + 2 slack` (the segment nearest to any point of the cell, and
//! every one within `slack` of it, are among them), found by visiting, per segment, the cells
//! whose centres lie within [`EDGE_REACH`] cells of its box. A cell whose window
//! `min_k d_k(q) + 2 r + 2 slack` is wider than that reach is not complete and lists no edge
//! ([`NearestGrid::edges`] says `None`): its callers fall back to the outlines.
//!
//! A cell lists its candidate edges by ascending `d_e(q)` ([`CellEdges`]), with that distance:
//! for a point `p` of the cell, `d_e(p) >= d_e(q) - |p - q|`, so a caller looking for the
//! nearest edge to `p` stops at the first edge whose bound is beyond what it still needs.

use parry2d_f64::math::Vector;
use parry2d_f64::query::PointQuery;
use parry2d_f64::shape::{Polyline, Segment};
use scenarios::Point;

/// The most cells the grid has.
pub const MAX_CELLS: usize = 1 << 16;

/// How many cell sides around a segment's box its candidate-edge visit reaches.
pub const EDGE_REACH: f64 = 8.0;

/// See the module doc.
pub struct NearestGrid {
    lo: Point,
    side: f64,
    cols: usize,
    rows: usize,
    /// `cols` and `rows` as `f64`, for the tests of [`NearestGrid::cell`].
    cols_f: f64,
    rows_f: f64,
    /// Per cell, row-major: a lower bound of the distance from its points to every obstacle.
    floor: Vec<f64>,
    /// Cell `c`'s candidates, ascending: `items[starts[c]..starts[c + 1]]`.
    starts: Vec<usize>,
    items: Vec<u32>,
    /// Every outline segment, obstacle by obstacle in the order of its polyline's segments.
    segments: Vec<Segment>,
    /// The slack of the module doc.
    slack: f64,
    /// Per cell: whether its candidate edges are complete (module doc).
    complete: Vec<bool>,
    /// Cell `c`'s candidate edges (ids into `segments`), by ascending distance from its
    /// centre: `edge_items[edge_starts[c]..edge_starts[c + 1]]`, the distances at the same
    /// places of `edge_near`.
    edge_starts: Vec<usize>,
    edge_items: Vec<u32>,
    edge_near: Vec<f64>,
}

/// The candidate edges of one cell ([`NearestGrid::edges`]).
#[derive(Clone, Copy)]
pub struct CellEdges<'g> {
    /// The cell's centre `q`.
    pub centre: Point,
    /// The edge ids, by ascending `d_e(q)`.
    pub ids: &'g [u32],
    /// `d_e(q)` of each edge of `ids`, ascending, as [`point_segment_distance`] gives it.
    pub near: &'g [f64],
}

impl NearestGrid {
    /// The grid over `lo..hi` (the workspace) of the obstacles with outlines `outlines` and
    /// bounding boxes `boxes` (in the world's order), in square cells of side at least
    /// `side`, more when [`MAX_CELLS`] asks; `slack` is the margin of the module doc.
    pub fn new(
        outlines: &[Polyline],
        boxes: &[(Point, Point)],
        (lo, hi): (Point, Point),
        side: f64,
        slack: f64,
    ) -> NearestGrid {
        let (w, h) = ((hi.x - lo.x).max(0.0), (hi.y - lo.y).max(0.0));
        let side = side
            .max((w * h / MAX_CELLS as f64).sqrt())
            .max(f64::MIN_POSITIVE);
        let count = |extent: f64| ((extent / side).ceil() as usize).max(1);
        let (cols, rows) = (count(w), count(h));
        let r = side * std::f64::consts::FRAC_1_SQRT_2;
        let mut grid = NearestGrid {
            lo,
            side,
            cols,
            rows,
            cols_f: cols as f64,
            rows_f: rows as f64,
            floor: Vec::with_capacity(cols * rows),
            starts: vec![0],
            items: Vec::new(),
            segments: outlines.iter().flat_map(Polyline::segments).collect(),
            slack,
            complete: Vec::new(),
            edge_starts: Vec::new(),
            edge_items: Vec::new(),
            edge_near: Vec::new(),
        };
        let mut near = Vec::new();
        let mut windows = Vec::with_capacity(cols * rows);
        // About one obstacle a bin, and bins no narrower than a few cells.
        let bin_side = (BIN_CELLS * side).max((w * h / boxes.len().max(1) as f64).sqrt());
        let mut bins = BoxBins::new(boxes, lo, bin_side, (w, h));
        for j in 0..rows {
            for i in 0..cols {
                let q = Point::new(
                    lo.x + (i as f64 + 0.5) * side,
                    lo.y + (j as f64 + 0.5) * side,
                );
                let best = bins.distances(outlines, boxes, q, 2.0 * r + slack, &mut near);
                grid.floor.push(best - r);
                windows.push(best + 2.0 * r + 2.0 * slack);
                grid.items.extend(
                    near.iter()
                        .filter(|&&(_, d)| d <= best + 2.0 * r + slack)
                        .map(|&(k, _)| k as u32),
                );
                grid.starts.push(grid.items.len());
            }
        }
        grid.fill_edges(&windows);
        grid
    }

    /// Lists each segment in the cells whose centre `q` lies within `windows[cell]` of it
    /// (`windows`: per cell, `min_k d_k(q) + 2 r + 2 slack`), visiting the cells within
    /// [`EDGE_REACH`] sides of its box.
    fn fill_edges(&mut self, windows: &[f64]) {
        let reach = EDGE_REACH * self.side;
        self.complete = windows.iter().map(|&w| w < reach).collect();
        let mut lists: Vec<Vec<(f64, u32)>> = vec![Vec::new(); self.cols * self.rows];
        let index = |v: f64, n: usize| (v.max(0.0).floor() as usize).min(n - 1);
        for (id, seg) in self.segments.iter().enumerate() {
            let (lo, hi) = (seg.a.min(seg.b), seg.a.max(seg.b));
            let i0 = index((lo.x - reach - self.lo.x) / self.side, self.cols);
            let i1 = index((hi.x + reach - self.lo.x) / self.side, self.cols);
            let j0 = index((lo.y - reach - self.lo.y) / self.side, self.rows);
            let j1 = index((hi.y + reach - self.lo.y) / self.side, self.rows);
            for j in j0..=j1 {
                for i in i0..=i1 {
                    let c = j * self.cols + i;
                    if !self.complete[c] {
                        continue;
                    }
                    let q = Vector::new(
                        self.lo.x + (i as f64 + 0.5) * self.side,
                        self.lo.y + (j as f64 + 0.5) * self.side,
                    );
                    // The distance from `q` to the segment's box bounds its distance from
                    // below; the slack dwarfs the rounding of both.
                    let gap = (lo - q).max(q - hi).max(Vector::ZERO);
                    let far = windows[c] + self.slack;
                    if gap.length_squared() > far * far {
                        continue;
                    }
                    let d = point_segment_distance(seg, q);
                    if d <= windows[c] {
                        lists[c].push((d, id as u32));
                    }
                }
            }
        }
        self.edge_starts = vec![0];
        for l in &mut lists {
            l.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
            self.edge_starts
                .push(self.edge_starts[self.edge_starts.len() - 1] + l.len());
        }
        self.edge_items = lists.iter().flatten().map(|&(_, id)| id).collect();
        self.edge_near = lists.iter().flatten().map(|&(d, _)| d).collect();
    }

    /// The slack of the module doc, in world units.
    pub fn slack(&self) -> f64 {
        self.slack
    }

    /// The outline segment with id `id` (an id [`NearestGrid::edges`] gave).
    pub fn segment(&self, id: u32) -> &Segment {
        &self.segments[id as usize]
    }

    /// The candidate edges of the cell holding `p`: every outline segment that can be the
    /// nearest to `p` or within the slack of the nearest. `None` outside the grid or in a cell
    /// whose list is not complete.
    pub fn edges(&self, p: Point) -> Option<CellEdges<'_>> {
        let (i, j) = self.cell(p)?;
        self.cell_edges(i, j)
    }

    fn cell_edges(&self, i: usize, j: usize) -> Option<CellEdges<'_>> {
        let c = j * self.cols + i;
        let range = self.edge_starts[c]..self.edge_starts[c + 1];
        self.complete[c].then(|| CellEdges {
            centre: Point::new(
                self.lo.x + (i as f64 + 0.5) * self.side,
                self.lo.y + (j as f64 + 0.5) * self.side,
            ),
            ids: &self.edge_items[range.clone()],
            near: &self.edge_near[range],
        })
    }

    /// The half-diagonal `r` of a cell: no point of a cell is farther from its centre.
    pub fn half_diagonal(&self) -> f64 {
        self.side * std::f64::consts::FRAC_1_SQRT_2
    }

    /// Calls `f` on the candidate edges of each of the cells `(i0, i1, j0, j1)` (inclusive);
    /// false, with no call, when one of them is not complete.
    pub fn edges_in(&self, [i0, i1, j0, j1]: [usize; 4], mut f: impl FnMut(CellEdges<'_>)) -> bool {
        for j in j0..=j1 {
            if !self.complete[j * self.cols + i0..=j * self.cols + i1]
                .iter()
                .all(|&c| c)
            {
                return false;
            }
        }
        for j in j0..=j1 {
            for i in i0..=i1 {
                if let Some(cell) = self.cell_edges(i, j) {
                    f(cell);
                }
            }
        }
        true
    }

    /// The cell `(i, j)` holding `p`, `None` outside the grid.
    fn cell(&self, p: Point) -> Option<(usize, usize)> {
        let (x, y) = ((p.x - self.lo.x) / self.side, (p.y - self.lo.y) / self.side);
        let inside = x >= 0.0 && y >= 0.0 && x < self.cols_f && y < self.rows_f;
        // Below `cols` and `rows`, at most `MAX_CELLS`: the casts through `u32` truncate.
        inside.then_some((x as u32 as usize, y as u32 as usize))
    }

    /// The candidates, ascending, of the cell holding `p`; `None` when `p` is outside the grid.
    pub fn candidates(&self, p: Point) -> Option<&[u32]> {
        let (i, j) = self.cell(p)?;
        let c = j * self.cols + i;
        Some(&self.items[self.starts[c]..self.starts[c + 1]])
    }

    /// For the box `lo..hi` of a path piece: the least cell floor over the cells it overlaps
    /// and those cells `(i0, i1, j0, j1)`, inclusive. `None` when the box leaves the grid or
    /// overlaps more than `max_cells` cells.
    pub fn floor(&self, lo: Point, hi: Point, max_cells: usize) -> Option<(f64, [usize; 4])> {
        let (i0, j0) = self.cell(lo)?;
        let (i1, j1) = self.cell(hi)?;
        if (i1 - i0 + 1) * (j1 - j0 + 1) > max_cells {
            return None;
        }
        let mut floor = f64::INFINITY;
        for j in j0..=j1 {
            floor = (i0..=i1).fold(floor, |f, i| f.min(self.floor[j * self.cols + i]));
        }
        Some((floor, [i0, i1, j0, j1]))
    }

    /// Sets `out` to the candidates, ascending and each once, of the cells `(i0, i1, j0, j1)`
    /// (inclusive, as [`NearestGrid::floor`] gives them).
    pub fn candidates_in(&self, [i0, i1, j0, j1]: [usize; 4], out: &mut Vec<u32>) {
        out.clear();
        for j in j0..=j1 {
            for i in i0..=i1 {
                let c = j * self.cols + i;
                out.extend_from_slice(&self.items[self.starts[c]..self.starts[c + 1]]);
            }
        }
        out.sort_unstable();
        out.dedup();
    }
}

/// The distance from `q` to the segment `seg` as parry's polyline point query measures it for
/// one of its segments: the length from `q` to the segment's projection of `q`.
pub fn point_segment_distance(seg: &Segment, q: Vector) -> f64 {
    (q - seg.project_local_point(q, false).point).length()
}

/// How many grid cells wide a bin of [`BoxBins`] is at least.
const BIN_CELLS: f64 = 4.0;

/// The obstacles' bounding boxes filed by the square bins (side `side`, from `lo`) they overlap,
/// so that [`BoxBins::distances`] visits the bins round a point ring by ring and stops where no
/// box can be near enough, instead of testing every obstacle.
struct BoxBins {
    lo: Point,
    side: f64,
    cols: usize,
    rows: usize,
    /// Bin `b`'s obstacles, ascending: `items[starts[b]..starts[b + 1]]`.
    starts: Vec<usize>,
    items: Vec<u32>,
    /// Per obstacle: the visit it was last seen in (an obstacle may lie in several bins).
    seen: Vec<u32>,
    visit: u32,
}

impl BoxBins {
    /// Files `boxes` in bins of side `side` (positive) over the `w x h` area from `lo`; a box
    /// reaching beyond the area is filed in the bins at its edge.
    fn new(boxes: &[(Point, Point)], lo: Point, side: f64, (w, h): (f64, f64)) -> BoxBins {
        let count = |extent: f64| ((extent / side).ceil() as usize).max(1);
        let (cols, rows) = (count(w), count(h));
        let mut bins = BoxBins {
            lo,
            side,
            cols,
            rows,
            starts: vec![0; cols * rows + 1],
            items: Vec::new(),
            seen: vec![0; boxes.len()],
            visit: 0,
        };
        let ranges: Vec<_> = boxes.iter().map(|b| bins.range(b)).collect();
        for &[i0, i1, j0, j1] in &ranges {
            for j in j0..=j1 {
                for i in i0..=i1 {
                    bins.starts[j * cols + i + 1] += 1;
                }
            }
        }
        for b in 0..cols * rows {
            bins.starts[b + 1] += bins.starts[b];
        }
        let mut next = bins.starts.clone();
        bins.items = vec![0; bins.starts[cols * rows]];
        for (k, &[i0, i1, j0, j1]) in ranges.iter().enumerate() {
            for j in j0..=j1 {
                for i in i0..=i1 {
                    let b = j * cols + i;
                    bins.items[next[b]] = k as u32;
                    next[b] += 1;
                }
            }
        }
        bins
    }

    /// The bins `[i0, i1, j0, j1]` (inclusive) the box `(lo, hi)` overlaps, clamped to the grid.
    fn range(&self, (lo, hi): &(Point, Point)) -> [usize; 4] {
        let index = |v: f64, n: usize| (v.max(0.0).floor() as usize).min(n - 1);
        [
            index((lo.x - self.lo.x) / self.side, self.cols),
            index((hi.x - self.lo.x) / self.side, self.cols),
            index((lo.y - self.lo.y) / self.side, self.rows),
            index((hi.y - self.lo.y) / self.side, self.rows),
        ]
    }

    /// The least distance from `q` (a point of the area) to an outline (infinite without
    /// obstacles), with the distances of every obstacle whose box lies within that least
    /// distance plus `reach` in `near` (`(index, distance)`, ascending index), and maybe of
    /// some farther ones. An obstacle left out has a box, and so an outline, farther than the
    /// least distance plus `reach`.
    ///
    /// The bins at Chebyshev distance `k` from `q`'s bin hold no point nearer to `q` than
    /// `(k - 1) side`; the rings stop when that is beyond the least distance so far plus
    /// `reach`. Within a ring, a box farther than that is skipped; the comparison of squares
    /// keeps a relative margin far above its rounding, so it skips no box `hypot` would keep.
    /// The least distance is a minimum, so the order of the visits does not change it.
    fn distances(
        &mut self,
        outlines: &[Polyline],
        boxes: &[(Point, Point)],
        q: Point,
        reach: f64,
        near: &mut Vec<(usize, f64)>,
    ) -> f64 {
        near.clear();
        self.visit = self.visit.wrapping_add(1);
        if self.visit == 0 {
            self.seen.fill(0);
            self.visit = 1;
        }
        let [ci, _, cj, _] = self.range(&(q, q));
        let (ci, cj) = (ci as isize, cj as isize);
        let mut best = f64::INFINITY;
        for k in 0isize.. {
            let lower = (k - 1).max(0) as f64 * self.side;
            let beyond = ci - k < 0
                && cj - k < 0
                && ci + k >= self.cols as isize
                && cj + k >= self.rows as isize;
            if lower > best + reach || beyond {
                break;
            }
            for (i, j) in ring(ci, cj, k) {
                if i < 0 || j < 0 || i >= self.cols as isize || j >= self.rows as isize {
                    continue;
                }
                let b = j as usize * self.cols + i as usize;
                for &ob in &self.items[self.starts[b]..self.starts[b + 1]] {
                    let ob = ob as usize;
                    if self.seen[ob] == self.visit {
                        continue;
                    }
                    self.seen[ob] = self.visit;
                    let (lo, hi) = boxes[ob];
                    let dx = (lo.x - q.x).max(q.x - hi.x).max(0.0);
                    let dy = (lo.y - q.y).max(q.y - hi.y).max(0.0);
                    let bound = best + reach;
                    if dx * dx + dy * dy > bound * bound * (1.0 + 1e-9) {
                        continue;
                    }
                    let d = outlines[ob].distance_to_local_point(Vector::new(q.x, q.y), false);
                    best = best.min(d);
                    near.push((ob, d));
                }
            }
        }
        near.sort_unstable_by_key(|&(k, _)| k);
        best
    }
}

/// The bins at Chebyshev distance `k` from bin `(i, j)`, some outside the grid.
fn ring(i: isize, j: isize, k: isize) -> impl Iterator<Item = (isize, isize)> {
    let side = (-k..=k).flat_map(move |d| [(i + d, j - k), (i + d, j + k)]);
    let ends = (1 - k..k).flat_map(move |d| [(i - k, j + d), (i + k, j + d)]);
    let centre = (k == 0).then_some((i, j));
    centre
        .into_iter()
        .chain(side.filter(move |_| k > 0))
        .chain(ends)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The plain visit of every obstacle that [`BoxBins::distances`] replaces.
    fn every_distance(
        outlines: &[Polyline],
        boxes: &[(Point, Point)],
        q: Point,
        reach: f64,
    ) -> (f64, Vec<(usize, f64)>) {
        let mut near = Vec::new();
        let mut best = f64::INFINITY;
        for (k, (outline, (lo, hi))) in outlines.iter().zip(boxes).enumerate() {
            let dx = (lo.x - q.x).max(q.x - hi.x).max(0.0);
            let dy = (lo.y - q.y).max(q.y - hi.y).max(0.0);
            if dx.hypot(dy) > best + reach {
                continue;
            }
            let d = outline.distance_to_local_point(Vector::new(q.x, q.y), false);
            best = best.min(d);
            near.push((k, d));
        }
        (best, near)
    }

    fn square(x: f64, y: f64, s: f64) -> (Polyline, (Point, Point)) {
        let v = [(x, y), (x + s, y), (x + s, y + s), (x, y + s), (x, y)];
        let outline = Polyline::new(v.iter().map(|&(a, b)| Vector::new(a, b)).collect(), None);
        (outline, (Point::new(x, y), Point::new(x + s, y + s)))
    }

    /// Seeded squares of every size, some reaching past the area and some wholly outside it,
    /// and points all over it: the binned visit gives the least distance bit for bit and every
    /// obstacle within it plus the reach, with the plain visit's distances, in ascending order.
    #[test]
    fn binned_distances_equal_a_visit_of_every_obstacle() {
        let mut state = 0x2545_F491_4F6C_DD1Du64;
        let mut rand = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        for case in 0..60 {
            let (w, h) = (20.0 + 80.0 * rand(), 20.0 + 80.0 * rand());
            let (outlines, boxes): (Vec<_>, Vec<_>) = (0..case % 17 * 3)
                .map(|_| {
                    let s = [0.5, 3.0, 30.0][(rand() * 3.0) as usize];
                    square(rand() * (w + 20.0) - 10.0, rand() * (h + 20.0) - 10.0, s)
                })
                .unzip();
            let side = [1.0, 2.5, 8.0][case % 3];
            let mut bins = BoxBins::new(&boxes, Point::origin(), side, (w, h));
            let mut near = Vec::new();
            for _ in 0..50 {
                let q = Point::new(rand() * w, rand() * h);
                let reach = [0.0, 1.5, 6.0][(rand() * 3.0) as usize];
                let best = bins.distances(&outlines, &boxes, q, reach, &mut near);
                let (want, all) = every_distance(&outlines, &boxes, q, reach);
                assert_eq!(best.to_bits(), want.to_bits(), "case {case} at {q:?}");
                let within = |v: &[(usize, f64)]| {
                    v.iter()
                        .filter(|&&(_, d)| d <= want + reach)
                        .map(|&(k, d)| (k, d.to_bits()))
                        .collect::<Vec<_>>()
                };
                assert_eq!(within(&near), within(&all), "case {case} at {q:?}");
                assert!(near.windows(2).all(|p| p[0].0 < p[1].0));
            }
        }
    }
}
