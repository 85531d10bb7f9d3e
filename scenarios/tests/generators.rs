//! Integration tests of the seeded scenario generators: queries keep their promised clearance
//! and separation, rasterisation of generated worlds is conservative, generation is
//! deterministic and pinned, and each family keeps its own promise.

use std::collections::VecDeque;
use std::time::{Duration, Instant};

use proptest::prelude::*;
use scenarios::generators::{Family, GenError, GenParams, generate, mazes};
use scenarios::math::{Location, segments_cross_properly, segments_intersect};
use scenarios::{Grid, Obstacle, Point, Scenario, World, rasterise};

fn point_segment_distance(p: Point, a: Point, b: Point) -> f64 {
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
fn clearance(world: &World, p: Point) -> f64 {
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

fn meets_segment(ob: &Obstacle, a: Point, b: Point) -> bool {
    ob.locate(a) != Location::Outside || ob.edges().any(|(c, d)| segments_intersect(a, b, c, d))
}

fn check_queries(sc: &Scenario, p: &GenParams) {
    assert_eq!(sc.queries.len(), p.queries, "{}", sc.id);
    let diag = p.width.hypot(p.height);
    for (k, q) in sc.queries.iter().enumerate() {
        for e in [q.start, q.goal] {
            let cl = clearance(&sc.world, e);
            assert!(
                cl >= p.min_clearance,
                "{} query {k}: {e} has clearance {cl}",
                sc.id
            );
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
fn check_obstacles_blocked(sc: &Scenario, grid: &Grid, seed: u64) {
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
fn check_free_cells(sc: &Scenario, grid: &Grid) {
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

/// False for the requests the family docs call impossible: fewer obstacles than queries for
/// `one_on_the_way`, maze corridors narrower than `2 min_clearance + 2 c`.
fn expected_ok(p: &GenParams) -> bool {
    let k = mazes::lattice_side(p.obstacles);
    let pitch = p.width.min(p.height) / k as f64;
    let corridor = pitch - p.cell_size.max(0.15 * pitch);
    match p.family {
        Family::OneOnTheWay => p.obstacles >= p.queries,
        Family::Mazes => k == 1 || corridor >= 2.0 * p.min_clearance + 2.0 * p.cell_size,
        _ => true,
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]

    #[test]
    fn generated_scenarios_keep_their_promises(
        fam in 0usize..Family::ALL.len(),
        obstacles in 1usize..60,
        seed in any::<u64>(),
        queries in 1usize..4,
        cell in prop::sample::select(vec![1.0, 0.5, 0.7, 2.0]),
        width in 60.0f64..140.0,
        height in 60.0f64..140.0,
    ) {
        let mut p = GenParams::new(Family::ALL[fam], obstacles, seed);
        p.queries = queries;
        (p.cell_size, p.width, p.height) = (cell, width, height);
        match generate(&p) {
            Ok(sc) => {
                prop_assert!(expected_ok(&p));
                prop_assert_eq!(&sc.id, &format!("{}-n{obstacles}-s{seed}", p.family.name()));
                check_queries(&sc, &p);
                let grid = rasterise(&sc.world);
                check_obstacles_blocked(&sc, &grid, seed);
                check_free_cells(&sc, &grid);
                prop_assert_eq!(&generate(&p).unwrap(), &sc);
                p.seed = seed.wrapping_add(1);
                prop_assert_ne!(&generate(&p).unwrap(), &sc);
            }
            Err(e) => {
                prop_assert!(!expected_ok(&p), "{}", e);
                prop_assert!(matches!(e, GenError::Impossible { .. }), "{}", e);
            }
        }
    }
}

#[test]
fn one_on_the_way_has_exactly_one_obstacle_on_each_segment() {
    for seed in 0..20 {
        let mut p = GenParams::new(Family::OneOnTheWay, 40, seed);
        p.queries = 1 + (seed as usize % 3);
        let sc = generate(&p).unwrap();
        assert_eq!(sc.world.obstacles().len(), 40);
        for q in &sc.queries {
            let on_way = sc
                .world
                .obstacles()
                .iter()
                .filter(|ob| meets_segment(ob, q.start, q.goal));
            assert_eq!(on_way.count(), 1, "{}", sc.id);
        }
    }
}

#[test]
fn types_border_obstacles_reach_past_the_border() {
    for seed in 0..20 {
        let p = GenParams::new(Family::Types, 3 + seed as usize, seed);
        let sc = generate(&p).unwrap();
        let (w, h, c) = (p.width, p.height, p.cell_size);
        let mut border = 0;
        for ob in sc.world.obstacles() {
            let (lo, hi) = ob.bbox();
            let sides = [lo.x <= 0.0, hi.x >= w, lo.y <= 0.0, hi.y >= h];
            if sides.iter().any(|&s| s) {
                border += 1;
                let past = [lo.x <= -c, hi.x >= w + c, lo.y <= -c, hi.y >= h + c];
                assert_eq!(sides, past, "{}: {lo} {hi}", sc.id);
            } else {
                assert!(
                    lo.x >= 2.0 * c
                        && lo.y >= 2.0 * c
                        && hi.x <= w - 2.0 * c
                        && hi.y <= h - 2.0 * c
                );
            }
        }
        assert_eq!(border, p.obstacles - p.obstacles.div_ceil(3), "{}", sc.id);
    }
}

/// 4-connected search over free cells of the conservative grid.
fn grid_connected(grid: &Grid, a: (usize, usize), b: (usize, usize)) -> bool {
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

#[test]
fn mazes_are_perfect_and_solvable_on_the_grid() {
    for (n, seed) in [(1, 0), (4, 1), (10, 2), (60, 3), (150, 4)] {
        let mut p = GenParams::new(Family::Mazes, n, seed);
        p.queries = 3;
        let sc = generate(&p).unwrap();
        let k = mazes::lattice_side(n);
        assert_eq!(sc.world.obstacles().len(), (k - 1) * (k - 1));
        let grid = rasterise(&sc.world);
        for q in &sc.queries {
            let (a, b) = (grid.free_cell_of(q.start), grid.free_cell_of(q.goal));
            assert!(grid_connected(&grid, a.unwrap(), b.unwrap()), "{}", sc.id);
        }
    }
}

/// True when every turn of the ring is a left turn or straight.
fn is_convex(ring: &[Point]) -> bool {
    let n = ring.len();
    (0..n).all(|k| scenarios::math::orient(ring[k], ring[(k + 1) % n], ring[(k + 2) % n]) >= 0.0)
}

#[test]
fn traps_open_towards_the_start() {
    for seed in 0..10 {
        let p = GenParams::new(Family::Traps, 12, seed);
        let sc = generate(&p).unwrap();
        let start = sc.queries[0].start;
        let cups: Vec<&[Point]> = sc
            .world
            .obstacles()
            .iter()
            .map(|ob| ob.outer())
            .filter(|r| r.len() == 8 && !is_convex(r))
            .collect();
        assert_eq!(cups.len(), 3, "{}", sc.id);
        for r in cups {
            // Vertices 1, 2 and 5, 6 are the arm tips (the mouth), 0 and 7 the back corners.
            let mouth = Point::from((r[1].coords + r[2].coords + r[5].coords + r[6].coords) / 4.0);
            let back = Point::from((r[0].coords + r[7].coords) / 2.0);
            assert!((mouth - start).norm() < (back - start).norm(), "{}", sc.id);
        }
    }
}

#[test]
fn first_vertices_are_pinned() {
    let cases = [
        (
            Family::Mixed,
            30,
            1u64,
            87.78004198462868,
            50.14227898092645,
            30,
        ),
        (
            Family::Irregular,
            12,
            7,
            52.531978596534046,
            49.06281359909714,
            12,
        ),
        (
            Family::OneOnTheWay,
            25,
            42,
            41.71815359021572,
            71.08760250655601,
            25,
        ),
        (Family::Mazes, 5, 3, 23.125, -1.0, 9),
    ];
    for (family, n, seed, x, y, count) in cases {
        let sc = generate(&GenParams::new(family, n, seed)).unwrap();
        let v = sc.world.obstacles()[0].outer()[0];
        let got = (v.x, v.y, sc.world.obstacles().len());
        assert_eq!(got, (x, y, count), "{family} seed {seed}");
    }
}

#[test]
fn impossible_requests_fail_quickly() {
    let t0 = Instant::now();
    let mut p = GenParams::new(Family::Rectangles, 10_000, 3);
    p.min_clearance = 30.0;
    p.min_separation = 0.3;
    p.queries = 50;
    let err = generate(&p).unwrap_err();
    assert!(
        matches!(
            err,
            GenError::Placement {
                family: Family::Rectangles,
                ..
            }
        ),
        "{err}"
    );
    assert!(
        err.to_string()
            .starts_with("rectangles: could not place query 0"),
        "{err}"
    );
    let mut p = GenParams::new(Family::Convex, 10, 3);
    p.min_separation = 0.99;
    p.min_clearance = 40.0;
    let err = generate(&p).unwrap_err();
    assert!(matches!(err, GenError::Impossible { .. }), "{err}");
    let mut p = GenParams::new(Family::Mazes, 10_000, 3);
    assert!(matches!(generate(&p), Err(GenError::Impossible { .. })));
    p.family = Family::OneOnTheWay;
    p.obstacles = 50;
    p.min_clearance = 30.0;
    p.min_separation = 0.3;
    assert!(matches!(generate(&p), Err(GenError::Placement { .. })));
    assert!(t0.elapsed() < Duration::from_secs(20), "{:?}", t0.elapsed());
}

#[test]
fn invalid_params_are_errors() {
    let base = GenParams::new(Family::Circles, 5, 0);
    let bad = [
        GenParams {
            width: 0.0,
            ..base.clone()
        },
        GenParams {
            height: f64::INFINITY,
            ..base.clone()
        },
        GenParams {
            cell_size: -1.0,
            ..base.clone()
        },
        GenParams {
            cell_size: 0.001,
            ..base.clone()
        },
        GenParams {
            min_separation: 1.01,
            ..base.clone()
        },
        GenParams {
            min_clearance: f64::NAN,
            ..base.clone()
        },
        GenParams {
            obstacles: 10_000_000,
            ..base.clone()
        },
    ];
    for p in bad {
        let err = generate(&p).unwrap_err();
        assert!(
            matches!(
                err,
                GenError::InvalidParams {
                    family: Family::Circles,
                    ..
                }
            ),
            "{err}"
        );
    }
}
