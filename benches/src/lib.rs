//! Criterion benches of every pathbench planner (see `benches/`), and the seeded fixtures they
//! share, built outside the timed loops.
//!
//! With the `peers` feature, [`peers`] holds the comparison of ours against the peers
//! (the `peers` bench and the `peer_ratios` example); [`visgraph_fixture`] the rectangles of the
//! `visgraph` bench and its profiling driver; [`cpu_time`] a criterion measurement of thread CPU
//! time for the long benches on a shared machine.

use scenarios::Scenario;
use scenarios::generators::{Family, GenParams, generate};

pub mod cpu_time;
#[cfg(feature = "peers")]
pub mod peers;
pub mod visgraph_fixture;

/// The peers' reference map: 200 non-overlapping, non-touching axis-aligned rectangles with
/// sides 10 to 50 in a 1000 x 1000 workspace (cell 1), and `queries` random free start/goal
/// pairs (clearance 1.5, no minimum separation), from `seed` (the `separated_rectangles`
/// family).
pub fn reference_map(seed: u64, queries: usize) -> Scenario {
    let mut p = GenParams::new(Family::SeparatedRectangles, 200, seed);
    (p.width, p.height, p.queries, p.min_separation) = (1000.0, 1000.0, queries, 0.0);
    generate(&p).expect("200 rectangles and free queries fit easily on 1000 x 1000")
}

/// The height-map benchmark map: 100 random (possibly overlapping) rectangles on 100 x 100, cell
/// 1, and `queries` far-apart queries (the `rectangles` family defaults), from `seed`.
pub fn heightmap_map(seed: u64, queries: usize) -> Scenario {
    let mut p = GenParams::new(Family::Rectangles, 100, seed);
    p.queries = queries;
    generate(&p).expect("100 rectangles on 100 x 100")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fixtures_are_seeded() {
        let a = reference_map(1, 4);
        assert_eq!(a.world.obstacles().len(), 200);
        assert_eq!(a.queries.len(), 4);
        assert_eq!(a, reference_map(1, 4));
        assert_ne!(a, reference_map(2, 4));
        assert_eq!(heightmap_map(1, 2).world.obstacles().len(), 100);
    }
}
