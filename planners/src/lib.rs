//! The planners pathbench evaluates, behind one object-safe [`Planner`] trait.
//!
//! - [`catalogue`]: every built-in planner registered once (description, origin, plot style,
//!   counters, role); the harness and the reports derive their planner lists from it.
//! - [`params`]: the keys a planner takes (`NAME:key=value`) and their resolved [`Settings`].
//! - [`planner`]: the [`Planner`] / [`Prepared`] traits, [`Outcome`], work [`Counters`] and
//!   the [`Precision`] a planner computes in.
//! - [`heightmap`]: the paper's planner on the three-dimensional-like map, kept faithful.
//! - [`heightmap_plus`]: `heightmap+`, the same method with backtracking over more corner
//!   points and path shortening.
//! - [`height_map`]: the three-dimensional-like map (regions, types, heights, highest points,
//!   corner points); [`region_hull`]: the regions' convex hull corners.
//! - [`runs`]: run-based union-find labelling of grid components.
//! - [`height_model`]: what both height-map planners share (model, segment check, marks).
//! - [`supercover`]: the supercover walk of a segment over a grid.
//! - [`astar`]: grid A* (8-connected, octile, no corner cutting) on the height-map planner's
//!   raster; its cell-path cost is the MovingAI octile optimum ([`AStar`], [`AStarGrid`]).
//! - [`potential`]: Khatib artificial potential field, steepest descent over 8 neighbours, with
//!   named failures ([`PotentialField`]).
//! - [`lattice`]: the 8-connected move masks both grid baselines share; [`astar_search`]: the
//!   A* core; [`distance_transform`]: the exact Euclidean distance transform of a grid.
//! - [`visgraph`]: visibility graph + A*, the exact Euclidean optimum in the polygon world.
//!   Its helpers: [`visibility`] (the segment-in-free-space predicate), [`contacts`] (a
//!   segment's contacts with the edges), [`sectors`] (local material around a boundary point),
//!   [`edge_grid`] (uniform-grid edge index), [`visgraph_build`] (the graph build),
//!   [`visgraph_cells`] (node cells for lazy start linking) and [`visgraph_search`] (graph and
//!   lazy A*); `visgraph_reference` is the frozen plain implementation the tests compare with.
//!
//! - With the `peers` feature, other people's planners on the same maps: [`polyanya_peer`]
//!   (the `polyanya` crate's any-angle search on a navigation mesh of the free space, built by
//!   [`polyanya_mesh`]) and [`pathfinding_astar`]
//!   (the `pathfinding` crate's `astar` on our lattice).
//!
//! - [`cancel`]: the cooperative cancellation flag a harness installs for a planner thread and
//!   the planners' long loops poll.
//!
//! Algorithms are plain functions over plain data (grids, point lists); the trait objects only
//! wrap them so the harness can hold a list of planners.

pub mod astar;
pub mod astar_search;
pub mod cancel;
pub mod catalogue;
pub mod contacts;
pub mod distance_transform;
pub mod edge_grid;
pub mod height_map;
pub mod height_model;
pub mod heightmap;
pub mod heightmap_plus;
pub mod lattice;
pub mod params;
#[cfg(feature = "peers")]
pub mod pathfinding_astar;
pub mod planner;
#[cfg(feature = "peers")]
pub mod polyanya_mesh;
#[cfg(feature = "peers")]
pub mod polyanya_peer;
pub mod potential;
pub mod region_hull;
pub mod runs;
pub mod sectors;
pub mod supercover;
pub mod visgraph;
pub mod visgraph_blockers;
pub mod visgraph_build;
pub mod visgraph_cdt;
pub mod visgraph_cells;
pub mod visgraph_mesh;
pub mod visgraph_mesh_input;
#[doc(hidden)]
pub mod visgraph_reference;
pub mod visgraph_search;
pub mod visgraph_tea;
pub mod visibility;

pub use astar::{AStar, AStarGrid};
pub use heightmap::HeightMapPlanner;
pub use heightmap_plus::HeightMapPlusPlanner;
pub use params::Settings;
#[cfg(feature = "peers")]
pub use pathfinding_astar::PathfindingAStar;
pub use planner::{Counters, Outcome, Planner, Precision, Prepared, QueryResult};
#[cfg(feature = "peers")]
pub use polyanya_peer::Polyanya;
pub use potential::{PotentialField, PotentialParams};
pub use visgraph::VisGraph;
