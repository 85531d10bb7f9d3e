//! Small geometry helpers the generators share: distances between points, segments and
//! obstacles, a convex hull, and moving rings around. Only IEEE-exact operations and `sqrt` are
//! used, so results are bit-identical across machines.

use crate::math::{Location, Point, orient, segments_intersect};
use crate::obstacle::{Obstacle, bbox_of};

use super::rng::GenRng;

/// The length of the vector `(x, y)` (plain `sqrt`, not libm's `hypot`, for portability).
pub(crate) fn norm(x: f64, y: f64) -> f64 {
    (x * x + y * y).sqrt()
}

/// Euclidean distance between two points.
pub(crate) fn dist(a: Point, b: Point) -> f64 {
    norm(a.x - b.x, a.y - b.y)
}

/// Distance from `p` to the closed segment `a b`.
pub(crate) fn point_segment_distance(p: Point, a: Point, b: Point) -> f64 {
    let (abx, aby) = (b.x - a.x, b.y - a.y);
    let len2 = abx * abx + aby * aby;
    if len2 == 0.0 {
        return dist(p, a);
    }
    let t = (((p.x - a.x) * abx + (p.y - a.y) * aby) / len2).clamp(0.0, 1.0);
    dist(p, Point::new(a.x + abx * t, a.y + aby * t))
}

/// Distance between the closed segments `a b` and `c d` (0 when they meet).
pub(crate) fn segment_segment_distance(a: Point, b: Point, c: Point, d: Point) -> f64 {
    if segments_intersect(a, b, c, d) {
        return 0.0;
    }
    point_segment_distance(a, c, d)
        .min(point_segment_distance(b, c, d))
        .min(point_segment_distance(c, a, b))
        .min(point_segment_distance(d, a, b))
}

/// How far `p` is from the closed obstacle: 0 when inside it or on its boundary.
pub(crate) fn obstacle_point_distance(ob: &Obstacle, p: Point) -> f64 {
    if ob.locate(p) != Location::Outside {
        return 0.0;
    }
    ob.edges()
        .map(|(a, b)| point_segment_distance(p, a, b))
        .fold(f64::INFINITY, f64::min)
}

/// How far the closed segment `a b` is from the closed obstacle: 0 when they meet.
pub(crate) fn obstacle_segment_distance(ob: &Obstacle, a: Point, b: Point) -> f64 {
    if ob.locate(a) != Location::Outside {
        return 0.0;
    }
    ob.edges()
        .map(|(c, d)| segment_segment_distance(a, b, c, d))
        .fold(f64::INFINITY, f64::min)
}

/// True when the obstacle's bounding box, grown by `margin`, contains `p` (a cheap pre-filter).
pub(crate) fn near_bbox(ob: &Obstacle, p: Point, margin: f64) -> bool {
    let (lo, hi) = ob.bbox();
    p.x >= lo.x - margin && p.x <= hi.x + margin && p.y >= lo.y - margin && p.y <= hi.y + margin
}

/// True when the closed axis-aligned square (or box) `[lo, hi]` shares a point with the closed
/// obstacle: a vertex in the box, an edge meeting a box side, or the box centre inside.
pub(crate) fn box_meets_obstacle(ob: &Obstacle, lo: Point, hi: Point) -> bool {
    let (olo, ohi) = ob.bbox();
    if olo.x > hi.x || ohi.x < lo.x || olo.y > hi.y || ohi.y < lo.y {
        return false;
    }
    let corners = [lo, Point::new(hi.x, lo.y), hi, Point::new(lo.x, hi.y)];
    let in_box = |p: &Point| p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y;
    let centre = Point::new((lo.x + hi.x) / 2.0, (lo.y + hi.y) / 2.0);
    ob.rings().flatten().any(in_box)
        || ob.edges().any(|(a, b)| {
            (0..4).any(|k| segments_intersect(a, b, corners[k], corners[(k + 1) % 4]))
        })
        || ob.locate(centre) != Location::Outside
}

/// The convex hull of `points`, counter-clockwise, collinear points dropped (Andrew's monotone
/// chain). Fewer than three points come back when the input is degenerate.
pub(crate) fn convex_hull(mut points: Vec<Point>) -> Vec<Point> {
    points.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    points.dedup();
    if points.len() < 3 {
        return points;
    }
    let mut lower = Vec::with_capacity(points.len());
    for &p in &points {
        push_hull(&mut lower, p);
    }
    let mut upper = Vec::with_capacity(points.len());
    for &p in points.iter().rev() {
        push_hull(&mut upper, p);
    }
    lower.pop();
    upper.pop();
    lower.extend(upper);
    lower
}

/// Appends `p` to a monotone-chain half hull, dropping points that no longer turn left.
fn push_hull(chain: &mut Vec<Point>, p: Point) {
    while chain.len() >= 2 && orient(chain[chain.len() - 2], chain[chain.len() - 1], p) <= 0.0 {
        chain.pop();
    }
    chain.push(p);
}

/// True when every turn of the ring goes the same way (a convex polygon).
pub(crate) fn is_convex(ring: &[Point]) -> bool {
    let n = ring.len();
    let turns: Vec<f64> = (0..n)
        .map(|k| orient(ring[k], ring[(k + 1) % n], ring[(k + 2) % n]))
        .collect();
    turns.iter().all(|&t| t >= 0.0) || turns.iter().all(|&t| t <= 0.0)
}

/// The ring moved by `(dx, dy)`.
pub(crate) fn translate(ring: &[Point], dx: f64, dy: f64) -> Vec<Point> {
    ring.iter()
        .map(|p| Point::new(p.x + dx, p.y + dy))
        .collect()
}

/// The ring rotated about the origin by the angle whose cosine and sine are `(c, s)`.
pub(crate) fn rotate(ring: &[Point], c: f64, s: f64) -> Vec<Point> {
    ring.iter()
        .map(|p| Point::new(c * p.x - s * p.y, s * p.x + c * p.y))
        .collect()
}

/// The ring moved to a uniformly random position with its bounding box inside
/// `[margin, width - margin] x [margin, height - margin]`; `None` when it does not fit.
pub(crate) fn place_inside(
    rng: &mut GenRng,
    ring: &[Point],
    width: f64,
    height: f64,
    margin: f64,
) -> Option<Vec<Point>> {
    let (lo, hi) = bbox_of(ring);
    let room_x = width - 2.0 * margin - (hi.x - lo.x);
    let room_y = height - 2.0 * margin - (hi.y - lo.y);
    if room_x < 0.0 || room_y < 0.0 {
        return None;
    }
    let x = margin + rng.range(0.0, room_x);
    let y = margin + rng.range(0.0, room_y);
    Some(translate(ring, x - lo.x, y - lo.y))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y)
    }

    #[test]
    fn distances() {
        assert_eq!(point_segment_distance(p(1., 1.), p(0., 0.), p(2., 0.)), 1.0);
        assert_eq!(point_segment_distance(p(5., 0.), p(0., 0.), p(2., 0.)), 3.0);
        assert_eq!(
            segment_segment_distance(p(0., 0.), p(2., 2.), p(0., 2.), p(2., 0.)),
            0.0
        );
        assert_eq!(
            segment_segment_distance(p(0., 0.), p(1., 0.), p(0., 2.), p(1., 2.)),
            2.0
        );
        let sq = Obstacle::rectangle(0., 0., 2., 2.).unwrap();
        assert_eq!(obstacle_point_distance(&sq, p(1., 1.)), 0.0);
        assert_eq!(obstacle_point_distance(&sq, p(4., 1.)), 2.0);
        assert_eq!(obstacle_segment_distance(&sq, p(3., -5.), p(3., 5.)), 1.0);
        assert_eq!(obstacle_segment_distance(&sq, p(-1., 1.), p(3., 1.)), 0.0);
    }

    #[test]
    fn box_contact() {
        let sq = Obstacle::rectangle(0., 0., 2., 2.).unwrap();
        assert!(box_meets_obstacle(&sq, p(2., 0.5), p(3., 1.5)));
        assert!(box_meets_obstacle(&sq, p(0.5, 0.5), p(1., 1.)));
        assert!(box_meets_obstacle(&sq, p(-1., -1.), p(3., 3.)));
        assert!(!box_meets_obstacle(&sq, p(2.1, 0.), p(3., 1.)));
    }

    #[test]
    fn hull_of_square_with_inner_points() {
        let pts = vec![
            p(0., 0.),
            p(1., 1.),
            p(2., 0.),
            p(2., 2.),
            p(0., 2.),
            p(1., 0.),
        ];
        let hull = convex_hull(pts);
        assert_eq!(hull, vec![p(0., 0.), p(2., 0.), p(2., 2.), p(0., 2.)]);
        assert!(is_convex(&hull));
        assert!(convex_hull(vec![p(0., 0.), p(1., 1.), p(2., 2.)]).len() < 3);
    }

    #[test]
    fn concave_ring_is_not_convex() {
        assert!(!is_convex(&[
            p(0., 0.),
            p(2., 0.),
            p(1., 0.5),
            p(2., 2.),
            p(0., 2.)
        ]));
    }

    #[test]
    fn place_inside_keeps_the_box_inside() {
        let mut rng = GenRng::new(5);
        let ring = vec![p(-1., -1.), p(1., -1.), p(1., 1.)];
        for _ in 0..100 {
            let moved = place_inside(&mut rng, &ring, 10., 5., 1.).unwrap();
            let (lo, hi) = bbox_of(&moved);
            assert!(lo.x >= 1. && lo.y >= 1. && hi.x <= 9. && hi.y <= 4.);
        }
        assert!(place_inside(&mut rng, &ring, 2., 2., 0.5).is_none());
    }
}
