//! `astar`: grid A* on the same raster the height-map planner uses (docs/design.md "Baselines").
//!
//! - Moves: 8-connected, straight cost `c`, diagonal `sqrt2 c`, no corner cutting (a diagonal
//!   move needs both orthogonal neighbours free); cells outside the grid are blocked
//!   ([`crate::grid::lattice`]).
//! - Heuristic: octile distance, consistent, so the first pop of the goal is optimal and closed
//!   cells are never reopened. Costs are exact integers ([`crate::grid::astar_search`]); ties in `f`
//!   go to the larger `g`, then the lower cell index.
//! - Endpoints: a query point maps to a free cell containing it ([`Grid::free_cell_of`],
//!   preferring the cell it is strictly inside). A free point whose every containing cell is
//!   blocked (it touches an obstacle) fails as `start_cell_blocked` / `goal_cell_blocked`;
//!   [`Outcome::NoPath`] means the search exhausted the start's component.
//! - Path: the query start, the centres of the cell path, the query goal, with consecutive
//!   duplicates removed; start and goal in one cell give `[start, goal]`. Each join lies in one
//!   closed free cell and each centre-to-centre move in free cells, so the path is valid in the
//!   true world (rasterisation is conservative).
//! - Octile length: the MovingAI "optimal" is the cost of the cell path, not the world path with
//!   its joins; [`AStarGrid::octile_cost`] and [`grid_search`] give it.
//! - Counters: `expansions` = nodes popped from the open list and expanded (the goal's pop
//!   included); the others stay 0.
//! - Cancellation ([`crate::cancel`]): the search polls the flag; a cancelled query fails as
//!   `cancelled`. Prepare (rasterising, the move masks) is linear in the cells and not polled.

use scenarios::{Grid, Point, World, rasterise};

use crate::cancel;
use crate::grid::lattice::Lattice;
use crate::planner::{Counters, Outcome, Planner, Prepared, QueryResult};

pub use crate::grid::astar_search::{DIAGONAL, STRAIGHT, SearchBuffers, grid_search};

/// A grid ready for repeated A* searches: its [`Lattice`] and reusable [`SearchBuffers`].
///
/// ```
/// use planners::AStarGrid;
/// use scenarios::Grid;
///
/// let mut grid = Grid::new(4, 3, 1.0);
/// grid.set_blocked(1, 0, true);
/// grid.set_blocked(1, 1, true);
/// let mut search = AStarGrid::new(&grid).expect("small grid");
/// // Around the wall's top end: no diagonal may cut its corners, so 6 straight moves.
/// assert_eq!(search.octile_cost((0, 0), (2, 0)), Some(6.0));
/// // Right of the wall a diagonal is allowed: 1 straight + 1 diagonal move.
/// let cost = search.octile_cost((2, 2), (3, 0)).expect("a path");
/// assert!((cost - (1.0 + 2f64.sqrt())).abs() < 1e-12);
/// grid.set_blocked(1, 2, true);
/// assert_eq!(AStarGrid::new(&grid).expect("small grid").octile_cost((0, 0), (2, 0)), None);
/// ```
#[derive(Debug, Clone)]
pub struct AStarGrid {
    lattice: Lattice,
    buffers: SearchBuffers,
}

impl AStarGrid {
    /// Prepares `grid`. `None` when it has more than `scenarios::world::MAX_GRID_CELLS` cells.
    pub fn new(grid: &Grid) -> Option<Self> {
        Some(AStarGrid {
            lattice: Lattice::new(grid)?,
            buffers: SearchBuffers::new(),
        })
    }

    /// The lattice searched.
    pub fn lattice(&self) -> &Lattice {
        &self.lattice
    }

    /// The octile cost of a shortest cell path from cell `start` to cell `goal` (`(i, j)`, `j`
    /// up), or `None` when there is none or an endpoint is blocked or outside the grid.
    pub fn octile_cost(&mut self, start: (usize, usize), goal: (usize, usize)) -> Option<f64> {
        self.search(start, goal).map(|(cost, _)| cost)
    }

    /// [`grid_search`] on this grid: the octile cost and the cells of a shortest path.
    pub fn search(
        &mut self,
        start: (usize, usize),
        goal: (usize, usize),
    ) -> Option<(f64, Vec<(usize, usize)>)> {
        grid_search(&self.lattice, start, goal, &mut self.buffers)
    }

    /// Expansions of the last search.
    pub fn expansions(&self) -> u64 {
        self.buffers.expansions()
    }
}

/// The `astar` planner.
#[derive(Debug, Clone, Copy, Default)]
pub struct AStar;

impl Planner for AStar {
    fn name(&self) -> &'static str {
        "astar"
    }

    fn prepare(&self, world: &World) -> Box<dyn Prepared> {
        let grid = rasterise(world);
        let search = AStarGrid::new(&grid);
        Box::new(AStarPrepared { grid, search })
    }
}

/// `astar` prepared for one world: the raster and the search state.
struct AStarPrepared {
    grid: Grid,
    /// `None` only for a grid beyond `MAX_GRID_CELLS`, which a validated world never has.
    search: Option<AStarGrid>,
}

impl Prepared for AStarPrepared {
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

impl AStarPrepared {
    fn plan(&mut self, start: Point, goal: Point) -> (Outcome, u64) {
        let Some(search) = self.search.as_mut() else {
            return (Outcome::Failed("grid_too_large"), 0);
        };
        let Some(s) = self.grid.free_cell_of(start) else {
            return (Outcome::Failed("start_cell_blocked"), 0);
        };
        let Some(g) = self.grid.free_cell_of(goal) else {
            return (Outcome::Failed("goal_cell_blocked"), 0);
        };
        let outcome = match search.search(s, g) {
            Some((_, cells)) => Outcome::Path(join_path(&self.grid, start, &cells, goal)),
            None => Outcome::NoPath,
        };
        (outcome, search.expansions())
    }
}

/// The world path of a cell path: `start`, the cell centres, `goal`, consecutive duplicates
/// removed; a single cell gives `[start, goal]` (the same point twice when `start == goal`).
pub fn join_path(grid: &Grid, start: Point, cells: &[(usize, usize)], goal: Point) -> Vec<Point> {
    if cells.len() <= 1 {
        return vec![start, goal];
    }
    let mut path = Vec::with_capacity(cells.len() + 2);
    path.push(start);
    for p in cells
        .iter()
        .map(|&(i, j)| grid.cell_centre(i, j))
        .chain(std::iter::once(goal))
    {
        if path.last() != Some(&p) {
            path.push(p);
        }
    }
    path
}

#[cfg(test)]
mod tests {
    use super::*;
    use scenarios::Obstacle;

    fn world(obstacles: Vec<Obstacle>) -> World {
        World::new(10.0, 10.0, 1.0, obstacles).expect("valid world")
    }

    fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Obstacle {
        Obstacle::rectangle(x0, y0, x1, y1).expect("valid rectangle")
    }

    #[test]
    fn same_cell_and_same_point() {
        let mut p = AStar.prepare(&world(vec![]));
        let (a, b) = (Point::new(2.2, 2.3), Point::new(2.7, 2.9));
        assert_eq!(p.query(a, b).outcome, Outcome::Path(vec![a, b]));
        assert_eq!(p.query(a, a).outcome, Outcome::Path(vec![a, a]));
    }

    #[test]
    fn centre_endpoints_are_not_repeated() {
        let mut p = AStar.prepare(&world(vec![]));
        let (a, b) = (Point::new(0.5, 0.5), Point::new(3.5, 0.5));
        let r = p.query(a, b);
        let Outcome::Path(path) = r.outcome else {
            panic!("expected a path, got {:?}", r.outcome);
        };
        assert_eq!(path.len(), 4);
        assert_eq!(r.counters.expansions, 4);
    }

    #[test]
    fn walled_off_goal_is_no_path() {
        let mut p = AStar.prepare(&world(vec![rect(5.0, -1.0, 6.0, 11.0)]));
        let r = p.query(Point::new(1.5, 1.5), Point::new(8.5, 8.5));
        assert_eq!(r.outcome, Outcome::NoPath);
        assert!(r.counters.expansions > 0);
    }

    #[test]
    fn free_point_in_a_blocked_cell_fails_by_name() {
        // (3.2, 3.5) is free but lies inside cell (3, 3) only, which the obstacle blocks.
        let mut p = AStar.prepare(&world(vec![rect(3.5, 3.0, 5.0, 5.0)]));
        let (inside, far) = (Point::new(3.2, 3.5), Point::new(0.5, 0.5));
        let r = p.query(far, inside);
        assert_eq!(r.outcome, Outcome::Failed("goal_cell_blocked"));
        let r = p.query(inside, far);
        assert_eq!(r.outcome, Outcome::Failed("start_cell_blocked"));
        // A point on the obstacle's top edge maps to a free cell above it.
        let r = p.query(Point::new(4.0, 5.0), far);
        assert!(matches!(r.outcome, Outcome::Path(_)), "{:?}", r.outcome);
    }
}
