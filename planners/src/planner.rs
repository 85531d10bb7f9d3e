//! The [`Planner`] trait every planner implements, and what a query returns.

use std::sync::Arc;

use scenarios::{Point, World};

/// Deterministic work counters of one query. Each planner documents what its counters mean;
/// a counter a planner does not use stays 0.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Counters {
    /// Search-node expansions (A*, Dijkstra), descent steps (potential field), or what the
    /// planner's module doc defines.
    pub expansions: u64,
    /// Segment (line-of-sight) checks made.
    pub segment_checks: u64,
    /// Obstacle regions dealt with (paper Fig. 15).
    pub obstacles_handled: u64,
    /// Corner points evaluated (paper Table II, Operations 2 and 3).
    pub corner_points: u64,
    /// Grid cells walked by segment checks (paper Table II, Operation 1).
    pub cells_walked: u64,
    /// Times the planner fell back to a slower complete search (`heightmap+`'s grid search).
    pub fallbacks: u64,
}

/// What a query ends with.
#[derive(Debug, Clone, PartialEq)]
pub enum Outcome {
    /// A path: waypoints from the query's start to its goal, both included.
    Path(Vec<Point>),
    /// The planner proves (or, for a complete grid planner, finds) that no path exists.
    NoPath,
    /// The planner gave up; the reason is a stable snake_case name such as `local_minimum`.
    Failed(&'static str),
}

/// The result of one query: its outcome and the work it took.
#[derive(Debug, Clone, PartialEq)]
pub struct QueryResult {
    /// The outcome.
    pub outcome: Outcome,
    /// The work counters.
    pub counters: Counters,
}

/// What an anytime planner reports of its last query besides the path: when it first had a
/// solution and how its best cost fell.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Anytime {
    /// Time from the start of the query to its first solution, ns (`None`: it had none).
    pub first_ns: Option<u64>,
    /// `(seconds since the query started, best cost)` at each improvement, in time order; empty
    /// for a planner that stops at its first solution.
    pub progress: Vec<(f64, f64)>,
}

/// The floating-point precision a planner computes its paths in. The validator judges a path
/// at a tolerance scaled to it: a planner that rounds its geometry to `f32` moves corners by up
/// to half an `f32` ulp, which is not a collision.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash)]
pub enum Precision {
    /// Geometry in `f64`, as the world is given.
    #[default]
    F64,
    /// Geometry rounded to `f32`.
    F32,
}

/// A planner: a name and a `prepare` step run once per world (the paper's "environment
/// modelling"), which returns the prepared state that answers queries. Prepare and query are
/// separate calls, so a harness can time them apart. Object-safe: a harness holds a
/// `Vec<Box<dyn Planner>>`.
pub trait Planner: Send + Sync {
    /// The planner's stable name, as used on the command line and in records.
    fn name(&self) -> &'static str;

    /// The precision of the planner's geometry; [`Precision::F64`] unless it rounds to `f32`.
    fn precision(&self) -> Precision {
        Precision::F64
    }

    /// The planner's resolved parameters as `key=value` joined by `,`, recorded beside its rows
    /// (`planner_config`); empty for a planner without parameters.
    fn config(&self) -> String {
        String::new()
    }

    /// Builds whatever the planner needs for `world` (grid, height map, graph, field).
    fn prepare(&self, world: &World) -> Box<dyn Prepared>;

    /// For a randomised planner, the seed of independent run `run` (0, 1, ...) and a copy of
    /// the planner that runs with it; `None` (the default) for a deterministic planner, whose
    /// repeats are timing repeats of one run.
    fn seeded(&self, run: u32) -> Option<(u64, Arc<dyn Planner>)> {
        let _ = run;
        None
    }
}

/// A planner prepared for one world. `query` may reuse internal buffers, hence `&mut self`.
pub trait Prepared: Send {
    /// Plans from `start` to `goal`, both free points of the world.
    fn query(&mut self, start: Point, goal: Point) -> QueryResult;

    /// The planner's own measurement of its prepare step, ns, for planners that time
    /// themselves (a planner in another process); `None` for in-process planners, whose time
    /// the harness measures directly.
    fn own_prepare_ns(&self) -> Option<u64> {
        None
    }

    /// The planner's own measurement of its last query, ns (see [`Prepared::own_prepare_ns`]).
    fn own_query_ns(&self) -> Option<u64> {
        None
    }

    /// What an anytime planner reported of its last query ([`Anytime`]); `None` for the others.
    fn own_anytime(&self) -> Option<Anytime> {
        None
    }
}
