//! The planners pathbench evaluates, behind one object-safe [`Planner`] trait.
//!
//! - [`catalogue`]: every built-in planner registered once (description, origin, plot style,
//!   counters, role); the harness and the reports derive their planner lists from it.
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

pub mod cancel;
pub mod catalogue;
pub mod grid;
pub mod heightmap;
#[cfg(feature = "peers")]
pub mod peers;
pub mod planner;
pub mod visgraph;

/// What the frozen reference planner (the dev-only `visgraph-reference` crate, the oracle of
/// `visgraph`'s tests) and those tests need of `visgraph`'s crate-private helpers: the
/// segment predicate and the node sectors the reference shares, and the two graph builds and
/// the mesh the tests compare. Not an API: nothing outside the workspace's tests and benches
/// may use it.
#[doc(hidden)]
pub mod reference_support {
    pub use crate::visgraph::build::{build_rows, compress};
    pub use crate::visgraph::mesh::Mesh;
    pub use crate::visgraph::node::convex_nodes;
    pub use crate::visgraph::sectors::{Ray, convex_hull_sector};
    pub use crate::visgraph::tea::{mesh_nodes, tea_pairs};
    pub use crate::visgraph::visibility::{Sight, Visibility};
}

pub use grid::astar::{AStar, AStarGrid};
pub use grid::potential::{PotentialField, PotentialParams};
pub use heightmap::faithful::HeightMapPlanner;
pub use heightmap::plus::HeightMapPlusPlanner;
#[cfg(feature = "peers")]
pub use peers::pathfinding_astar::PathfindingAStar;
#[cfg(feature = "peers")]
pub use peers::polyanya::Polyanya;
pub use planner::{Counters, Outcome, Planner, Precision, Prepared, QueryResult};
pub use visgraph::VisGraph;
