//! `mixed`: the Fig. 14 sweep ("shapes and positions randomly generated") with every obstacle
//! independently a rectangle, a convex polygon or a circle (probability 1/3 each), each drawn as
//! in the [`rectangles`](super::rectangles), [`convex`](super::convex) and
//! [`circles`](super::circles) families (extent 4%-15% of the shorter side, inside the
//! workspace, overlaps allowed).

use super::random;
use super::shapes::SWEEP_KINDS;
use super::{Built, Ctx, GenError};

/// Builds the obstacles and queries.
pub(crate) fn build(ctx: &mut Ctx<'_>) -> Result<Built, GenError> {
    random::build(ctx, &SWEEP_KINDS)
}
