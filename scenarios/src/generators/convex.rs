//! `convex`: the Fig. 14 sweep with random convex polygons.
//!
//! Parameters: `obstacles` polygons, each the convex hull of 5 to 12 uniform points in a box
//! whose sides are uniform in 4%-15% of the workspace's shorter side (so 3 to 12 vertices and an
//! extent of at most 15 units on the default 100 x 100 map), placed uniformly with the polygon
//! inside the workspace; overlaps are allowed. Degenerate hulls are redrawn.

use super::random;
use super::shapes::Kind;
use super::{Built, Ctx, GenError};

/// Builds the obstacles and queries.
pub(crate) fn build(ctx: &mut Ctx<'_>) -> Result<Built, GenError> {
    random::build(ctx, &[Kind::Convex])
}
