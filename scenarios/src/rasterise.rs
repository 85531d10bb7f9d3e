//! Conservative rasterisation of a polygon world onto its grid (paper Fig. 6).
//!
//! A cell is blocked iff its closed square meets the interior of an obstacle. (Meeting an
//! obstacle's interior is the same as the open square meeting it, so an obstacle that only
//! touches a cell along its edge or at a corner leaves it free; that is what makes
//! `rasterise(trace_contours(grid)) == grid` hold, and a path through the closed squares of free
//! cells still never enters an obstacle.) Cells reaching past the workspace border, when W or H
//! is not a whole number of cells, are blocked too.
//!
//! The work per obstacle is one pass over its edges, each visiting only the rows its own y-range
//! spans, plus one slice fill per span: every edge's part inside a row band blocks the columns
//! it overlaps, and the band's middle line adds the interior spans between its crossings. For
//! rings that are y-monotone (every convex ring) a row's spans form one interval, kept as a
//! per-row minimum and maximum and filled once; other obstacles fill each span and sort their
//! crossings by row once. The floating-point expressions are the ones of the plain per-band
//! version, so the result is the same cell for cell.

mod bands;

use crate::grid::Grid;
use crate::obstacle::Obstacle;
use crate::world::World;
use bands::{Hulls, Spans, block_columns, for_each_edge, y_monotone};

/// Rasterises every obstacle of `world` onto a fresh grid of `world.grid_dims()` cells.
pub fn rasterise(world: &World) -> Grid {
    let (cols, rows) = world.grid_dims();
    let c = world.cell_size();
    let mut grid = Grid::new(cols, rows, c);
    block_past_border(&mut grid, world.width(), world.height());
    let mut scratch = Scratch::default();
    for ob in world.obstacles() {
        rasterise_obstacle(&mut grid, ob, &mut scratch);
    }
    grid
}

/// Blocks the cells `(i, j)` with `(i + 1) c > W + tol` or `(j + 1) c > H + tol`: a suffix of
/// the columns and of the rows, since both tests grow with the index.
fn block_past_border(grid: &mut Grid, width: f64, height: f64) {
    let c = grid.cell_size();
    let tol = 1e-9 * width.max(height);
    let first_past = |n: usize, limit: f64| {
        let mut k = n;
        while k > 0 && k as f64 * c > limit + tol {
            k -= 1;
        }
        k
    };
    let (cols, rows) = (grid.cols(), grid.rows());
    let (ic, jr) = (first_past(cols, width), first_past(rows, height));
    for j in 0..rows {
        let from = if j >= jr { 0 } else { ic };
        grid.block_row_span(j, from, cols);
    }
}

/// Reusable scratch space of [`rasterise_obstacle`] (the middle-line crossings of one obstacle).
#[derive(Debug, Clone, Default)]
pub struct Scratch {
    /// `(row, x)` for obstacles with holes or rings that are not y-monotone.
    crossings: Vec<(u32, f64)>,
    /// Per row of the obstacle's box: the x-hull of all its spans (y-monotone rings).
    hulls: Vec<(f64, f64)>,
}

/// Blocks every cell whose open square meets the obstacle's interior.
///
/// For a y-monotone ring without holes the obstacle's part in an open row band is connected,
/// so the spans of a row (edge pieces and middle-line interval) cover one interval up to
/// rounding gaps of a few ulps, far narrower than a cell: blocking the hull of the spans blocks
/// the same cells as blocking each span, with one fill per row.
pub fn rasterise_obstacle(grid: &mut Grid, ob: &Obstacle, scratch: &mut Scratch) {
    let c = grid.cell_size();
    let (lo, hi) = ob.bbox();
    let j0 = ((lo.y / c).floor().max(0.0)) as usize;
    let j1 = ((hi.y / c).ceil().min(grid.rows() as f64)).max(0.0) as usize;
    if j0 >= j1 {
        return;
    }
    let Scratch { crossings, hulls } = scratch;
    hulls.clear();
    crossings.clear();
    if ob.holes().is_empty() && y_monotone(ob.outer()) {
        hulls.resize(j1 - j0, (f64::INFINITY, f64::NEG_INFINITY));
        for_each_edge(ob, c, (j0, j1), &mut Hulls { hulls, j0 });
        for (k, &(a, b)) in hulls.iter().enumerate() {
            if a <= b {
                block_columns(grid, j0 + k, a, b);
            }
        }
        return;
    }
    let mut spans = Spans {
        grid: &mut *grid,
        crossings: &mut *crossings,
    };
    for_each_edge(ob, c, (j0, j1), &mut spans);
    crossings.sort_unstable_by(|p, q| p.0.cmp(&q.0).then(p.1.total_cmp(&q.1)));
    for pair in crossings.chunks_exact(2) {
        debug_assert_eq!(pair[0].0, pair[1].0);
        block_columns(grid, pair[0].0 as usize, pair[0].1, pair[1].1);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Point;

    fn world(obstacles: Vec<Obstacle>) -> World {
        World::new(10., 10., 1., obstacles).unwrap()
    }

    fn blocked(g: &Grid) -> Vec<(usize, usize)> {
        let mut v = Vec::new();
        for j in 0..g.rows() {
            for i in 0..g.cols() {
                if g.is_blocked(i as i64, j as i64) {
                    v.push((i, j));
                }
            }
        }
        v
    }

    #[test]
    fn grid_aligned_rectangle_blocks_exactly_its_cells() {
        let g = rasterise(&world(vec![Obstacle::rectangle(2., 3., 4., 5.).unwrap()]));
        assert_eq!(blocked(&g), vec![(2, 3), (3, 3), (2, 4), (3, 4)]);
    }

    #[test]
    fn offset_rectangle_blocks_every_cell_it_overlaps() {
        let g = rasterise(&world(vec![
            Obstacle::rectangle(2.5, 3.5, 3.5, 4.5).unwrap(),
        ]));
        assert_eq!(blocked(&g), vec![(2, 3), (3, 3), (2, 4), (3, 4)]);
    }

    #[test]
    fn thin_sliver_inside_one_cell_blocks_it() {
        let ob = Obstacle::new(vec![
            Point::new(5.2, 5.1),
            Point::new(5.3, 5.1),
            Point::new(5.25, 5.9),
        ])
        .unwrap();
        assert_eq!(blocked(&rasterise(&world(vec![ob]))), vec![(5, 5)]);
    }

    #[test]
    fn diagonal_triangle_blocks_cells_along_its_hypotenuse() {
        let ob = Obstacle::new(vec![
            Point::new(0., 0.),
            Point::new(3., 0.),
            Point::new(0., 3.),
        ])
        .unwrap();
        // The hypotenuse x + y = 3 passes through corners only, so cells above it stay free.
        assert_eq!(
            blocked(&rasterise(&world(vec![ob]))),
            vec![(0, 0), (1, 0), (2, 0), (0, 1), (1, 1), (0, 2)]
        );
    }

    #[test]
    fn obstacle_past_the_border_is_clipped() {
        let g = rasterise(&world(vec![
            Obstacle::rectangle(-2., -2., 1.5, 1.).unwrap(),
        ]));
        assert_eq!(blocked(&g), vec![(0, 0), (1, 0)]);
    }

    #[test]
    fn partial_border_cells_are_blocked() {
        let w = World::new(2.5, 1., 1., vec![]).unwrap();
        assert_eq!(blocked(&rasterise(&w)), vec![(2, 0)]);
    }
}
