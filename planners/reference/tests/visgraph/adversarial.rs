//! Adversarial worlds for the triangular-expansion build of `visgraph`: each world's graph
//! rows must equal the pairwise build's (`same_rows`) and its query results the frozen
//! reference's (`agree`). Near-degenerate floats (vertices 1e-12..1e-6 off other edges or off
//! lines through two vertices, nearly collinear chains, slivers, tiny next to big, coordinates
//! at 0 and W, huge and tiny worlds), exact degeneracies (integer grids of squares, cocircular
//! points, shared and partially shared edges, T-junctions, border contacts, holes, nested and
//! non-convex obstacles), large random worlds and the MovingAI maps. The worlds themselves are
//! in `adversarial_worlds.rs` and `adversarial_gen.rs`. Worlds near the expansion's 1e-9
//! angular margin are in `adversarial_margin.rs`.

use std::path::Path;

use proptest::prelude::*;
use scenarios::movingai::MovingAiMap;
use scenarios::{Obstacle, Point, World};

use super::adversarial_gen::{
    near_collinear_world, random_convex, random_rectangles, rotated, shifted,
};
use super::adversarial_worlds::{
    chain_sliver_tiny_worlds, exact_worlds, near_edge_worlds, scaled_worlds, shape_worlds,
};
use super::reference::agree;
use super::tea::same_rows;

/// Up to `n` free query pairs: obstacle vertices (boundary points) and points on a 7 x 7
/// lattice of the workspace, paired in a fixed shuffled order.
fn queries(world: &World, n: usize) -> Vec<(Point, Point)> {
    let (w, h) = (world.width(), world.height());
    let mut pts: Vec<Point> = world
        .obstacles()
        .iter()
        .flat_map(|o| {
            o.rings()
                .flat_map(|r| r.iter().copied())
                .collect::<Vec<_>>()
        })
        .collect();
    for i in 0..7 {
        for j in 0..7 {
            pts.push(Point::new(
                w * (i as f64 + 0.37) / 7.0,
                h * (j as f64 + 0.61) / 7.0,
            ));
        }
    }
    pts.retain(|&p| world.is_free(p));
    let m = pts.len();
    if m < 2 {
        return Vec::new();
    }
    (0..n)
        .map(|k| (pts[(k * 7919) % m], pts[(k * 104_729 + m / 2 + 1) % m]))
        .filter(|(a, b)| a != b)
        .collect()
}

/// Checks one named world: `Err` names the world and the difference. Returns whether the
/// expansion ran (`false`: the pairwise fallback was used).
fn check(name: &str, world: &World, n_queries: usize) -> Result<bool, String> {
    let expanded = same_rows(world).map_err(|e| format!("{name}: rows: {e}"))?;
    let q = queries(world, n_queries);
    agree(world, &q).map_err(|e| format!("{name}: query: {e}"))?;
    Ok(expanded)
}

/// Runs `check` on every world, collects all failures, and asserts at least `min_expanded`
/// worlds used the expansion (so the test exercises the new build).
pub fn check_all(worlds: Vec<(String, World)>, n_queries: usize, min_expanded: usize) {
    let mut failures = Vec::new();
    let mut expanded = 0;
    let total = worlds.len();
    for (name, world) in &worlds {
        match check(name, world, n_queries) {
            Ok(e) => expanded += e as usize,
            Err(e) => failures.push(format!("{e}\n  obstacles: {:?}", world.obstacles())),
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert!(
        expanded >= min_expanded,
        "only {expanded} of {total} worlds used the expansion"
    );
}

#[test]
fn vertices_near_edges_and_lines_agree() {
    check_all(near_edge_worlds(), 12, 20);
}

#[test]
fn collinear_chains_slivers_and_tiny_obstacles_agree() {
    check_all(chain_sliver_tiny_worlds(), 12, 8);
}

#[test]
fn border_hugging_huge_and_tiny_worlds_agree() {
    check_all(scaled_worlds(), 12, 8);
}

/// Small-feature worlds moved next to the far corner of a 1e6 x 1e6 workspace, where a unit
/// in the last place is 1.2e-10 (the smaller offsets round away).
#[test]
fn small_features_far_from_the_origin_agree() {
    let far = 1e6 - 20.0;
    let mut worlds: Vec<(String, World)> = near_edge_worlds()
        .into_iter()
        .chain(chain_sliver_tiny_worlds())
        .map(|(n, w)| (format!("{n} at 1e6"), shifted(&w, far, far, 1e6, 1e6)))
        .collect();
    for s in 0..30 {
        let w = near_collinear_world(s, 12);
        worlds.push((
            format!("near-collinear seed {s} at 1e6"),
            shifted(&w, far, far, 1e6, 1e6),
        ));
    }
    check_all(worlds, 8, 60);
}

#[test]
fn exact_degeneracies_agree() {
    check_all(exact_worlds(), 16, 7);
}

#[test]
fn holes_nested_and_non_convex_obstacles_agree() {
    check_all(shape_worlds(), 16, 4);
}

#[test]
fn large_random_worlds_agree() {
    let r = |name: &str, w: World| (name.to_string(), w);
    let worlds = vec![
        r("500 rectangles", random_rectangles(500, 1, 0.0, 0.0)),
        r("2000 rectangles", random_rectangles(2000, 2, 0.0, 0.0)),
        r(
            "1000 touching rectangles",
            random_rectangles(1000, 5, 0.2, 0.0),
        ),
        r(
            "1000 rectangles 1e-9 apart",
            random_rectangles(1000, 6, 0.3, 1e-9),
        ),
        r(
            "1000 rectangles 1e-6 apart",
            random_rectangles(1000, 7, 0.3, 1e-6),
        ),
        r(
            "1000 rectangles 1e-12 apart",
            random_rectangles(1000, 8, 0.5, 1e-12),
        ),
        r("800 convex", random_convex(800, 3)),
        r("1500 convex", random_convex(1500, 4)),
    ];
    check_all(worlds, 6, 6);
}

#[test]
fn movingai_maps_agree() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/movingai/");
    let mut worlds = Vec::new();
    for f in [
        "rmtst01.map",
        "arena.map",
        "random-32-32-10.map",
        "maze-32-32-2.map",
        "room-32-32-4.map",
        "den312d.map",
        "maze-128-128-10.map",
    ] {
        let map = MovingAiMap::read(&Path::new(dir).join(f)).expect("map");
        worlds.push((f.to_string(), map.to_world()));
    }
    check_all(worlds, 8, 7);
}

/// Three MovingAI maps rotated by 0.3, 0.5 and 0.7 rad with coordinates rounded to 6, 8, 9
/// and 10 decimals (near-collinear chains of every contour; many fall back, rounding makes
/// edges cross).
#[test]
fn rotated_rounded_movingai_maps_agree() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/movingai/");
    let mut worlds = Vec::new();
    for f in [
        "random-32-32-10.map",
        "maze-32-32-2.map",
        "room-32-32-4.map",
    ] {
        let map = MovingAiMap::read(&Path::new(dir).join(f)).expect("map");
        let w = map.to_world();
        for (angle, scale) in [(0.5, 1e9), (0.5, 1e6), (0.3, 1e8), (0.3, 1e10), (0.7, 1e9)] {
            worlds.push((
                format!("{f} rotated {angle} rounded {scale:e}"),
                rotated(&w, angle, scale),
            ));
        }
    }
    check_all(worlds, 8, 7);
}

/// The prepared graph itself (through the public planner) has the pairwise build's edge
/// count on a near-degenerate world, so `same_rows` tests what `prepare` runs.
#[test]
fn prepared_graph_matches_pairwise_edge_count() {
    for (name, world) in near_edge_worlds().into_iter().take(6) {
        let p = planners::visgraph::VisGraphPrepared::new(&world);
        let mut vis = planners::reference_support::Visibility::new(&world);
        let nodes = planners::reference_support::convex_nodes(&world, &mut vis);
        let rows = planners::reference_support::build_rows(&nodes, &mut vis);
        assert_eq!(p.nodes(), &nodes[..], "{name}");
        assert_eq!(p.edge_count(), rows.1.len() / 2, "{name}");
        for k in 0..nodes.len() {
            let want = &rows.1[rows.0[k] as usize..rows.0[k + 1] as usize];
            assert_eq!(p.neighbours(k), want, "{name}: row {k}");
        }
    }
}

/// An integer rectangle or triangle whose vertices are then moved by multiples of `eps`.
fn perturbed_obstacle(eps: f64) -> impl Strategy<Value = Option<Obstacle>> {
    let shape = prop_oneof![
        (0i32..11, 0i32..11, 1i32..5, 1i32..5).prop_map(|(x, y, w, h)| vec![
            (x, y),
            (x + w, y),
            (x + w, y + h),
            (x, y + h)
        ]),
        proptest::collection::vec((0i32..=12, 0i32..=12), 3),
    ];
    (shape, proptest::collection::vec((-2i32..=2, -2i32..=2), 4)).prop_map(move |(v, d)| {
        let pts = v
            .iter()
            .zip(d.iter().cycle())
            .map(|(&(x, y), &(dx, dy))| {
                let p = Point::new(x as f64 + dx as f64 * eps, y as f64 + dy as f64 * eps);
                Point::new(p.x.clamp(0.0, 12.0), p.y.clamp(0.0, 12.0))
            })
            .collect();
        Obstacle::new(pts).ok()
    })
}

/// Perturbed worlds whose obstacles do not overlap (kept greedily by a bounding-box test
/// padded by nothing, so boxes may touch), so that the mesh is usually built.
fn perturbed_world(obs: Vec<Option<Obstacle>>) -> World {
    let mut kept: Vec<Obstacle> = Vec::new();
    for o in obs.into_iter().flatten() {
        let (lo, hi) = o.bbox();
        if kept.iter().all(|k| {
            let (a, b) = k.bbox();
            hi.x <= a.x || b.x <= lo.x || hi.y <= a.y || b.y <= lo.y
        }) {
            kept.push(o);
        }
    }
    World::new(12.0, 12.0, 1.0, kept).unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn perturbed_integer_worlds_agree(
        (eps, obs) in (0usize..4).prop_flat_map(|k| {
            let eps = [1e-12, 1e-9, 1e-7, 1e-6][k];
            (Just(eps), proptest::collection::vec(perturbed_obstacle(eps), 1..=9))
        })
    ) {
        let world = perturbed_world(obs);
        if let Err(e) = check("perturbed", &world, 8) {
            prop_assert!(false, "eps {eps}: {e}\nworld: {:?}", world.obstacles());
        }
    }
}

/// Up to 43 triangles with vertices 1e-12..1e-6 off segments between earlier vertices
/// (or off earlier vertices), kept only while the world meshes.
#[test]
fn near_collinear_meshed_worlds_agree() {
    let worlds = (0..150u64)
        .map(|s| {
            let n = 4 + s as usize % 40;
            (
                format!("near-collinear seed {s}"),
                near_collinear_world(s, n),
            )
        })
        .collect();
    check_all(worlds, 8, 150);
}
