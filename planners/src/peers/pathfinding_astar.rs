//! `pathfinding-astar`: the `pathfinding` crate's (4.16) generic `astar` on the same lattice as
//! our `astar`, a peer that users would otherwise pick.
//!
//! - Grid: the conservative raster of [`scenarios::rasterise`], 8-connected, no corner cutting,
//!   via the same [`Lattice`] move masks; nodes are flat cell indices (`usize`).
//! - Costs: the integer octile costs of [`crate::grid::astar_search`] ([`STRAIGHT`], [`DIAGONAL`]) and
//!   the same integer octile heuristic, so the crate finds a cell path of exactly our optimal
//!   integer cost. Equal integer costs imply equal straight and diagonal move counts (the Pell
//!   convergent argument of [`crate::grid::astar_search`]), so the octile cost, computed from the
//!   counts, is bit-identical to ours. The crate breaks `f` ties towards the larger `g` like
//!   ours but then by insertion order, so the cell path itself may differ from ours among
//!   equal-cost paths; the world length then differs from ours only by summation rounding.
//! - Endpoints and path: the same cell selection ([`Grid::free_cell_of`]) and the same joining
//!   ([`join_path`]) as `astar`, with the same named failures.
//! - Counters: `expansions` = calls of the successor function plus the goal's pop (the crate
//!   tests success when it pops a node, before expanding it), our `astar`'s definition.
//! - Cancellation ([`crate::cancel`]): the successor function polls the flag and, once it is
//!   set, gives no successors, so the crate's search drains its open list and returns; the
//!   query then fails as `cancelled`.

use std::cell::Cell;

use pathfinding::directed::astar::astar;
use scenarios::{Grid, Point, World, rasterise};

use crate::cancel::{self, Poll};
use crate::grid::astar::join_path;
use crate::grid::astar_search::{DIAGONAL, STRAIGHT};
use crate::grid::lattice::{Lattice, is_diagonal};
use crate::planner::{Counters, Outcome, Planner, Prepared, QueryResult};

/// The `pathfinding-astar` planner.
#[derive(Debug, Clone, Copy, Default)]
pub struct PathfindingAStar;

impl Planner for PathfindingAStar {
    fn name(&self) -> &'static str {
        "pathfinding-astar"
    }

    fn prepare(&self, world: &World) -> Box<dyn Prepared> {
        let grid = rasterise(world);
        let lattice = Lattice::new(&grid);
        Box::new(PathfindingPrepared { grid, lattice })
    }
}

/// `pathfinding-astar` prepared for one world: the raster and its lattice.
struct PathfindingPrepared {
    grid: Grid,
    /// `None` only for a grid beyond `MAX_GRID_CELLS`, which a validated world never has.
    lattice: Option<Lattice>,
}

impl Prepared for PathfindingPrepared {
    fn query(&mut self, start: Point, goal: Point) -> QueryResult {
        let (outcome, expansions) = self.plan(start, goal);
        cancel::checked(QueryResult {
            outcome,
            counters: Counters {
                expansions,
                ..Counters::default()
            },
        })
    }
}

impl PathfindingPrepared {
    fn plan(&self, start: Point, goal: Point) -> (Outcome, u64) {
        let Some(lattice) = self.lattice.as_ref() else {
            return (Outcome::Failed("grid_too_large"), 0);
        };
        let Some(s) = self.grid.free_cell_of(start) else {
            return (Outcome::Failed("start_cell_blocked"), 0);
        };
        let Some(g) = self.grid.free_cell_of(goal) else {
            return (Outcome::Failed("goal_cell_blocked"), 0);
        };
        let (found, expansions) = crate_search(lattice, s, g);
        let outcome = match found {
            Some((_, cells)) => Outcome::Path(join_path(&self.grid, start, &cells, goal)),
            None => Outcome::NoPath,
        };
        (outcome, expansions)
    }
}

/// An octile cost and the cells of a path (as [`crate::grid::astar::grid_search`] returns them).
pub type CellPath = (f64, Vec<(usize, usize)>);

/// The crate's `astar` from cell `start` to cell `goal` (`(i, j)`, `j` up) on `lattice`: the
/// octile cost (from the move counts, as [`crate::grid::astar::grid_search`] reports it) and the
/// cells of the path, both ends included, or `None` when there is none or an endpoint is
/// blocked or outside, or when the thread's cancellation flag was set ([`crate::cancel`],
/// polled in the successor function every [`Poll::EVERY`] calls); and the expansions.
pub fn crate_search(
    lattice: &Lattice,
    start: (usize, usize),
    goal: (usize, usize),
) -> (Option<CellPath>, u64) {
    let (Some(s), Some(t)) = (lattice.free_index(start), lattice.free_index(goal)) else {
        return (None, 0);
    };
    let offsets = lattice.offsets();
    let cols = lattice.cols();
    let (gi, gj) = (goal.0 as i64, goal.1 as i64);
    let expanded = Cell::new(0u64);
    let poll = Cell::new(Poll::new());
    let stopped = Cell::new(false);
    let successors = |&k: &usize| {
        expanded.set(expanded.get() + 1);
        let mut p = poll.get();
        if p.stop() {
            stopped.set(true);
        }
        poll.set(p);
        // Once cancelled, no node has successors: the crate drains its open list and ends.
        let mask = if stopped.get() { 0 } else { lattice.moves(k) };
        (0..8).filter(move |d| mask & (1 << d) != 0).map(move |d| {
            let cost = if is_diagonal(d) { DIAGONAL } else { STRAIGHT };
            (k.wrapping_add_signed(offsets[d]), cost)
        })
    };
    let heuristic = |&k: &usize| {
        let (dx, dy) = (
            ((k % cols) as i64 - gi).unsigned_abs(),
            ((k / cols) as i64 - gj).unsigned_abs(),
        );
        STRAIGHT * dx.max(dy) - STRAIGHT * dx.min(dy) + DIAGONAL * dx.min(dy)
    };
    let found = astar(&s, successors, heuristic, |&k| k == t);
    // The goal's pop ends the search before its successors are asked for.
    let expansions = expanded.get() + u64::from(found.is_some());
    let found = found.map(|(path, _)| {
        let diagonal = path
            .windows(2)
            .filter(|w| w[0] % cols != w[1] % cols && w[0] / cols != w[1] / cols)
            .count();
        let straight = path.len() - 1 - diagonal;
        let cost =
            (straight as f64 + diagonal as f64 * std::f64::consts::SQRT_2) * lattice.cell_size();
        (cost, path.into_iter().map(|k| lattice.cell_of(k)).collect())
    });
    (found, expansions)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::astar::{AStar, AStarGrid};
    use proptest::prelude::*;
    use scenarios::Obstacle;

    fn world(obstacles: Vec<Obstacle>) -> World {
        World::new(10.0, 10.0, 1.0, obstacles).expect("valid world")
    }

    fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Obstacle {
        Obstacle::rectangle(x0, y0, x1, y1).expect("valid rectangle")
    }

    fn length(path: &[Point]) -> f64 {
        path.windows(2).map(|w| (w[1] - w[0]).norm()).sum()
    }

    #[test]
    fn known_optimum_round_a_wall() {
        // The wall blocks columns 4 and 5 up to row 7; row 8 passes over it. The octile
        // optimum from cell (1, 1) to (8, 1): to (3, 8) 2 diagonal + 5 straight moves, on to
        // (6, 8) 3 straight (no corner cutting at the wall's top), down to (8, 1) 2 + 5.
        let w = world(vec![rect(4.0, -1.0, 6.0, 8.0)]);
        let (a, b) = (Point::new(1.5, 1.5), Point::new(8.5, 1.5));
        let r = PathfindingAStar.prepare(&w).query(a, b);
        let Outcome::Path(path) = r.outcome else {
            panic!("expected a path, got {:?}", r.outcome);
        };
        let want = 13.0 + 4.0 * std::f64::consts::SQRT_2;
        assert!((length(&path) - want).abs() < 1e-9, "{}", length(&path));
        let Outcome::Path(ours) = AStar.prepare(&w).query(a, b).outcome else {
            panic!("astar finds the path too");
        };
        assert!((length(&ours) - length(&path)).abs() < 1e-12);
    }

    #[test]
    fn walled_off_goal_is_no_path() {
        let mut p = PathfindingAStar.prepare(&world(vec![rect(5.0, -1.0, 6.0, 11.0)]));
        let r = p.query(Point::new(1.5, 1.5), Point::new(8.5, 8.5));
        assert_eq!(r.outcome, Outcome::NoPath);
        assert!(r.counters.expansions > 0);
        let r = p.query(Point::new(5.5, 5.5), Point::new(8.5, 8.5));
        assert!(matches!(r.outcome, Outcome::Failed(_)), "{:?}", r.outcome);
    }

    fn grid_of(cells: &[bool], n: usize) -> Grid {
        let mut g = Grid::new(n, n, 1.0);
        for (k, &b) in cells.iter().enumerate() {
            g.set_blocked(k % n, k / n, b);
        }
        g
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(200))]
        #[test]
        fn cost_equals_ours_exactly(
            n in 2usize..24,
            cells in proptest::collection::vec(proptest::bool::weighted(0.3), 24 * 24),
            ends in (0usize..576, 0usize..576),
        ) {
            let grid = grid_of(&cells[..n * n], n);
            let lattice = Lattice::new(&grid).expect("small grid");
            let (s, t) = (lattice.cell_of(ends.0 % (n * n)), lattice.cell_of(ends.1 % (n * n)));
            let mut ours = AStarGrid::new(&grid).expect("small grid");
            let want = ours.search(s, t);
            let (got, _) = crate_search(&lattice, s, t);
            prop_assert_eq!(want.is_some(), got.is_some());
            if let (Some((a, pa)), Some((b, pb))) = (want, got) {
                // Bit-identical octile costs and the same number of cells.
                prop_assert_eq!(a.to_bits(), b.to_bits());
                prop_assert_eq!(pa.len(), pb.len());
            }
        }
    }
}
