//! The paper's height-map method and what its two planners share:
//!
//! - [`faithful`]: `heightmap`, the paper's planner on the three-dimensional-like map, kept
//!   faithful ([`HeightMapPlanner`](crate::HeightMapPlanner)).
//! - [`plus`]: `heightmap+`, our variant: the same model as the index of the regions a segment
//!   meets, a best-first search over the exact free-space vertices of those regions with the
//!   exact segment predicate, string pulling, and a counted grid-search fallback
//!   ([`HeightMapPlusPlanner`](crate::HeightMapPlusPlanner)).
//! - [`map`]: the three-dimensional-like map (regions, types, heights, highest points, corner
//!   points, [`HeightMap`]); `region_hull`: the regions' convex hull corners; `runs`: run-based
//!   union-find labelling of grid components; `model`: what both planners share (model,
//!   segment check, marks); `supercover`: the supercover walk of a segment over a grid.

pub mod faithful;
pub mod map;
pub(crate) mod model;
pub mod plus;
pub(crate) mod region_hull;
pub(crate) mod runs;
pub(crate) mod supercover;

pub use map::HeightMap;
