//! The grid baselines and what they share, on the conservative raster of the world:
//!
//! - [`astar`]: grid A* (8-connected, octile, no corner cutting); its cell-path cost is the
//!   MovingAI octile optimum ([`AStar`](crate::AStar), [`AStarGrid`](crate::AStarGrid)).
//! - [`potential`]: Khatib artificial potential field, steepest descent over 8 neighbours, with
//!   named failures ([`PotentialField`](crate::PotentialField)).
//! - `lattice`: the 8-connected move masks both share ([`Lattice`]); `astar_search`: the A*
//!   core, `astar_queue` its open list; `distance_transform`: the exact Euclidean distance
//!   transform the potential field reads its obstacle distances from.

pub mod astar;
pub(crate) mod astar_queue;
pub(crate) mod astar_search;
pub(crate) mod distance_transform;
pub(crate) mod lattice;
pub mod potential;

pub use lattice::Lattice;
