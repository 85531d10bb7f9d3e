//! `polyanya`: the `polyanya` crate (0.18, `default-features = false`), optimal any-angle
//! search on a navigation mesh, as a peer planner on our maps.
//!
//! - Mesh (`prepare`, timed as environment modelling): the world's free space as the crate's
//!   triangulations, one per boundary that encloses free space (the workspace rectangle, and
//!   each obstacle's free pocket), with the obstacles inside as holes, joined into one layer and
//!   then `merge_polygons` and `bake`, the sequence the crate recommends
//!   ([`crate::peers::polyanya_mesh`], which also says what the mesh drops).
//! - Query: `mesh.path(start, goal)` in `f32`. The crate's path lists the turning points and
//!   the destination; ours is the query start as given, the turning points widened to `f64`,
//!   and the query goal as given. `None` from the crate with both endpoints on the mesh is
//!   [`Outcome::NoPath`]; an endpoint the mesh does not contain is `Failed`.
//! - Precision: [`Precision::F32`]. The mesh is `f32`, so on maps whose coordinates are not
//!   `f32`-exact a corner may move by up to half an `f32` ulp (3e-5 at 1000) and a path that
//!   touches it may enter the obstacle by as much; the validator judges this planner at the
//!   `f32` tolerance.
//! - Counters: the crate exposes none without its `stats` feature; all stay 0.
//! - Cancellation ([`crate::cancel`]): the mesh build and the search run inside the crate and
//!   cannot be interrupted; the flag is checked before a query and after each call, so a
//!   cancelled run ends when the crate call in progress returns.

use polyanya::Mesh;
use scenarios::{Point, World};

use crate::cancel;
pub use crate::peers::polyanya_mesh::build_mesh;
use crate::peers::polyanya_mesh::to_vec2;
use crate::planner::{Counters, Outcome, Planner, Precision, Prepared, QueryResult};

/// The `polyanya` planner.
#[derive(Debug, Clone, Copy, Default)]
pub struct Polyanya;

impl Planner for Polyanya {
    fn name(&self) -> &'static str {
        "polyanya"
    }

    fn precision(&self) -> Precision {
        Precision::F32
    }

    fn prepare(&self, world: &World) -> Box<dyn Prepared> {
        cancel::prepared(Box::new(PolyanyaPrepared {
            mesh: build_mesh(world),
        }))
    }
}

/// `polyanya` prepared for one world: the baked mesh.
struct PolyanyaPrepared {
    mesh: Mesh,
}

impl Prepared for PolyanyaPrepared {
    fn query(&mut self, start: Point, goal: Point) -> QueryResult {
        if cancel::requested() {
            return cancel::Cancelled.query(start, goal);
        }
        cancel::checked(QueryResult {
            outcome: plan(&self.mesh, start, goal),
            counters: Counters::default(),
        })
    }
}

/// The crate's path from `start` to `goal` on `mesh` as an [`Outcome`].
pub fn plan(mesh: &Mesh, start: Point, goal: Point) -> Outcome {
    if !(start.x.is_finite() && start.y.is_finite() && goal.x.is_finite() && goal.y.is_finite()) {
        return Outcome::Failed("non_finite_endpoint");
    }
    let (s, g) = (to_vec2(start), to_vec2(goal));
    if !mesh.point_in_mesh(s) {
        return Outcome::Failed("start_off_mesh");
    }
    if !mesh.point_in_mesh(g) {
        return Outcome::Failed("goal_off_mesh");
    }
    let Some(found) = mesh.path(s, g) else {
        return Outcome::NoPath;
    };
    let mut path = Vec::with_capacity(found.path.len() + 1);
    path.push(start);
    // The crate's last step is the destination: replaced by the goal as given.
    let turns = found.path.len().saturating_sub(1);
    path.extend(
        found.path[..turns]
            .iter()
            .map(|v| Point::new(f64::from(v.x), f64::from(v.y))),
    );
    path.push(goal);
    Outcome::Path(path)
}

#[cfg(test)]
mod tests {
    use super::*;
    use scenarios::Obstacle;

    fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Obstacle {
        Obstacle::rectangle(x0, y0, x1, y1).expect("valid rectangle")
    }

    fn length(path: &[Point]) -> f64 {
        path.windows(2).map(|w| (w[1] - w[0]).norm()).sum()
    }

    fn solve(obstacles: Vec<Obstacle>, a: Point, b: Point) -> Outcome {
        let w = World::new(10.0, 10.0, 1.0, obstacles).expect("valid world");
        Polyanya.prepare(&w).query(a, b).outcome
    }

    #[test]
    fn known_optimum_round_a_wall() {
        // Round the wall's top corners (4, 8) and (6, 8): two slanted legs and the top.
        let (a, b) = (Point::new(1.0, 1.0), Point::new(9.0, 1.0));
        let Outcome::Path(path) = solve(vec![rect(4.0, -1.0, 6.0, 8.0)], a, b) else {
            panic!("expected a path");
        };
        let want = 2.0 * (3f64 * 3.0 + 7.0 * 7.0).sqrt() + 2.0;
        assert!((length(&path) - want).abs() < 1e-3 * want, "{path:?}");
        assert_eq!((path[0], path[path.len() - 1]), (a, b));
    }

    #[test]
    fn overlapping_obstacles_block_their_union() {
        // Two overlapping walls form one taller wall reaching y = 9.
        let obs = vec![rect(4.0, -1.0, 6.0, 5.0), rect(4.5, 4.0, 5.5, 9.0)];
        let (a, b) = (Point::new(1.0, 1.0), Point::new(9.0, 1.0));
        let Outcome::Path(path) = solve(obs, a, b) else {
            panic!("expected a path");
        };
        let want = (3.5f64.powi(2) + 64.0).sqrt() * 2.0 + 1.0;
        assert!((length(&path) - want).abs() < 1e-3 * want, "{path:?}");
    }

    #[test]
    fn walled_off_goal_is_no_path() {
        let wall = vec![rect(5.0, -1.0, 6.0, 11.0)];
        let out = solve(wall.clone(), Point::new(1.5, 1.5), Point::new(8.5, 8.5));
        assert_eq!(out, Outcome::NoPath);
        let out = solve(wall, Point::new(5.5, 5.5), Point::new(8.5, 8.5));
        assert_eq!(out, Outcome::Failed("start_off_mesh"));
    }
}
