//! Shortening a `heightmap+` path: string pulling (drop every waypoint whose neighbours see
//! each other, until none can be dropped) and local optimisation (slide each waypoint to a
//! nearby convex corner where that is shorter and both new segments are clear).

use crate::heightmap::model::Model;
use crate::heightmap::supercover::Occupancy;
use crate::planner::Counters;
use scenarios::Point;

use super::segments::{Ends, Segments};

/// How many sliding passes a path gets at most.
const SLIDE_PASSES: usize = 16;

/// Shortens `path` (start first, goal last, every segment clear) in place: string pulling,
/// then sliding passes while they shorten it, each followed by string pulling. Every segment
/// stays clear, and when it returns no waypoint can be dropped.
pub fn tighten(m: &Model, seg: &mut Segments, path: &mut Vec<Point>, k: &mut Counters) {
    pull(m, seg, path, k);
    for _ in 0..SLIDE_PASSES {
        if !slide(m, seg, path, k) {
            break;
        }
        pull(m, seg, path, k);
    }
}

/// String pulling: removes every interior waypoint whose neighbours see each other, repeating
/// passes until one drops nothing.
pub fn pull(m: &Model, seg: &mut Segments, path: &mut Vec<Point>, k: &mut Counters) {
    loop {
        let before = path.len();
        let mut i = 1;
        while i + 1 < path.len() {
            if path[i - 1] == path[i] || seg.clear(m, path[i - 1], path[i + 1], Ends::default(), k)
            {
                path.remove(i);
            } else {
                i += 1;
            }
        }
        if path.len() == before {
            return;
        }
    }
}

/// One sliding pass: moves each interior waypoint to the convex corner within one cell of it
/// that shortens the path most while both new segments stay clear. True when one moved.
fn slide(m: &Model, seg: &mut Segments, path: &mut [Point], k: &mut Counters) -> bool {
    let mut moved = false;
    for i in 1..path.len().saturating_sub(1) {
        let (a, p, b) = (path[i - 1], path[i], path[i + 1]);
        let now = (p - a).norm() + (b - p).norm();
        let mut options: Vec<(f64, Point)> = near_corners(m, p)
            .into_iter()
            .map(|q| ((q - a).norm() + (b - q).norm(), q))
            .filter(|&(len, q)| len < now - m.tol && q != p)
            .collect();
        options.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.x.total_cmp(&y.1.x)));
        for (_, q) in options {
            if seg.clear(m, a, q, Ends::default(), k) && seg.clear(m, q, b, Ends::default(), k) {
                path[i] = q;
                moved = true;
                break;
            }
        }
    }
    moved
}

/// The convex corners (grid vertices with exactly one blocked cell around them, cells outside
/// the grid counted as blocked) within one cell of `p` in each axis, world units.
fn near_corners(m: &Model, p: Point) -> Vec<Point> {
    let c = m.hm.cell_size();
    let (fx, fy) = (p.x / c, p.y / c);
    let mut out = Vec::new();
    for y in (fy - 1.0).ceil() as i64..=(fy + 1.0).floor() as i64 {
        for x in (fx - 1.0).ceil() as i64..=(fx + 1.0).floor() as i64 {
            let around = [(x - 1, y - 1), (x, y - 1), (x - 1, y), (x, y)];
            if around.iter().filter(|&&(i, j)| m.hm.blocked(i, j)).count() == 1 {
                out.push(Point::new(x as f64 * c, y as f64 * c));
            }
        }
    }
    out
}
