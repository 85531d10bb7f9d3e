//! The 8-connected cell lattice the grid baselines move on (docs/design.md "Grid moves"): a move
//! goes to one of the 8 neighbouring cells, the target must be free, and a diagonal move needs
//! both orthogonal neighbours free (no corner cutting, the MovingAI rule). Cells outside the
//! grid count as blocked.
//!
//! [`Lattice`] precomputes, for every cell, an 8-bit mask of the moves allowed from it, so a
//! search tests one bit per neighbour and never checks bounds: a move whose bit is set always
//! lands inside the grid.

use scenarios::grid::Grid;
use scenarios::world::MAX_GRID_CELLS;

/// The 8 move directions as `(di, dj)`, straight moves at even indices, diagonals at odd ones:
/// E, NE, N, NW, W, SW, S, SE (counter-clockwise from +x, y up).
pub const DIRECTIONS: [(i64, i64); 8] = [
    (1, 0),
    (1, 1),
    (0, 1),
    (-1, 1),
    (-1, 0),
    (-1, -1),
    (0, -1),
    (1, -1),
];

/// True when direction `d` (an index into [`DIRECTIONS`]) is diagonal.
pub fn is_diagonal(d: usize) -> bool {
    d % 2 == 1
}

/// A grid's free cells and the moves allowed between them, as flat arrays indexed
/// `j * cols + i` (the [`Grid`] order).
#[derive(Debug, Clone, PartialEq)]
pub struct Lattice {
    cols: usize,
    rows: usize,
    cell_size: f64,
    blocked: Vec<bool>,
    moves: Vec<u8>,
}

impl Lattice {
    /// Builds the lattice of `grid`. `None` when the grid has more than [`MAX_GRID_CELLS`]
    /// cells (a validated world never does; the bound keeps indices in `u32` and integer path
    /// costs far from overflow).
    pub fn new(grid: &Grid) -> Option<Self> {
        let (cols, rows) = (grid.cols(), grid.rows());
        if (cols as u64).saturating_mul(rows as u64) > MAX_GRID_CELLS {
            return None;
        }
        let mut moves = vec![0u8; cols * rows];
        for j in 0..rows {
            for i in 0..cols {
                moves[j * cols + i] = move_mask(grid, i as i64, j as i64);
            }
        }
        Some(Lattice {
            cols,
            rows,
            cell_size: grid.cell_size(),
            blocked: grid.cells().to_vec(),
            moves,
        })
    }

    /// Number of columns.
    pub fn cols(&self) -> usize {
        self.cols
    }

    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Number of cells, `cols * rows`.
    pub fn len(&self) -> usize {
        self.blocked.len()
    }

    /// True when the lattice has no cells.
    pub fn is_empty(&self) -> bool {
        self.blocked.is_empty()
    }

    /// The side of a cell in world units.
    pub fn cell_size(&self) -> f64 {
        self.cell_size
    }

    /// The flat index of `(i, j)` when it is a free cell of the grid.
    pub fn free_index(&self, (i, j): (usize, usize)) -> Option<usize> {
        (i < self.cols && j < self.rows && !self.blocked[j * self.cols + i])
            .then_some(j * self.cols + i)
    }

    /// The cell `(i, j)` of a flat index (in range).
    pub fn cell_of(&self, k: usize) -> (usize, usize) {
        (k % self.cols, k / self.cols)
    }

    /// The moves allowed from the cell at flat index `k`: bit `d` set means direction
    /// [`DIRECTIONS`]`[d]` is allowed. Blocked cells allow none.
    pub fn moves(&self, k: usize) -> u8 {
        self.moves[k]
    }

    /// The flat-index offsets of the 8 directions on this grid.
    pub fn offsets(&self) -> [isize; 8] {
        let w = self.cols as isize;
        DIRECTIONS.map(|(di, dj)| di as isize + dj as isize * w)
    }
}

/// The mask of moves allowed from cell `(i, j)` of `grid`.
fn move_mask(grid: &Grid, i: i64, j: i64) -> u8 {
    if grid.is_blocked(i, j) {
        return 0;
    }
    let mut mask = 0u8;
    for (d, &(di, dj)) in DIRECTIONS.iter().enumerate() {
        let free = !grid.is_blocked(i + di, j + dj)
            && (!is_diagonal(d) || (!grid.is_blocked(i + di, j) && !grid.is_blocked(i, j + dj)));
        if free {
            mask |= 1 << d;
        }
    }
    mask
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn corner_cutting_is_refused() {
        let mut g = Grid::new(2, 2, 1.0);
        g.set_blocked(1, 0, true);
        let l = Lattice::new(&g).expect("small grid");
        let k = l.free_index((0, 0)).expect("free");
        // From (0, 0): N is free, NE would squeeze past the blocked (1, 0).
        assert_eq!(l.moves(k), 1 << 2);
        assert_eq!(
            l.moves(l.free_index((0, 1)).expect("free")),
            (1 << 0) | (1 << 6)
        );
        assert_eq!(l.free_index((1, 0)), None);
        assert_eq!(l.free_index((2, 0)), None);
    }

    #[test]
    fn offsets_match_directions() {
        let l = Lattice::new(&Grid::new(5, 4, 1.0)).expect("small grid");
        let k = l.free_index((2, 2)).expect("free");
        for (d, off) in l.offsets().iter().enumerate() {
            let (i, j) = l.cell_of((k as isize + off) as usize);
            assert_eq!((i as i64 - 2, j as i64 - 2), DIRECTIONS[d]);
        }
        assert_eq!(l.moves(k), 0xFF);
        // The corner (0, 0) allows E, NE and N only.
        assert_eq!(l.moves(0), 0b0000_0111);
    }
}
