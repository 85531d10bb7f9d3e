//! The paper's "three-dimensional-like map" (Sec. 2): obstacle regions of the occupancy grid,
//! their types, an artificial height for every cell (Rules 1-3, Steps 1-3), the highest point of
//! every region, and the corner points the planner steers by.
//!
//! - A **region** is an 8-connected component of blocked cells (DESIGN.md), found by one flood
//!   fill over the flat cell array.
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

use crate::region_hull::hull_corners;
use crate::supercover::Occupancy;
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
    height: Vec<u32>,
    regions: Vec<Region>,
    corners: Vec<Point>,
}

impl HeightMap {
    /// Builds the height map of `grid`. Linear in the number of cells (plus a sort of each
    /// region's row extremes for its hull).
    pub fn build(grid: &Grid) -> HeightMap {
        let (cols, rows) = (grid.cols(), grid.rows());
        let mut hm = HeightMap {
            cols,
            rows,
            cell: grid.cell_size(),
            label: vec![FREE; cols * rows],
            height: vec![0; cols * rows],
            regions: Vec::new(),
            corners: Vec::new(),
        };
        hm.label_regions(grid.cells());
        hm.assign_heights();
        let ranges = hull_corners(&hm.label, cols, rows, hm.regions.len(), &mut hm.corners);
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

    /// The height of cell `(i, j)` (in bounds): 0 when free.
    pub fn height(&self, i: usize, j: usize) -> u32 {
        self.height[j * self.cols + i]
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

    fn label_regions(&mut self, blocked: &[bool]) {
        let (cols, rows) = (self.cols as i64, self.rows as i64);
        let mut stack: Vec<u32> = Vec::new();
        for start in 0..blocked.len() {
            if !blocked[start] || self.label[start] != FREE {
                continue;
            }
            let r = self.regions.len() as u32;
            let (si, sj) = ((start as i64 % cols) as u32, (start as i64 / cols) as u32);
            let mut reg = Region {
                imin: si,
                imax: si,
                jmin: sj,
                jmax: sj,
                kind: RegionType::FreeStanding,
                cells: 0,
                max_height: 0,
                highest: Point::origin(),
                corners: (0, 0),
            };
            self.label[start] = r;
            stack.push(start as u32);
            while let Some(k) = stack.pop() {
                let (i, j) = (k as i64 % cols, k as i64 / cols);
                reg.cells += 1;
                reg.imin = reg.imin.min(i as u32);
                reg.imax = reg.imax.max(i as u32);
                reg.jmin = reg.jmin.min(j as u32);
                reg.jmax = reg.jmax.max(j as u32);
                for (di, dj) in NEIGHBOURS_8 {
                    let (ni, nj) = (i + di, j + dj);
                    if ni < 0 || nj < 0 || ni >= cols || nj >= rows {
                        continue;
                    }
                    let n = (nj * cols + ni) as usize;
                    if blocked[n] && self.label[n] == FREE {
                        self.label[n] = r;
                        stack.push(n as u32);
                    }
                }
            }
            let sides = [
                reg.imin == 0,
                reg.imax as usize == self.cols - 1,
                reg.jmin == 0,
                reg.jmax as usize == self.rows - 1,
            ];
            reg.kind = match sides.iter().filter(|&&s| s).count() {
                0 => RegionType::FreeStanding,
                1 => RegionType::OneSide,
                _ => RegionType::TwoOrMoreSides,
            };
            self.regions.push(reg);
        }
    }

    fn assign_heights(&mut self) {
        let n = self.regions.len();
        let mut sums = vec![(0.0f64, 0.0f64, 0u32); n];
        for j in 0..self.rows {
            for i in 0..self.cols {
                let k = j * self.cols + i;
                let r = self.label[k];
                if r == FREE {
                    continue;
                }
                let reg = &mut self.regions[r as usize];
                let h = rank(i as u32, reg.imin, reg.imax, self.cols)
                    + rank(j as u32, reg.jmin, reg.jmax, self.rows);
                self.height[k] = h;
                let s = &mut sums[r as usize];
                if h > reg.max_height {
                    reg.max_height = h;
                    *s = (0.0, 0.0, 0);
                }
                if h == reg.max_height {
                    *s = (s.0 + i as f64 + 0.5, s.1 + j as f64 + 0.5, s.2 + 1);
                }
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

const NEIGHBOURS_8: [(i64, i64); 8] = [
    (-1, -1),
    (0, -1),
    (1, -1),
    (-1, 0),
    (1, 0),
    (-1, 1),
    (0, 1),
    (1, 1),
];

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
