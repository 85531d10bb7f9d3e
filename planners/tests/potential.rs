//! The potential field: paths that stay in free cells without cutting corners, and failures by
//! name (U trap, plateau oscillation, step limit). Its distance transform is checked against
//! brute force in the crate's unit tests.

use planners::{Outcome, Planner, PotentialField, PotentialParams};
use proptest::prelude::*;
use scenarios::{Grid, Obstacle, Point, World, rasterise};

fn random_cells(max: usize) -> impl Strategy<Value = (usize, usize, Vec<bool>)> {
    (1..max, 1..max, 0.0f64..0.6).prop_flat_map(|(cols, rows, density)| {
        let cells = prop::collection::vec(prop::bool::weighted(density), cols * rows);
        (Just(cols), Just(rows), cells)
    })
}

fn square(i: usize, j: usize) -> Obstacle {
    let (x, y) = (i as f64, j as f64);
    Obstacle::rectangle(x, y, x + 1.0, y + 1.0).expect("valid square")
}

/// Checks a potential-field path on `grid`: every waypoint between the ends is the centre of a
/// free cell, consecutive centres are one allowed move apart (no corner cutting), and the ends
/// lie in the closed squares of the first and last cells.
fn check_path(grid: &Grid, path: &[Point], start: Point, goal: Point) -> Result<(), String> {
    if path.first() != Some(&start) || path.last() != Some(&goal) {
        return Err("path does not run from start to goal".into());
    }
    // An end at a cell centre was merged with that centre: check it as a cell of the walk.
    let centre = |p: &Point| p.x.fract() == 0.5 && p.y.fract() == 0.5;
    let lo = if centre(&start) { 0 } else { 1 };
    let hi = if centre(&goal) {
        path.len()
    } else {
        path.len() - 1
    };
    let inner = &path[lo.min(hi)..hi];
    let cells: Vec<(i64, i64)> = inner
        .iter()
        .map(|p| (p.x.floor() as i64, p.y.floor() as i64))
        .collect();
    for (p, &(i, j)) in inner.iter().zip(&cells) {
        if grid.is_blocked(i, j) || (p.x - i as f64 - 0.5, p.y - j as f64 - 0.5) != (0.0, 0.0) {
            return Err(format!("waypoint {p:?} is not a free cell centre"));
        }
    }
    for w in cells.windows(2) {
        let ((i, j), (ni, nj)) = (w[0], w[1]);
        let step = ((ni - i).abs(), (nj - j).abs());
        let ok = match step {
            (1, 0) | (0, 1) => true,
            (1, 1) => !grid.is_blocked(ni, j) && !grid.is_blocked(i, nj),
            _ => false,
        };
        if !ok {
            return Err(format!("illegal move {:?} -> {:?}", w[0], w[1]));
        }
    }
    for (end, c) in [(start, cells.first()), (goal, cells.last())] {
        if let Some(&(i, j)) = c {
            let (dx, dy) = (end.x - i as f64, end.y - j as f64);
            if !((0.0..=1.0).contains(&dx) && (0.0..=1.0).contains(&dy)) {
                return Err(format!("end {end:?} is not in cell {:?}", (i, j)));
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn paths_stay_free_and_failures_are_named(
        (cols, rows, cells) in random_cells(20),
        s in (0.0f64..1.0, 0.0f64..1.0, any::<prop::sample::Index>()),
        g in (0.0f64..1.0, 0.0f64..1.0, any::<prop::sample::Index>()),
    ) {
        let (sk, gk) = (s.2.index(cols * rows), g.2.index(cols * rows));
        let obstacles: Vec<Obstacle> = cells.iter().enumerate()
            .filter(|&(k, &b)| b && k != sk && k != gk)
            .map(|(k, _)| square(k % cols, k / cols))
            .collect();
        let world = World::new(cols as f64, rows as f64, 1.0, obstacles).expect("valid world");
        // Points strictly inside their cells, so no endpoint touches an obstacle.
        let at = |k: usize, fx: f64, fy: f64| Point::new(
            (k % cols) as f64 + 0.05 + 0.9 * fx, (k / cols) as f64 + 0.05 + 0.9 * fy);
        let (start, goal) = (at(sk, s.0, s.1), at(gk, g.0, g.1));
        let mut prepared = PotentialField::default().prepare(&world);
        match prepared.query(start, goal).outcome {
            Outcome::Path(path) => check_path(&rasterise(&world), &path, start, goal)
                .map_err(TestCaseError::fail)?,
            Outcome::Failed(r) => prop_assert!(
                ["local_minimum", "oscillation", "step_limit"].contains(&r), "{}", r),
            Outcome::NoPath => prop_assert!(false, "the field never proves there is no path"),
        }
    }
}

#[test]
fn u_trap_is_a_local_minimum() {
    // A U open to the left, the start inside it, the goal behind its closed side.
    let obstacles = vec![
        Obstacle::rectangle(18.0, 8.0, 20.0, 22.0).expect("bar"),
        Obstacle::rectangle(10.0, 8.0, 20.0, 10.0).expect("lower arm"),
        Obstacle::rectangle(10.0, 20.0, 20.0, 22.0).expect("upper arm"),
    ];
    let world = World::new(30.0, 30.0, 1.0, obstacles).expect("valid world");
    let mut p = PotentialField::default().prepare(&world);
    let r = p.query(Point::new(13.3, 15.6), Point::new(26.4, 15.2));
    assert_eq!(r.outcome, Outcome::Failed("local_minimum"));
    assert!(r.counters.expansions > 0);
    // Without the U the same query succeeds.
    let open = World::new(30.0, 30.0, 1.0, vec![]).expect("valid world");
    let r = PotentialField::default()
        .prepare(&open)
        .query(Point::new(13.3, 15.6), Point::new(26.4, 15.2));
    assert!(matches!(r.outcome, Outcome::Path(_)), "{:?}", r.outcome);
}

#[test]
fn symmetric_plateau_oscillates() {
    // A wall over columns 2..8 of row 6, symmetric about x = 5, the goal above it on x = 5:
    // the walk steps down from (4, 5) to (4, 4), out of the wall's strong repulsion, where
    // (4, 4) and (5, 4) have equal potential and nothing lower: it goes across and back.
    let wall = Obstacle::rectangle(2.0, 6.0, 8.0, 7.0).expect("wall");
    let world = World::new(10.0, 10.0, 1.0, vec![wall]).expect("valid world");
    let mut p = PotentialField::default().prepare(&world);
    let r = p.query(Point::new(4.5, 5.5), Point::new(5.0, 8.5));
    assert_eq!(r.outcome, Outcome::Failed("oscillation"));
    assert_eq!(r.counters.expansions, 2);
}

#[test]
fn long_walks_hit_the_step_limit() {
    let world = World::new(40.0, 40.0, 1.0, vec![]).expect("valid world");
    // Away from the border ring: a goal cell next to a wall is not a minimum of the classic field.
    let (s, g) = (Point::new(3.5, 3.5), Point::new(36.5, 36.5));
    let params = PotentialParams {
        step_limit_factor: 0,
        ..PotentialParams::default()
    };
    let r = PotentialField { params }.prepare(&world).query(s, g);
    assert_eq!(r.outcome, Outcome::Failed("step_limit"));
    let r = PotentialField::default().prepare(&world).query(s, g);
    let Outcome::Path(path) = &r.outcome else {
        panic!("expected a path, got {:?}", r.outcome);
    };
    check_path(&rasterise(&world), path, s, g).expect("valid path");
    assert_eq!(path.len(), 34);
    assert_eq!(r.counters.expansions, 33);
}
