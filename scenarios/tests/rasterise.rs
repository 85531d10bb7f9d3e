//! The optimised rasteriser against a straightforward reference written here: per cell, does
//! the open square meet an obstacle's interior? Checked on random worlds of every generator
//! family and random cell sizes.
//!
//! The reference says yes when any of these holds: an obstacle vertex lies in the open square;
//! a square corner lies strictly inside the obstacle; an obstacle edge properly crosses a
//! square side; the square's centre lies strictly inside; or the obstacle clipped to the closed
//! square (Sutherland-Hodgman, ring by ring, holes negative) has an area above `1e-9 c^2`. The
//! first four are sound tests; the area catches the remaining case of boundary pieces that enter
//! the square only from vertices on its sides. Cells reaching past the border are blocked.

use proptest::prelude::*;
use scenarios::generators::{Family, GenParams, generate};
use scenarios::math::{Location, Point, segments_cross_properly, signed_area2};
use scenarios::{Grid, Obstacle, World, rasterise};

fn meets_interior(ob: &Obstacle, x0: f64, y0: f64, c: f64) -> bool {
    let (x1, y1) = (x0 + c, y0 + c);
    let corners = [
        Point::new(x0, y0),
        Point::new(x1, y0),
        Point::new(x1, y1),
        Point::new(x0, y1),
    ];
    let in_open = |p: Point| p.x > x0 && p.x < x1 && p.y > y0 && p.y < y1;
    if ob.rings().flatten().any(|&p| in_open(p)) {
        return true;
    }
    let centre = Point::new(x0 + 0.5 * c, y0 + 0.5 * c);
    if corners
        .iter()
        .chain([&centre])
        .any(|&p| ob.locate(p) == Location::Inside)
    {
        return true;
    }
    for (a, b) in ob.edges() {
        for k in 0..4 {
            if segments_cross_properly(a, b, corners[k], corners[(k + 1) % 4]) {
                return true;
            }
        }
    }
    let area: f64 = ob.rings().map(|r| clipped_area(r, x0, y0, x1, y1)).sum();
    area > 1e-9 * c * c
}

/// Half the signed area of `ring` clipped to the box `[x0, x1] x [y0, y1]` (times two undone).
fn clipped_area(ring: &[Point], x0: f64, y0: f64, x1: f64, y1: f64) -> f64 {
    let mut pts = ring.to_vec();
    // Each half-plane as (axis, bound, keep-below).
    for (axis, bound, below) in [(0, x0, false), (0, x1, true), (1, y0, false), (1, y1, true)] {
        let inside = |p: &Point| {
            let v = if axis == 0 { p.x } else { p.y };
            if below { v <= bound } else { v >= bound }
        };
        let mut out = Vec::with_capacity(pts.len() + 4);
        for k in 0..pts.len() {
            let (a, b) = (pts[k], pts[(k + 1) % pts.len()]);
            let (ia, ib) = (inside(&a), inside(&b));
            if ia {
                out.push(a);
            }
            if ia != ib {
                let (va, vb) = if axis == 0 { (a.x, b.x) } else { (a.y, b.y) };
                let t = (bound - va) / (vb - va);
                let q = a + (b - a) * t;
                out.push(if axis == 0 {
                    Point::new(bound, q.y)
                } else {
                    Point::new(q.x, bound)
                });
            }
        }
        pts = out;
        if pts.is_empty() {
            return 0.0;
        }
    }
    signed_area2(&pts) / 2.0
}

/// The reference raster of `world`.
fn reference(world: &World) -> Grid {
    let (cols, rows) = world.grid_dims();
    let c = world.cell_size();
    let mut g = Grid::new(cols, rows, c);
    let tol = 1e-9 * world.width().max(world.height());
    for j in 0..rows {
        for i in 0..cols {
            let past = (i + 1) as f64 * c > world.width() + tol
                || (j + 1) as f64 * c > world.height() + tol;
            if past {
                g.set_blocked(i, j, true);
            }
        }
    }
    for ob in world.obstacles() {
        let (lo, hi) = ob.bbox();
        let range = |a: f64, b: f64, n: usize| {
            let s = ((a / c).floor() - 1.0).max(0.0) as usize;
            let e = (((b / c).ceil() + 1.0).max(0.0) as usize).min(n);
            s..e
        };
        for j in range(lo.y, hi.y, rows) {
            for i in range(lo.x, hi.x, cols) {
                if meets_interior(ob, i as f64 * c, j as f64 * c, c) {
                    g.set_blocked(i, j, true);
                }
            }
        }
    }
    g
}

fn diff(a: &Grid, b: &Grid) -> Vec<(usize, usize, bool)> {
    let mut out = Vec::new();
    for j in 0..a.rows() {
        for i in 0..a.cols() {
            let (x, y) = (
                a.is_blocked(i as i64, j as i64),
                b.is_blocked(i as i64, j as i64),
            );
            if x != y {
                out.push((i, j, x));
            }
        }
    }
    out
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn optimised_rasteriser_equals_the_reference(
        fam in 0usize..Family::ALL.len(),
        obstacles in 1usize..30,
        seed in any::<u64>(),
        size in 20.0f64..70.0,
        cell in prop_oneof![
            0.25f64..2.5,
            prop::sample::select(vec![1.0, 0.5, 0.7, 2.0, 1.25]),
        ],
    ) {
        let mut params = GenParams::new(Family::ALL[fam], obstacles, seed);
        params.width = size;
        params.height = size * 0.8;
        params.cell_size = cell;
        params.min_clearance = 0.5 * cell;
        let Ok(sc) = generate(&params) else { return Ok(()) };
        let (got, want) = (rasterise(&sc.world), reference(&sc.world));
        prop_assert_eq!((got.cols(), got.rows()), (want.cols(), want.rows()));
        let d = diff(&got, &want);
        prop_assert!(d.is_empty(), "{}: cells (i, j, optimised) differ: {:?}", sc.id, d);
    }
}

#[test]
fn reference_handles_the_vertex_on_side_case() {
    // A triangle with all vertices on the boundary of cell (0, 0), inside it near its right side.
    let ob = Obstacle::new(vec![
        Point::new(0.9, 0.0),
        Point::new(1.0, 0.5),
        Point::new(1.0, 1.0),
    ])
    .unwrap();
    let w = World::new(3.0, 3.0, 1.0, vec![ob]).unwrap();
    let (got, want) = (rasterise(&w), reference(&w));
    assert!(want.is_blocked(0, 0) && !want.is_blocked(1, 0));
    assert_eq!(got, want);
}
