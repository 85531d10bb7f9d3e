//! The distance transform against brute force on random grids and cell sizes.

use proptest::prelude::*;
use scenarios::Grid;

use super::{edt, squared_edt_cells};

/// Every cell's squared distance in cells to the nearest blocked cell (the ring outside the
/// grid counts as blocked), by trying every one.
fn brute_force_edt(grid: &Grid) -> Vec<u64> {
    let (cols, rows) = (grid.cols() as i64, grid.rows() as i64);
    let mut out = Vec::new();
    for j in 0..rows {
        for i in 0..cols {
            let mut best = u64::MAX;
            for bj in -1..=rows {
                for bi in -1..=cols {
                    if grid.is_blocked(bi, bj) {
                        best = best.min(((bi - i).pow(2) + (bj - j).pow(2)) as u64);
                    }
                }
            }
            out.push(best);
        }
    }
    out
}

/// A grid of up to `max - 1` x `max - 1` cells, each blocked with one random density.
fn random_cells(max: usize) -> impl Strategy<Value = (usize, usize, Vec<bool>)> {
    (1..max, 1..max, 0.0f64..0.6).prop_flat_map(|(cols, rows, density)| {
        let cells = prop::collection::vec(prop::bool::weighted(density), cols * rows);
        (Just(cols), Just(rows), cells)
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn edt_equals_brute_force((cols, rows, cells) in random_cells(16), c in 0.5f64..3.0) {
        let mut grid = Grid::new(cols, rows, c);
        for (k, b) in cells.into_iter().enumerate() {
            grid.set_blocked(k % cols, k / cols, b);
        }
        let want = brute_force_edt(&grid);
        prop_assert_eq!(squared_edt_cells(&grid), want.clone());
        for (d, w) in edt(&grid).into_iter().zip(want) {
            prop_assert!((d - (w as f64).sqrt() * c).abs() < 1e-12);
        }
    }
}
