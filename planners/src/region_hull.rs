//! Corner points of the height map's regions: the convex hull of each region's cell corners,
//! from one pass over the rows (each row's leftmost and rightmost cell of a region are the only
//! candidates) and Andrew's monotone chain on integer grid vertices.

use crate::height_map::FREE;
use scenarios::Point;

/// Appends to `out` the strictly convex hull vertices (counter-clockwise, starting from the
/// lowest-x-then-lowest-y vertex) of every region `0..regions` of the row-major `label` array
/// (`cols x rows`, [`FREE`] or a region index), in cell units, and returns each region's index
/// range in `out`.
pub fn hull_corners(
    label: &[u32],
    cols: usize,
    rows: usize,
    regions: usize,
    out: &mut Vec<Point>,
) -> Vec<(u32, u32)> {
    // Row extremes per region, grouped by region with a counting sort (rows stay in order).
    let mut runs: Vec<(u32, u32, u32, u32)> = Vec::new();
    for j in 0..rows {
        let row = &label[j * cols..(j + 1) * cols];
        let mut i = 0;
        while i < cols {
            let r = row[i];
            if r == FREE {
                i += 1;
                continue;
            }
            let s = i;
            while i < cols && row[i] != FREE {
                i += 1;
            }
            runs.push((r, j as u32, s as u32, i as u32));
        }
    }
    let mut start = vec![0u32; regions + 1];
    for &(r, ..) in &runs {
        start[r as usize + 1] += 1;
    }
    for r in 0..regions {
        start[r + 1] += start[r];
    }
    let mut fill = start.clone();
    let mut sorted = vec![(0u32, 0u32, 0u32, 0u32); runs.len()];
    for &run in &runs {
        let slot = &mut fill[run.0 as usize];
        sorted[*slot as usize] = run;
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
            let j = group[k].1;
            let (mut lo, mut hi) = (group[k].2, group[k].3);
            while k < group.len() && group[k].1 == j {
                lo = lo.min(group[k].2);
                hi = hi.max(group[k].3);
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
        // 5 x 4 grid; region 0: cells (1..=2, 1..=2); region 1: an L at (4, 0..=2) + (3, 0).
        let mut label = vec![FREE; 20];
        for (i, j) in [(1, 1), (2, 1), (1, 2), (2, 2)] {
            label[j * 5 + i] = 0;
        }
        for (i, j) in [(4, 0), (4, 1), (4, 2), (3, 0)] {
            label[j * 5 + i] = 1;
        }
        let mut out = Vec::new();
        let ranges = hull_corners(&label, 5, 4, 2, &mut out);
        let p = |x: f64, y: f64| Point::new(x, y);
        assert_eq!(
            out[ranges[0].0 as usize..ranges[0].1 as usize],
            [p(1., 1.), p(3., 1.), p(3., 3.), p(1., 3.)]
        );
        assert_eq!(
            out[ranges[1].0 as usize..ranges[1].1 as usize],
            [p(3., 0.), p(5., 0.), p(5., 3.), p(4., 3.), p(3., 1.)]
        );
    }
}
