//! The world every pathbench planner runs in, and where worlds come from.
//!
//! - [`math`]: point and vector aliases (nalgebra), orientation and segment predicates.
//! - [`obstacle`]: simple polygon obstacles with optional holes, validated and normalised
//!   (outer ring counter-clockwise, holes clockwise).
//! - [`world`]: the workspace `[0, W] x [0, H]`, its obstacles and cell size ([`World`]), the
//!   start/goal [`Query`] and the [`Scenario`] that bundles them; validation errors name the
//!   obstacle or query at fault.
//! - [`grid`]: the occupancy [`Grid`] (cell `(i, j)` covers `[i c, (i+1) c] x [j c, (j+1) c]`).
//! - [`grow`]: the world of a disc robot, obstacles grown by its radius ([`World::grown`]).
//! - [`rasterise`]: conservative rasterisation of a world onto its grid (paper Fig. 6).
//! - [`contour`]: contour tracing from a grid back to polygons, holes included.
//! - [`generators`]: seeded scenario families (the paper's Fig. 1, Fig. 13 and Fig. 14 maps).
//! - [`files`]: the id rules, the id-to-file-stem map and atomic whole-file writes.
//! - [`json`]: the scenario JSON format of docs/design.md, read and written.
//! - [`load_error`]: [`LoadError`], the error of every file reader (`FILE:LINE: FIELD: message`).
//! - [`movingai`]: MovingAI `.map` and `.scen` benchmark files.
//! - [`import`]: ROS `map_server` maps, plain images and GeoJSON/WKT polygon files as worlds,
//!   with seeded random queries in one free component.
//!
//! World conventions (docs/design.md): y points up; obstacles may overlap one another and reach
//! past the border; free space is the closed workspace minus the obstacles' interiors, and a path
//! may not pass through a point where two obstacles (or an obstacle and the border) touch.

pub mod contour;
pub mod files;
pub mod generators;
pub mod grid;
pub mod grow;
pub mod import;
pub mod json;
pub mod load_error;
pub mod math;
pub mod movingai;
pub mod obstacle;
pub mod rasterise;
pub mod world;

pub use grid::Grid;
pub use load_error::LoadError;
pub use math::{Point, Vector};
pub use obstacle::{Obstacle, PolygonError};
pub use rasterise::rasterise;
pub use world::{
    DEFAULT_MAX_MEMORY_MB, Metadata, Query, Scenario, World, WorldError, check_memory,
    memory_estimate,
};
