//! `traps`: U-shaped traps whose opening faces the start (Fig. 13b), plus filler obstacles.
//!
//! The queries are placed first, in the empty workspace. Then `ceil(obstacles / 4)` traps: trap
//! `k` belongs to query `k mod queries`; it is a U-shaped cup (a simple 8-vertex polygon)
//! `12%-22%` of the shorter side `s` across its opening, `8%-16%` of `s` deep, with walls
//! `max(c, 1.5% s)` to `max(c, 3% s)` thick, centred on that query's start-goal segment at
//! 30%-70% of its length (shifted sideways by up to a quarter of its width) and turned so its
//! opening faces the start: a robot heading straight for the goal walks into it. The remaining
//! obstacles are fillers, each a rectangle, convex polygon or circle of extent 4%-12% of `s`
//! anywhere in the workspace. Every obstacle lies inside the workspace and keeps
//! the query clearance (`min_clearance` plus the robot's radius) from every start and goal; the obstacle order is shuffled. Without queries
//! the traps get random positions and directions.

use std::f64::consts::TAU;

use crate::math::Point;
use crate::obstacle::bbox_of;
use crate::world::Query;

use super::geom::{dist, rotate, translate};
use super::place::{Keepout, place_one};
use super::rng::GenRng;
use super::shapes::{self, SWEEP_KINDS};
use super::trig::sin_cos;
use super::{Built, Ctx, GenError, queries};

/// Filler extents, as fractions of the shorter side.
const FILLER: (f64, f64) = (0.04, 0.12);

/// Builds the queries, then the traps and fillers.
pub(crate) fn build(ctx: &mut Ctx<'_>) -> Result<Built, GenError> {
    let queries = queries::sample(ctx, &[])?;
    let keep = Keepout::of_queries(&queries, ctx.p, false);
    let n = ctx.p.obstacles;
    let traps = n.div_ceil(4);
    let (s, c, w, h) = (ctx.side(), ctx.p.cell_size, ctx.p.width, ctx.p.height);
    let mut obstacles = Vec::with_capacity(n);
    for k in 0..n {
        let ob = if k < traps {
            let q = (!queries.is_empty()).then(|| queries[k % queries.len()]);
            place_one(
                ctx,
                || format!("trap {k} clear of the queries"),
                |rng| trap(rng, q, s, c, (w, h)),
                |ob| keep.allows(ob),
            )?
        } else {
            let (lo, hi) = (FILLER.0 * s, FILLER.1 * s);
            place_one(
                ctx,
                || format!("filler obstacle {k} clear of the queries"),
                |rng| {
                    let kind = rng.pick(&SWEEP_KINDS);
                    shapes::draw_inside(kind, rng, (lo, hi), (w, h), 0.0)
                },
                |ob| keep.allows(ob),
            )?
        };
        obstacles.push(ob);
    }
    ctx.rng.shuffle(&mut obstacles);
    Ok((obstacles, queries))
}

/// One cup facing `q`'s start from a point of its segment, or random when there is no query;
/// `None` when it does not fit in the workspace.
fn trap(
    rng: &mut GenRng,
    q: Option<Query>,
    s: f64,
    c: f64,
    size: (f64, f64),
) -> Option<Vec<Point>> {
    let width = rng.range(0.12 * s, 0.22 * s);
    let depth = rng.range(0.08 * s, 0.16 * s);
    let t_lo = c.max(0.015 * s);
    let thickness = rng.range(t_lo, t_lo.max(c.max(0.03 * s)));
    if width - 2.0 * thickness <= 0.0 || depth <= thickness {
        return None;
    }
    let (centre, (cos, sin)) = match q {
        Some(q) => {
            let tau = rng.range(0.3, 0.7);
            let len = dist(q.start, q.goal);
            let (ux, uy) = ((q.goal.x - q.start.x) / len, (q.goal.y - q.start.y) / len);
            let off = rng.range(-width / 4.0, width / 4.0);
            let centre = Point::new(
                q.start.x + ux * len * tau - uy * off,
                q.start.y + uy * len * tau + ux * off,
            );
            let d = dist(q.start, centre);
            (
                centre,
                ((q.start.x - centre.x) / d, (q.start.y - centre.y) / d),
            )
        }
        None => {
            let centre = Point::new(rng.range(0.0, size.0), rng.range(0.0, size.1));
            let (sn, cs) = sin_cos(rng.range(0.0, TAU));
            (centre, (cs, sn))
        }
    };
    let ring = translate(
        &rotate(&shapes::cup(width, depth, thickness), cos, sin),
        centre.x,
        centre.y,
    );
    let (lo, hi) = bbox_of(&ring);
    (lo.x >= 0.0 && lo.y >= 0.0 && hi.x <= size.0 && hi.y <= size.1).then_some(ring)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Location;
    use crate::obstacle::Obstacle;

    #[test]
    fn a_trap_opens_towards_the_start_of_its_query() {
        let q = Query {
            start: Point::new(10.0, 10.0),
            goal: Point::new(90.0, 80.0),
        };
        let mut rng = GenRng::new(9);
        let mut seen = 0;
        for _ in 0..200 {
            let Some(ring) = trap(&mut rng, Some(q), 100.0, 1.0, (100.0, 100.0)) else {
                continue;
            };
            seen += 1;
            let mouth = Point::from(
                (ring[1].coords + ring[2].coords + ring[5].coords + ring[6].coords) / 4.0,
            );
            let back = Point::from((ring[0].coords + ring[7].coords) / 2.0);
            assert!(dist(mouth, q.start) < dist(back, q.start));
            let cup = Obstacle::new(ring).unwrap();
            assert_eq!(cup.locate(mouth), Location::Outside);
        }
        assert!(seen > 100);
    }
}
