//! The exact Euclidean distance transform of an occupancy grid (Felzenszwalb and Huttenlocher,
//! "Distance Transforms of Sampled Functions", 2012): for every cell, the distance from its
//! centre to the centre of the nearest blocked cell, in O(cols x rows).
//!
//! Decisions: distances run between cell centres (the lattice the potential field descends
//! on); cells outside the grid count as blocked (as [`Grid::is_blocked`] says), so the border
//! is a wall one cell beyond the last row and column and every distance is finite.

use scenarios::Grid;

use crate::cancel;

/// Squared distances in cells (exact integers) from each cell's centre to the nearest blocked
/// cell's centre, row by row like [`Grid::cells`]; blocked cells get 0. An empty grid gives an
/// empty vector. When the thread's cancellation flag is set ([`crate::cancel`], polled once per
/// column and row) the passes stop early and the distances are meaningless.
pub fn squared_edt_cells(grid: &Grid) -> Vec<u64> {
    let (cols, rows) = (grid.cols(), grid.rows());
    // A padded copy with a blocked ring: (cols + 2) x (rows + 2).
    let (pc, pr) = (cols + 2, rows + 2);
    let mut f = vec![0.0f64; pc * pr];
    for j in 0..rows {
        for i in 0..cols {
            if !grid.cells()[j * cols + i] {
                f[(j + 1) * pc + i + 1] = f64::INFINITY;
            }
        }
    }
    let mut env = Envelope::default();
    let mut line = vec![0.0; pc.max(pr)];
    let mut out = vec![0.0; pc.max(pr)];
    for i in 0..pc {
        if cancel::requested() {
            break;
        }
        for j in 0..pr {
            line[j] = f[j * pc + i];
        }
        env.transform(&line[..pr], &mut out[..pr]);
        for j in 0..pr {
            f[j * pc + i] = out[j];
        }
    }
    for j in 0..pr {
        if cancel::requested() {
            break;
        }
        env.transform(&f[j * pc..(j + 1) * pc], &mut out[..pc]);
        f[j * pc..(j + 1) * pc].copy_from_slice(&out[..pc]);
    }
    let mut d2 = Vec::with_capacity(cols * rows);
    for j in 0..rows {
        d2.extend((0..cols).map(|i| f[(j + 1) * pc + i + 1] as u64));
    }
    d2
}

/// Euclidean distances in world units (cells times the cell size) from each cell's centre to
/// the nearest blocked cell's centre; blocked cells get 0. See [`squared_edt_cells`].
pub fn edt(grid: &Grid) -> Vec<f64> {
    let c = grid.cell_size();
    squared_edt_cells(grid)
        .into_iter()
        .map(|d2| (d2 as f64).sqrt() * c)
        .collect()
}

/// The lower envelope of parabolas of the 1D transform, with reusable buffers.
#[derive(Debug, Default)]
struct Envelope {
    /// Locations of the parabolas in the envelope.
    v: Vec<usize>,
    /// Boundaries between them: parabola `v[k]` rules over `[z[k], z[k + 1]]`.
    z: Vec<f64>,
}

impl Envelope {
    /// `d[q] = min_p (q - p)^2 + f[p]` over the finite samples `f[p]` (infinite everywhere when
    /// none is finite).
    fn transform(&mut self, f: &[f64], d: &mut [f64]) {
        self.v.clear();
        self.z.clear();
        for (q, &fq) in f.iter().enumerate() {
            if fq.is_finite() {
                self.add(f, q);
            }
        }
        if self.v.is_empty() {
            d.fill(f64::INFINITY);
            return;
        }
        self.z.push(f64::INFINITY);
        let mut k = 0;
        for (q, dq) in d.iter_mut().enumerate() {
            while self.z[k + 1] < q as f64 {
                k += 1;
            }
            let p = self.v[k];
            *dq = (q as f64 - p as f64).powi(2) + f[p];
        }
    }

    /// Adds the parabola rooted at `q`, dropping those it hides.
    fn add(&mut self, f: &[f64], q: usize) {
        let qf = q as f64;
        while let Some(&p) = self.v.last() {
            let pf = p as f64;
            let s = ((f[q] + qf * qf) - (f[p] + pf * pf)) / (2.0 * qf - 2.0 * pf);
            if s <= *self.z.last().unwrap_or(&f64::NEG_INFINITY) {
                self.v.pop();
                self.z.pop();
            } else {
                self.v.push(q);
                self.z.push(s);
                return;
            }
        }
        self.v.push(q);
        self.z.push(f64::NEG_INFINITY);
    }
}

#[cfg(test)]
mod brute_force;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn free_grid_measures_to_the_border_ring() {
        let g = Grid::new(5, 3, 2.0);
        let d2 = squared_edt_cells(&g);
        // Row 1 (middle), column 2: 2 cells to the ring above/below, 3 to the sides.
        assert_eq!(d2[5 + 2], 4);
        assert_eq!(d2[0], 1);
        assert_eq!(edt(&g)[5 + 2], 4.0);
    }

    #[test]
    fn blocked_cells_are_zero_and_diagonals_exact() {
        let mut g = Grid::new(9, 9, 1.0);
        g.set_blocked(4, 4, true);
        let d2 = squared_edt_cells(&g);
        assert_eq!(d2[4 * 9 + 4], 0);
        assert_eq!(d2[5 * 9 + 5], 2);
        assert_eq!(d2[6 * 9 + 5], 5);
        assert!(squared_edt_cells(&Grid::new(0, 0, 1.0)).is_empty());
    }
}
