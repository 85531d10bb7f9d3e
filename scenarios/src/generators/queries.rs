//! Query placement: start and goal drawn uniformly in the workspace shrunk by the query
//! clearance ([`GenParams::query_clearance`]: `min_clearance` plus the robot's radius), kept only
//! when clear of every obstacle by it, inside a grid cell that conservative rasterisation leaves
//! free (for a disc robot, free in the raster of the grown world: the cell grown by
//! [`GenParams::cell_reach`] meets no obstacle), and at least `min_separation` of the diagonal
//! apart. A start that cannot have a far-enough goal is redrawn at once; a valid start gets up
//! to [`GOAL_TRIES`] goals before it is redrawn; one query gets at most [`MAX_ATTEMPTS`] point
//! draws in all.

use crate::math::Point;
use crate::obstacle::Obstacle;
use crate::world::Query;

use super::geom::{box_meets_obstacle, dist, near_bbox, norm, obstacle_point_distance};
use super::{Ctx, GenError, GenParams, MAX_ATTEMPTS};

/// Goals tried for one valid start before a new start is drawn.
pub(crate) const GOAL_TRIES: usize = 64;

/// True when `p` keeps the query clearance ([`GenParams::query_clearance`]) from the border and
/// from every obstacle's edges, is outside every obstacle, and lies in a grid cell that, grown by
/// [`GenParams::cell_reach`] (its [`endpoint_box`]), meets no obstacle and ends inside the
/// workspace (so grid planners find a free cell there, in the grown world for a disc robot;
/// implied when `min_clearance >= sqrt(2) c`).
pub(crate) fn endpoint_ok(p: Point, obstacles: &[Obstacle], params: &GenParams) -> bool {
    let (cl, c) = (params.query_clearance(), params.cell_size);
    let in_box = p.x >= cl && p.x <= params.width - cl && p.y >= cl && p.y <= params.height - cl;
    let (lo, hi) = endpoint_box(p, params);
    let near = cl.max(2.0 * c + params.cell_reach());
    in_box
        && lo.x >= 0.0
        && lo.y >= 0.0
        && hi.x <= params.width
        && hi.y <= params.height
        && obstacles.iter().all(|ob| {
            if !near_bbox(ob, p, near) {
                return true;
            }
            let d = obstacle_point_distance(ob, p);
            d > 0.0 && d >= cl && !box_meets_obstacle(ob, lo, hi)
        })
}

/// The grid cell (cell size `c`) whose closed square holds `p` and starts at or below it, as
/// `(min, max)` corners.
pub(crate) fn endpoint_cell(p: Point, c: f64) -> (Point, Point) {
    let lo = Point::new((p.x / c).floor() * c, (p.y / c).floor() * c);
    (lo, Point::new(lo.x + c, lo.y + c))
}

/// The box obstacles must not meet round endpoint `p`: its grid cell grown on every side by
/// [`GenParams::cell_reach`] (the cell itself for a point robot).
pub(crate) fn endpoint_box(p: Point, params: &GenParams) -> (Point, Point) {
    let (lo, hi) = endpoint_cell(p, params.cell_size);
    let e = params.cell_reach();
    (
        Point::new(lo.x - e, lo.y - e),
        Point::new(hi.x + e, hi.y + e),
    )
}

/// Fails at once when no two points of the clearance-shrunk workspace are far enough apart.
pub(crate) fn check_room(ctx: &Ctx<'_>) -> Result<(), GenError> {
    let p = ctx.p;
    let cl = p.query_clearance();
    let (w, h) = (p.width - 2.0 * cl, p.height - 2.0 * cl);
    let need = p.min_separation * norm(p.width, p.height);
    if w < 0.0 || h < 0.0 || norm(w, h) < need {
        return Err(ctx.impossible(format!(
            "queries {need} apart at clearance {cl}{} do not fit in a {} x {} workspace",
            robot_note(p),
            p.width,
            p.height
        )));
    }
    Ok(())
}

/// Places `params.queries` queries among `obstacles`.
pub(crate) fn sample(ctx: &mut Ctx<'_>, obstacles: &[Obstacle]) -> Result<Vec<Query>, GenError> {
    if ctx.p.queries == 0 {
        return Ok(Vec::new());
    }
    check_room(ctx)?;
    (0..ctx.p.queries)
        .map(|k| sample_one(ctx, obstacles, k, |_| true))
        .collect()
}

/// Places query number `k` among `obstacles`, taking only a pair `accept` agrees to.
pub(crate) fn sample_one(
    ctx: &mut Ctx<'_>,
    obstacles: &[Obstacle],
    k: usize,
    accept: impl Fn(&Query) -> bool,
) -> Result<Query, GenError> {
    let p = ctx.p;
    let cl = p.query_clearance();
    let need = p.min_separation * norm(p.width, p.height);
    let mut draws = 0;
    while draws < MAX_ATTEMPTS {
        draws += 1;
        let start = draw_point(ctx);
        let far_x = (start.x - cl).max(p.width - cl - start.x);
        let far_y = (start.y - cl).max(p.height - cl - start.y);
        if norm(far_x, far_y) < need || !endpoint_ok(start, obstacles, p) {
            continue;
        }
        for _ in 0..GOAL_TRIES.min(MAX_ATTEMPTS - draws) {
            draws += 1;
            let goal = draw_point(ctx);
            let q = Query { start, goal };
            if dist(start, goal) >= need && endpoint_ok(goal, obstacles, p) && accept(&q) {
                return Ok(q);
            }
        }
    }
    Err(ctx.placement_error(format!(
        "query {k} (start and goal {need} apart, clearance {cl}{})",
        robot_note(p)
    )))
}

/// `" for a robot of radius r"` for a disc robot, else nothing: the errors' hint that the
/// robot's size is what does not fit.
pub(crate) fn robot_note(p: &GenParams) -> String {
    match p.robot_radius {
        r if r > 0.0 => format!(" for a robot of radius {r}"),
        _ => String::new(),
    }
}

/// A uniform point of the workspace shrunk by the clearance.
fn draw_point(ctx: &mut Ctx<'_>) -> Point {
    let (p, cl) = (ctx.p, ctx.p.query_clearance());
    let x = ctx.rng.range(cl, p.width - cl);
    let y = ctx.rng.range(cl, p.height - cl);
    Point::new(x, y)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::generators::rng::GenRng;
    use crate::generators::{Family, GenParams};

    #[test]
    fn endpoints_keep_clearance_from_border_and_obstacles() {
        let p = GenParams::new(Family::Rectangles, 1, 0);
        let obs = vec![Obstacle::rectangle(40.0, 40.0, 60.0, 60.0).unwrap()];
        assert!(endpoint_ok(Point::new(20.0, 20.0), &obs, &p));
        assert!(!endpoint_ok(Point::new(1.0, 20.0), &obs, &p));
        assert!(!endpoint_ok(Point::new(61.0, 50.0), &obs, &p));
        assert!(!endpoint_ok(Point::new(50.0, 50.0), &obs, &p));
        assert!(endpoint_ok(Point::new(61.5, 50.0), &obs, &p));
    }

    #[test]
    fn no_room_is_reported_at_once() {
        let mut p = GenParams::new(Family::Circles, 1, 0);
        p.min_clearance = 40.0;
        let ctx = Ctx {
            p: &p,
            rng: GenRng::new(0),
        };
        assert!(matches!(check_room(&ctx), Err(GenError::Impossible { .. })));
        p.min_separation = 0.1;
        let ctx = Ctx {
            p: &p,
            rng: GenRng::new(0),
        };
        assert!(check_room(&ctx).is_ok());
    }

    #[test]
    fn sampled_queries_are_far_apart() {
        let mut p = GenParams::new(Family::Rectangles, 0, 0);
        p.queries = 20;
        let mut ctx = Ctx {
            p: &p,
            rng: GenRng::new(1),
        };
        for q in sample(&mut ctx, &[]).unwrap() {
            assert!(dist(q.start, q.goal) >= 0.6 * norm(100.0, 100.0));
        }
    }
}
