//! The planners pathbench evaluates, behind one object-safe [`Planner`] trait.
//!
//! - [`planner`]: the [`Planner`] / [`Prepared`] traits, [`Outcome`] and work [`Counters`].
//! - [`astar`]: grid A* (8-connected, octile, no corner cutting) on the height-map planner's
//!   raster; its cell-path cost is the MovingAI octile optimum ([`AStar`], [`AStarGrid`]).
//! - [`potential`]: Khatib artificial potential field, steepest descent over 8 neighbours, with
//!   named failures ([`PotentialField`]).
//! - [`lattice`]: the 8-connected move masks both grid baselines share; [`astar_search`]: the
//!   A* core; [`distance_transform`]: the exact Euclidean distance transform of a grid.
//!
//! Algorithms are plain functions over plain data (grids, point lists); the trait objects only
//! wrap them so the harness can hold a list of planners.

pub mod astar;
pub mod astar_search;
pub mod distance_transform;
pub mod lattice;
pub mod planner;
pub mod potential;

pub use astar::{AStar, AStarGrid};
pub use planner::{Counters, Outcome, Planner, Prepared, QueryResult};
pub use potential::{PotentialField, PotentialParams};
