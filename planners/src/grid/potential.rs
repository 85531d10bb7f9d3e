//! `potential`: the classic artificial potential field (Khatib 1986), descended cell by cell
//! (docs/design.md "Baselines").
//!
//! Field, with distances measured in cells so its shape does not depend on the cell size:
//! - attraction to the goal point: `U_att = 0.5 k_att d^2` for `d <= d*`, conic beyond
//!   (`k_att d* d - 0.5 k_att d*^2`, the same value and slope at `d*`), `d` from the cell's
//!   centre to the query goal;
//! - repulsion: `U_rep = 0.5 k_rep (1 / rho - 1 / rho0)^2` when `rho <= rho0`, else 0, `rho` the
//!   exact Euclidean distance from the cell's centre to the nearest blocked cell's centre (the
//!   border counts as a wall one cell outside the grid), computed once in `prepare`
//!   ([`crate::grid::distance_transform`]). Free cells have `rho >= 1`, so `U_rep` is finite.
//!
//! Descent: from the start's cell, move to the neighbour of lowest `U` among the moves the
//! lattice allows (8-connected, free target, no corner cutting; ties to the first direction
//! counter-clockwise from +x), as long as it is not higher than the current cell (so plateaus can
//! be crossed). It stops with success on the goal's cell, and fails by name:
//! - `local_minimum`: every allowed neighbour is strictly higher (or there is none);
//! - `oscillation`: the chosen neighbour was visited before (a plateau walked back and forth);
//! - `step_limit`: more than `step_limit` moves, by default `step_limit_factor x (cols + rows)`;
//! - `start_cell_blocked` / `goal_cell_blocked`: as in [`crate::grid::astar`].
//!
//! The classic field's known failures are kept: a goal whose cell lies next to a blocked cell is
//! usually not a minimum (the repulsion there outweighs the quadratic pull), and concave
//! obstacles trap the walk. A failed descent never reports its partial walk. The path on success: the query start, the
//! visited cell centres, the query goal ([`crate::grid::astar::join_path`]). Counters: `expansions` =
//! descent moves made. Cancellation ([`crate::cancel`]): the descent and the distance transform
//! poll the flag; a cancelled query fails as `cancelled`, a cancelled prepare fails every query.

use scenarios::{Grid, Point, World, rasterise};

use crate::cancel::{self, Poll};
use crate::grid::astar::join_path;
use crate::grid::distance_transform::edt;
use crate::grid::lattice::Lattice;
use crate::params::{BadValue, Key, Settings};
use crate::planner::{Counters, Outcome, Planner, Prepared, QueryResult};

/// The field's parameters; distances in cells.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PotentialParams {
    /// Attraction gain `k_att` (> 0).
    pub k_att: f64,
    /// Distance `d*` (cells, > 0) beyond which the attraction is conic rather than quadratic.
    pub conic_radius: f64,
    /// Repulsion gain `k_rep` (>= 0).
    pub k_rep: f64,
    /// Influence distance `rho0` (cells, > 0): no repulsion farther from blocked cells.
    pub influence: f64,
    /// The walk stops as `step_limit` after `step_limit_factor x (cols + rows)` moves...
    pub step_limit_factor: usize,
    /// ... or after this many moves when set, whatever the grid's size.
    pub step_limit: Option<u64>,
}

impl Default for PotentialParams {
    /// - `k_att = 1`: sets the unit; only `k_rep / k_att` shapes the descent.
    /// - `conic_radius = 5`: far from the goal the pull is bounded (`k_att d*` = 5 per cell),
    ///   so obstacles can bend the walk anywhere, not only near the goal (Latombe's combination).
    /// - `k_rep = 25`: stepping from 2 cells to 1 cell from an obstacle raises `U_rep` by about
    ///   `0.21 k_rep` = 5.2, just above the conic pull per cell, so the walk keeps a cell of
    ///   clearance where it can without being pushed back from every gap.
    /// - `influence = 3`: repulsion reaches 3 cells, so a corridor 6 cells wide keeps a
    ///   repulsion-free centre line and a gap of 2 cells is still entered symmetrically.
    /// - `step_limit_factor = 4`: a descent that works crosses the grid roughly once
    ///   (`cols + rows` moves for a staircase); four times that bounds a wandering walk.
    /// - `step_limit = None`: the limit scales with the grid, by `step_limit_factor`.
    fn default() -> Self {
        PotentialParams {
            k_att: 1.0,
            conic_radius: 5.0,
            k_rep: 25.0,
            influence: 3.0,
            step_limit_factor: 4,
            step_limit: None,
        }
    }
}

impl PotentialParams {
    /// Attraction at distance `d` (cells) from the goal.
    pub fn attraction(&self, d: f64) -> f64 {
        if d <= self.conic_radius {
            0.5 * self.k_att * d * d
        } else {
            self.k_att * self.conic_radius * (d - 0.5 * self.conic_radius)
        }
    }

    /// Repulsion at distance `rho` (cells, > 0) from the nearest blocked cell.
    pub fn repulsion(&self, rho: f64) -> f64 {
        if rho > self.influence {
            0.0
        } else {
            0.5 * self.k_rep * (1.0 / rho - 1.0 / self.influence).powi(2)
        }
    }
}

/// The keys `potential` takes (`potential:k_rep=2,step_limit=5000`), the fields of
/// [`PotentialParams`] with the defaults of [`PotentialParams::default`].
pub const KEYS: &[Key] = &[
    Key {
        key: "k_att",
        default: "1",
        meaning: "attraction gain (> 0)",
    },
    Key {
        key: "conic_radius",
        default: "5",
        meaning: "distance d* in cells beyond which the attraction is conic (> 0)",
    },
    Key {
        key: "k_rep",
        default: "25",
        meaning: "repulsion gain (>= 0)",
    },
    Key {
        key: "influence",
        default: "3",
        meaning: "distance rho0 in cells beyond which there is no repulsion (> 0)",
    },
    Key {
        key: "step_limit_factor",
        default: "4",
        meaning: "moves allowed per cell of cols + rows",
    },
    Key {
        key: "step_limit",
        default: "auto",
        meaning: "moves allowed (a count >= 1, or auto: step_limit_factor x (cols + rows))",
    },
];

/// A `potential` planner from settings of [`KEYS`]; `Err` names a value out of its range.
pub fn from_settings(s: &Settings) -> Result<std::sync::Arc<dyn Planner>, BadValue> {
    let positive = |key: &'static str| -> Result<f64, BadValue> {
        let v: f64 = s.get(key)?;
        if v.is_finite() && v > 0.0 {
            Ok(v)
        } else {
            Err(BadValue {
                key,
                problem: format!("{v} is not a positive number"),
            })
        }
    };
    let k_rep: f64 = s.get("k_rep")?;
    if !(k_rep.is_finite() && k_rep >= 0.0) {
        return Err(BadValue {
            key: "k_rep",
            problem: format!("{k_rep} is not a number >= 0"),
        });
    }
    let step_limit = match s.get::<String>("step_limit")?.as_str() {
        "auto" => None,
        _ => match s.get::<u64>("step_limit")? {
            0 => {
                return Err(BadValue {
                    key: "step_limit",
                    problem: "0 moves cannot reach any goal".into(),
                });
            }
            n => Some(n),
        },
    };
    let params = PotentialParams {
        k_att: positive("k_att")?,
        conic_radius: positive("conic_radius")?,
        k_rep,
        influence: positive("influence")?,
        step_limit_factor: s.get("step_limit_factor")?,
        step_limit,
    };
    Ok(std::sync::Arc::new(PotentialField { params }))
}

/// The `potential` planner.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PotentialField {
    /// The field's parameters.
    pub params: PotentialParams,
}

impl Planner for PotentialField {
    fn name(&self) -> &'static str {
        "potential"
    }

    fn prepare(&self, world: &World) -> Box<dyn Prepared> {
        let grid = rasterise(world);
        let c = grid.cell_size();
        let repulsion = edt(&grid)
            .into_iter()
            .map(|rho| self.params.repulsion(rho / c))
            .collect();
        let visited = vec![0; grid.cols() * grid.rows()];
        cancel::prepared(Box::new(PotentialPrepared {
            lattice: Lattice::new(&grid),
            grid,
            params: self.params,
            repulsion,
            visited,
            generation: 0,
        }))
    }
}

/// `potential` prepared for one world.
struct PotentialPrepared {
    grid: Grid,
    /// `None` only beyond `MAX_GRID_CELLS`, which a validated world never reaches.
    lattice: Option<Lattice>,
    params: PotentialParams,
    /// `U_rep` of every cell (blocked cells are never entered).
    repulsion: Vec<f64>,
    /// Generation stamps of the cells the current walk visited.
    visited: Vec<u32>,
    generation: u32,
}

impl Prepared for PotentialPrepared {
    fn query(&mut self, start: Point, goal: Point) -> QueryResult {
        let mut steps = 0;
        let outcome = self.descend(start, goal, &mut steps);
        cancel::checked(QueryResult {
            outcome,
            counters: Counters {
                expansions: steps,
                ..Counters::default()
            },
        })
    }
}

impl PotentialPrepared {
    /// The potential of flat cell `k` for a goal at `goal` (in cells).
    fn potential(&self, lattice: &Lattice, k: usize, goal: (f64, f64)) -> f64 {
        let (i, j) = lattice.cell_of(k);
        let d = (i as f64 + 0.5 - goal.0).hypot(j as f64 + 0.5 - goal.1);
        self.params.attraction(d) + self.repulsion[k]
    }

    /// The allowed neighbour of `k` with the lowest potential, if it is not above `here`.
    fn lowest_neighbour(
        &self,
        lattice: &Lattice,
        k: usize,
        goal: (f64, f64),
        here: f64,
    ) -> Option<usize> {
        let offsets = lattice.offsets();
        let mut best: Option<(f64, usize)> = None;
        let mut mask = lattice.moves(k);
        while mask != 0 {
            let d = mask.trailing_zeros() as usize;
            mask &= mask - 1;
            let n = k.wrapping_add_signed(offsets[d]);
            let u = self.potential(lattice, n, goal);
            if best.is_none_or(|(b, _)| u < b) {
                best = Some((u, n));
            }
        }
        best.filter(|&(u, _)| u <= here).map(|(_, n)| n)
    }

    fn descend(&mut self, start: Point, goal: Point, steps: &mut u64) -> Outcome {
        let Some(lattice) = self.lattice.as_ref() else {
            return Outcome::Failed("grid_too_large");
        };
        let Some(s) = self.grid.free_cell_of(start) else {
            return Outcome::Failed("start_cell_blocked");
        };
        let Some(t) = self.grid.free_cell_of(goal) else {
            return Outcome::Failed("goal_cell_blocked");
        };
        if self.generation == u32::MAX {
            self.visited.fill(0);
            self.generation = 0;
        }
        self.generation += 1;
        let c = self.grid.cell_size();
        let goal_cells = (goal.x / c, goal.y / c);
        let limit = self.params.step_limit.unwrap_or(
            self.params.step_limit_factor as u64 * (lattice.cols() + lattice.rows()) as u64,
        );
        let target = self.grid.index(t.0, t.1);
        let mut k = self.grid.index(s.0, s.1);
        let mut walk = vec![s];
        self.visited[k] = self.generation;
        let mut poll = Poll::new();
        while k != target {
            if poll.stop() {
                return Outcome::Failed(cancel::CANCELLED);
            }
            if *steps >= limit {
                return Outcome::Failed("step_limit");
            }
            let here = self.potential(lattice, k, goal_cells);
            let Some(n) = self.lowest_neighbour(lattice, k, goal_cells, here) else {
                return Outcome::Failed("local_minimum");
            };
            if self.visited[n] == self.generation {
                return Outcome::Failed("oscillation");
            }
            self.visited[n] = self.generation;
            *steps += 1;
            k = n;
            walk.push(lattice.cell_of(k));
        }
        Outcome::Path(join_path(&self.grid, start, &walk, goal))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn field_pieces_join_and_vanish() {
        let p = PotentialParams::default();
        let d = p.conic_radius;
        assert!((p.attraction(d) - p.attraction(d + 1e-9)).abs() < 1e-6);
        assert_eq!(p.repulsion(p.influence), 0.0);
        assert_eq!(p.repulsion(p.influence + 0.5), 0.0);
        assert!(p.repulsion(1.0) > p.repulsion(2.0));
    }

    #[test]
    fn open_world_descends_to_the_goal() {
        let world = World::new(20.0, 20.0, 1.0, vec![]).expect("valid world");
        let mut p = PotentialField::default().prepare(&world);
        let (s, g) = (Point::new(10.2, 10.3), Point::new(15.5, 12.5));
        let r = p.query(s, g);
        let Outcome::Path(path) = r.outcome else {
            panic!("expected a path, got {:?}", r.outcome);
        };
        assert_eq!((path[0], path[path.len() - 1]), (s, g));
        assert_eq!(r.counters.expansions, 5);
        assert_eq!(p.query(s, s).outcome, Outcome::Path(vec![s, s]));
    }
}
