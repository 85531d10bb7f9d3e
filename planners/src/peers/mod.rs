//! Other people's planners on the same maps (the `peers` feature):
//!
//! - [`polyanya`]: the `polyanya` crate's any-angle search on a navigation mesh of the free
//!   space ([`Polyanya`](crate::Polyanya)), the mesh built by `polyanya_mesh`.
//! - [`pathfinding_astar`]: the `pathfinding` crate's `astar` on our lattice
//!   ([`PathfindingAStar`](crate::PathfindingAStar)).

pub mod pathfinding_astar;
pub mod polyanya;
pub(crate) mod polyanya_mesh;
