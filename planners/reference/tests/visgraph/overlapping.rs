//! Worlds whose obstacles overlap, the ones `visgraph` builds pairwise: fig14-like fields of
//! `mixed` obstacles, warehouse-like shelf blocks of overlapping rectangles, obstacles past the
//! border, nested and touching obstacles, and random overlapping integer worlds. On each the
//! fast planner must agree with the frozen reference (statuses, lengths within 1e-9).

use proptest::prelude::*;
use scenarios::generators::{Family, GenParams, generate};
use scenarios::{Obstacle, Point, World};

use super::reference::{agree, obstacle};

/// Free query pairs on a lattice of `world` (every `step` units, corners included), chained.
fn lattice_queries(world: &World, step: f64) -> Vec<(Point, Point)> {
    let (w, h) = (world.width(), world.height());
    let mut free = Vec::new();
    let (mut k, cols) = (0u64, (w / step) as u64 + 1);
    while k < cols * ((h / step) as u64 + 1) {
        let p = Point::new((k % cols) as f64 * step, (k / cols) as f64 * step);
        if p.x <= w && p.y <= h && world.is_free(p) {
            free.push(p);
        }
        k += 7;
    }
    free.windows(2).map(|w| (w[0], w[1])).collect()
}

/// Shelf blocks of `cols` x `rows`, each four 6 x 2 rectangles overlapping by 1, and one wall
/// across the middle column overlapping its shelves.
pub fn warehouse(cols: usize, rows: usize) -> World {
    let mut obstacles = Vec::new();
    for row in 0..rows {
        for col in 0..cols {
            let (x0, y0) = (5.0 + 31.0 * col as f64, 2.0 + 6.0 * row as f64);
            for k in 0..4 {
                let x = x0 + 5.0 * k as f64;
                obstacles.push(Obstacle::rectangle(x, y0, x + 6.0, y0 + 2.0).unwrap());
            }
        }
    }
    let mid = 5.0 + 31.0 * (cols / 2) as f64 + 8.0;
    obstacles.push(Obstacle::rectangle(mid, 3.0, mid + 3.0, 6.0 * rows as f64 - 1.0).unwrap());
    let (w, h) = (31.0 * cols as f64 + 10.0, 6.0 * rows as f64 + 3.0);
    World::new(w, h, 1.0, obstacles).unwrap()
}

#[test]
fn fig14_like_fields_agree() {
    for (count, seed) in [(100, 1), (100, 2), (60, 3)] {
        let world = generate(&GenParams::new(Family::Mixed, count, seed))
            .unwrap()
            .world;
        let q = lattice_queries(&world, 3.0);
        assert!(q.len() > 50, "{} queries", q.len());
        agree(&world, &q).unwrap_or_else(|e| panic!("mixed {count}, seed {seed}: {e}"));
    }
}

#[test]
fn warehouse_like_fields_agree() {
    let world = warehouse(4, 6);
    let q = lattice_queries(&world, 1.0);
    assert!(q.len() > 500, "{} queries", q.len());
    agree(&world, &q).unwrap();
}

#[test]
fn border_crossing_nested_and_touching_obstacles_agree() {
    let r = |x0, y0, x1, y1| Obstacle::rectangle(x0, y0, x1, y1).unwrap();
    let worlds = [
        // Past every side, overlapping one another.
        vec![
            r(-2., 3., 4., 5.),
            r(3., -1., 5., 6.),
            r(8., 6., 13., 7.),
            r(5., 9., 7., 13.),
        ],
        // Nested, the inner one sharing a corner with the outer.
        vec![
            r(2., 2., 9., 9.),
            r(2., 2., 5., 5.),
            r(6., 6., 7., 7.),
            r(10., 1., 11., 11.),
        ],
        // Touching along edges and at corners, and overlapping the toucher.
        vec![
            r(1., 1., 4., 4.),
            r(4., 4., 7., 7.),
            r(4., 1., 7., 3.),
            r(6., 2., 9., 5.),
        ],
        // A triangle over a rectangle's corner.
        vec![
            r(3., 3., 8., 8.),
            Obstacle::new(vec![
                Point::new(6., 6.),
                Point::new(11., 7.),
                Point::new(7., 11.),
            ])
            .unwrap(),
        ],
    ];
    for (k, obstacles) in worlds.into_iter().enumerate() {
        let world = World::new(12.0, 12.0, 1.0, obstacles).unwrap();
        let q = lattice_queries(&world, 0.5);
        assert!(q.len() > 20, "world {k}: {} queries", q.len());
        agree(&world, &q).unwrap_or_else(|e| panic!("world {k}: {e}"));
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn random_overlapping_worlds_agree(obs in proptest::collection::vec(obstacle(), 6..=16)) {
        let world = World::new(12.0, 12.0, 1.0, obs.into_iter().flatten().collect()).unwrap();
        let q = lattice_queries(&world, 0.5);
        if let Err(e) = agree(&world, &q) {
            prop_assert!(false, "{e}\nworld: {:?}", world.obstacles());
        }
    }
}
