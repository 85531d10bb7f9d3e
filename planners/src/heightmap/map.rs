//! The paper's "three-dimensional-like map" (Sec. 2): obstacle regions of the occupancy grid,
//! their types, an artificial height for every cell (Rules 1-3, Steps 1-3), the highest point of
//! every region, and the corner points the planner steers by.
//!
//! - A **region** is an 8-connected component of blocked cells (docs/design.md), found by one flood
//!   pass of run-based union-find over the flat cell array ([`crate::heightmap::runs`]).
//! - Its **type** counts the grid sides its bounding box reaches: type 1 none (free-standing),
//!   type 2 one side, type 3 two or more (paper Fig. 1).
//! - **Heights** (Rule 1: free cells 0; Rule 2: blocked cells positive; Rule 3 with Steps 1-3):
//!   over the region's bounding box `[imin, imax] x [jmin, jmax]`, `h(i, j) = r(i) + s(j)`.
//!   Along an axis on which the region reaches no border, or both borders, the rank rises from 1
//!   at the two edges inwards, `r(i) = min(i - imin, imax - i) + 1` (peak in the middle); along
//!   an axis on which it reaches one border, the rank rises towards that border
//!   (`r(i) = imax - i + 1` for the left border), so the highest point of a boundary obstacle
//!   lies on the border. Decision: reaching both opposite borders (a wall across the map) is
//!   treated like reaching none on that axis, since the paper gives no rule for it.
//! - The **highest point** is the mean of the centres of the region's maximum-height cells, in
//!   world units.
//! - The **corner points** of a region are the vertices of the convex hull of its cells' corners
//!   (four for a rectangle, as Table II counts), computed once here, counter-clockwise from the
//!   lowest-then-leftmost, in world units (`(i c, j c)`), strictly convex (no collinear vertex).

use crate::heightmap::region_hull::hull_corners;
use crate::heightmap::runs::{Run, label_runs};
use crate::heightmap::supercover::Occupancy;
use scenarios::{Grid, Point};

/// The label of a free cell.
pub const FREE: u32 = u32::MAX;

/// The paper's obstacle types (Fig. 1).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RegionType {
    /// Type 1: reaches no border of the map.
    FreeStanding,
    /// Type 2: reaches one side of the border.
    OneSide,
    /// Type 3: reaches two or more sides.
    TwoOrMoreSides,
}

/// One obstacle region of the height map.
#[derive(Debug, Clone, PartialEq)]
pub struct Region {
    /// Bounding box in cells, inclusive: `[imin, imax] x [jmin, jmax]`.
    pub imin: u32,
    /// See `imin`.
    pub imax: u32,
    /// See `imin`.
    pub jmin: u32,
    /// See `imin`.
    pub jmax: u32,
    /// The paper's type.
    pub kind: RegionType,
    /// Number of cells.
    pub cells: u32,
    /// The largest height of its cells.
    pub max_height: u32,
    /// The highest point (world units).
    pub highest: Point,
    corners: (u32, u32),
}

/// The three-dimensional-like map of one grid.
#[derive(Debug, Clone)]
pub struct HeightMap {
    cols: usize,
    rows: usize,
    cell: f64,
    label: Vec<u32>,
    regions: Vec<Region>,
    corners: Vec<Point>,
}

impl HeightMap {
    /// Builds the height map of `grid`: one scan of the cells, then work per run of blocked
    /// cells (labels, boxes, highest points, hull candidates) and a sort per region's hull.
    pub fn build(grid: &Grid) -> HeightMap {
        let (runs, count) = label_runs(grid.cells(), grid.cols(), grid.rows(), true, true);
        HeightMap::from_runs(grid, &runs, count)
    }

    /// [`HeightMap::build`] from the grid's blocked runs labelled 8-connected (`runs` in
    /// row-major order with labels `0..count`, as [`label_runs`] gives them).
    pub fn from_runs(grid: &Grid, runs: &[Run], count: u32) -> HeightMap {
        let (cols, rows) = (grid.cols(), grid.rows());
        let mut hm = HeightMap {
            cols,
            rows,
            cell: grid.cell_size(),
            label: vec![FREE; cols * rows],
            regions: Vec::with_capacity(count as usize),
            corners: Vec::new(),
        };
        hm.label_regions(runs, count);
        hm.find_highest_points(runs);
        let ranges = hull_corners(runs, &hm.regions, &mut hm.corners);
        let c = hm.cell;
        for p in hm.corners.iter_mut() {
            *p = Point::new(p.x * c, p.y * c);
        }
        for (r, range) in hm.regions.iter_mut().zip(ranges) {
            r.corners = range;
        }
        hm
    }

    /// Columns of the grid.
    pub fn cols(&self) -> usize {
        self.cols
    }

    /// Rows of the grid.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Cell size in world units.
    pub fn cell_size(&self) -> f64 {
        self.cell
    }

    /// The regions, indexed by label.
    pub fn regions(&self) -> &[Region] {
        &self.regions
    }

    /// The region of cell `(i, j)`; `None` for free cells and cells outside the grid.
    pub fn region_at(&self, i: i64, j: i64) -> Option<usize> {
        if i < 0 || j < 0 || i as usize >= self.cols || j as usize >= self.rows {
            return None;
        }
        match self.label[j as usize * self.cols + i as usize] {
            FREE => None,
            r => Some(r as usize),
        }
    }

    /// The height of cell `(i, j)` (in bounds): 0 when free, else `r(i) + s(j)` over its
    /// region's bounding box (computed on demand from the labels; nothing per cell is stored).
    pub fn height(&self, i: usize, j: usize) -> u32 {
        match self.label[j * self.cols + i] {
            FREE => 0,
            r => {
                let reg = &self.regions[r as usize];
                rank(i as u32, reg.imin, reg.imax, self.cols)
                    + rank(j as u32, reg.jmin, reg.jmax, self.rows)
            }
        }
    }

    /// The corner points of region `r` (a valid label), world units, counter-clockwise.
    pub fn corner_points(&self, r: usize) -> &[Point] {
        let (a, b) = self.regions[r].corners;
        &self.corners[a as usize..b as usize]
    }

    /// The index of region `r`'s first corner point among all corner points, and its corner
    /// points (as [`HeightMap::corner_points`]).
    pub fn corner_range(&self, r: usize) -> (usize, &[Point]) {
        (self.regions[r].corners.0 as usize, self.corner_points(r))
    }

    /// The number of corner points of all regions together.
    pub fn corner_count(&self) -> usize {
        self.corners.len()
    }

    /// The cell labels row by row: a region index, or [`FREE`].
    pub fn labels(&self) -> &[u32] {
        &self.label
    }

    /// Fills the cell labels and each region's bounding box, cell count and type.
    fn label_regions(&mut self, runs: &[Run], count: u32) {
        let empty = Region {
            imin: u32::MAX,
            imax: 0,
            jmin: u32::MAX,
            jmax: 0,
            kind: RegionType::FreeStanding,
            cells: 0,
            max_height: 0,
            highest: Point::origin(),
            corners: (0, 0),
        };
        self.regions = vec![empty; count as usize];
        for run in runs {
            let row = run.j as usize * self.cols;
            self.label[row + run.s as usize..row + run.e as usize].fill(run.label);
            let reg = &mut self.regions[run.label as usize];
            reg.imin = reg.imin.min(run.s);
            reg.imax = reg.imax.max(run.e - 1);
            reg.jmin = reg.jmin.min(run.j);
            reg.jmax = reg.jmax.max(run.j);
            reg.cells += run.e - run.s;
        }
        let (cols, rows) = (self.cols as u32, self.rows as u32);
        for reg in &mut self.regions {
            let sides = [
                reg.imin == 0,
                reg.imax + 1 == cols,
                reg.jmin == 0,
                reg.jmax + 1 == rows,
            ];
            reg.kind = match sides.iter().filter(|&&s| s).count() {
                0 => RegionType::FreeStanding,
                1 => RegionType::OneSide,
                _ => RegionType::TwoOrMoreSides,
            };
        }
    }

    /// Each region's maximum height and highest point, run by run: along a run the row rank is
    /// constant and the column rank unimodal, so its maximum cells form one short interval.
    fn find_highest_points(&mut self, runs: &[Run]) {
        let mut sums = vec![(0.0f64, 0.0f64, 0u32); self.regions.len()];
        for run in runs {
            let reg = &mut self.regions[run.label as usize];
            let (lo, hi) = argmax_interval(run.s, run.e - 1, reg.imin, reg.imax, self.cols);
            let h = rank(lo, reg.imin, reg.imax, self.cols)
                + rank(run.j, reg.jmin, reg.jmax, self.rows);
            let s = &mut sums[run.label as usize];
            if h > reg.max_height {
                reg.max_height = h;
                *s = (0.0, 0.0, 0);
            }
            if h == reg.max_height {
                let n = hi - lo + 1;
                let xs = f64::from(n) * (f64::from(lo) + f64::from(hi) + 1.0) / 2.0;
                *s = (
                    s.0 + xs,
                    s.1 + f64::from(n) * (f64::from(run.j) + 0.5),
                    s.2 + n,
                );
            }
        }
        for (reg, s) in self.regions.iter_mut().zip(sums) {
            let m = f64::from(s.2.max(1));
            reg.highest = Point::new(s.0 / m * self.cell, s.1 / m * self.cell);
        }
    }
}

impl Occupancy for HeightMap {
    fn dims(&self) -> (usize, usize) {
        (self.cols, self.rows)
    }

    fn blocked(&self, i: i64, j: i64) -> bool {
        i < 0
            || j < 0
            || i as usize >= self.cols
            || j as usize >= self.rows
            || self.label[j as usize * self.cols + i as usize] != FREE
    }
}

/// The cells of `[a, b]` (inside a region spanning `[lo, hi]` on an axis of `n` cells) where
/// [`rank`] is largest: `rank` rises to a plateau `[p1, p2]` and falls after it.
fn argmax_interval(a: u32, b: u32, lo: u32, hi: u32, n: usize) -> (u32, u32) {
    let (p1, p2) = match (lo == 0, hi as usize == n - 1) {
        (true, false) => (lo, lo),
        (false, true) => (hi, hi),
        _ => ((lo + hi) / 2, (lo + hi).div_ceil(2)),
    };
    if b < p1 {
        (b, b)
    } else if a > p2 {
        (a, a)
    } else {
        (a.max(p1), b.min(p2))
    }
}

/// The rank of index `x` in a region spanning `[lo, hi]` on an axis of `n` cells (Steps 2-3):
/// rising towards the one border the region reaches, else from 1 at both edges inwards.
fn rank(x: u32, lo: u32, hi: u32, n: usize) -> u32 {
    let (low_border, high_border) = (lo == 0, hi as usize == n - 1);
    match (low_border, high_border) {
        (true, false) => hi - x + 1,
        (false, true) => x - lo + 1,
        _ => (x - lo).min(hi - x) + 1,
    }
}

#[cfg(test)]
mod tests;
