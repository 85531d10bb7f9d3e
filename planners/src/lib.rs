//! The planners pathbench evaluates, behind one object-safe [`Planner`] trait.
//!
//! - [`planner`]: the [`Planner`] / [`Prepared`] traits, [`Outcome`] and work [`Counters`].
//!
//! Algorithms are plain functions over plain data (grids, point lists); the trait objects only
//! wrap them so the harness can hold a list of planners.

pub mod height_map;
pub mod planner;
pub mod region_hull;
pub mod supercover;

pub use planner::{Counters, Outcome, Planner, Prepared, QueryResult};
