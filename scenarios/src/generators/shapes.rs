//! Random obstacle outlines built around the origin; the families move them into place. Sizes
//! are given as a range `[lo, hi]` of the outline's extent (side length, box side or diameter) in
//! world units. Outlines are plain vertex rings; the caller validates them with `Obstacle::new`.

use std::f64::consts::TAU;

use crate::math::Point;

use super::geom::{convex_hull, place_inside};
use super::rng::GenRng;
use super::trig::sin_cos;

/// The outline kinds of the random families.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Kind {
    /// An axis-aligned rectangle.
    Rectangle,
    /// The convex hull of random points in a random box.
    Convex,
    /// A regular polygon of 16 to 32 sides (a "circle").
    Circle,
    /// A star-shaped, usually non-convex polygon.
    Star,
}

/// The three kinds of the Fig. 14 sweep (`mixed` picks among these).
pub(crate) const SWEEP_KINDS: [Kind; 3] = [Kind::Rectangle, Kind::Convex, Kind::Circle];

/// A random outline of `kind` with extent in `[lo, hi]`, centred near the origin.
pub(crate) fn draw(kind: Kind, rng: &mut GenRng, lo: f64, hi: f64) -> Vec<Point> {
    match kind {
        Kind::Rectangle => rectangle(rng, lo, hi),
        Kind::Convex => convex(rng, lo, hi),
        Kind::Circle => circle(rng, lo, hi),
        Kind::Star => star(rng, lo, hi),
    }
}

/// A random outline of `kind` (extent in `[lo, hi]`) moved to a uniform position with its
/// bounding box inside `[margin, width - margin] x [margin, height - margin]`; `None` when it
/// does not fit or the draw is degenerate.
pub(crate) fn draw_inside(
    kind: Kind,
    rng: &mut GenRng,
    (lo, hi): (f64, f64),
    (width, height): (f64, f64),
    margin: f64,
) -> Option<Vec<Point>> {
    let ring = draw(kind, rng, lo, hi);
    if ring.len() < 3 {
        return None;
    }
    place_inside(rng, &ring, width, height, margin)
}

/// An axis-aligned rectangle with both sides uniform in `[lo, hi]`, centred on the origin.
pub(crate) fn rectangle(rng: &mut GenRng, lo: f64, hi: f64) -> Vec<Point> {
    let w = rng.range(lo, hi) / 2.0;
    let h = rng.range(lo, hi) / 2.0;
    vec![
        Point::new(-w, -h),
        Point::new(w, -h),
        Point::new(w, h),
        Point::new(-w, h),
    ]
}

/// The convex hull of 5 to 12 uniform points in a box whose sides are uniform in `[lo, hi]`.
/// The hull may come back degenerate (fewer than 3 vertices) in rare draws; callers retry.
pub(crate) fn convex(rng: &mut GenRng, lo: f64, hi: f64) -> Vec<Point> {
    let w = rng.range(lo, hi) / 2.0;
    let h = rng.range(lo, hi) / 2.0;
    let n = rng.int_in(5, 12);
    let points = (0..n)
        .map(|_| Point::new(rng.range(-w, w), rng.range(-h, h)))
        .collect();
    convex_hull(points)
}

/// A regular polygon of 16 to 32 sides, diameter uniform in `[lo, hi]`, random phase.
pub(crate) fn circle(rng: &mut GenRng, lo: f64, hi: f64) -> Vec<Point> {
    let r = rng.range(lo, hi) / 2.0;
    let sides = rng.int_in(16, 32);
    let phase = rng.range(0.0, TAU / sides as f64);
    (0..sides)
        .map(|k| {
            let (s, c) = sin_cos(phase + TAU * k as f64 / sides as f64);
            Point::new(r * c, r * s)
        })
        .collect()
}

/// A star-shaped polygon: 6 to 12 vertices at sorted random angles (one per equal sector,
/// jittered within 80% of it, so angles strictly increase and the ring is simple) and radii
/// uniform in `[0.3 R, R]`, with the outer diameter `2 R` uniform in `[lo, hi]`.
pub(crate) fn star(rng: &mut GenRng, lo: f64, hi: f64) -> Vec<Point> {
    let big_r = rng.range(lo, hi) / 2.0;
    let n = rng.int_in(6, 12);
    let sector = TAU / n as f64;
    let phase = rng.range(0.0, sector);
    (0..n)
        .map(|k| {
            let angle = phase + sector * (k as f64 + 0.8 * rng.unit());
            let r = rng.range(0.3 * big_r, big_r);
            let (s, c) = sin_cos(angle);
            Point::new(r * c, r * s)
        })
        .collect()
}

/// A U-shaped cup (a trap) centred on the origin with its opening facing `+x`: `width` across
/// the opening, `depth` from the opening to the back wall, walls `thickness` thick
/// (`2 thickness < width`, `thickness < depth`).
pub(crate) fn cup(width: f64, depth: f64, thickness: f64) -> Vec<Point> {
    let (x0, x1) = (-depth / 2.0, depth / 2.0);
    let (y0, y1) = (-width / 2.0, width / 2.0);
    let t = thickness;
    vec![
        Point::new(x0, y0),
        Point::new(x1, y0),
        Point::new(x1, y0 + t),
        Point::new(x0 + t, y0 + t),
        Point::new(x0 + t, y1 - t),
        Point::new(x1, y1 - t),
        Point::new(x1, y1),
        Point::new(x0, y1),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Location;
    use crate::obstacle::{Obstacle, bbox_of};

    #[test]
    fn every_kind_is_a_valid_polygon_of_the_asked_size() {
        let mut rng = GenRng::new(11);
        for kind in [Kind::Rectangle, Kind::Convex, Kind::Circle, Kind::Star] {
            for _ in 0..200 {
                let ring = draw(kind, &mut rng, 4.0, 15.0);
                if ring.len() < 3 {
                    continue;
                }
                let (lo, hi) = bbox_of(&ring);
                assert!(hi.x - lo.x <= 15.0 && hi.y - lo.y <= 15.0, "{kind:?}");
                Obstacle::new(ring).unwrap_or_else(|e| panic!("{kind:?}: {e}"));
            }
        }
    }

    #[test]
    fn circle_has_16_to_32_sides() {
        let mut rng = GenRng::new(12);
        for _ in 0..50 {
            let n = circle(&mut rng, 4.0, 15.0).len();
            assert!((16..=32).contains(&n));
        }
    }

    #[test]
    fn cup_opens_towards_plus_x() {
        let cup = Obstacle::new(cup(10.0, 8.0, 2.0)).unwrap();
        assert!((cup.area() - (80.0 - 6.0 * 6.0)).abs() < 1e-12);
        assert_eq!(cup.locate(Point::new(3.9, 0.0)), Location::Outside);
        assert_eq!(cup.locate(Point::new(-3.5, 0.0)), Location::Inside);
    }
}
