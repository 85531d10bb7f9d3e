//! Placing one obstacle by bounded rejection sampling, and the keep-out constraints (points and
//! segments an obstacle must stay clear of) that the query-first families use.

use crate::math::Point;
use crate::obstacle::Obstacle;
use crate::world::Query;

use super::geom::{
    box_meets_obstacle, near_bbox, obstacle_point_distance, obstacle_segment_distance,
};
use super::queries::endpoint_box;
use super::rng::GenRng;
use super::{Ctx, GenError, GenParams, MAX_ATTEMPTS};

/// Points and segments an obstacle must keep `clearance` from (and must not meet at all, even
/// when `clearance` is 0), and the boxes round the points' grid cells, which it must not touch.
#[derive(Debug, Clone)]
pub(crate) struct Keepout {
    /// Points to stay clear of (query endpoints).
    points: Vec<Point>,
    /// The box round each point's grid cell ([`endpoint_box`]), as `(min, max)` corners.
    cells: Vec<(Point, Point)>,
    /// The generator's parameters (cell size and robot radius) the boxes follow.
    params: GenParams,
    /// Segments to stay clear of (start-goal segments).
    pub(crate) segments: Vec<(Point, Point)>,
    /// The least distance to keep.
    pub(crate) clearance: f64,
}

impl Keepout {
    /// The endpoints of `queries`, placed under `params`, with the boxes round their grid
    /// cells and, when `segments` is true, their segments; obstacles keep the query clearance
    /// ([`GenParams::query_clearance`]).
    pub(crate) fn of_queries(queries: &[Query], params: &GenParams, segments: bool) -> Self {
        let mut keep = Keepout {
            clearance: params.query_clearance(),
            params: params.clone(),
            points: Vec::new(),
            cells: Vec::new(),
            segments: Vec::new(),
        };
        for q in queries {
            keep.add_point(q.start);
            keep.add_point(q.goal);
            if segments {
                keep.segments.push((q.start, q.goal));
            }
        }
        keep
    }

    /// Adds a point (and the box round its grid cell) to stay clear of.
    pub(crate) fn add_point(&mut self, p: Point) {
        self.points.push(p);
        self.cells.push(endpoint_box(p, &self.params));
    }

    /// True when `ob` keeps the clearance from every point and segment.
    pub(crate) fn allows(&self, ob: &Obstacle) -> bool {
        let cl = self.clearance;
        let ok = |d: f64| d > 0.0 && d >= cl;
        self.points
            .iter()
            .all(|&p| !near_bbox(ob, p, cl) || ok(obstacle_point_distance(ob, p)))
            && self
                .cells
                .iter()
                .all(|&(lo, hi)| !box_meets_obstacle(ob, lo, hi))
            && self
                .segments
                .iter()
                .all(|&(a, b)| !boxes_near(ob, a, b, cl) || ok(obstacle_segment_distance(ob, a, b)))
    }
}

/// True when the obstacle's bounding box grown by `margin` meets the segment's bounding box.
fn boxes_near(ob: &Obstacle, a: Point, b: Point, margin: f64) -> bool {
    let (lo, hi) = ob.bbox();
    a.x.max(b.x) >= lo.x - margin
        && a.x.min(b.x) <= hi.x + margin
        && a.y.max(b.y) >= lo.y - margin
        && a.y.min(b.y) <= hi.y + margin
}

/// Draws outlines with `make` until one is a valid obstacle that `accept` takes, at most
/// [`MAX_ATTEMPTS`] times; `make` returns `None` for a draw that does not fit. `what` names the
/// item for the error.
pub(crate) fn place_one(
    ctx: &mut Ctx<'_>,
    what: impl FnOnce() -> String,
    make: impl FnMut(&mut GenRng) -> Option<Vec<Point>>,
    accept: impl Fn(&Obstacle) -> bool,
) -> Result<Obstacle, GenError> {
    place_within(&mut ctx.rng, MAX_ATTEMPTS, make, accept)
        .ok_or_else(|| ctx.placement_error(what()))
}

/// As [`place_one`] with an explicit attempt budget, `None` when it runs out.
pub(crate) fn place_within(
    rng: &mut GenRng,
    attempts: usize,
    mut make: impl FnMut(&mut GenRng) -> Option<Vec<Point>>,
    accept: impl Fn(&Obstacle) -> bool,
) -> Option<Obstacle> {
    for _ in 0..attempts {
        let Some(ring) = make(rng) else {
            continue;
        };
        if let Ok(ob) = Obstacle::new(ring)
            && accept(&ob)
        {
            return Some(ob);
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(ax: f64, ay: f64, bx: f64, by: f64) -> Query {
        Query {
            start: Point::new(ax, ay),
            goal: Point::new(bx, by),
        }
    }

    /// Default parameters with clearance `cl` (cell 1, point robot).
    fn params(cl: f64) -> GenParams {
        let mut p = GenParams::new(crate::generators::Family::Rectangles, 1, 0);
        p.min_clearance = cl;
        p
    }

    #[test]
    fn keepout_rejects_near_points_and_crossed_segments() {
        let k = Keepout::of_queries(&[q(0.5, 5.5, 20.5, 5.5)], &params(1.5), true);
        let far = Obstacle::rectangle(5., 8., 8., 10.).unwrap();
        let near = Obstacle::rectangle(5., 6., 8., 10.).unwrap();
        let across = Obstacle::rectangle(5., 0., 8., 10.).unwrap();
        assert!(k.allows(&far));
        assert!(!k.allows(&near));
        assert!(!k.allows(&across));
        let points_only = Keepout::of_queries(&[q(0.5, 5.5, 20.5, 5.5)], &params(1.5), false);
        assert!(points_only.allows(&across));
        let zero = Keepout::of_queries(&[q(5., 5., 20., 5.)], &params(0.0), false);
        assert!(!zero.allows(&Obstacle::rectangle(5., 0., 8., 10.).unwrap()));
    }

    #[test]
    fn a_disc_robot_keeps_obstacles_farther_from_its_endpoints() {
        let mut p = params(1.5);
        let k = Keepout::of_queries(&[q(20.5, 20.5, 80.5, 80.5)], &p, false);
        // 2.5 from the start: clear for a point robot, not for a robot of radius 2.
        let ob = Obstacle::rectangle(23., 10., 30., 30.).unwrap();
        assert!(k.allows(&ob));
        p.robot_radius = 2.0;
        let k = Keepout::of_queries(&[q(20.5, 20.5, 80.5, 80.5)], &p, false);
        assert_eq!(k.clearance, 3.5);
        assert!(!k.allows(&ob));
    }
}
