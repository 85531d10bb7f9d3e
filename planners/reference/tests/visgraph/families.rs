//! Every generator family: each path `visgraph` returns passes the brute-force validator, and
//! it finds a path whenever the conservative raster has an 8-connected free path (a path
//! through free closed cells is valid in the true world, so the optimum exists).

use planners::{Outcome, Planner, VisGraph};
use proptest::prelude::*;
use scenarios::generators::{Family, GenParams, generate};
use scenarios::{Grid, Point, rasterise};

use crate::brute::Brute;

/// True when free cells join the cells of `s` and `g` (8-connected, no corner cutting).
fn grid_connected(grid: &Grid, s: Point, g: Point) -> bool {
    let (Some(a), Some(b)) = (grid.free_cell_of(s), grid.free_cell_of(g)) else {
        return false;
    };
    let (a, b) = ((a.0 as i64, a.1 as i64), (b.0 as i64, b.1 as i64));
    let mut seen = std::collections::HashSet::from([a]);
    let mut stack = vec![a];
    while let Some((i, j)) = stack.pop() {
        if (i, j) == b {
            return true;
        }
        for (di, dj) in [
            (1, 0),
            (-1, 0),
            (0, 1),
            (0, -1),
            (1, 1),
            (1, -1),
            (-1, 1),
            (-1, -1),
        ] {
            let n = (i + di, j + dj);
            let open = !grid.is_blocked(n.0, n.1)
                && !grid.is_blocked(i + di, j)
                && !grid.is_blocked(i, j + dj);
            if open && seen.insert(n) {
                stack.push(n);
            }
        }
    }
    false
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn every_family_gives_valid_paths(fam in 0usize..Family::ALL.len(),
                                      obstacles in 1usize..30, seed in any::<u64>()) {
        let mut p = GenParams::new(Family::ALL[fam], obstacles, seed);
        p.queries = 3;
        let Ok(sc) = generate(&p) else { return Ok(()); };
        let brute = Brute::new(&sc.world);
        let grid = rasterise(&sc.world);
        let mut prepared = VisGraph.prepare(&sc.world);
        for q in &sc.queries {
            match prepared.query(q.start, q.goal).outcome {
                Outcome::Path(path) => {
                    let len = brute.validate(&path, q.start, q.goal);
                    prop_assert!(len.is_ok(), "{}: {:?}", sc.id, len);
                    prop_assert!(len.unwrap() >= (q.goal - q.start).norm() - 1e-9);
                }
                other => prop_assert!(
                    !grid_connected(&grid, q.start, q.goal),
                    "{}: {other:?} but the raster connects {:?} and {:?}", sc.id, q.start, q.goal
                ),
            }
        }
    }
}
