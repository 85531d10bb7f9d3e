//! Seeded scenario generators, one family per module (the paper's Fig. 1, 13, 14 and 15 maps).
//!
//! [`generate`] turns [`GenParams`] into a validated [`Scenario`] or a [`GenError`] that says
//! which family failed and what it could not place. The same `(family, params, seed)` gives a
//! bit-identical scenario on any machine: randomness comes from one `rand_pcg` stream read
//! through raw 64-bit words (`rng`), and angles use our own sine and cosine (`trig`).
//!
//! Families, registered once in [`FAMILIES`] (each module's doc gives its shapes and size
//! ranges):
//! - [`rectangles`], [`convex`], [`circles`], [`mixed`]: the Fig. 14 sweep, random shapes at
//!   random positions, overlaps allowed.
//! - [`types`]: Fig. 1, free-standing, one-side and corner obstacles.
//! - [`traps`]: Fig. 13b, U-shaped traps opening towards the start, plus fillers.
//! - [`irregular`]: Fig. 13c, random non-convex star-shaped polygons.
//! - [`one_on_the_way`]: Fig. 13d and 15, many obstacles, exactly one on each start-goal
//!   segment.
//! - [`mazes`]: perfect mazes of wall rectangles, solvable by construction.
//! - [`separated_rectangles`]: whole-unit rectangles that neither overlap nor touch (the
//!   reference map the peers are compared on).
//!
//! Decisions the paper leaves open: sizes scale with the workspace's shorter side `s`; queries
//! keep `min_clearance` (world units) plus the robot's radius (`robot_radius`, 0 for a point
//! robot) from every obstacle edge and the border, lie in a grid cell that conservative
//! rasterisation leaves free, in the world grown for the robot (grid planners can start there),
//! and are
//! `min_separation` times the workspace diagonal apart; each item (obstacle or query) gets at
//! most [`MAX_ATTEMPTS`] draws; queries are not checked for reachability (a sealed start is a
//! legitimate `unsolvable` benchmark case), except that mazes are solvable by construction.
//! Very dense requests fail honestly with [`GenError::Placement`]: on the default 100 x 100 map
//! `types` with 200 obstacles finds no far-apart query about 2 times in 3, the sweep families
//! start failing near 1000 obstacles.

pub mod circles;
pub mod convex;
mod error;
pub mod families;
mod geom;
pub mod irregular;
pub mod mazes;
pub mod mixed;
pub mod one_on_the_way;
mod params;
mod place;
mod queries;
mod random;
pub mod rectangles;
pub(crate) mod rng;
pub mod separated_rectangles;
mod shapes;
pub mod traps;
mod trig;
pub mod types;

pub use error::GenError;
pub use families::{FAMILIES, FamilyInfo};
pub use params::{Family, GenParams};

use crate::obstacle::Obstacle;
use crate::world::{Query, Scenario, World};
use rng::GenRng;

/// The most draws any single obstacle or query gets before the generator gives up.
pub const MAX_ATTEMPTS: usize = 10_000;

/// The most obstacles one scenario may ask for (also the harness's limit of a sweep).
pub const MAX_OBSTACLES: usize = 10_000;

/// Generates the scenario `params` describe. The id is `{family}-n{obstacles}-s{seed}`; a
/// scenario whose queries are drawn for a disc robot records its radius in its metadata
/// (`query_robot_radius`), as imported maps do.
pub fn generate(params: &GenParams) -> Result<Scenario, GenError> {
    params.validate()?;
    let mut ctx = Ctx {
        p: params,
        rng: GenRng::new(params.seed),
    };
    let (obstacles, queries) = (params.family.info().build)(&mut ctx)?;
    let family = params.family;
    let world = World::new(params.width, params.height, params.cell_size, obstacles)
        .map_err(|source| GenError::World { family, source })?;
    let id = format!("{}-n{}-s{}", family.name(), params.obstacles, params.seed);
    let scenario = Scenario::new(id, family.name(), params.seed, world, queries)
        .map_err(|source| GenError::World { family, source })?;
    if params.robot_radius == 0.0 {
        return Ok(scenario);
    }
    let mut metadata = crate::world::Metadata::new();
    metadata.insert(
        "query_robot_radius".into(),
        serde_json::json!(params.robot_radius),
    );
    Ok(scenario.with_metadata(metadata))
}

/// What a family builds: the obstacles and the queries.
type Built = (Vec<Obstacle>, Vec<Query>);

/// The parameters and the random stream, handed to every family.
pub(crate) struct Ctx<'a> {
    /// The validated parameters.
    pub(crate) p: &'a GenParams,
    /// The scenario's random stream.
    pub(crate) rng: GenRng,
}

impl Ctx<'_> {
    /// The workspace's shorter side, the unit the families scale their sizes by.
    pub(crate) fn side(&self) -> f64 {
        self.p.width.min(self.p.height)
    }

    /// A placement failure for this family.
    pub(crate) fn placement_error(&self, what: String) -> GenError {
        GenError::Placement {
            family: self.p.family,
            what,
            attempts: MAX_ATTEMPTS,
        }
    }

    /// An analytically impossible request for this family.
    pub(crate) fn impossible(&self, what: String) -> GenError {
        GenError::Impossible {
            family: self.p.family,
            what,
        }
    }
}
