//! The world a disc robot of radius `r` plans in: every obstacle grown by `r` (a Minkowski sum
//! with the disc) and the workspace border grown inwards by `r` (the robot's body stays in the
//! workspace), the grown shapes merged by `i_overlay`'s union.
//!
//! The disc is replaced by a regular polygon. [`Arcs::Outside`] circumscribes the disc (its
//! edges touch the circle), so the grown world contains the exact disc-robot obstacles: a path
//! free in it keeps a clearance of at least `r`. It is rotated so that four of its edges face
//! the axes, so an axis-aligned obstacle edge moves out by exactly `r`, with no new vertices.
//! [`Arcs::Inside`] inscribes the disc (its vertices lie on the circle): the grown world is then
//! contained in the exact one, so its shortest paths are a lower bound of the disc robot's.
//!
//! The sum of a polygon `P` with a convex polygon `Q` is `P` united with `e + Q` for each edge
//! `e` of every ring, and `e + Q` is the convex hull of `Q` placed at the edge's two ends.
//! `i_overlay` works on a 2^30 integer grid over the input's bounding box, so its output may
//! move by about `1e-9 x` the box; [`Arcs::Outside`] adds [`MARGIN`] `x max(W, H)` to `r` to
//! stay conservative.

use i_overlay::core::fill_rule::FillRule;
use i_overlay::core::overlay_rule::OverlayRule;
use i_overlay::float::overlay::{FloatOverlay, OverlayOptions};

use crate::math::Point;
use crate::obstacle::Obstacle;
use crate::world::{World, WorldError};

/// The sides of the regular polygon that stands for the disc in [`World::grown`] (a multiple of
/// 4, so edges face the axes): the grown obstacles reach at most `1 / cos(pi / 32) - 1`, about
/// 0.5 %, of `r` farther than the exact ones.
pub const ARC_SEGMENTS: usize = 32;

/// How far beyond `r`, as a fraction of `max(W, H)`, [`Arcs::Outside`] grows the obstacles, to
/// cover the rounding of `i_overlay`'s integer grid (about `1e-9 x` the input's extent).
pub const MARGIN: f64 = 1e-8;

/// How the disc's arcs are approximated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Arcs {
    /// A regular polygon of `segments` sides (a multiple of 4, at least 4) circumscribing the
    /// disc: the grown world contains the exact one.
    Outside {
        /// The polygon's sides.
        segments: usize,
    },
    /// A regular polygon of `segments` sides (at least 3) inscribed in the disc: the grown world
    /// is contained in the exact one.
    Inside {
        /// The polygon's sides.
        segments: usize,
    },
}

impl World {
    /// The world of a disc robot of radius `r` (finite, at least 0), arcs approximated outwards
    /// with [`ARC_SEGMENTS`] sides: same workspace and cell size, obstacles grown by `r` and the
    /// border by `r` (see the module doc). `r = 0` gives the world back unchanged.
    pub fn grown(&self, r: f64) -> Result<World, WorldError> {
        self.grown_with(
            r,
            Arcs::Outside {
                segments: ARC_SEGMENTS,
            },
        )
    }

    /// [`World::grown`] with the arcs approximated as `arcs` says. `r` must be finite and at
    /// least 0; an error names the grown obstacle the union made invalid (none is expected).
    pub fn grown_with(&self, r: f64, arcs: Arcs) -> Result<World, WorldError> {
        if r == 0.0 {
            return Ok(self.clone());
        }
        let (disc, reach) = match arcs {
            Arcs::Outside { segments } => {
                let reach = outside_offset(r, self.width(), self.height());
                (outside_polygon(reach, segments), reach)
            }
            Arcs::Inside { segments } => (inside_polygon(r, segments), r),
        };
        let mut shapes: Vec<Vec<Vec<[f64; 2]>>> = Vec::new();
        for ob in self.obstacles() {
            shapes.push(
                ob.rings()
                    .map(|ring| ring.iter().map(xy).collect())
                    .collect(),
            );
            for ring in ob.rings() {
                for k in 0..ring.len() {
                    let (a, b) = (ring[k], ring[(k + 1) % ring.len()]);
                    shapes.push(vec![edge_sum(a, b, &disc)]);
                }
            }
        }
        shapes.extend(frame(self.width(), self.height(), reach));
        let merged =
            FloatOverlay::with_subj_custom(&shapes, OverlayOptions::ogc(), Default::default())
                .overlay(OverlayRule::Subject, FillRule::NonZero);
        let obstacles = merged
            .into_iter()
            .enumerate()
            .map(|(index, shape)| to_obstacle(shape).map_err(|e| (index, e)))
            .collect::<Result<Vec<_>, _>>()
            .map_err(|(index, source)| WorldError::Obstacle { index, source })?;
        World::new(self.width(), self.height(), self.cell_size(), obstacles)
    }
}

/// The distance [`World::grown`] moves the edges of a workspace `width x height` out by for a
/// robot of radius `r`: `r` plus the rounding margin ([`MARGIN`]).
fn outside_offset(r: f64, width: f64, height: f64) -> f64 {
    r + MARGIN * width.max(height)
}

/// How far from the original obstacles and border the obstacles of [`World::grown`] (radius `r`,
/// finite and at least 0, on a workspace `width x height`) reach at most: the corner radius of
/// the circumscribing polygon, a hair above. 0 for `r = 0`. A closed box that keeps more than
/// this from every obstacle and from the border meets no grown obstacle.
pub fn grown_reach(r: f64, width: f64, height: f64) -> f64 {
    if r == 0.0 {
        return 0.0;
    }
    let half_step = std::f64::consts::PI / ARC_SEGMENTS as f64;
    outside_offset(r, width, height) / half_step.cos() * (1.0 + 1e-12)
}

fn xy(p: &Point) -> [f64; 2] {
    [p.x, p.y]
}

/// A regular `n`-gon whose edges lie at distance `r` from the origin, an edge facing +x.
fn outside_polygon(r: f64, n: usize) -> Vec<[f64; 2]> {
    assert!(
        n >= 4 && n.is_multiple_of(4),
        "Arcs::Outside needs a multiple of 4 sides, got {n}"
    );
    let step = std::f64::consts::TAU / n as f64;
    let corner = r / (step / 2.0).cos();
    (0..n)
        .map(|j| {
            let t = (j as f64 + 0.5) * step;
            [corner * t.cos(), corner * t.sin()]
        })
        .collect()
}

/// A regular `n`-gon whose vertices lie on the circle of radius `r` about the origin.
fn inside_polygon(r: f64, n: usize) -> Vec<[f64; 2]> {
    assert!(n >= 3, "Arcs::Inside needs at least 3 sides, got {n}");
    let step = std::f64::consts::TAU / n as f64;
    (0..n)
        .map(|j| {
            let t = j as f64 * step;
            [r * t.cos(), r * t.sin()]
        })
        .collect()
}

/// The Minkowski sum of the segment `a b` with the convex polygon `disc`: the convex hull of
/// `disc` placed at `a` and at `b`, counter-clockwise.
fn edge_sum(a: Point, b: Point, disc: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let mut pts: Vec<[f64; 2]> = disc
        .iter()
        .flat_map(|d| [[a.x + d[0], a.y + d[1]], [b.x + d[0], b.y + d[1]]])
        .collect();
    convex_hull(&mut pts)
}

/// The convex hull of `pts`, counter-clockwise, by Andrew's monotone chain.
fn convex_hull(pts: &mut [[f64; 2]]) -> Vec<[f64; 2]> {
    pts.sort_by(|p, q| p[0].total_cmp(&q[0]).then(p[1].total_cmp(&q[1])));
    let cross = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| {
        (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    };
    let mut hull: Vec<[f64; 2]> = Vec::with_capacity(pts.len() + 1);
    for pass in 0..2 {
        let floor = hull.len();
        let push = |p: [f64; 2], hull: &mut Vec<[f64; 2]>| {
            while hull.len() >= floor + 2
                && cross(hull[hull.len() - 2], hull[hull.len() - 1], p) <= 0.0
            {
                hull.pop();
            }
            hull.push(p);
        };
        if pass == 0 {
            pts.iter().for_each(|&p| push(p, &mut hull));
        } else {
            pts.iter().rev().for_each(|&p| push(p, &mut hull));
        }
        hull.pop();
    }
    hull
}

/// Four bands of width `reach` along the inside of the workspace `[0, w] x [0, h]`, reaching
/// `reach` past it: the border as the disc robot's centre sees it.
fn frame(w: f64, h: f64, reach: f64) -> Vec<Vec<Vec<[f64; 2]>>> {
    let e = reach;
    let rect =
        |x0: f64, y0: f64, x1: f64, y1: f64| vec![vec![[x0, y0], [x1, y0], [x1, y1], [x0, y1]]];
    vec![
        rect(-e, -e, w + e, reach),
        rect(-e, h - reach, w + e, h + e),
        rect(-e, -e, reach, h + e),
        rect(w - reach, -e, w + e, h + e),
    ]
}

/// One shape of the union (outer ring first, then holes) as a validated obstacle.
fn to_obstacle(shape: Vec<Vec<[f64; 2]>>) -> Result<Obstacle, crate::PolygonError> {
    let mut rings = shape.into_iter().map(|ring| {
        ring.into_iter()
            .map(|[x, y]| Point::new(x, y))
            .collect::<Vec<_>>()
    });
    let outer = rings.next().unwrap_or_default();
    Obstacle::with_holes(outer, rings.collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Location;

    fn world(obstacles: Vec<Obstacle>) -> World {
        World::new(10.0, 10.0, 0.5, obstacles).unwrap()
    }

    #[test]
    fn a_square_grows_by_r_along_its_sides_and_rounds_its_corners() {
        let w = world(vec![Obstacle::rectangle(4., 4., 6., 6.).unwrap()]);
        let g = w.grown(0.5).unwrap();
        // The square and the frame stay apart: two obstacles.
        assert_eq!(g.obstacles().len(), 2);
        let blocked = |x: f64, y: f64| g.obstacle_containing(Point::new(x, y)).is_some();
        assert!(blocked(3.501, 5.0) && blocked(5.0, 6.499));
        assert!(!blocked(3.49, 5.0) && !blocked(5.0, 6.51));
        // The exact disc sum reaches 0.5 diagonally past the corner; the polygon a bit more.
        let d = 0.5 / 2f64.sqrt();
        assert!(blocked(4.0 - d + 1e-3, 4.0 - d + 1e-3));
        assert!(!blocked(4.0 - d - 0.01, 4.0 - d - 0.01));
        // The border moves in by r.
        assert!(blocked(0.49, 5.0) && blocked(5.0, 9.51));
        assert!(!blocked(0.51, 5.0) && !blocked(5.0, 9.49));
    }

    #[test]
    fn outside_arcs_contain_the_disc_and_inside_arcs_lie_in_it() {
        let w = world(vec![Obstacle::rectangle(4., 4., 6., 6.).unwrap()]);
        let out = w.grown(1.0).unwrap();
        let inside = w.grown_with(1.0, Arcs::Inside { segments: 32 }).unwrap();
        for k in 0..360 {
            let t = (k as f64).to_radians();
            // Just inside and just outside the exact disc about the corner (4, 4), on the side
            // away from the square.
            if t.cos() > 0.0 || t.sin() > 0.0 {
                continue;
            }
            let at = |r: f64| Point::new(4.0 + r * t.cos(), 4.0 + r * t.sin());
            assert!(out.obstacle_containing(at(0.999)).is_some(), "{k}");
            assert!(inside.obstacle_containing(at(1.001)).is_none(), "{k}");
        }
    }

    #[test]
    fn touching_grown_obstacles_merge_and_holes_shrink() {
        let ring = Obstacle::with_holes(
            vec![
                Point::new(2., 2.),
                Point::new(8., 2.),
                Point::new(8., 8.),
                Point::new(2., 8.),
            ],
            vec![vec![
                Point::new(4., 4.),
                Point::new(4., 6.),
                Point::new(6., 6.),
                Point::new(6., 4.),
            ]],
        )
        .unwrap();
        let g = world(vec![ring]).grown(0.25).unwrap();
        let held = g
            .obstacles()
            .iter()
            .find(|o| o.locate(Point::new(3., 3.)) == Location::Inside)
            .unwrap();
        assert_eq!(held.holes().len(), 1);
        assert!(g.is_free(Point::new(5.0, 5.0)));
        assert!(!g.is_free(Point::new(4.2, 5.0)));
        // A radius that closes the hole leaves it blocked.
        let g = world(vec![held.clone()]).grown(1.5).unwrap();
        assert!(!g.is_free(Point::new(5.0, 5.0)));
    }

    #[test]
    fn zero_radius_is_the_world_itself() {
        let w = world(vec![Obstacle::rectangle(4., 4., 6., 6.).unwrap()]);
        assert_eq!(w.grown(0.0).unwrap(), w);
    }
}
