//! Polygon obstacles: a simple outer ring (stored counter-clockwise) and optional simple holes
//! (stored clockwise), validated on construction.

use std::fmt;

use crate::math::{
    Location, Point, RingLocator, locate_in_ring, on_segment, orient, segments_cross_properly,
    segments_intersect, signed_area2,
};

/// Which ring of an obstacle an error or a query refers to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RingId {
    /// The outer boundary.
    Outer,
    /// Hole number `k` (0-based).
    Hole(usize),
}

impl fmt::Display for RingId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RingId::Outer => write!(f, "outer boundary"),
            RingId::Hole(k) => write!(f, "hole {k}"),
        }
    }
}

/// Why a polygon was rejected.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PolygonError {
    /// A coordinate is NaN or infinite.
    #[error("{ring}: vertex {vertex} has a non-finite coordinate ({x}, {y})")]
    NonFinite {
        /// The ring.
        ring: RingId,
        /// The vertex index in the input.
        vertex: usize,
        /// Its x.
        x: f64,
        /// Its y.
        y: f64,
    },
    /// Fewer than three distinct vertices.
    #[error("{ring}: has {count} distinct vertices, at least 3 are needed")]
    TooFewVertices {
        /// The ring.
        ring: RingId,
        /// How many distinct consecutive vertices it has.
        count: usize,
    },
    /// The ring encloses no area.
    #[error("{ring}: encloses zero area")]
    ZeroArea {
        /// The ring.
        ring: RingId,
    },
    /// Two edges of the ring meet away from their shared vertex.
    #[error("{ring}: is self-intersecting (edges {first} and {second} meet)")]
    SelfIntersecting {
        /// The ring.
        ring: RingId,
        /// First edge index (edge k joins vertex k to vertex k+1).
        first: usize,
        /// Second edge index.
        second: usize,
    },
    /// A hole is not inside the outer boundary, or two holes overlap.
    #[error("hole {hole}: {problem}")]
    BadHole {
        /// The hole.
        hole: usize,
        /// What is wrong.
        problem: String,
    },
}

/// A simple polygon obstacle, possibly with holes. The outer ring is counter-clockwise and every
/// hole clockwise, so the obstacle's interior always lies to the left of every ring edge.
#[derive(Debug, Clone, PartialEq)]
pub struct Obstacle {
    outer: Vec<Point>,
    holes: Vec<Vec<Point>>,
}

impl Obstacle {
    /// Validates and normalises a polygon without holes. Consecutive duplicate vertices (and a
    /// closing vertex equal to the first) are dropped; a clockwise ring is reversed.
    pub fn new(outer: Vec<Point>) -> Result<Self, PolygonError> {
        Self::with_holes(outer, Vec::new())
    }

    /// Validates and normalises a polygon with holes. Each ring must be simple; every hole must
    /// lie inside the outer ring and outside every other hole (rings may touch at vertices).
    pub fn with_holes(outer: Vec<Point>, holes: Vec<Vec<Point>>) -> Result<Self, PolygonError> {
        let mut outer = clean_ring(outer, RingId::Outer)?;
        if signed_area2(&outer) < 0.0 {
            outer.reverse();
        }
        let mut cleaned: Vec<Vec<Point>> = Vec::with_capacity(holes.len());
        // Built on the first hole: most obstacles have none.
        let mut locator = None;
        for (k, hole) in holes.into_iter().enumerate() {
            let mut hole = clean_ring(hole, RingId::Hole(k))?;
            if signed_area2(&hole) > 0.0 {
                hole.reverse();
            }
            let locator = locator.get_or_insert_with(|| RingLocator::new(&outer));
            check_hole(locator, &outer, &hole, k)?;
            for (m, other) in cleaned.iter().enumerate() {
                check_disjoint_holes(other, &hole, m, k)?;
            }
            cleaned.push(hole);
        }
        Ok(Obstacle {
            outer,
            holes: cleaned,
        })
    }

    /// Builds an obstacle without validation, for rings that are correct by construction
    /// (contour tracing). Contract: every ring is simple with at least three distinct vertices,
    /// `outer` is counter-clockwise, every hole clockwise, inside `outer` and outside every other
    /// hole (rings may touch at single vertices). Callers prove it with `with_holes` in tests.
    pub(crate) fn from_rings_unchecked(outer: Vec<Point>, holes: Vec<Vec<Point>>) -> Self {
        Obstacle { outer, holes }
    }

    /// An axis-aligned rectangle `[x0, x1] x [y0, y1]`.
    pub fn rectangle(x0: f64, y0: f64, x1: f64, y1: f64) -> Result<Self, PolygonError> {
        Self::new(vec![
            Point::new(x0, y0),
            Point::new(x1, y0),
            Point::new(x1, y1),
            Point::new(x0, y1),
        ])
    }

    /// The outer ring, counter-clockwise.
    pub fn outer(&self) -> &[Point] {
        &self.outer
    }

    /// The holes, each clockwise.
    pub fn holes(&self) -> &[Vec<Point>] {
        &self.holes
    }

    /// Every ring: the outer one first, then the holes.
    pub fn rings(&self) -> impl Iterator<Item = &[Point]> {
        std::iter::once(self.outer.as_slice()).chain(self.holes.iter().map(Vec::as_slice))
    }

    /// Every edge `(a, b)` of every ring, with the interior to the left of `a -> b`.
    pub fn edges(&self) -> impl Iterator<Item = (Point, Point)> + '_ {
        self.rings()
            .flat_map(|r| (0..r.len()).map(move |k| (r[k], r[(k + 1) % r.len()])))
    }

    /// The area enclosed (outer minus holes).
    pub fn area(&self) -> f64 {
        self.rings().map(signed_area2).sum::<f64>() / 2.0
    }

    /// The bounding box as `(min, max)`.
    pub fn bbox(&self) -> (Point, Point) {
        bbox_of(&self.outer)
    }

    /// Where `p` lies relative to the closed obstacle.
    pub fn locate(&self, p: Point) -> Location {
        match locate_in_ring(p, &self.outer) {
            Location::Inside => {}
            other => return other,
        }
        for hole in &self.holes {
            match locate_in_ring(p, hole) {
                Location::Outside => {}
                Location::Inside => return Location::Outside,
                Location::Boundary => return Location::Boundary,
            }
        }
        Location::Inside
    }
}

/// The bounding box `(min, max)` of a non-empty point list.
pub fn bbox_of(points: &[Point]) -> (Point, Point) {
    let mut lo = Point::new(f64::INFINITY, f64::INFINITY);
    let mut hi = Point::new(f64::NEG_INFINITY, f64::NEG_INFINITY);
    for p in points {
        lo.x = lo.x.min(p.x);
        lo.y = lo.y.min(p.y);
        hi.x = hi.x.max(p.x);
        hi.y = hi.y.max(p.y);
    }
    (lo, hi)
}

fn clean_ring(ring: Vec<Point>, id: RingId) -> Result<Vec<Point>, PolygonError> {
    for (vertex, p) in ring.iter().enumerate() {
        if !p.x.is_finite() || !p.y.is_finite() {
            return Err(PolygonError::NonFinite {
                ring: id,
                vertex,
                x: p.x,
                y: p.y,
            });
        }
    }
    let mut out: Vec<Point> = Vec::with_capacity(ring.len());
    for p in ring {
        if out.last() != Some(&p) {
            out.push(p);
        }
    }
    while out.len() > 1 && out.first() == out.last() {
        out.pop();
    }
    if out.len() < 3 {
        return Err(PolygonError::TooFewVertices {
            ring: id,
            count: out.len(),
        });
    }
    let (lo, hi) = bbox_of(&out);
    let scale = (hi.x - lo.x).max(hi.y - lo.y);
    if scale == 0.0 {
        return Err(PolygonError::ZeroArea { ring: id });
    }
    check_simple(&out, id)?;
    // Judged on the ring shrunk to a unit box: the area of a ring with coordinates beyond
    // about 1e154 overflows to infinity, which compared with an infinite `scale * scale` made
    // every such ring "flat".
    let unit: Vec<Point> = out.iter().map(|&p| Point::from((p - lo) / scale)).collect();
    if signed_area2(&unit).abs() <= 1e-12 {
        return Err(PolygonError::ZeroArea { ring: id });
    }
    Ok(out)
}

/// Rejects rings whose edges meet anywhere but at the vertex two neighbouring edges share.
/// Candidate pairs are culled with a sort on the edges' lower x, so traced outlines with
/// thousands of vertices stay fast.
fn check_simple(ring: &[Point], id: RingId) -> Result<(), PolygonError> {
    let n = ring.len();
    let edge = |k: usize| (ring[k], ring[(k + 1) % n]);
    let mut order: Vec<usize> = (0..n).collect();
    let lo_x = |k: usize| edge(k).0.x.min(edge(k).1.x);
    order.sort_by(|&a, &b| lo_x(a).total_cmp(&lo_x(b)));
    for (pos, &e) in order.iter().enumerate() {
        let (a, b) = edge(e);
        let hi_x = a.x.max(b.x);
        for &f in &order[pos + 1..] {
            if lo_x(f) > hi_x {
                break;
            }
            let (c, d) = edge(f);
            let adjacent = (e + 1) % n == f || (f + 1) % n == e;
            let bad = if adjacent {
                overlapping_neighbours(ring, e, f)
            } else {
                segments_intersect(a, b, c, d)
            };
            if bad {
                return Err(PolygonError::SelfIntersecting {
                    ring: id,
                    first: e.min(f),
                    second: e.max(f),
                });
            }
        }
    }
    Ok(())
}

/// Two edges sharing a vertex overlap when they fold back onto each other (a spike).
fn overlapping_neighbours(ring: &[Point], e: usize, f: usize) -> bool {
    let n = ring.len();
    if n == 3 {
        return false;
    }
    let (first, second) = if (e + 1) % n == f { (e, f) } else { (f, e) };
    let a = ring[first];
    let shared = ring[(first + 1) % n];
    let c = ring[(second + 1) % n];
    orient(a, shared, c) == 0.0 && (c - shared).dot(&(a - shared)) > 0.0
}

/// `Err` unless `hole` lies inside `outer` (located through `locator`, built on `outer`),
/// touching it at most at single vertices.
fn check_hole(
    locator: &RingLocator,
    outer: &[Point],
    hole: &[Point],
    k: usize,
) -> Result<(), PolygonError> {
    if hole.iter().any(|&p| locator.locate(p) == Location::Outside) {
        return Err(PolygonError::BadHole {
            hole: k,
            problem: "has a vertex outside the outer boundary".into(),
        });
    }
    if rings_cross(outer, hole) || locator.locate(centroid_probe(hole)) != Location::Inside {
        return Err(PolygonError::BadHole {
            hole: k,
            problem: "crosses the outer boundary".into(),
        });
    }
    Ok(())
}

fn check_disjoint_holes(a: &[Point], b: &[Point], m: usize, k: usize) -> Result<(), PolygonError> {
    let inside = |p: Point, r: &[Point]| locate_in_ring(p, r) == Location::Inside;
    if rings_cross(a, b) || b.iter().any(|&p| inside(p, a)) || a.iter().any(|&p| inside(p, b)) {
        return Err(PolygonError::BadHole {
            hole: k,
            problem: format!("overlaps hole {m}"),
        });
    }
    Ok(())
}

/// True when an edge of ring `a` crosses an edge of ring `b` properly or overlaps it along a
/// piece. Either needs the two edges to meet, so only the edges of each ring whose boxes meet
/// the other ring's box are tried.
fn rings_cross(a: &[Point], b: &[Point]) -> bool {
    let edges = |r: &[Point], (lo, hi): (Point, Point)| {
        (0..r.len())
            .map(|k| (r[k], r[(k + 1) % r.len()]))
            .filter(|&(p, q)| {
                p.x.max(q.x) >= lo.x
                    && p.x.min(q.x) <= hi.x
                    && p.y.max(q.y) >= lo.y
                    && p.y.min(q.y) <= hi.y
            })
            .collect::<Vec<_>>()
    };
    let (ea, eb) = (edges(a, bbox_of(b)), edges(b, bbox_of(a)));
    ea.iter().any(|&(p, q)| {
        eb.iter().any(|&(r, s)| {
            segments_cross_properly(p, q, r, s)
                || (on_segment(r, p, q) && on_segment(s, p, q))
                || (on_segment(p, r, s) && on_segment(q, r, s))
        })
    })
}

/// A point strictly inside a simple ring: the midpoint of the first edge nudged inwards, falling
/// back to the vertex average.
fn centroid_probe(ring: &[Point]) -> Point {
    let n = ring.len() as f64;
    let sum = ring
        .iter()
        .fold(nalgebra::Vector2::zeros(), |acc, p| acc + p.coords);
    let avg = Point::from(sum / n);
    for k in 0..ring.len() {
        let (a, b) = (ring[k], ring[(k + 1) % ring.len()]);
        let mid = nalgebra::center(&a, &b);
        let d = b - a;
        let normal = nalgebra::Vector2::new(-d.y, d.x) * 1e-6;
        for probe in [mid + normal, mid - normal] {
            if locate_in_ring(probe, ring) == Location::Inside {
                return probe;
            }
        }
    }
    avg
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pts(v: &[(f64, f64)]) -> Vec<Point> {
        v.iter().map(|&(x, y)| Point::new(x, y)).collect()
    }

    #[test]
    fn clockwise_input_is_normalised() {
        let ob = Obstacle::new(pts(&[(0., 0.), (0., 1.), (1., 1.), (1., 0.)])).unwrap();
        assert!(signed_area2(ob.outer()) > 0.0);
        assert!((ob.area() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn closing_vertex_and_duplicates_are_dropped() {
        let ob = Obstacle::new(pts(&[(0., 0.), (1., 0.), (1., 0.), (1., 1.), (0., 0.)])).unwrap();
        assert_eq!(ob.outer().len(), 3);
    }

    #[test]
    fn bow_tie_is_rejected() {
        let err = Obstacle::new(pts(&[(0., 0.), (1., 1.), (1., 0.), (0., 1.)])).unwrap_err();
        assert!(
            matches!(err, PolygonError::SelfIntersecting { .. }),
            "{err}"
        );
    }

    #[test]
    fn flat_ring_is_rejected() {
        let err = Obstacle::new(pts(&[(0., 0.), (1., 0.), (3., 0.)])).unwrap_err();
        assert!(
            matches!(
                err,
                PolygonError::SelfIntersecting { .. } | PolygonError::ZeroArea { .. }
            ),
            "{err}"
        );
        let err = Obstacle::new(pts(&[(0., 0.), (1., 1e-14), (2., 0.)])).unwrap_err();
        assert_eq!(
            err,
            PolygonError::ZeroArea {
                ring: RingId::Outer
            }
        );
    }

    #[test]
    fn huge_rings_have_area() {
        for side in [1e150, 1e160, 1e200] {
            let ob = Obstacle::rectangle(0., 0., side, side);
            assert!(ob.is_ok(), "{side}: {ob:?}");
        }
        let err = Obstacle::new(pts(&[(0., 0.), (1e160, 1e140), (2e160, 0.)])).unwrap_err();
        assert_eq!(
            err,
            PolygonError::ZeroArea {
                ring: RingId::Outer
            }
        );
    }

    #[test]
    fn spike_is_rejected() {
        let err = Obstacle::new(pts(&[(0., 0.), (2., 0.), (1., 0.), (1., 1.)])).unwrap_err();
        assert!(
            matches!(err, PolygonError::SelfIntersecting { .. }),
            "{err}"
        );
    }

    #[test]
    fn collinear_vertices_are_kept() {
        let ob = Obstacle::new(pts(&[(0., 0.), (1., 0.), (2., 0.), (2., 2.), (0., 2.)])).unwrap();
        assert_eq!(ob.outer().len(), 5);
    }

    #[test]
    fn hole_makes_interior_free() {
        let ob = Obstacle::with_holes(
            pts(&[(0., 0.), (4., 0.), (4., 4.), (0., 4.)]),
            vec![pts(&[(1., 1.), (3., 1.), (3., 3.), (1., 3.)])],
        )
        .unwrap();
        assert!(signed_area2(&ob.holes()[0]) < 0.0);
        assert_eq!(ob.locate(Point::new(2., 2.)), Location::Outside);
        assert_eq!(ob.locate(Point::new(0.5, 2.)), Location::Inside);
        assert_eq!(ob.locate(Point::new(1., 2.)), Location::Boundary);
        assert!((ob.area() - 12.0).abs() < 1e-12);
    }

    #[test]
    fn hole_outside_is_rejected() {
        let err = Obstacle::with_holes(
            pts(&[(0., 0.), (4., 0.), (4., 4.), (0., 4.)]),
            vec![pts(&[(3., 3.), (5., 3.), (5., 5.), (3., 5.)])],
        )
        .unwrap_err();
        assert!(
            matches!(err, PolygonError::BadHole { hole: 0, .. }),
            "{err}"
        );
    }
}
