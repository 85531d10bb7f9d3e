//! Corner points of the height map's regions: the convex hull of each region's cell corners
//! (the paper's corner points). The hull comes from the runs of blocked cells (each row's
//! leftmost and rightmost cell of a region are the only candidates) and Andrew's monotone chain
//! on integer grid vertices.

use crate::heightmap::map::Region;
use crate::heightmap::runs::Run;
use scenarios::Point;

/// Appends to `out` the strictly convex hull vertices (counter-clockwise, starting from the
/// lowest-x-then-lowest-y vertex) of every region, given the runs of blocked cells in row-major
/// order with their region labels and the regions' bounding boxes, in cell units, and returns
/// each region's index range in `out`.
///
/// An 8-connected region has cells in every row of its box, so one pass over the runs gives each
/// row's leftmost and rightmost cell; at each grid line `y` the only hull candidates are the
/// extremes of the rows below and above it. Those points come out sorted by `(y, x)`, so the
/// monotone chain needs no sort; its result is rotated to start at the lowest `(x, y)`.
pub fn hull_corners(runs: &[Run], regions: &[Region], out: &mut Vec<Point>) -> Vec<(u32, u32)> {
    let mut start = Vec::with_capacity(regions.len() + 1);
    let mut total = 0usize;
    for r in regions {
        start.push(total);
        total += (r.jmax - r.jmin + 1) as usize;
    }
    start.push(total);
    let mut ext = vec![(u32::MAX, 0u32); total];
    for run in runs {
        let k = run.label as usize;
        let e = &mut ext[start[k] + (run.j - regions[k].jmin) as usize];
        e.0 = e.0.min(run.s);
        e.1 = e.1.max(run.e);
    }
    let mut pts: Vec<(i64, i64)> = Vec::new();
    let mut hull: Vec<(i64, i64)> = Vec::new();
    let mut ranges = Vec::with_capacity(regions.len());
    for (k, r) in regions.iter().enumerate() {
        let rows = &ext[start[k]..start[k + 1]];
        pts.clear();
        for level in 0..=rows.len() {
            let below = if level > 0 {
                rows[level - 1]
            } else {
                (u32::MAX, 0)
            };
            let above = rows.get(level).copied().unwrap_or((u32::MAX, 0));
            let (lo, hi) = (below.0.min(above.0), below.1.max(above.1));
            if lo > hi {
                continue;
            }
            let y = i64::from(r.jmin) + level as i64;
            pts.push((i64::from(lo), y));
            if hi != lo {
                pts.push((i64::from(hi), y));
            }
        }
        monotone_chain(&pts, &mut hull);
        if let Some(first) = (0..hull.len()).min_by_key(|&n| hull[n]) {
            hull.rotate_left(first);
        }
        let a = out.len() as u32;
        out.extend(hull.iter().map(|&(x, y)| Point::new(x as f64, y as f64)));
        ranges.push((a, out.len() as u32));
    }
    ranges
}

fn cross(o: (i64, i64), a: (i64, i64), b: (i64, i64)) -> i64 {
    (a.0 - o.0) * (b.1 - o.1) - (a.1 - o.1) * (b.0 - o.0)
}

/// Andrew's monotone chain over `pts`, distinct and sorted along one sweep direction
/// (lexicographically by `(y, x)` here): the strictly convex hull into `hull`,
/// counter-clockwise, starting from the first point.
fn monotone_chain(pts: &[(i64, i64)], hull: &mut Vec<(i64, i64)>) {
    hull.clear();
    if pts.len() < 3 {
        hull.extend_from_slice(pts);
        return;
    }
    for &p in pts {
        while hull.len() >= 2 && cross(hull[hull.len() - 2], hull[hull.len() - 1], p) <= 0 {
            hull.pop();
        }
        hull.push(p);
    }
    let lower = hull.len() + 1;
    for &p in pts.iter().rev().skip(1) {
        while hull.len() >= lower && cross(hull[hull.len() - 2], hull[hull.len() - 1], p) <= 0 {
            hull.pop();
        }
        hull.push(p);
    }
    hull.pop();
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::heightmap::map::HeightMap;

    fn grid_of(cells: &[bool], cols: usize, rows: usize) -> scenarios::Grid {
        let mut g = scenarios::Grid::new(cols, rows, 1.0);
        for (k, &b) in cells.iter().enumerate() {
            g.set_blocked(k % cols, k / cols, b);
        }
        g
    }

    #[test]
    fn rectangle_and_l_shape() {
        // 6 x 4 grid: a square at (1..=2, 1..=2) and an L at (5, 0..=2) + (4, 0).
        let mut cells = vec![false; 24];
        let square = [(1, 1), (2, 1), (1, 2), (2, 2)];
        let l_shape = [(5, 0), (5, 1), (5, 2), (4, 0)];
        for (i, j) in square.into_iter().chain(l_shape) {
            cells[j * 6 + i] = true;
        }
        let (runs, n) = crate::heightmap::runs::label_runs(&cells, 6, 4, true, true);
        assert_eq!(n, 2);
        let hm = HeightMap::build(&grid_of(&cells, 6, 4));
        let mut out = Vec::new();
        let ranges = hull_corners(&runs, hm.regions(), &mut out);
        let p = |x: f64, y: f64| Point::new(x, y);
        // Region 0 is the L (its first cell, (4, 0), comes first row by row).
        assert_eq!(
            out[ranges[0].0 as usize..ranges[0].1 as usize],
            [p(4., 0.), p(6., 0.), p(6., 3.), p(5., 3.), p(4., 1.)]
        );
        assert_eq!(
            out[ranges[1].0 as usize..ranges[1].1 as usize],
            [p(1., 1.), p(3., 1.), p(3., 3.), p(1., 3.)]
        );
    }
}
