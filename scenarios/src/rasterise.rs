//! Conservative rasterisation of a polygon world onto its grid (paper Fig. 6).
//!
//! A cell is blocked iff its closed square meets the interior of an obstacle. (Meeting an
//! obstacle's interior is the same as the open square meeting it, so an obstacle that only
//! touches a cell along its edge or at a corner leaves it free; that is what makes
//! `rasterise(trace_contours(grid)) == grid` hold, and a path through the closed squares of free
//! cells still never enters an obstacle.) Cells reaching past the workspace border, when W or H
//! is not a whole number of cells, are blocked too.
//!
//! The work per obstacle is one pass over its edges per row of its bounding box plus the cells it
//! covers, so 1000 x 1000 grids with hundreds of obstacles take milliseconds.

use crate::grid::Grid;
use crate::obstacle::Obstacle;
use crate::world::World;

/// Rasterises every obstacle of `world` onto a fresh grid of `world.grid_dims()` cells.
pub fn rasterise(world: &World) -> Grid {
    let (cols, rows) = world.grid_dims();
    let c = world.cell_size();
    let mut grid = Grid::new(cols, rows, c);
    block_past_border(&mut grid, world.width(), world.height());
    let mut spans = Vec::new();
    for ob in world.obstacles() {
        rasterise_obstacle(&mut grid, ob, &mut spans);
    }
    grid
}

fn block_past_border(grid: &mut Grid, width: f64, height: f64) {
    let c = grid.cell_size();
    let tol = 1e-9 * width.max(height);
    for j in 0..grid.rows() {
        for i in 0..grid.cols() {
            if (i + 1) as f64 * c > width + tol || (j + 1) as f64 * c > height + tol {
                grid.set_blocked(i, j, true);
            }
        }
    }
}

/// Blocks every cell whose open square meets the obstacle's interior. `spans` is scratch space.
pub fn rasterise_obstacle(grid: &mut Grid, ob: &Obstacle, spans: &mut Vec<(f64, f64)>) {
    let c = grid.cell_size();
    let (lo, hi) = ob.bbox();
    let j0 = ((lo.y / c).floor().max(0.0)) as usize;
    let j1 = ((hi.y / c).ceil().min(grid.rows() as f64)).max(0.0) as usize;
    for j in j0..j1 {
        let (y0, y1) = (j as f64 * c, (j + 1) as f64 * c);
        spans.clear();
        band_spans(ob, y0, y1, spans);
        for &(a, b) in spans.iter() {
            block_columns(grid, j, a, b);
        }
    }
}

/// The x extents covered by the obstacle's interior inside the open band `y0 < y < y1`, as
/// closed intervals whose open overlap with a cell decides it: every edge's part strictly inside
/// the band, and the interior spans of the band's middle line.
fn band_spans(ob: &Obstacle, y0: f64, y1: f64, spans: &mut Vec<(f64, f64)>) {
    let mid = 0.5 * (y0 + y1);
    let mut crossings: Vec<f64> = Vec::new();
    for (a, b) in ob.edges() {
        let (ylo, yhi) = (a.y.min(b.y), a.y.max(b.y));
        if yhi <= y0 || ylo >= y1 {
            continue;
        }
        if a.y == b.y {
            spans.push((a.x.min(b.x), a.x.max(b.x)));
        } else {
            let x_at = |y: f64| a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y);
            let (xa, xb) = (x_at(ylo.max(y0)), x_at(yhi.min(y1)));
            spans.push((xa.min(xb), xa.max(xb)));
        }
        if (a.y > mid) != (b.y > mid) {
            crossings.push(a.x + (mid - a.y) * (b.x - a.x) / (b.y - a.y));
        }
    }
    crossings.sort_by(f64::total_cmp);
    for pair in crossings.chunks_exact(2) {
        spans.push((pair[0], pair[1]));
    }
}

/// Blocks the cells of row `j` whose open x-interval overlaps the closed interval `[a, b]`
/// (`a <= b`); a zero-width interval strictly inside a column blocks that column.
fn block_columns(grid: &mut Grid, j: usize, a: f64, b: f64) {
    let c = grid.cell_size();
    let mut i = (a / c).floor().max(0.0) as usize;
    while i < grid.cols() && (i as f64) * c < b {
        if a < (i + 1) as f64 * c {
            grid.set_blocked(i, j, true);
        }
        i += 1;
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
