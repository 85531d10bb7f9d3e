//! `one_on_the_way`: many obstacles, but exactly one meets each start-goal segment (Fig. 13d,
//! Fig. 15: "only one obstacle needs to be dealt with").
//!
//! The queries are placed first, each with its blocker: query `k` is drawn clear of the earlier
//! blockers (its segment too), then its blocker, a rectangle, convex polygon or circle of extent
//! 6%-15% of the shorter side `s`, its bounding box centred on the segment at 25%-75% of its
//! length, kept only if it meets that segment and keeps clear of the earlier queries; when no
//! blocker fits, the query is redrawn (up to 50 rounds of 200 blocker draws). The other `obstacles - queries` obstacles are fillers of extent 4%-12% of `s`
//! anywhere in the workspace. Every obstacle lies inside the workspace, keeps the query
//! clearance (`min_clearance` plus the robot's radius) from every start and goal, and
//! (blockers apart, each on its own segment) keeps it from every segment; the obstacle order is shuffled. Asking for fewer
//! obstacles than queries is an impossible request.

use crate::math::Point;
use crate::obstacle::{Obstacle, bbox_of};
use crate::world::Query;

use super::geom::{obstacle_segment_distance, translate};
use super::place::{Keepout, place_one, place_within};
use super::rng::GenRng;
use super::shapes::{self, SWEEP_KINDS};
use super::{Built, Ctx, GenError, MAX_ATTEMPTS, queries};

/// Blocker extents, as fractions of the shorter side.
const BLOCKER: (f64, f64) = (0.06, 0.15);
/// Filler extents, as fractions of the shorter side.
const FILLER: (f64, f64) = (0.04, 0.12);

/// Query rounds tried for one query before giving up.
const ROUNDS: usize = 50;
/// Blocker draws per query round (`ROUNDS x BLOCKER_TRIES` = `MAX_ATTEMPTS`).
const BLOCKER_TRIES: usize = MAX_ATTEMPTS / ROUNDS;

/// Builds each query with its blocker, then the fillers.
pub(crate) fn build(ctx: &mut Ctx<'_>) -> Result<Built, GenError> {
    let (n, nq) = (ctx.p.obstacles, ctx.p.queries);
    if n < nq {
        return Err(ctx.impossible(format!(
            "one blocking obstacle per query needs at least {nq} obstacles, got {n}"
        )));
    }
    if nq > 0 {
        queries::check_room(ctx)?;
    }
    let mut queries = Vec::with_capacity(nq);
    let mut obstacles = Vec::with_capacity(n);
    for k in 0..nq {
        let (q, ob) = query_and_blocker(ctx, &queries, &obstacles, k)?;
        queries.push(q);
        obstacles.push(ob);
    }
    let keep = Keepout::of_queries(&queries, ctx.p, true);
    let (s, w, h) = (ctx.side(), ctx.p.width, ctx.p.height);
    let (lo, hi) = (FILLER.0 * s, FILLER.1 * s);
    for k in nq..n {
        let ob = place_one(
            ctx,
            || format!("filler obstacle {k} clear of every start-goal segment"),
            |rng| {
                let kind = rng.pick(&SWEEP_KINDS);
                shapes::draw_inside(kind, rng, (lo, hi), (w, h), 0.0)
            },
            |ob| keep.allows(ob),
        )?;
        obstacles.push(ob);
    }
    ctx.rng.shuffle(&mut obstacles);
    Ok((obstacles, queries))
}

/// Query `k` (clear of the earlier blockers, its segment too) and a blocker that meets its
/// segment and keeps clear of every earlier query; the query is redrawn when no blocker fits.
fn query_and_blocker(
    ctx: &mut Ctx<'_>,
    queries: &[Query],
    blockers: &[Obstacle],
    k: usize,
) -> Result<(Query, Obstacle), GenError> {
    let cl = ctx.p.query_clearance();
    let (s, w, h) = (ctx.side(), ctx.p.width, ctx.p.height);
    let clear = |d: f64| d > 0.0 && d >= cl;
    for _ in 0..ROUNDS {
        let q = queries::sample_one(ctx, blockers, k, |q| {
            blockers
                .iter()
                .all(|b| clear(obstacle_segment_distance(b, q.start, q.goal)))
        })?;
        let mut keep = Keepout::of_queries(queries, ctx.p, true);
        keep.add_point(q.start);
        keep.add_point(q.goal);
        let found = place_within(
            &mut ctx.rng,
            BLOCKER_TRIES,
            |rng| blocker(rng, q, s, (w, h)),
            |ob| obstacle_segment_distance(ob, q.start, q.goal) == 0.0 && keep.allows(ob),
        );
        if let Some(ob) = found {
            return Ok((q, ob));
        }
    }
    Err(ctx.placement_error(format!(
        "query {k} with an obstacle on its segment clear of the other queries"
    )))
}

/// A random outline with its bounding-box centre on `q`'s segment; `None` when it would leave
/// the workspace.
fn blocker(rng: &mut GenRng, q: Query, s: f64, size: (f64, f64)) -> Option<Vec<Point>> {
    let kind = rng.pick(&SWEEP_KINDS);
    let ring = shapes::draw(kind, rng, BLOCKER.0 * s, BLOCKER.1 * s);
    if ring.len() < 3 {
        return None;
    }
    let tau = rng.range(0.25, 0.75);
    let at = Point::new(
        q.start.x + (q.goal.x - q.start.x) * tau,
        q.start.y + (q.goal.y - q.start.y) * tau,
    );
    let (lo, hi) = bbox_of(&ring);
    let ring = translate(
        &ring,
        at.x - (lo.x + hi.x) / 2.0,
        at.y - (lo.y + hi.y) / 2.0,
    );
    let (lo, hi) = bbox_of(&ring);
    (lo.x >= 0.0 && lo.y >= 0.0 && hi.x <= size.0 && hi.y <= size.1).then_some(ring)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::generators::geom::point_segment_distance;
    use crate::generators::rng::GenRng;
    use crate::generators::{Family, GenParams};

    #[test]
    fn fewer_obstacles_than_queries_is_impossible() {
        let mut p = GenParams::new(Family::OneOnTheWay, 2, 0);
        p.queries = 3;
        let mut ctx = Ctx {
            p: &p,
            rng: GenRng::new(0),
        };
        let err = build(&mut ctx).unwrap_err();
        assert!(matches!(err, GenError::Impossible { .. }), "{err}");
    }

    #[test]
    fn blockers_sit_on_their_segment() {
        let q = Query {
            start: Point::new(5.0, 5.0),
            goal: Point::new(95.0, 60.0),
        };
        let mut rng = GenRng::new(3);
        for _ in 0..100 {
            let Some(ring) = blocker(&mut rng, q, 100.0, (100.0, 100.0)) else {
                continue;
            };
            let (lo, hi) = bbox_of(&ring);
            let centre = Point::new((lo.x + hi.x) / 2.0, (lo.y + hi.y) / 2.0);
            let d = point_segment_distance(centre, q.start, q.goal);
            assert!(d < 1e-9, "{d}");
        }
    }
}
