//! `rectangles`: the Fig. 14 sweep with axis-aligned rectangles.
//!
//! Parameters: `obstacles` rectangles, each side uniform in 4%-15% of the workspace's shorter
//! side (4 to 15 units on the default 100 x 100 map), placed uniformly with the rectangle inside
//! the workspace; overlaps are allowed (overlapping rectangles form larger, non-convex regions).
//! Queries come after the obstacles (see the crate-level rules for clearance and separation).

use super::random;
use super::shapes::Kind;
use super::{Built, Ctx, GenError};

/// Builds the obstacles and queries.
pub(crate) fn build(ctx: &mut Ctx<'_>) -> Result<Built, GenError> {
    random::build(ctx, &[Kind::Rectangle])
}
