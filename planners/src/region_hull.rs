//! Corner points of the height map's regions: the convex hull of each region's cell corners,
//! from the runs of blocked cells (each row's leftmost and rightmost cell of a region are the only
//! candidates) and Andrew's monotone chain on integer grid vertices.

use crate::runs::Run;
use scenarios::Point;

/// Appends to `out` the strictly convex hull vertices (counter-clockwise, starting from the
/// lowest-x-then-lowest-y vertex) of every region `0..regions`, given the runs of blocked cells
/// in row-major order with their region labels, in cell units, and returns each region's index
/// range in `out`.
pub fn hull_corners(runs: &[Run], regions: usize, out: &mut Vec<Point>) -> Vec<(u32, u32)> {
    // Runs grouped by region with a counting sort (rows stay in order).
    let mut start = vec![0u32; regions + 1];
    for run in runs {
        start[run.label as usize + 1] += 1;
    }
    for r in 0..regions {
        start[r + 1] += start[r];
    }
    let mut fill = start.clone();
    let mut sorted = vec![(0u32, 0u32, 0u32); runs.len()];
    for run in runs {
        let slot = &mut fill[run.label as usize];
        sorted[*slot as usize] = (run.j, run.s, run.e);
        *slot += 1;
    }
    let mut pts: Vec<(i64, i64)> = Vec::new();
    let mut hull: Vec<(i64, i64)> = Vec::new();
    let mut ranges = Vec::with_capacity(regions);
    for r in 0..regions {
        pts.clear();
        let group = &sorted[start[r] as usize..start[r + 1] as usize];
        let mut k = 0;
        while k < group.len() {
            let j = group[k].0;
            let (mut lo, mut hi) = (group[k].1, group[k].2);
            while k < group.len() && group[k].0 == j {
                lo = lo.min(group[k].1);
                hi = hi.max(group[k].2);
                k += 1;
            }
            let (j, lo, hi) = (i64::from(j), i64::from(lo), i64::from(hi));
            pts.extend([(lo, j), (lo, j + 1), (hi, j), (hi, j + 1)]);
        }
        convex_hull(&mut pts, &mut hull);
        let a = out.len() as u32;
        out.extend(hull.iter().map(|&(x, y)| Point::new(x as f64, y as f64)));
        ranges.push((a, out.len() as u32));
    }
    ranges
}

fn cross(o: (i64, i64), a: (i64, i64), b: (i64, i64)) -> i64 {
    (a.0 - o.0) * (b.1 - o.1) - (a.1 - o.1) * (b.0 - o.0)
}

/// Andrew's monotone chain: the strictly convex hull of `pts` (sorted and deduplicated in
/// place) into `hull`, counter-clockwise.
fn convex_hull(pts: &mut Vec<(i64, i64)>, hull: &mut Vec<(i64, i64)>) {
    pts.sort_unstable();
    pts.dedup();
    hull.clear();
    if pts.len() < 3 {
        hull.extend_from_slice(pts);
        return;
    }
    for &p in pts.iter() {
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

    #[test]
    fn rectangle_and_l_shape() {
        // 6 x 4 grid: a square at (1..=2, 1..=2) and an L at (5, 0..=2) + (4, 0).
        let mut cells = vec![false; 24];
        let square = [(1, 1), (2, 1), (1, 2), (2, 2)];
        let l_shape = [(5, 0), (5, 1), (5, 2), (4, 0)];
        for (i, j) in square.into_iter().chain(l_shape) {
            cells[j * 6 + i] = true;
        }
        let (runs, n) = crate::runs::label_runs(&cells, 6, 4, true, true);
        assert_eq!(n, 2);
        let mut out = Vec::new();
        let ranges = hull_corners(&runs, 2, &mut out);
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
