//! `heightmap+` on hand-built maps and on seeded random scenarios: complete on the raster,
//! every path clear, never crossing itself, with no waypoint left that string pulling could
//! drop, and never shorter than the exact optimum.

use planners::heightmap::plus::PreparedHeightMapPlus;
use planners::{HeightMapPlusPlanner, Outcome, Planner, Prepared, VisGraph};
use scenarios::{Obstacle, Point, World};

fn p(x: f64, y: f64) -> Point {
    Point::new(x, y)
}

fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Obstacle {
    Obstacle::rectangle(x0, y0, x1, y1).expect("valid rectangle")
}

fn path_of(outcome: &Outcome) -> &[Point] {
    match outcome {
        Outcome::Path(path) => path,
        other => panic!("expected a path, got {other:?}"),
    }
}

fn length(path: &[Point]) -> f64 {
    path.windows(2).map(|s| (s[1] - s[0]).norm()).sum()
}

/// True when segments `a b` and `c d` cross at a point inside both (proper crossing), or
/// overlap collinearly for a positive length.
fn crosses(a: Point, b: Point, c: Point, d: Point) -> bool {
    let o = |p: Point, q: Point, r: Point| (q - p).perp(&(r - p));
    let (d1, d2, d3, d4) = (o(c, d, a), o(c, d, b), o(a, b, c), o(a, b, d));
    if d1 * d2 < 0.0 && d3 * d4 < 0.0 {
        return true;
    }
    if d1 == 0.0 && d2 == 0.0 {
        // Collinear: overlapping for a positive length along the line?
        let dir = b - a;
        let t = |p: Point| (p - a).dot(&dir) / dir.norm_squared();
        let (lo, hi) = (t(c).min(t(d)), t(c).max(t(d)));
        return hi.min(1.0) - lo.max(0.0) > 1e-9;
    }
    false
}

/// Every pair of non-adjacent segments of `path`, checked for crossing.
fn self_crossing(path: &[Point]) -> Option<(usize, usize)> {
    let n = path.len();
    for i in 0..n.saturating_sub(1) {
        for j in i + 2..n - 1 {
            if crosses(path[i], path[i + 1], path[j], path[j + 1]) {
                return Some((i, j));
            }
        }
    }
    None
}

/// Checks what every `heightmap+` path must satisfy: ends, clear segments, the exact world's
/// free space along them, no self-crossing, no droppable waypoint.
fn check(pp: &mut PreparedHeightMapPlus, w: &World, path: &[Point], s: Point, g: Point) {
    assert_eq!((path.first(), path.last()), (Some(&s), Some(&g)));
    for seg in path.windows(2) {
        assert!(pp.sees(seg[0], seg[1]), "blocked segment {seg:?}");
        // A path may run along an obstacle's edge, where a sample rounds to either side: a
        // sample counts as free when it, or a point 1e-9 x the workspace to one side of the
        // segment, is free.
        let d = seg[1] - seg[0];
        let eps = 1e-9 * w.width().max(w.height());
        let n = if d.norm() > 0.0 {
            scenarios::Vector::new(-d.y, d.x) * (eps / d.norm())
        } else {
            d
        };
        for k in 0..=64 {
            let q = seg[0] + d * (f64::from(k) / 64.0);
            let free = w.is_free(q) || w.is_free(q + n) || w.is_free(q - n);
            assert!(free, "{q:?} on {seg:?} is not free");
        }
    }
    assert_eq!(self_crossing(path), None, "{path:?}");
    for i in 1..path.len().saturating_sub(1) {
        assert!(
            !pp.sees(path[i - 1], path[i + 1]),
            "waypoint {i} of {path:?} could be dropped"
        );
    }
}

#[test]
fn detours_round_a_square_by_its_nearer_corner() {
    let w = World::new(40.0, 40.0, 1.0, vec![rect(10.5, 10.5, 20.5, 20.5)]).unwrap();
    let (s, g) = (p(5.0, 12.0), p(35.0, 17.0));
    let mut pp = PreparedHeightMapPlus::new(&w);
    let r = pp.query(s, g);
    let path = path_of(&r.outcome).to_vec();
    check(&mut pp, &w, &path, s, g);
    // The raster blocks cells 10..=20, but the corners are the square's exact vertices: the
    // path bends at its two lower ones, as the exact optimum does.
    assert_eq!(path, [s, p(10.5, 10.5), p(20.5, 10.5), g]);
    assert_eq!(r.counters.fallbacks, 0);
}

#[test]
fn leaves_a_u_shaped_trap_through_its_mouth() {
    let u = vec![
        rect(10.0, 10.0, 30.0, 13.0),
        rect(10.0, 13.0, 13.0, 30.0),
        rect(27.0, 13.0, 30.0, 30.0),
    ];
    let w = World::new(40.0, 40.0, 1.0, u).unwrap();
    let (s, g) = (p(20.0, 18.0), p(20.0, 4.0));
    let mut pp = PreparedHeightMapPlus::new(&w);
    let r = pp.query(s, g);
    let path = path_of(&r.outcome).to_vec();
    check(&mut pp, &w, &path, s, g);
    assert_eq!(r.counters.fallbacks, 0);
    // Out over an inner tip, round an outer corner, down to the goal: 4 segments.
    assert_eq!(path.len(), 5, "{path:?}");
}

#[test]
fn a_wall_with_one_gap_is_passed_through_the_gap() {
    let w = World::new(
        40.0,
        40.0,
        1.0,
        vec![rect(-1.0, 18.0, 30.0, 22.0), rect(33.0, 18.0, 41.0, 22.0)],
    )
    .unwrap();
    let (s, g) = (p(5.0, 5.0), p(5.0, 35.0));
    let mut pp = PreparedHeightMapPlus::new(&w);
    let r = pp.query(s, g);
    let path = path_of(&r.outcome).to_vec();
    check(&mut pp, &w, &path, s, g);
    assert!(path.iter().any(|q| q.x >= 30.0 && q.x <= 33.0));
    assert_eq!(HeightMapPlusPlanner.name(), "heightmap+");
}

mod property {
    use super::*;
    use planners::HeightMapPlanner;
    use proptest::prelude::*;
    use scenarios::generators::{Family, GenParams, generate};

    proptest! {
        #![proptest_config(ProptestConfig {
            cases: 64,
            rng_seed: proptest::test_runner::RngSeed::Fixed(15),
            ..ProptestConfig::default()
        })]

        /// Over random scenarios of every family: a query connected on the grid gets a path
        /// (the faithful method's `NoPath` is the grid test both share); the path is clear,
        /// free in the exact world, does not cross itself, has no waypoint string pulling could
        /// drop, is never shorter than `visgraph`'s optimum, and repeats identically.
        #[test]
        fn paths_are_complete_simple_taut_and_not_below_the_optimum(
            family in 0..Family::ALL.len(),
            obstacles in 1usize..60,
            seed: u64,
        ) {
            let mut params = GenParams::new(Family::ALL[family], obstacles, seed);
            params.queries = 3;
            let Ok(scenario) = generate(&params) else { return Ok(()) };
            let w = &scenario.world;
            let mut pp = PreparedHeightMapPlus::new(w);
            let mut faithful = HeightMapPlanner.prepare(w);
            let mut exact = VisGraph.prepare(w);
            for q in &scenario.queries {
                let r = pp.query(q.start, q.goal);
                prop_assert_eq!(&pp.query(q.start, q.goal), &r);
                let connected = faithful.query(q.start, q.goal).outcome != Outcome::NoPath;
                prop_assert_eq!(matches!(r.outcome, Outcome::Path(_)), connected, "{}", scenario.id);
                prop_assert!(r.counters.fallbacks <= 1);
                let Outcome::Path(path) = &r.outcome else { continue };
                check(&mut pp, w, path, q.start, q.goal);
                if let Outcome::Path(best) = exact.query(q.start, q.goal).outcome {
                    prop_assert!(length(path) >= length(&best) - 1e-6, "{}", scenario.id);
                }
            }
        }
    }
}

/// On a maze whose walls form several regions, the lazy pass runs dry (no segment from the
/// nodes it closes runs first into the wall the shortest path bends round); the eager pass
/// then finds `visgraph`'s optimum, with no grid fallback.
#[test]
fn a_maze_where_the_lazy_pass_runs_dry_gets_the_optimum_from_the_eager_pass() {
    use scenarios::generators::{Family, GenParams, generate};
    let mut params = GenParams::new(Family::Mazes, 40, 16676174998591821051);
    params.queries = 2;
    let scenario = generate(&params).unwrap();
    let q = &scenario.queries[1];
    assert_eq!(q.start, p(23.203099903893126, 66.34476788005081));
    let r = HeightMapPlusPlanner
        .prepare(&scenario.world)
        .query(q.start, q.goal);
    let Outcome::Path(best) = VisGraph
        .prepare(&scenario.world)
        .query(q.start, q.goal)
        .outcome
    else {
        panic!("visgraph found no path");
    };
    assert_eq!(r.counters.fallbacks, 0);
    assert!((length(path_of(&r.outcome)) - length(&best)).abs() < 1e-9);
}
