//! Why a generator could not deliver a scenario.

use super::params::Family;
use crate::world::WorldError;

/// A generator failure; every variant names the family.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GenError {
    /// A parameter is out of range (non-finite or non-positive size, grid too large, ...).
    #[error("{family}: invalid parameter {field}: {problem}")]
    InvalidParams {
        /// The family asked for.
        family: Family,
        /// The offending field of `GenParams`.
        field: &'static str,
        /// What is wrong with it.
        problem: String,
    },
    /// The request cannot be met whatever the draws (e.g. no room for the query separation).
    #[error("{family}: impossible request: {what}")]
    Impossible {
        /// The family asked for.
        family: Family,
        /// What cannot be done.
        what: String,
    },
    /// An item could not be placed within the attempt budget.
    #[error("{family}: could not place {what} after {attempts} attempts")]
    Placement {
        /// The family asked for.
        family: Family,
        /// The obstacle or query that could not be placed, and the constraint it failed.
        what: String,
        /// How many draws were tried.
        attempts: usize,
    },
    /// The generated world or scenario failed validation (a generator bug, reported not hidden).
    #[error("{family}: generated scenario is invalid: {source}")]
    World {
        /// The family asked for.
        family: Family,
        /// The validation error.
        source: WorldError,
    },
}
