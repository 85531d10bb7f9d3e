//! Contour tracing round trips: grid -> polygons -> rasterise gives the same grid, with the same
//! blocked area, on random grids and on every MovingAI map.

use std::path::PathBuf;
use std::time::Instant;

use proptest::prelude::*;
use scenarios::contour::trace_contours;
use scenarios::math::orient;
use scenarios::movingai::MovingAiMap;
use scenarios::{Grid, Obstacle, World, rasterise};

fn fixture(name: &str) -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../fixtures/movingai")).join(name)
}

/// Checks the round trip, the area and that every ring keeps only corner vertices.
fn check_round_trip(g: &Grid, obstacles: Vec<Obstacle>) -> Result<(), TestCaseError> {
    let c = g.cell_size();
    for ob in &obstacles {
        let checked = Obstacle::with_holes(ob.outer().to_vec(), ob.holes().to_vec());
        prop_assert_eq!(checked.as_ref(), Ok(ob), "traced obstacle fails validation");
    }
    let area: f64 = obstacles.iter().map(Obstacle::area).sum();
    let expected = g.blocked_count() as f64 * c * c;
    prop_assert!(
        (area - expected).abs() <= 1e-9 * expected.max(1.0),
        "{area} vs {expected}"
    );
    for ring in obstacles.iter().flat_map(Obstacle::rings) {
        for k in 0..ring.len() {
            let (a, b, d) = (
                ring[k],
                ring[(k + 1) % ring.len()],
                ring[(k + 2) % ring.len()],
            );
            prop_assert!(orient(a, b, d) != 0.0, "collinear vertex {b:?}");
        }
    }
    let (w, h) = (g.cols() as f64 * c, g.rows() as f64 * c);
    let world = World::new(w, h, c, obstacles).map_err(|e| TestCaseError::fail(e.to_string()))?;
    prop_assert_eq!(&rasterise(&world), g);
    Ok(())
}

fn random_grid() -> impl Strategy<Value = Grid> {
    (
        1usize..40,
        1usize..40,
        0.0f64..1.0,
        prop::sample::select(vec![1.0, 0.5, 0.3, 2.5]),
    )
        .prop_flat_map(|(cols, rows, density, c)| {
            prop::collection::vec(prop::bool::weighted(density), cols * rows).prop_map(
                move |cells| {
                    let mut g = Grid::new(cols, rows, c);
                    for (k, b) in cells.into_iter().enumerate() {
                        g.set_blocked(k % cols, k / cols, b);
                    }
                    g
                },
            )
        })
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 400,
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn random_grids_round_trip(g in random_grid()) {
        check_round_trip(&g, trace_contours(&g))?;
    }
}

#[test]
fn checkerboard_round_trips() {
    let mut g = Grid::new(21, 17, 1.0);
    for j in 0..17 {
        for i in 0..21 {
            g.set_blocked(i, j, (i + j) % 2 == 0);
        }
    }
    let obstacles = trace_contours(&g);
    assert_eq!(obstacles.len(), g.blocked_count());
    check_round_trip(&g, obstacles).unwrap();
}

#[test]
fn every_movingai_map_round_trips() {
    for name in [
        "arena.map",
        "den312d.map",
        "maze-128-128-10.map",
        "maze-32-32-2.map",
        "random-32-32-10.map",
        "rmtst01.map",
        "room-32-32-4.map",
    ] {
        let map = MovingAiMap::read(&fixture(name)).unwrap();
        let grid = map.to_grid();
        let t = Instant::now();
        let obstacles = trace_contours(&grid);
        let elapsed = t.elapsed();
        let holes: usize = obstacles.iter().map(|o| o.holes().len()).sum();
        println!(
            "{name}: {} obstacles, {holes} holes, traced in {elapsed:?}",
            obstacles.len()
        );
        check_round_trip(&grid, obstacles).unwrap();
        let world = map.to_world();
        assert_eq!(
            (world.width(), world.height()),
            (map.width as f64, map.height as f64)
        );
        assert_eq!(rasterise(&world), grid, "{name}");
    }
}
