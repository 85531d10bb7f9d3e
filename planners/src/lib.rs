//! The planners pathbench evaluates, behind one object-safe [`Planner`] trait.
//!
//! - [`planner`]: the [`Planner`] / [`Prepared`] traits, [`Outcome`] and work [`Counters`].
//! - [`visgraph`]: visibility graph + A*, the exact Euclidean optimum in the polygon world.
//!   Its helpers: [`visibility`] (the segment-in-free-space predicate), [`contacts`] (a
//!   segment's contacts with the edges), [`sectors`] (local material around a boundary point),
//!   [`edge_grid`] (uniform-grid edge index) and [`visgraph_search`] (graph and lazy A*).
//!
//! Algorithms are plain functions over plain data (grids, point lists); the trait objects only
//! wrap them so the harness can hold a list of planners.

pub mod contacts;
pub mod edge_grid;
pub mod planner;
pub mod sectors;
pub mod visgraph;
pub mod visgraph_search;
pub mod visibility;

pub use planner::{Counters, Outcome, Planner, Prepared, QueryResult};
pub use visgraph::VisGraph;
