//! `irregular`: random simple non-convex polygons (Fig. 13c).
//!
//! Parameters: `obstacles` star-shaped polygons of 6 to 12 vertices, at sorted random angles (one
//! per equal sector, jittered) with radii uniform in 30%-100% of the outer radius; the outer
//! diameter is uniform in 6%-20% of the workspace's shorter side. Convex draws are redrawn, so
//! every obstacle has at least one reflex vertex. Placed uniformly inside the workspace;
//! overlaps are allowed.

use super::geom::is_convex;
use super::place::place_one;
use super::shapes::{self, Kind};
use super::{Built, Ctx, GenError, queries};

/// The smallest outer diameter, as a fraction of the shorter side.
const MIN_EXTENT: f64 = 0.06;
/// The largest outer diameter, as a fraction of the shorter side.
const MAX_EXTENT: f64 = 0.20;

/// Builds the obstacles and queries.
pub(crate) fn build(ctx: &mut Ctx<'_>) -> Result<Built, GenError> {
    let (lo, hi) = (MIN_EXTENT * ctx.side(), MAX_EXTENT * ctx.side());
    let (w, h) = (ctx.p.width, ctx.p.height);
    let mut obstacles = Vec::with_capacity(ctx.p.obstacles);
    for k in 0..ctx.p.obstacles {
        let ob = place_one(
            ctx,
            || format!("non-convex obstacle {k} inside the workspace"),
            |rng| {
                let ring = shapes::draw_inside(Kind::Star, rng, (lo, hi), (w, h), 0.0)?;
                (!is_convex(&ring)).then_some(ring)
            },
            |_| true,
        )?;
        obstacles.push(ob);
    }
    let queries = queries::sample(ctx, &obstacles)?;
    Ok((obstacles, queries))
}
