//! The fast graph build against a plain pairwise build over the same nodes: every pair that is
//! bitangent at both ends and passes the full segment predicate (`Visibility::check`, the
//! reference implementation's test) is an edge, and nothing else is, with the same length.
//! Seeded rectangle worlds (real and integer-snapped, touching), every generator family,
//! small degenerate integer worlds (touching, overlapping, collinear, past the border), and
//! overlapping worlds: warehouse-like shelf rows (whose collinear contacts the passage memo
//! decides; there the plain build's fresh predicate fills its memo in another order, and the
//! brute force of `brute.rs` checks every bitangent pair too) and fig14-like fields.

use planners::reference_support::{Sight, Visibility};
use planners::visgraph::VisGraphPrepared;
use proptest::prelude::*;
use scenarios::generators::{Family, GenParams, generate};
use scenarios::{Obstacle, Point, World};

use super::brute::Brute;
use super::overlapping::warehouse;
use super::reference::{obstacle, rectangles};

/// `Err` names the first pair on which the fast graph and the plain build disagree.
fn same_edges(world: &World) -> Result<usize, String> {
    let fast = VisGraphPrepared::new(world);
    let nodes = fast.nodes();
    let mut vis = Visibility::new(world);
    let mut count = 0;
    for (i, a) in nodes.iter().enumerate() {
        let row = fast.neighbours(i);
        for (j, b) in nodes.iter().enumerate().skip(i + 1) {
            let r = b.pos - a.pos;
            let plain =
                a.is_tangent(r) && b.is_tangent(r) && vis.check(a.pos, b.pos) == Sight::Free;
            let got = row.iter().find(|e| e.0 as usize == j).map(|e| e.1);
            match (plain, got) {
                (true, Some(c)) if c == r.norm() => count += 1,
                (false, None) => {}
                _ => return Err(format!("pair {i} {j}: plain {plain}, fast {got:?}")),
            }
        }
    }
    if count != fast.edge_count() {
        return Err(format!(
            "{count} plain edges, fast has {}",
            fast.edge_count()
        ));
    }
    Ok(count)
}

#[test]
fn seeded_rectangle_worlds_have_the_plain_edges() {
    for k in 0..8u64 {
        let count = [20, 60, 120, 200][k as usize % 4];
        let (world, _) = rectangles(count, 0, 77 + k, k % 2 == 1);
        let n = same_edges(&world).unwrap_or_else(|e| panic!("seed {k}, {count}: {e}"));
        assert!(n > count, "seed {k}: only {n} edges");
    }
}

#[test]
fn every_family_has_the_plain_edges() {
    for fam in Family::ALL {
        for seed in 0..2 {
            let Ok(sc) = generate(&GenParams::new(fam, 40, seed)) else {
                continue;
            };
            same_edges(&sc.world).unwrap_or_else(|e| panic!("{}: {e}", sc.id));
        }
    }
}

#[test]
fn warehouse_and_fig14_like_worlds_have_the_plain_edges() {
    for (cols, rows) in [(3, 4), (5, 8)] {
        let world = warehouse(cols, rows);
        let n = same_edges(&world).unwrap_or_else(|e| panic!("shelves {cols} x {rows}: {e}"));
        assert!(
            n > 20 * cols * rows,
            "shelves {cols} x {rows}: only {n} edges"
        );
    }
    for seed in 1..=2 {
        let world = generate(&GenParams::new(Family::Mixed, 100, seed))
            .unwrap()
            .world;
        same_edges(&world).unwrap_or_else(|e| panic!("mixed 100, seed {seed}: {e}"));
    }
}

/// `warehouse(3, 3)` with zero-width gaps on its aisle lines: a square under a shelf row
/// sharing part of its bottom edge, a triangle whose apex touches a bottom edge, a triangle
/// whose apex touches a top edge at a shelf's corner, and a square cornering a gap between
/// two blocks.
fn pinched_shelves() -> World {
    let base = warehouse(3, 3);
    let p = Point::new;
    let tri = |a, b, c| Obstacle::new(vec![a, b, c]).unwrap();
    let mut obstacles = base.obstacles().to_vec();
    obstacles.extend([
        Obstacle::rectangle(7.0, 6.5, 8.0, 8.0).unwrap(),
        tri(p(40.0, 14.0), p(39.0, 13.0), p(41.0, 13.0)),
        tri(p(26.0, 16.0), p(27.0, 17.0), p(25.0, 17.0)),
        Obstacle::rectangle(57.0, 4.0, 67.0, 8.0).unwrap(),
    ]);
    World::new(base.width(), base.height(), 1.0, obstacles).unwrap()
}

#[test]
fn shelf_rows_have_the_brute_force_edges() {
    let world = pinched_shelves();
    let fast = VisGraphPrepared::new(&world);
    let brute = Brute::new(&world);
    let nodes = fast.nodes();
    let (mut edges, mut along_axes) = (0, 0);
    for (i, a) in nodes.iter().enumerate() {
        for (j, b) in nodes.iter().enumerate().skip(i + 1) {
            let r = b.pos - a.pos;
            if !(a.is_tangent(r) && b.is_tangent(r)) {
                continue;
            }
            let got = fast.neighbours(i).iter().any(|e| e.0 as usize == j);
            assert_eq!(
                got,
                brute.segment_free(a.pos, b.pos),
                "{:?} {:?}",
                a.pos,
                b.pos
            );
            edges += got as usize;
            along_axes += (got && (r.x == 0.0 || r.y == 0.0)) as usize;
        }
    }
    assert!(
        edges > 120 && along_axes > 90,
        "{edges} edges, {along_axes} along an axis"
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn small_degenerate_worlds_have_the_plain_edges(
        obs in proptest::collection::vec(obstacle(), 1..=12)
    ) {
        let world = World::new(12.0, 12.0, 1.0, obs.into_iter().flatten().collect()).unwrap();
        if let Err(e) = same_edges(&world) {
            prop_assert!(false, "{e}\nworld: {:?}", world.obstacles());
        }
    }
}
