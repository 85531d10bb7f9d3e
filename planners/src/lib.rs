//! The planners pathbench evaluates, behind one object-safe [`Planner`] trait.
//!
//! - [`planner`]: the [`Planner`] / [`Prepared`] traits, [`Outcome`] and work [`Counters`].
//! - [`heightmap`]: the paper's planner on the three-dimensional-like map, kept faithful.
//! - [`heightmap_plus`]: `heightmap+`, the same method with backtracking over more corner
//!   points and path shortening.
//! - [`height_map`]: the three-dimensional-like map (regions, types, heights, highest points,
//!   corner points); [`region_hull`]: the regions' convex hull corners.
//! - [`runs`]: run-based union-find labelling of grid components.
//! - [`height_model`]: what both height-map planners share (model, segment check, marks).
//! - [`supercover`]: the supercover walk of a segment over a grid.
//!
//! Algorithms are plain functions over plain data (grids, point lists); the trait objects only
//! wrap them so the harness can hold a list of planners.

pub mod height_map;
pub mod height_model;
pub mod heightmap;
pub mod heightmap_plus;
pub mod planner;
pub mod region_hull;
pub mod runs;
pub mod supercover;

pub use heightmap::HeightMapPlanner;
pub use heightmap_plus::HeightMapPlusPlanner;
pub use planner::{Counters, Outcome, Planner, Prepared, QueryResult};
