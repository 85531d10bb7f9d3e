//! The occupancy grid: cell `(i, j)` covers `[i c, (i+1) c] x [j c, (j+1) c]`, `i` the column
//! (x) and `j` the row (y, up). Cells are stored row by row, `index = j * cols + i`.

use crate::math::Point;

/// A boolean occupancy grid over the workspace.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Grid {
    cols: usize,
    rows: usize,
    cell_size_bits: u64,
    blocked: Vec<bool>,
}

impl Grid {
    /// An all-free grid of `cols x rows` cells of side `cell_size` (positive, finite).
    pub fn new(cols: usize, rows: usize, cell_size: f64) -> Self {
        Grid {
            cols,
            rows,
            cell_size_bits: cell_size.to_bits(),
            blocked: vec![false; cols * rows],
        }
    }

    /// Number of columns (cells along x).
    pub fn cols(&self) -> usize {
        self.cols
    }

    /// Number of rows (cells along y).
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// The side of a cell in world units.
    pub fn cell_size(&self) -> f64 {
        f64::from_bits(self.cell_size_bits)
    }

    /// The flat index of cell `(i, j)`; the caller guarantees it is in bounds.
    pub fn index(&self, i: usize, j: usize) -> usize {
        j * self.cols + i
    }

    /// True when `(i, j)` (signed, so neighbours can be asked for freely) is a cell of the grid.
    pub fn in_bounds(&self, i: i64, j: i64) -> bool {
        i >= 0 && j >= 0 && (i as u64) < self.cols as u64 && (j as u64) < self.rows as u64
    }

    /// True when `(i, j)` is blocked; cells outside the grid count as blocked.
    pub fn is_blocked(&self, i: i64, j: i64) -> bool {
        !self.in_bounds(i, j) || self.blocked[self.index(i as usize, j as usize)]
    }

    /// Marks cell `(i, j)` (in bounds) blocked or free.
    pub fn set_blocked(&mut self, i: usize, j: usize, blocked: bool) {
        let k = self.index(i, j);
        self.blocked[k] = blocked;
    }

    /// Blocks the cells `i0..i1` of row `j` (`i0 <= i1 <= cols`, `j < rows`).
    pub(crate) fn block_row_span(&mut self, j: usize, i0: usize, i1: usize) {
        let row = j * self.cols;
        self.blocked[row + i0..row + i1].fill(true);
    }

    /// The cells row by row; `true` is blocked.
    pub fn cells(&self) -> &[bool] {
        &self.blocked
    }

    /// How many cells are blocked.
    pub fn blocked_count(&self) -> usize {
        self.blocked.iter().filter(|&&b| b).count()
    }

    /// The centre of cell `(i, j)` in world coordinates.
    pub fn cell_centre(&self, i: usize, j: usize) -> Point {
        let c = self.cell_size();
        Point::new((i as f64 + 0.5) * c, (j as f64 + 0.5) * c)
    }

    /// The cells whose closed square contains `p` (one to four of them), free ones first. Points
    /// outside the grid give none.
    pub fn cells_containing(&self, p: Point) -> Vec<(usize, usize)> {
        let c = self.cell_size();
        let xs = candidates(p.x, c, self.cols);
        let ys = candidates(p.y, c, self.rows);
        let mut out: Vec<(usize, usize)> = ys
            .iter()
            .flat_map(|&j| xs.iter().map(move |&i| (i, j)))
            .collect();
        out.sort_by_key(|&(i, j)| self.blocked[self.index(i, j)]);
        out
    }

    /// The free cell whose closed square contains `p`, preferring the one `p` is strictly inside.
    pub fn free_cell_of(&self, p: Point) -> Option<(usize, usize)> {
        self.cells_containing(p)
            .into_iter()
            .find(|&(i, j)| !self.blocked[self.index(i, j)])
    }
}

/// The cell indices along one axis whose closed interval `[k c, (k+1) c]`, with the bounds
/// computed in floating point exactly as the rasteriser computes them, contains `x`. The
/// quotient `x / c` only picks the neighbourhood: with `c = 0.7`, `10.5 / 0.7` rounds to
/// `15.000000000000002` although `10.5 == 15 * 0.7`, the corner shared by cells 14 and 15.
fn candidates(x: f64, c: f64, n: usize) -> Vec<usize> {
    let f = x / c;
    if !(f > -1.0 && f < n as f64 + 1.0) {
        return Vec::new();
    }
    let k = f.floor() as i64;
    // Higher cell first, as before: a point on a grid line prefers the cell above / right.
    (k - 1..=k + 1)
        .rev()
        .filter(|&j| j >= 0 && (j as u64) < n as u64)
        .filter(|&j| j as f64 * c <= x && x <= (j + 1) as f64 * c)
        .map(|j| j as usize)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn outside_counts_as_blocked() {
        let g = Grid::new(3, 2, 1.0);
        assert!(g.is_blocked(-1, 0));
        assert!(g.is_blocked(3, 0));
        assert!(g.is_blocked(0, 2));
        assert!(!g.is_blocked(2, 1));
    }

    #[test]
    fn cells_containing_a_corner_point() {
        let mut g = Grid::new(3, 3, 2.0);
        g.set_blocked(1, 1, true);
        let cells = g.cells_containing(Point::new(2.0, 2.0));
        assert_eq!(cells.len(), 4);
        assert_eq!(cells.last(), Some(&(1, 1)));
        assert_eq!(g.free_cell_of(Point::new(3.0, 3.0)), None);
        assert_eq!(g.free_cell_of(Point::new(1.0, 1.0)), Some((0, 0)));
        assert!(g.cells_containing(Point::new(6.5, 1.0)).is_empty());
        assert_eq!(g.cells_containing(Point::new(6.0, 1.0)), vec![(2, 0)]);
    }

    #[test]
    fn cell_bounds_decide_not_the_rounded_quotient() {
        let g = Grid::new(20, 20, 0.7);
        // 10.5 / 0.7 rounds above 15, yet 10.5 == 15 * 0.7 is on the line between 14 and 15.
        assert_eq!(
            g.cells_containing(Point::new(10.5, 0.35)),
            vec![(15, 0), (14, 0)]
        );
        assert_eq!(g.cells_containing(Point::new(10.6, 0.35)), vec![(15, 0)]);
    }

    #[test]
    fn centre() {
        let g = Grid::new(4, 4, 0.5);
        assert_eq!(g.cell_centre(1, 2), Point::new(0.75, 1.25));
    }
}
