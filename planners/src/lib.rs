//! The planners pathbench evaluates, behind one object-safe [`Planner`] trait.
//!
//! - [`planner`]: the [`Planner`] / [`Prepared`] traits, [`Outcome`] and work [`Counters`].
//! - [`heightmap`]: the paper's planner on the three-dimensional-like map, kept faithful.
//! - [`heightmap_plus`]: `heightmap+`, the same method with backtracking over more corner
//!   points and path shortening.
//! - [`height_map`]: the three-dimensional-like map (regions, types, heights, highest points,
//!   corner points); [`region_hull`]: the regions' convex hull corners.
//! - [`height_model`]: what both height-map planners share (model, segment check, marks).
//! - [`supercover`]: the supercover walk of a segment over a grid.
//! - [`visgraph`]: visibility graph + A*, the exact Euclidean optimum in the polygon world;
//!   helpers [`visibility`] (the segment-in-free-space predicate), [`sectors`] (local material
//!   around a boundary point), [`edge_grid`] (uniform-grid edge index) and [`visgraph_search`]
//!   (graph and lazy A*).
//!
//! Algorithms are plain functions over plain data (grids, point lists); the trait objects only
//! wrap them so the harness can hold a list of planners.

pub mod edge_grid;
pub mod height_map;
pub mod height_model;
pub mod heightmap;
pub mod heightmap_plus;
pub mod planner;
pub mod region_hull;
pub mod sectors;
pub mod supercover;
pub mod visgraph;
pub mod visgraph_search;
pub mod visibility;

pub use heightmap::HeightMapPlanner;
pub use heightmap_plus::HeightMapPlusPlanner;
pub use planner::{Counters, Outcome, Planner, Prepared, QueryResult};
pub use visgraph::VisGraph;
