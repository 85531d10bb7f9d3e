//! The height-map planners on hand-built maps (docs/design.md "The height-map planner") and on
//! seeded random scenarios, every returned path checked by an independent cell walk.

use planners::{HeightMapPlanner, HeightMapPlusPlanner, Outcome, Planner, QueryResult};
use scenarios::{Grid, Obstacle, Point, World, rasterise};

const FAITHFUL_REASONS: [&str; 5] = [
    "no_inferior_corner",
    "corner_in_region",
    "repeated_waypoint",
    "depth_limit",
    "leaves_grid",
];

fn p(x: f64, y: f64) -> Point {
    Point::new(x, y)
}

fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Obstacle {
    Obstacle::rectangle(x0, y0, x1, y1).expect("valid rectangle")
}

fn world(size: f64, obstacles: Vec<Obstacle>) -> World {
    World::new(size, size, 1.0, obstacles).expect("valid world")
}

fn run(planner: &dyn Planner, w: &World, s: Point, g: Point) -> QueryResult {
    planner.prepare(w).query(s, g)
}

/// Independent validity check: the path starts at `s`, ends at `g`, and every segment, sampled
/// densely, stays in closed free cells of the raster and in the world's free space, crosses no
/// edge between two blocked cells, and passes no grid vertex with a blocked diagonal pair.
fn check_path(w: &World, path: &[Point], s: Point, g: Point) -> Result<(), String> {
    if path.first() != Some(&s) || path.last() != Some(&g) {
        return Err(format!("path {path:?} does not run from {s:?} to {g:?}"));
    }
    let grid = rasterise(w);
    for seg in path.windows(2) {
        check_segment(w, &grid, seg[0], seg[1])?;
    }
    Ok(())
}

/// Like [`check_path`] for `heightmap+`, whose paths bend at exact obstacle vertices and may
/// cross blocked cells: every sample of every segment is free in the exact world, or within
/// `1e-9 x` the workspace of it to one side (a path may run along an obstacle's edge).
fn check_exact_path(w: &World, path: &[Point], s: Point, g: Point) -> Result<(), String> {
    if path.first() != Some(&s) || path.last() != Some(&g) {
        return Err(format!("path {path:?} does not run from {s:?} to {g:?}"));
    }
    let eps = 1e-9 * w.width().max(w.height());
    for seg in path.windows(2) {
        let (a, b) = (seg[0], seg[1]);
        let d = b - a;
        let len = d.norm();
        if len == 0.0 {
            continue;
        }
        let n = scenarios::Vector::new(-d.y, d.x) * (eps / len);
        let steps = ((len / w.cell_size()) * 64.0).ceil().max(1.0) as usize;
        for k in 0..=steps {
            let q = a + d * (k as f64 / steps as f64);
            if !(w.is_free(q) || w.is_free(q + n) || w.is_free(q - n)) {
                return Err(format!("segment {a:?} -> {b:?} meets an obstacle at {q:?}"));
            }
        }
    }
    Ok(())
}

fn check_segment(w: &World, grid: &Grid, a: Point, b: Point) -> Result<(), String> {
    let c = grid.cell_size();
    let blocked = |i: i64, j: i64| grid.is_blocked(i, j);
    let near = |v: f64| (v - v.round()).abs() < 1e-7;
    let n = (((b - a).norm() / c) * 64.0).ceil().max(1.0) as usize;
    for k in 1..n {
        let q = a + (b - a) * (k as f64 / n as f64);
        let (fx, fy) = (q.x / c, q.y / c);
        let bad = match (near(fx), near(fy)) {
            (true, true) => false, // vertices: exact test below
            (true, false) => {
                let (i, j) = (fx.round() as i64, fy.floor() as i64);
                blocked(i - 1, j) && blocked(i, j)
            }
            (false, true) => {
                let (i, j) = (fx.floor() as i64, fy.round() as i64);
                blocked(i, j - 1) && blocked(i, j)
            }
            (false, false) => blocked(fx.floor() as i64, fy.floor() as i64),
        };
        if bad || !w.is_free(q) {
            return Err(format!("segment {a:?} -> {b:?} meets an obstacle at {q:?}"));
        }
    }
    // Exact vertex test: every grid vertex strictly inside the segment.
    let (ax, ay, bx, by) = (a.x / c, a.y / c, b.x / c, b.y / c);
    for i in ax.min(bx).floor() as i64..=ax.max(bx).ceil() as i64 {
        for j in ay.min(by).floor() as i64..=ay.max(by).ceil() as i64 {
            let (vx, vy) = (i as f64, j as f64);
            let cross = (bx - ax) * (vy - ay) - (by - ay) * (vx - ax);
            let len = ((bx - ax).powi(2) + (by - ay).powi(2)).sqrt();
            let t = ((vx - ax) * (bx - ax) + (vy - ay) * (by - ay)) / (len * len);
            if cross.abs() > 1e-7 * len || t <= 1e-9 || t >= 1.0 - 1e-9 {
                continue;
            }
            let pinch = (blocked(i - 1, j - 1) && blocked(i, j))
                || (blocked(i - 1, j) && blocked(i, j - 1));
            if pinch {
                return Err(format!(
                    "segment {a:?} -> {b:?} passes a pinch at ({i}, {j})"
                ));
            }
        }
    }
    Ok(())
}

fn path_of(r: &QueryResult) -> &[Point] {
    match &r.outcome {
        Outcome::Path(path) => path,
        other => panic!("expected a path, got {other:?}"),
    }
}

#[test]
fn empty_map_is_the_straight_line() {
    let w = world(40.0, vec![]);
    for planner in [&HeightMapPlanner as &dyn Planner, &HeightMapPlusPlanner] {
        let r = run(planner, &w, p(2.5, 3.5), p(37.0, 31.0));
        assert_eq!(path_of(&r), [p(2.5, 3.5), p(37.0, 31.0)]);
        assert_eq!(
            (r.counters.obstacles_handled, r.counters.expansions),
            (0, 0)
        );
        assert!(r.counters.segment_checks >= 1 && r.counters.cells_walked > 30);
    }
}

#[test]
fn free_standing_rectangle_goes_round_the_inferior_side() {
    let w = world(40.0, vec![rect(15.0, 10.0, 25.0, 22.0)]);
    let (s, g) = (p(5.0, 14.0), p(35.0, 17.0));
    let r = run(&HeightMapPlanner, &w, s, g);
    // The highest point (20, 16) lies above the line: the inferior side is below it, and its
    // farthest corner (25, 10) is joined first, then (15, 10) on the way to it (Case 3).
    assert_eq!(path_of(&r), [s, p(15.0, 10.0), p(25.0, 10.0), g]);
    assert_eq!(r.counters.obstacles_handled, 1);
    assert_eq!(r.counters.expansions, 2);
    assert_eq!(r.counters.corner_points, 8);
    check_path(&w, path_of(&r), s, g).unwrap();
}

#[test]
fn border_obstacle_is_passed_round_its_free_end() {
    let w = world(40.0, vec![rect(-1.0, 18.0, 25.0, 22.0)]);
    let (s, g) = (p(10.0, 5.0), p(10.0, 35.0));
    for planner in [&HeightMapPlanner as &dyn Planner, &HeightMapPlusPlanner] {
        let r = run(planner, &w, s, g);
        let path = path_of(&r);
        check_path(&w, path, s, g).unwrap();
        assert!(
            path[1..path.len() - 1].iter().all(|q| q.x >= 25.0),
            "{path:?}"
        );
        assert_eq!(r.counters.obstacles_handled, 1);
    }
}

#[test]
fn fig15_only_the_obstacle_on_the_line_is_handled() {
    let mut obs = vec![rect(45.0, 40.0, 55.0, 60.0)];
    for k in 0..8 {
        let x = 8.0 + 11.0 * k as f64;
        obs.push(rect(x, 10.0, x + 5.0, 20.0));
        obs.push(rect(x, 80.0, x + 5.0, 90.0));
    }
    let w = world(100.0, obs);
    let (s, g) = (p(5.0, 48.0), p(95.0, 50.0));
    for planner in [&HeightMapPlanner as &dyn Planner, &HeightMapPlusPlanner] {
        let r = run(planner, &w, s, g);
        check_path(&w, path_of(&r), s, g).unwrap();
        assert_eq!(r.counters.obstacles_handled, 1);
    }
}

#[test]
fn u_shaped_trap_ends_valid_or_named() {
    // A U open upwards around the start; the goal lies below it.
    let u = vec![
        rect(10.0, 10.0, 30.0, 13.0),
        rect(10.0, 13.0, 13.0, 30.0),
        rect(27.0, 13.0, 30.0, 30.0),
    ];
    let w = world(40.0, u);
    let (s, g) = (p(20.0, 18.0), p(20.0, 4.0));
    let r = run(&HeightMapPlanner, &w, s, g);
    match &r.outcome {
        Outcome::Path(path) => check_path(&w, path, s, g).unwrap(),
        Outcome::Failed(reason) => assert!(FAITHFUL_REASONS.contains(reason), "{reason}"),
        Outcome::NoPath => panic!("a path exists"),
    }
    let plus = run(&HeightMapPlusPlanner, &w, s, g);
    check_path(&w, path_of(&plus), s, g).unwrap();
}

#[test]
fn wall_across_the_map_is_no_path_at_once() {
    let w = world(40.0, vec![rect(-1.0, 18.0, 41.0, 22.0)]);
    for planner in [&HeightMapPlanner as &dyn Planner, &HeightMapPlusPlanner] {
        let r = run(planner, &w, p(20.0, 5.0), p(20.0, 35.0));
        assert_eq!(r.outcome, Outcome::NoPath);
        assert_eq!(r.counters.segment_checks, 0);
    }
}

#[test]
fn start_inside_an_obstacle_is_no_path() {
    let w = world(40.0, vec![rect(10.0, 10.0, 20.0, 20.0)]);
    let r = run(&HeightMapPlanner, &w, p(15.0, 15.0), p(35.0, 35.0));
    assert_eq!(r.outcome, Outcome::NoPath);
}

mod property {
    use super::*;
    use proptest::prelude::*;
    use scenarios::generators::{Family, GenParams, generate};

    proptest! {
        #![proptest_config(ProptestConfig { cases: 96, ..ProptestConfig::default() })]

        /// Over random scenarios of every family: every path either planner returns starts and
        /// ends at the query's points and stays in free cells (independent walk; for
        /// `heightmap+`, in the exact free space); every query
        /// terminates with a path, `NoPath` or a named failure, and repeats identically.
        #[test]
        fn paths_stay_free(
            family in 0..Family::ALL.len(),
            obstacles in 1usize..80,
            seed: u64,
            cell in prop::sample::select(vec![1.0, 1.0, 0.7, 2.5]),
        ) {
            let mut params = GenParams::new(Family::ALL[family], obstacles, seed);
            params.queries = 3;
            params.cell_size = cell;
            params.min_clearance = 1.5 * cell;
            let Ok(scenario) = generate(&params) else { return Ok(()) };
            for planner in [&HeightMapPlanner as &dyn Planner, &HeightMapPlusPlanner] {
                let mut prepared = planner.prepare(&scenario.world);
                for q in &scenario.queries {
                    let r = prepared.query(q.start, q.goal);
                    prop_assert_eq!(&prepared.query(q.start, q.goal), &r);
                    match &r.outcome {
                        Outcome::Path(path) => {
                            let checked = if planner.name() == "heightmap+" {
                                check_exact_path(&scenario.world, path, q.start, q.goal)
                            } else {
                                check_path(&scenario.world, path, q.start, q.goal)
                            };
                            prop_assert!(checked.is_ok(), "{} {}: {:?}", planner.name(), scenario.id, checked);
                        }
                        Outcome::Failed(reason) => prop_assert!(
                            FAITHFUL_REASONS.contains(reason) || ["no_corner", "budget"].contains(reason),
                            "{reason}"
                        ),
                        Outcome::NoPath => {}
                    }
                }
            }
        }
    }
}

#[test]
fn the_independent_check_rejects_bad_paths() {
    let w = world(
        40.0,
        vec![rect(10.0, 10.0, 20.0, 20.0), rect(20.0, 20.0, 30.0, 30.0)],
    );
    let (s, g) = (p(5.0, 15.0), p(35.0, 15.0));
    assert!(
        check_path(&w, &[s, g], s, g).is_err(),
        "through an obstacle"
    );
    assert!(
        check_path(&w, &[s, p(10.0, 10.0), g], s, g).is_err(),
        "clips a corner"
    );
    assert!(
        check_path(
            &w,
            &[p(15.0, 25.0), p(25.0, 15.0)],
            p(15.0, 25.0),
            p(25.0, 15.0)
        )
        .is_err(),
        "pinch"
    );
    assert!(
        check_path(&w, &[s, p(5.0, 5.0)], s, g).is_err(),
        "wrong end"
    );
    let around = [s, p(10.0, 10.0), p(20.0, 10.0), g];
    assert!(check_path(&w, &around, s, g).is_ok());
}
