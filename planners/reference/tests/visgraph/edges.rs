//! The fast graph build against a plain pairwise build over the same nodes: every pair that is
//! bitangent at both ends and passes the full segment predicate (`Visibility::check`, the
//! reference implementation's test) is an edge, and nothing else is, with the same length.
//! Seeded rectangle worlds (real and integer-snapped, touching), every generator family, and
//! small degenerate integer worlds (touching, overlapping, collinear, past the border).

use planners::reference_support::{Sight, Visibility};
use planners::visgraph::VisGraphPrepared;
use proptest::prelude::*;
use scenarios::World;
use scenarios::generators::{Family, GenParams, generate};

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
