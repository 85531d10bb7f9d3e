//! Exact checks the generator tests share: clearance, segment contact, conservative
//! rasterisation and grid connectivity, written independently of the generators' own helpers.

use std::collections::VecDeque;

use scenarios::generators::{Family, GenParams};
use scenarios::math::{Location, orient, segments_cross_properly, segments_intersect};
use scenarios::{Grid, Obstacle, Point, Scenario, World, rasterise};

pub fn point_segment_distance(p: Point, a: Point, b: Point) -> f64 {
    let ab = b - a;
    let t = if ab.norm_squared() == 0.0 {
        0.0
    } else {
        ((p - a).dot(&ab) / ab.norm_squared()).clamp(0.0, 1.0)
    };
    (p - (a + ab * t)).norm()
}

/// The distance from `p` to the nearest obstacle edge or border side; negative when `p` is not
/// strictly outside every obstacle.
pub fn clearance(world: &World, p: Point) -> f64 {
    if world
        .obstacles()
        .iter()
        .any(|ob| ob.locate(p) != Location::Outside)
    {
        return -1.0;
    }
    let border =
        p.x.min(world.width() - p.x)
            .min(p.y)
            .min(world.height() - p.y);
    world
        .obstacles()
        .iter()
        .flat_map(|ob| ob.edges())
        .map(|(a, b)| point_segment_distance(p, a, b))
        .fold(border, f64::min)
}

pub fn meets_segment(ob: &Obstacle, a: Point, b: Point) -> bool {
    ob.locate(a) != Location::Outside || ob.edges().any(|(c, d)| segments_intersect(a, b, c, d))
}

/// Every start and goal keeps the promised clearance (plus the robot radius), lies in a free grid
/// cell (of the grown world for a disc robot), and each pair is the promised fraction of the
/// diagonal apart.
pub fn check_queries(sc: &Scenario, p: &GenParams, grid: &Grid) {
    assert_eq!(sc.queries.len(), p.queries, "{}", sc.id);
    // A disc robot's planners start in the raster of the grown world.
    let grown = (p.robot_radius > 0.0).then(|| {
        let world = sc.world.grown(p.robot_radius).expect("the world grows");
        rasterise(&world)
    });
    let grid = grown.as_ref().unwrap_or(grid);
    let diag = p.width.hypot(p.height);
    for (k, q) in sc.queries.iter().enumerate() {
        for e in [q.start, q.goal] {
            let cl = clearance(&sc.world, e);
            assert!(
                cl >= p.query_clearance(),
                "{} query {k}: {e} has clearance {cl}",
                sc.id
            );
            let free = grid.free_cell_of(e);
            assert!(free.is_some(), "{} query {k}: {e} in no free cell", sc.id);
        }
        let sep = (q.goal - q.start).norm();
        assert!(
            sep >= p.min_separation * diag,
            "{} query {k}: {sep} apart",
            sc.id
        );
    }
}

/// Every obstacle vertex in the workspace lies in some blocked closed square, and every sampled
/// interior point lies only in blocked closed squares.
pub fn check_obstacles_blocked(sc: &Scenario, grid: &Grid, seed: u64) {
    let w = &sc.world;
    let inside = |p: Point| p.x > 0.0 && p.x < w.width() && p.y > 0.0 && p.y < w.height();
    let blocked = |i: usize, j: usize| grid.is_blocked(i as i64, j as i64);
    let mut s = seed | 1;
    let mut unit = || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    for (n, ob) in w.obstacles().iter().enumerate() {
        for &v in ob.outer().iter().filter(|&&v| inside(v)) {
            let cells = grid.cells_containing(v);
            assert!(
                cells.iter().any(|&(i, j)| blocked(i, j)),
                "{} ob {n} vertex {v}",
                sc.id
            );
        }
        let (lo, hi) = ob.bbox();
        for _ in 0..40 {
            let p = Point::new(lo.x + (hi.x - lo.x) * unit(), lo.y + (hi.y - lo.y) * unit());
            if inside(p) && ob.locate(p) == Location::Inside {
                let cells = grid.cells_containing(p);
                assert!(
                    cells.iter().all(|&(i, j)| blocked(i, j)),
                    "{} ob {n} at {p}",
                    sc.id
                );
            }
        }
    }
}

/// No free cell's open square meets an obstacle's interior.
pub fn check_free_cells(sc: &Scenario, grid: &Grid) {
    let c = grid.cell_size();
    for j in 0..grid.rows() {
        for i in 0..grid.cols() {
            if grid.is_blocked(i as i64, j as i64) {
                continue;
            }
            let (x0, y0, x1, y1) = (
                i as f64 * c,
                j as f64 * c,
                (i + 1) as f64 * c,
                (j + 1) as f64 * c,
            );
            let corners = [
                Point::new(x0, y0),
                Point::new(x1, y0),
                Point::new(x1, y1),
                Point::new(x0, y1),
            ];
            let centre = Point::new((x0 + x1) / 2.0, (y0 + y1) / 2.0);
            for (n, ob) in sc.world.obstacles().iter().enumerate() {
                let (lo, hi) = ob.bbox();
                if lo.x >= x1 || hi.x <= x0 || lo.y >= y1 || hi.y <= y0 {
                    continue;
                }
                let at = format!("{} free cell ({i}, {j}) vs obstacle {n}", sc.id);
                let strictly_in = |v: &Point| v.x > x0 && v.x < x1 && v.y > y0 && v.y < y1;
                assert!(
                    !ob.rings().flatten().any(strictly_in),
                    "{at}: vertex inside"
                );
                assert!(
                    corners.iter().all(|&q| ob.locate(q) != Location::Inside),
                    "{at}: corner"
                );
                assert!(ob.locate(centre) != Location::Inside, "{at}: centre");
                for (a, b) in ob.edges() {
                    for k in 0..4 {
                        let (p, q) = (corners[k], corners[(k + 1) % 4]);
                        assert!(
                            !segments_cross_properly(a, b, p, q),
                            "{at}: edge crosses side"
                        );
                    }
                }
            }
        }
    }
}

/// 4-connected search over free cells of the conservative grid.
pub fn grid_connected(grid: &Grid, a: (usize, usize), b: (usize, usize)) -> bool {
    let mut seen = vec![false; grid.cols() * grid.rows()];
    let mut queue = VecDeque::from([a]);
    seen[grid.index(a.0, a.1)] = true;
    while let Some((i, j)) = queue.pop_front() {
        if (i, j) == b {
            return true;
        }
        for (di, dj) in [(1i64, 0i64), (-1, 0), (0, 1), (0, -1)] {
            let (ni, nj) = (i as i64 + di, j as i64 + dj);
            if !grid.is_blocked(ni, nj) && !seen[grid.index(ni as usize, nj as usize)] {
                seen[grid.index(ni as usize, nj as usize)] = true;
                queue.push_back((ni as usize, nj as usize));
            }
        }
    }
    false
}

/// True when every turn of the ring is a left turn or straight.
pub fn is_convex(ring: &[Point]) -> bool {
    let n = ring.len();
    (0..n).all(|k| orient(ring[k], ring[(k + 1) % n], ring[(k + 2) % n]) >= 0.0)
}

/// The promise of each family that is checkable on any scenario: one obstacle on each segment
/// (`one_on_the_way`), border obstacles a cell past the border (`types`), every query
/// connected on the conservative grid (`mazes`).
pub fn check_family(sc: &Scenario, p: &GenParams, grid: &Grid) {
    let obstacles = sc.world.obstacles();
    match p.family {
        Family::OneOnTheWay => {
            for q in &sc.queries {
                let on_way = obstacles
                    .iter()
                    .filter(|ob| meets_segment(ob, q.start, q.goal));
                assert_eq!(on_way.count(), 1, "{}", sc.id);
            }
        }
        Family::Types => {
            let (w, h, c) = (p.width, p.height, p.cell_size);
            for ob in obstacles {
                let (lo, hi) = ob.bbox();
                let touch = [lo.x <= 0.0, hi.x >= w, lo.y <= 0.0, hi.y >= h];
                let past = [lo.x <= -c, hi.x >= w + c, lo.y <= -c, hi.y >= h + c];
                assert_eq!(touch, past, "{}: {lo} {hi}", sc.id);
            }
        }
        Family::Mazes => {
            for q in &sc.queries {
                let (a, b) = (grid.free_cell_of(q.start), grid.free_cell_of(q.goal));
                assert!(grid_connected(grid, a.unwrap(), b.unwrap()), "{}", sc.id);
            }
        }
        _ => {}
    }
}
