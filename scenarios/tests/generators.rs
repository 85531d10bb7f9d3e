//! Integration tests of the seeded scenario generators: queries keep their promised clearance
//! and separation, rasterisation of generated worlds is conservative, generation is
//! deterministic and pinned, and each family keeps its own promise.

#[path = "generators/checks.rs"]
mod checks;

use std::time::{Duration, Instant};

use checks::{
    check_family, check_free_cells, check_obstacles_blocked, check_queries, grid_connected,
    is_convex, meets_segment,
};
use proptest::prelude::*;
use scenarios::generators::{Family, GenError, GenParams, generate, mazes};
use scenarios::{Point, rasterise};

/// False for the requests the family docs call impossible: fewer obstacles than queries for
/// `one_on_the_way`, maze corridors narrower than `2 q + 2 (c + e)` (`q` the query clearance,
/// `e` the cell reach of the robot).
fn expected_ok(p: &GenParams) -> bool {
    let k = mazes::lattice_side(p.obstacles);
    let pitch = p.width.min(p.height) / k as f64;
    let corridor = pitch - p.cell_size.max(0.15 * pitch);
    match p.family {
        Family::OneOnTheWay => p.obstacles >= p.queries,
        Family::Mazes => {
            k == 1 || corridor >= 2.0 * p.query_clearance() + 2.0 * (p.cell_size + p.cell_reach())
        }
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
        robot in prop::sample::select(vec![0.0, 0.0, 0.6, 2.0]),
    ) {
        let mut p = GenParams::new(Family::ALL[fam], obstacles, seed);
        p.queries = queries;
        (p.cell_size, p.width, p.height, p.robot_radius) = (cell, width, height, robot);
        match generate(&p) {
            Ok(sc) => {
                prop_assert!(expected_ok(&p));
                prop_assert_eq!(&sc.id, &format!("{}-n{obstacles}-s{seed}", p.family.name()));
                let grid = rasterise(&sc.world);
                check_queries(&sc, &p, &grid);
                check_obstacles_blocked(&sc, &grid, seed);
                check_free_cells(&sc, &grid);
                check_family(&sc, &p, &grid);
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
            robot_radius: -0.5,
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
