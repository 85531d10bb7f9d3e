//! The shared builder of the Fig. 14 sweep families: `obstacles` random outlines of the given
//! kinds, each with extent uniform in [`SWEEP_MIN`, `SWEEP_MAX`] of the workspace's shorter side,
//! moved to a uniform position with its bounding box inside the workspace (so no obstacle
//! reaches the border and the sweep maps hold type 1 obstacles, overlapping freely), then the
//! queries.

use super::place::place_one;
use super::shapes::{self, Kind};
use super::{Built, Ctx, GenError, queries};

/// The smallest obstacle extent, as a fraction of the workspace's shorter side.
pub(crate) const SWEEP_MIN: f64 = 0.04;
/// The largest obstacle extent, as a fraction of the workspace's shorter side.
pub(crate) const SWEEP_MAX: f64 = 0.15;

/// Builds a sweep scenario whose every obstacle is of one of `kinds` (picked uniformly).
pub(crate) fn build(ctx: &mut Ctx<'_>, kinds: &[Kind]) -> Result<Built, GenError> {
    let (lo, hi) = (SWEEP_MIN * ctx.side(), SWEEP_MAX * ctx.side());
    let (w, h) = (ctx.p.width, ctx.p.height);
    let mut obstacles = Vec::with_capacity(ctx.p.obstacles);
    for k in 0..ctx.p.obstacles {
        let ob = place_one(
            ctx,
            || format!("obstacle {k} inside the workspace"),
            |rng| {
                let kind = rng.pick(kinds);
                shapes::draw_inside(kind, rng, (lo, hi), (w, h), 0.0)
            },
            |_| true,
        )?;
        obstacles.push(ob);
    }
    let queries = queries::sample(ctx, &obstacles)?;
    Ok((obstacles, queries))
}
