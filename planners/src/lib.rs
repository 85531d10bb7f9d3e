//! The planners pathbench evaluates, behind one object-safe [`Planner`] trait.
//!
//! - [`catalogue`]: every built-in planner registered once (description, origin, plot style,
//!   counters, role); the harness and the reports derive their planner lists from it.
//! - [`params`]: the keys a planner takes (`NAME:key=value`) and their resolved [`Settings`].
//! - [`planner`]: the [`Planner`] / [`Prepared`] traits, [`Outcome`], work [`Counters`] and
//!   the [`Precision`] a planner computes in.
//! - [`visgraph`]: visibility graph + A*, the exact Euclidean optimum in the polygon world
//!   ([`VisGraph`]). Its folder holds the planner's parts, crate-private: the graph nodes
//!   (`node`), the pairwise graph build (`build`, with the blocker caches of `blockers`), the
//!   triangular-expansion build (`tea`) over the free-space mesh (`mesh`, its input
//!   `mesh_input`, the constrained triangulation `cdt`), the graph and the lazy query search
//!   (`search`, with the node cells of `cells`), and the geometry only it uses: the
//!   segment-in-free-space predicate (`visibility`), a segment's contacts with the edges
//!   (`contacts`), the material around a boundary point (`sectors`) and the uniform-grid edge
//!   index (`edge_grid`). The frozen plain implementation the tests compare with is the
//!   dev-only crate `visgraph-reference` (`planners/reference/`).
//! - [`heightmap`]: the paper's method. [`heightmap::faithful`] is its planner on the
//!   three-dimensional-like map, kept faithful ([`HeightMapPlanner`]); [`heightmap::plus`] is
//!   `heightmap+`, our variant: a best-first search over the regions' convex corners on the
//!   same model, pulled tight, with a counted grid-search fallback ([`HeightMapPlusPlanner`]); [`heightmap::map`] is the map itself (regions,
//!   types, heights, highest points, corner points, [`heightmap::HeightMap`]); the shared
//!   model and segment check, the regions' hull corners, run-based component labelling and
//!   the supercover walk are crate-private beside them.
//! - [`grid`]: the grid baselines on the conservative raster. [`grid::astar`]: grid A*
//!   (8-connected, octile, no corner cutting); its cell-path cost is the MovingAI octile
//!   optimum ([`AStar`], [`AStarGrid`]). [`grid::potential`]: Khatib artificial potential field,
//!   steepest descent over 8 neighbours, with named failures ([`PotentialField`]). Both move on
//!   the 8-connected [`grid::Lattice`]; the A* core and the exact Euclidean distance transform
//!   are crate-private.
//!
//! - With the `peers` feature, `peers`: other people's planners on the same maps, `polyanya`
//!   (the `polyanya` crate's any-angle search on a navigation mesh of the free space) and
//!   `pathfinding_astar` (the `pathfinding` crate's `astar` on our lattice).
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
pub mod ompl;
pub mod params;
#[cfg(feature = "peers")]
pub mod peers;
pub mod planner;
pub mod visgraph;

/// What the frozen reference planner (the dev-only `visgraph-reference` crate, the oracle of
/// `visgraph`'s tests) and those tests need of `visgraph`'s crate-private helpers: the
/// segment predicate and the node sectors the reference shares, and the two graph builds and
/// the mesh the tests compare. Not an API: only the `visgraph-reference` crate and its tests
/// use it.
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
pub use params::Settings;
#[cfg(feature = "peers")]
pub use peers::pathfinding_astar::PathfindingAStar;
#[cfg(feature = "peers")]
pub use peers::polyanya::Polyanya;
pub use planner::{Anytime, Counters, Outcome, Planner, Precision, Prepared, QueryResult};
pub use visgraph::VisGraph;
