//! Corner points of the height map's regions: the convex hull of each region's cell corners
//! (the paper's corner points) and, for `heightmap+`, every convex boundary corner. The hull comes
//! from the runs of blocked cells (each row's leftmost and rightmost cell of a region are the only
//! candidates) and Andrew's monotone chain on integer grid vertices.

use crate::height_map::HeightMap;
use crate::runs::Run;
use crate::supercover::Occupancy;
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

/// Every grid vertex with exactly one blocked cell around it (cells outside the grid count as
/// blocked), grouped by that cell's region: points in world units and each region's range.
pub fn boundary_corners(hm: &HeightMap) -> (Vec<Point>, Vec<(u32, u32)>) {
    let c = hm.cell_size();
    let mut found: Vec<(u32, Point)> = Vec::new();
    for y in 0..=hm.rows() as i64 {
        for x in 0..=hm.cols() as i64 {
            let around = [(x - 1, y - 1), (x, y - 1), (x - 1, y), (x, y)];
            let mut blocked = around.iter().filter(|&&(i, j)| hm.blocked(i, j));
            if let (Some(&(i, j)), None) = (blocked.next(), blocked.next())
                && let Some(r) = hm.region_at(i, j)
            {
                found.push((r as u32, Point::new(x as f64 * c, y as f64 * c)));
            }
        }
    }
    found.sort_by_key(|e| e.0);
    let mut ranges = vec![(0u32, 0u32); hm.regions().len()];
    for (n, &(r, _)) in found.iter().enumerate() {
        let e = &mut ranges[r as usize];
        if e.1 == 0 {
            e.0 = n as u32;
        }
        e.1 = n as u32 + 1;
    }
    (found.into_iter().map(|e| e.1).collect(), ranges)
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

    #[test]
    fn convex_boundary_corners_of_a_u() {
        let r = |x0, y0, x1, y1| scenarios::Obstacle::rectangle(x0, y0, x1, y1).unwrap();
        let u = vec![
            r(10.0, 10.0, 30.0, 13.0),
            r(10.0, 13.0, 13.0, 30.0),
            r(27.0, 13.0, 30.0, 30.0),
        ];
        let m =
            crate::height_model::Model::new(&scenarios::World::new(40.0, 40.0, 1.0, u).unwrap());
        let (pts, ranges) = boundary_corners(&m.hm);
        assert_eq!(ranges, [(0, 6)]);
        let p = |x, y| Point::new(x, y);
        for q in [
            p(10., 10.),
            p(30., 10.),
            p(10., 30.),
            p(13., 30.),
            p(27., 30.),
            p(30., 30.),
        ] {
            assert!(pts.contains(&q), "{q:?}");
        }
    }
}
