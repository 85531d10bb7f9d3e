//! `circles`: the Fig. 14 sweep with discs, drawn as regular polygons.
//!
//! Parameters: `obstacles` regular polygons of 16 to 32 sides (uniform) and random phase, their
//! circumscribed diameter uniform in 4%-15% of the workspace's shorter side, placed uniformly
//! inside the workspace; overlaps are allowed.

use super::random;
use super::shapes::Kind;
use super::{Built, Ctx, GenError};

/// Builds the obstacles and queries.
pub(crate) fn build(ctx: &mut Ctx<'_>) -> Result<Built, GenError> {
    random::build(ctx, &[Kind::Circle])
}
