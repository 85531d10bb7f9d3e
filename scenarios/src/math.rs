//! Geometry aliases and the few exact predicates every crate shares.

/// A point of the workspace, in world units, y up.
pub type Point = nalgebra::Point2<f64>;
/// A displacement between two points.
pub type Vector = nalgebra::Vector2<f64>;

/// A number for a message: as Rust prints it when its magnitude lies in [1e-6, 1e15] (or it is
/// 0 or not finite), in `e` notation otherwise, so `1e300` does not print as 301 digits.
pub fn short(x: f64) -> String {
    if x.is_finite() && x != 0.0 && !(1e-6..=1e15).contains(&x.abs()) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// Twice the signed area of the triangle `a b c`: positive when `c` lies to the left of the
/// directed line `a -> b` (counter-clockwise turn), negative to the right, zero when collinear.
pub fn orient(a: Point, b: Point, c: Point) -> f64 {
    (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)
}

/// Twice the signed area of a closed ring (shoelace formula); positive for counter-clockwise.
/// The vertices are taken relative to the first one, so a small ring far from the origin
/// keeps its sign (absolute coordinates would cancel: a 1e-6 square at 1e6 came out with
/// either orientation).
pub fn signed_area2(ring: &[Point]) -> f64 {
    let Some(&o) = ring.first() else {
        return 0.0;
    };
    let n = ring.len();
    (1..n.saturating_sub(1))
        .map(|k| {
            let (a, b) = (ring[k] - o, ring[k + 1] - o);
            a.x * b.y - b.x * a.y
        })
        .sum()
}

/// True when `p` lies on the closed segment `a b`: in its box and exactly collinear (the box
/// test first, as it rejects most points for less).
pub fn on_segment(p: Point, a: Point, b: Point) -> bool {
    p.y >= a.y.min(b.y)
        && p.y <= a.y.max(b.y)
        && p.x >= a.x.min(b.x)
        && p.x <= a.x.max(b.x)
        && orient(a, b, p) == 0.0
}

/// True when the closed segments `a b` and `c d` share at least one point.
pub fn segments_intersect(a: Point, b: Point, c: Point, d: Point) -> bool {
    let (d1, d2) = (orient(c, d, a), orient(c, d, b));
    let (d3, d4) = (orient(a, b, c), orient(a, b, d));
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return true;
    }
    on_segment(a, c, d) || on_segment(b, c, d) || on_segment(c, a, b) || on_segment(d, a, b)
}

/// True when the segments `a b` and `c d` cross at a single point interior to both.
pub fn segments_cross_properly(a: Point, b: Point, c: Point, d: Point) -> bool {
    let (d1, d2) = (orient(c, d, a), orient(c, d, b));
    let (d3, d4) = (orient(a, b, c), orient(a, b, d));
    d1 * d2 < 0.0 && d3 * d4 < 0.0
}

/// Where a point lies relative to a closed region.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Location {
    /// Strictly inside.
    Inside,
    /// On the boundary.
    Boundary,
    /// Strictly outside.
    Outside,
}

/// Locates `p` against the closed ring `ring` (either orientation) by ray crossing.
pub fn locate_in_ring(p: Point, ring: &[Point]) -> Location {
    let n = ring.len();
    ray_crossing(p, (0..n).map(|k| (ring[k], ring[(k + 1) % n])))
}

/// Locates `p` by the edges `edges` of a closed ring (any order; those that cannot hold `p`
/// or cross its ray may be left out): on the boundary when it lies on one of them, else inside
/// when the ray from `p` towards `+x` crosses an odd number of them.
fn ray_crossing(p: Point, edges: impl Iterator<Item = (Point, Point)>) -> Location {
    let mut inside = false;
    for (a, b) in edges {
        if on_segment(p, a, b) {
            return Location::Boundary;
        }
        if (a.y > p.y) != (b.y > p.y) {
            let x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
            if x > p.x {
                inside = !inside;
            }
        }
    }
    if inside {
        Location::Inside
    } else {
        Location::Outside
    }
}

/// A ring's edges filed by horizontal bands, to locate many points against it: only the edges
/// whose closed `y` span holds a point's `y` can have it on them or cross its ray, so
/// [`RingLocator::locate`] tries those alone and gives [`locate_in_ring`]'s answer.
pub struct RingLocator<'r> {
    ring: &'r [Point],
    y0: f64,
    band: f64,
    /// Band `b`'s edges (index of the edge's first vertex): `edges[starts[b]..starts[b + 1]]`.
    starts: Vec<usize>,
    edges: Vec<u32>,
}

impl<'r> RingLocator<'r> {
    /// Files the edges of `ring` (at least one vertex, finite coordinates) in about one band
    /// per four edges.
    pub fn new(ring: &'r [Point]) -> Self {
        let n = ring.len();
        let (y0, y1) = ring
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(p.y), hi.max(p.y))
            });
        let bands = (n / 4).max(1);
        let band = ((y1 - y0) / bands as f64).max(f64::MIN_POSITIVE);
        let mut locator = RingLocator {
            ring,
            y0,
            band,
            starts: vec![0; bands + 1],
            edges: Vec::new(),
        };
        let spans: Vec<_> = (0..n)
            .map(|k| {
                let (a, b) = (ring[k], ring[(k + 1) % n]);
                (locator.band_of(a.y.min(b.y)), locator.band_of(a.y.max(b.y)))
            })
            .collect();
        for &(lo, hi) in &spans {
            for count in &mut locator.starts[lo + 1..=hi + 1] {
                *count += 1;
            }
        }
        for b in 0..bands {
            locator.starts[b + 1] += locator.starts[b];
        }
        let mut next = locator.starts.clone();
        locator.edges = vec![0; locator.starts[bands]];
        for (k, &(lo, hi)) in spans.iter().enumerate() {
            for slot in &mut next[lo..=hi] {
                locator.edges[*slot] = k as u32;
                *slot += 1;
            }
        }
        locator
    }

    /// The band holding height `y`, clamped to the bands.
    fn band_of(&self, y: f64) -> usize {
        (((y - self.y0) / self.band).max(0.0) as usize).min(self.starts.len() - 2)
    }

    /// [`locate_in_ring`]`(p, ring)`.
    pub fn locate(&self, p: Point) -> Location {
        let (ring, n) = (self.ring, self.ring.len());
        let b = self.band_of(p.y);
        let edges = self.edges[self.starts[b]..self.starts[b + 1]].iter();
        ray_crossing(
            p,
            edges.map(|&k| (ring[k as usize], ring[(k as usize + 1) % n])),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Seeded star-shaped rings with axis-parallel and slanted edges, points on a lattice that
    /// hits their vertices and edges, and random points: the banded location equals the plain.
    #[test]
    fn ring_locator_equals_locate_in_ring() {
        let mut state = 0x9E37_79B9_7F4A_7C15u64;
        let mut rand = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        for case in 0..40 {
            let n = 3 + case * 5;
            let ring: Vec<Point> = (0..n)
                .map(|k| {
                    let t = std::f64::consts::TAU * k as f64 / n as f64;
                    let r = (2.0 + 8.0 * rand()).round();
                    Point::new((10.0 + r * t.cos()).round(), (10.0 + r * t.sin()).round())
                })
                .collect();
            let locator = RingLocator::new(&ring);
            for i in -2..44 {
                for j in -2..44 {
                    let p = Point::new(i as f64 * 0.5, j as f64 * 0.5);
                    assert_eq!(locator.locate(p), locate_in_ring(p, &ring), "{case} {p}");
                }
            }
            for _ in 0..200 {
                let p = Point::new(24.0 * rand() - 2.0, 24.0 * rand() - 2.0);
                assert_eq!(locator.locate(p), locate_in_ring(p, &ring), "{case} {p}");
            }
        }
    }

    #[test]
    fn orient_signs() {
        let (a, b) = (Point::new(0.0, 0.0), Point::new(1.0, 0.0));
        assert!(orient(a, b, Point::new(0.5, 1.0)) > 0.0);
        assert!(orient(a, b, Point::new(0.5, -1.0)) < 0.0);
        assert_eq!(orient(a, b, Point::new(2.0, 0.0)), 0.0);
    }

    #[test]
    fn touching_segments_intersect_but_do_not_cross() {
        let p = |x, y| Point::new(x, y);
        assert!(segments_intersect(
            p(0., 0.),
            p(1., 0.),
            p(1., 0.),
            p(1., 1.)
        ));
        assert!(!segments_cross_properly(
            p(0., 0.),
            p(1., 0.),
            p(1., 0.),
            p(1., 1.)
        ));
        assert!(segments_cross_properly(
            p(0., 0.),
            p(2., 2.),
            p(0., 2.),
            p(2., 0.)
        ));
        assert!(!segments_intersect(
            p(0., 0.),
            p(1., 0.),
            p(0., 1.),
            p(1., 1.)
        ));
    }

    #[test]
    fn ring_location() {
        let sq = [
            Point::new(0., 0.),
            Point::new(2., 0.),
            Point::new(2., 2.),
            Point::new(0., 2.),
        ];
        assert_eq!(locate_in_ring(Point::new(1., 1.), &sq), Location::Inside);
        assert_eq!(locate_in_ring(Point::new(2., 1.), &sq), Location::Boundary);
        assert_eq!(locate_in_ring(Point::new(0., 0.), &sq), Location::Boundary);
        assert_eq!(locate_in_ring(Point::new(3., 1.), &sq), Location::Outside);
        assert!((signed_area2(&sq) - 8.0).abs() < 1e-12);
        let far = |x: f64, y: f64| Point::new(1e6 + x * 1e-6, 1e6 + y * 1e-6);
        let tiny = [far(0., 1.), far(1., 1.), far(1., 0.), far(0., 0.)];
        assert!(signed_area2(&tiny) < 0.0, "clockwise, far from the origin");
    }
}
