//! Integration tests of `visgraph`: a brute-force property test on small degenerate worlds,
//! named edge cases, every generator family, the triangular-expansion build against the pairwise one, adversarial (near-degenerate, exactly degenerate, large, MovingAI) worlds against both, overlapping worlds (fig14-like, warehouse-like, past the border, nested, touching) against the reference, the any-angle optimum on arena.map, and bounds on every MovingAI
//! development-set scenario.

#[path = "visgraph/adversarial.rs"]
mod adversarial;
#[path = "visgraph/adversarial_gen.rs"]
mod adversarial_gen;
#[path = "visgraph/adversarial_margin.rs"]
mod adversarial_margin;
#[path = "visgraph/adversarial_worlds.rs"]
mod adversarial_worlds;
#[path = "visgraph/arena.rs"]
mod arena;
#[path = "visgraph/brute.rs"]
mod brute;
#[path = "visgraph/cases.rs"]
mod cases;
#[path = "visgraph/edges.rs"]
mod edges;
#[path = "visgraph/families.rs"]
mod families;
#[path = "visgraph/movingai.rs"]
mod movingai;
#[path = "visgraph/overlapping.rs"]
mod overlapping;
#[path = "visgraph/reference.rs"]
mod reference;
#[path = "visgraph/tea.rs"]
mod tea;

use planners::{Outcome, Planner, VisGraph};
use proptest::prelude::*;
use scenarios::{Point, World};

use brute::Brute;
use reference::obstacle;

/// Plans with visgraph, checks the outcome against the brute force, and returns it.
pub fn check_against_brute(world: &World, s: Point, g: Point) -> Result<Outcome, String> {
    let brute = Brute::new(world);
    let expected = brute.shortest(s, g);
    let outcome = VisGraph.prepare(world).query(s, g).outcome;
    match (&outcome, expected) {
        (Outcome::Path(p), Some(len)) => {
            let got = brute.validate(p, s, g)?;
            if (got - len).abs() > 1e-9 {
                return Err(format!("length {got}, brute force {len}, path {p:?}"));
            }
        }
        (Outcome::NoPath, None) => {}
        (other, exp) => return Err(format!("visgraph {other:?}, brute force {exp:?}")),
    }
    Ok(outcome)
}

/// Candidate endpoints on a half-unit lattice (so some lie on edges and vertices).
fn endpoints() -> impl Strategy<Value = Vec<Point>> {
    proptest::collection::vec((0i32..=24, 0i32..=24), 12).prop_map(|v| {
        v.into_iter()
            .map(|(x, y)| Point::new(x as f64 / 2.0, y as f64 / 2.0))
            .collect()
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn visgraph_matches_brute_force(obs in proptest::collection::vec(obstacle(), 2..=6),
                                     cands in endpoints()) {
        let world = World::new(12.0, 12.0, 1.0, obs.into_iter().flatten().collect()).unwrap();
        let free: Vec<Point> = cands.into_iter().filter(|&p| world.is_free(p)).collect();
        prop_assume!(free.len() >= 2 && free[0] != free[1]);
        if let Err(e) = check_against_brute(&world, free[0], free[1]) {
            prop_assert!(false, "{e}\nworld: {:?}\nstart {:?} goal {:?}", world.obstacles(), free[0], free[1]);
        }
    }
}
