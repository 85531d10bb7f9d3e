//! Ours against the peers on identical maps: the correctness checks every timing
//! run makes once before it times anything, and a plain median timer for the ratio table of
//! the `peer_ratios` example (criterion reports no ratios).
//!
//! Pairs: `visgraph` vs `polyanya` (build = `prepare`, and query) on [`crate::reference_map`];
//! `astar` vs `pathfinding-astar` (query, and expansions per second) on the same map's
//! 1000 x 1000 raster at cell 1; `heightmap` and `heightmap+` prepare and query on
//! [`crate::heightmap_map`] (no peer: reported for its own targets).

use std::time::Instant;

use planners::peers::pathfinding_astar::crate_search;
use planners::{AStar, AStarGrid, Outcome, PathfindingAStar, Planner, Polyanya, VisGraph};
use scenarios::{Point, World, rasterise};

/// Relative tolerance of `polyanya`'s `f32` lengths against `visgraph`'s exact ones.
pub const F32_TOLERANCE: f64 = 1e-3;

/// The queries of a scenario as `(start, goal)` pairs.
pub fn pairs(sc: &scenarios::Scenario) -> Vec<(Point, Point)> {
    sc.queries.iter().map(|q| (q.start, q.goal)).collect()
}

/// The Euclidean length of a polyline.
pub fn length(path: &[Point]) -> f64 {
    path.windows(2).map(|w| (w[1] - w[0]).norm()).sum()
}

/// Every query's length from `planner` on `world` (`None` for anything but a path).
pub fn lengths(
    planner: &dyn Planner,
    world: &World,
    queries: &[(Point, Point)],
) -> Vec<Option<f64>> {
    let mut prepared = planner.prepare(world);
    queries
        .iter()
        .map(|&(s, g)| match prepared.query(s, g).outcome {
            Outcome::Path(p) => Some(length(&p)),
            _ => None,
        })
        .collect()
}

/// Checks that `polyanya` finds every query `visgraph` finds, with a length within
/// [`F32_TOLERANCE`] of the exact one. The error names the first query that disagrees.
pub fn check_polyanya(world: &World, queries: &[(Point, Point)]) -> Result<(), String> {
    let exact = lengths(&VisGraph, world, queries);
    let peer = lengths(&Polyanya, world, queries);
    for (k, (a, b)) in exact.iter().zip(&peer).enumerate() {
        match (a, b) {
            (Some(a), Some(b)) if (a - b).abs() <= F32_TOLERANCE * a.max(1.0) => {}
            (None, None) => {}
            _ => return Err(format!("query {k}: visgraph {a:?}, polyanya {b:?}")),
        }
    }
    Ok(())
}

/// Checks that `astar` and `pathfinding-astar` agree exactly: bit-identical octile costs of
/// the cell paths, and world lengths equal up to the summation order of equal move counts
/// (1e-12 relative). The error names the first query that disagrees.
pub fn check_pathfinding(world: &World, queries: &[(Point, Point)]) -> Result<(), String> {
    let grid = rasterise(world);
    let mut ours = AStarGrid::new(&grid).ok_or("grid too large")?;
    for (k, &(s, g)) in queries.iter().enumerate() {
        let (Some(cs), Some(cg)) = (grid.free_cell_of(s), grid.free_cell_of(g)) else {
            return Err(format!("query {k}: an endpoint has no free cell"));
        };
        let a = ours.search(cs, cg).map(|(c, _)| c.to_bits());
        let b = crate_search(ours.lattice(), cs, cg)
            .0
            .map(|(c, _)| c.to_bits());
        if a != b {
            return Err(format!(
                "query {k}: octile cost astar {a:?}, pathfinding {b:?}"
            ));
        }
    }
    let (a, b) = (
        lengths(&AStar, world, queries),
        lengths(&PathfindingAStar, world, queries),
    );
    for (k, (a, b)) in a.iter().zip(&b).enumerate() {
        let same = match (a, b) {
            (Some(a), Some(b)) => (a - b).abs() <= 1e-12 * a.max(1.0),
            (None, None) => true,
            _ => false,
        };
        if !same {
            return Err(format!("query {k}: astar {a:?}, pathfinding-astar {b:?}"));
        }
    }
    Ok(())
}

/// The median wall time in nanoseconds of `rounds` calls of `f`, each timed on its own.
pub fn median_ns(rounds: usize, mut f: impl FnMut()) -> f64 {
    let mut times: Vec<f64> = (0..rounds.max(1))
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed().as_nanos() as f64
        })
        .collect();
    times.sort_by(f64::total_cmp);
    times[times.len() / 2]
}

/// The median query time in nanoseconds of `planner` over `rounds` passes through `queries`
/// (each query timed on its own), after one untimed warm-up pass, and the total expansions of
/// one pass.
pub fn median_query_ns(
    planner: &dyn Planner,
    world: &World,
    queries: &[(Point, Point)],
    rounds: usize,
) -> (f64, u64) {
    let mut prepared = planner.prepare(world);
    let expansions = queries
        .iter()
        .map(|&(s, g)| prepared.query(s, g).counters.expansions)
        .sum();
    let mut times = Vec::with_capacity(rounds * queries.len());
    for _ in 0..rounds.max(1) {
        for &(s, g) in queries {
            let t = Instant::now();
            std::hint::black_box(prepared.query(s, g));
            times.push(t.elapsed().as_nanos() as f64);
        }
    }
    times.sort_by(f64::total_cmp);
    (times[times.len() / 2], expansions)
}

/// The total time in nanoseconds of one pass of `planner` through `queries` (best of
/// `rounds` passes), for expansions per second.
pub fn best_pass_ns(
    planner: &dyn Planner,
    world: &World,
    queries: &[(Point, Point)],
    rounds: usize,
) -> f64 {
    let mut prepared = planner.prepare(world);
    (0..rounds.max(1))
        .map(|_| {
            let t = Instant::now();
            for &(s, g) in queries {
                std::hint::black_box(prepared.query(s, g));
            }
            t.elapsed().as_nanos() as f64
        })
        .fold(f64::INFINITY, f64::min)
}
