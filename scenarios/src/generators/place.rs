//! Placing one obstacle by bounded rejection sampling, and the keep-out constraints (points and
//! segments an obstacle must stay clear of) that the query-first families use.

use crate::math::Point;
use crate::obstacle::Obstacle;
use crate::world::Query;

use super::geom::{
    box_meets_obstacle, near_bbox, obstacle_point_distance, obstacle_segment_distance,
};
use super::queries::endpoint_cell;
use super::rng::GenRng;
use super::{Ctx, GenError, MAX_ATTEMPTS};

/// Points and segments an obstacle must keep `clearance` from (and must not meet at all, even
/// when `clearance` is 0), and the grid cells of the points, which it must not touch.
#[derive(Debug, Clone, Default)]
pub(crate) struct Keepout {
    /// Points to stay clear of (query endpoints).
    points: Vec<Point>,
    /// The grid cell of each point, as `(min, max)` corners.
    cells: Vec<(Point, Point)>,
    /// The grid cell size.
    cell_size: f64,
    /// Segments to stay clear of (start-goal segments).
    pub(crate) segments: Vec<(Point, Point)>,
    /// The least distance to keep.
    pub(crate) clearance: f64,
}

impl Keepout {
    /// The endpoints of `queries` and their grid cells (size `cell_size`), and their segments
    /// when `segments` is true.
    pub(crate) fn of_queries(
        queries: &[Query],
        clearance: f64,
        cell_size: f64,
        segments: bool,
    ) -> Self {
        let mut keep = Keepout {
            clearance,
            cell_size,
            ..Keepout::default()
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

    /// Adds a point (and its grid cell) to stay clear of.
    pub(crate) fn add_point(&mut self, p: Point) {
        self.points.push(p);
        self.cells.push(endpoint_cell(p, self.cell_size));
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

    #[test]
    fn keepout_rejects_near_points_and_crossed_segments() {
        let k = Keepout::of_queries(&[q(0.5, 5.5, 20.5, 5.5)], 1.5, 1.0, true);
        let far = Obstacle::rectangle(5., 8., 8., 10.).unwrap();
        let near = Obstacle::rectangle(5., 6., 8., 10.).unwrap();
        let across = Obstacle::rectangle(5., 0., 8., 10.).unwrap();
        assert!(k.allows(&far));
        assert!(!k.allows(&near));
        assert!(!k.allows(&across));
        let points_only = Keepout::of_queries(&[q(0.5, 5.5, 20.5, 5.5)], 1.5, 1.0, false);
        assert!(points_only.allows(&across));
        let zero = Keepout::of_queries(&[q(5., 5., 20., 5.)], 0.0, 1.0, false);
        assert!(!zero.allows(&Obstacle::rectangle(5., 0., 8., 10.).unwrap()));
    }
}
