//! The navigation mesh `polyanya` searches: the free space of a world, built part by part with
//! the crate's own [`polyanya::Triangulation`] and joined into one layer.
//!
//! The crate's triangulation takes one outer polygon and a list of holes, and keeps a face when
//! its centre lies inside the outer polygon and outside every hole. Free space is the workspace
//! outside every obstacle plus the free pockets (holes) of obstacles, so one outer polygon is not
//! enough: a ring that encloses free space (a MovingAI map's blocked border, whose hole is the
//! map's free area) must be an outer boundary, not a hole. The mesh therefore has one part per
//! boundary that encloses free space:
//!
//! - the workspace part: outer polygon the workspace rectangle, holes every obstacle's outer
//!   ring (overlapping obstacles, and obstacles past the border, block the union of their
//!   interiors: the crate's constrained triangulation splits crossing edges). It is skipped when
//!   an obstacle's outer ring is the workspace rectangle itself, which leaves it no free face;
//! - one pocket part per hole ring of an obstacle: outer polygon the pocket's ring, holes the
//!   rings of the other obstacles that reach into it: an obstacle's outer ring, or, when that
//!   ring encloses the pocket (the pocket's owner lies in one of that obstacle's own pockets),
//!   that obstacle's other hole rings.
//!
//! The parts' triangulations (`as_layer`, in `f32` as the crate works) are concatenated into one
//! layer, then `merge_polygons` and `bake` as the crate recommends. The parts share no face; a
//! position two parts share (where an obstacle's outer ring touches one of its own holes) stays
//! two vertices, so no path passes through that pinch. One layer keeps the crate's islands
//! detection (an unreachable goal fails fast) and has no limit on the number of parts (the
//! crate numbers layers with a `u8`).
//!
//! Dropped (meshed as solid): a pocket that lies in another obstacle's material rather than in
//! one of its pockets, and the part of a pocket that another obstacle's pocket overlaps. Both
//! need obstacles with holes that overlap other obstacles; traced MovingAI maps (disjoint
//! obstacles) and the generated families (no holes) have none.

use glam::Vec2;
use polyanya::{Layer, Mesh, Triangulation};
use scenarios::math::{Location, locate_in_ring};
use scenarios::obstacle::bbox_of;
use scenarios::{Obstacle, Point, World};

/// An axis-aligned box `(low corner, high corner)`.
type Box2 = (Point, Point);

/// The baked navigation mesh of `world`'s free space, one layer, in `f32`.
pub fn build_mesh(world: &World) -> Mesh {
    let mut layer = Layer::default();
    if !workspace_is_covered(world) {
        let outer = workspace_ring(world);
        let holes: Vec<&[Point]> = world.obstacles().iter().map(Obstacle::outer).collect();
        append(&mut layer, triangulate(&outer, &holes));
    }
    for (owner, ob) in world.obstacles().iter().enumerate() {
        for pocket in ob.holes() {
            if let Some(holes) = pocket_holes(world, owner, pocket) {
                append(&mut layer, triangulate(pocket, &holes));
            }
        }
    }
    let mut mesh = Mesh {
        layers: vec![layer],
        ..Mesh::default()
    };
    mesh.merge_polygons();
    mesh.bake();
    mesh
}

/// The workspace rectangle of `world`, counter-clockwise from the origin.
fn workspace_ring(world: &World) -> [Point; 4] {
    let (w, h) = (world.width(), world.height());
    [
        Point::new(0.0, 0.0),
        Point::new(w, 0.0),
        Point::new(w, h),
        Point::new(0.0, h),
    ]
}

/// True when some obstacle's outer ring is the workspace rectangle: its box is the workspace and
/// its area the workspace's (a ring inside a rectangle with the rectangle's area is the
/// rectangle).
fn workspace_is_covered(world: &World) -> bool {
    let (w, h) = (world.width(), world.height());
    world.obstacles().iter().any(|ob| {
        let (lo, hi) = bbox_of(ob.outer());
        let area = scenarios::math::signed_area2(ob.outer()).abs() / 2.0;
        lo == Point::new(0.0, 0.0) && hi == Point::new(w, h) && area >= w * h
    })
}

/// The hole rings of the pocket part of `pocket`, a hole ring of obstacle `owner`; `None` when
/// the pocket lies in another obstacle's material (dropped).
fn pocket_holes<'w>(world: &'w World, owner: usize, pocket: &[Point]) -> Option<Vec<&'w [Point]>> {
    let pocket_box = bbox_of(pocket);
    let mut holes = Vec::new();
    for (k, ob) in world.obstacles().iter().enumerate() {
        if k == owner || !boxes_overlap(ob.bbox(), pocket_box) {
            continue;
        }
        if !encloses(ob.outer(), pocket, pocket_box) {
            holes.push(ob.outer());
            continue;
        }
        let mut in_a_pocket = false;
        for ring in ob.holes() {
            if encloses(ring, pocket, pocket_box) {
                in_a_pocket = true;
            } else if boxes_overlap(bbox_of(ring), pocket_box) {
                holes.push(ring.as_slice());
            }
        }
        if !in_a_pocket {
            return None;
        }
    }
    Some(holes)
}

/// True when ring `outer` encloses ring `inner` (whose box is `inner_box`): the first vertex of
/// `inner` not on `outer` lies inside it. Exact for rings that do not cross.
fn encloses(outer: &[Point], inner: &[Point], inner_box: Box2) -> bool {
    let (lo, hi) = bbox_of(outer);
    let (ilo, ihi) = inner_box;
    if ilo.x < lo.x || ilo.y < lo.y || ihi.x > hi.x || ihi.y > hi.y {
        return false;
    }
    inner
        .iter()
        .map(|&p| locate_in_ring(p, outer))
        .find(|l| *l != Location::Boundary)
        == Some(Location::Inside)
}

/// True when the closed boxes `a` and `b` meet.
fn boxes_overlap(a: Box2, b: Box2) -> bool {
    a.0.x <= b.1.x && b.0.x <= a.1.x && a.0.y <= b.1.y && b.0.y <= a.1.y
}

/// The crate's triangulation of one part: faces inside `outer` and outside every ring of
/// `holes`, unmerged and unbaked.
fn triangulate(outer: &[Point], holes: &[&[Point]]) -> Layer {
    let outer: Vec<Vec2> = outer.iter().map(|p| to_vec2(*p)).collect();
    let mut triangulation = Triangulation::from_outer_edges(&outer);
    triangulation.add_obstacles(
        holes
            .iter()
            .map(|ring| ring.iter().map(|p| to_vec2(*p)).collect::<Vec<_>>()),
    );
    triangulation.as_layer()
}

/// Appends `part`'s vertices and polygons to `layer`, renumbering their cross references; a part
/// without polygons adds nothing.
fn append(layer: &mut Layer, part: Layer) {
    if part.polygons.is_empty() {
        return;
    }
    let vertex_base = layer.vertices.len() as u32;
    let polygon_base = layer.polygons.len() as u32;
    layer
        .vertices
        .extend(part.vertices.into_iter().map(|mut v| {
            for p in v.polygons.iter_mut().filter(|p| **p != u32::MAX) {
                *p += polygon_base;
            }
            v
        }));
    layer
        .polygons
        .extend(part.polygons.into_iter().map(|mut p| {
            for v in &mut p.vertices {
                *v += vertex_base;
            }
            p
        }));
}

/// `p` rounded to the crate's `f32` point.
pub fn to_vec2(p: Point) -> Vec2 {
    Vec2::new(p.x as f32, p.y as f32)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::peers::polyanya::plan;
    use crate::planner::{Outcome, Planner};
    use crate::visgraph::VisGraph;
    use scenarios::movingai::MovingAiMap;

    fn square(cx: f64, cy: f64, r: f64) -> Vec<Point> {
        vec![
            Point::new(cx - r, cy - r),
            Point::new(cx + r, cy - r),
            Point::new(cx + r, cy + r),
            Point::new(cx - r, cy + r),
        ]
    }

    fn length(outcome: &Outcome) -> Option<f64> {
        match outcome {
            Outcome::Path(p) => Some(p.windows(2).map(|w| (w[1] - w[0]).norm()).sum()),
            _ => None,
        }
    }

    /// Checks that polyanya on `world` agrees with `visgraph` on every query: the same outcome
    /// kind, and lengths within the `f32` rounding.
    fn agrees_with_visgraph(world: &World, queries: &[(Point, Point)]) {
        let mesh = build_mesh(world);
        let mut exact = VisGraph.prepare(world);
        for &(a, b) in queries {
            let got = plan(&mesh, a, b);
            let want = exact.query(a, b).outcome;
            match (length(&got), length(&want)) {
                (Some(g), Some(w)) => assert!((g - w).abs() < 1e-4 * w.max(1.0), "{a:?} {b:?}"),
                (None, None) => assert_eq!(got, Outcome::NoPath, "{a:?} {b:?}"),
                _ => panic!("{a:?} -> {b:?}: polyanya {got:?}, visgraph {want:?}"),
            }
        }
    }

    #[test]
    fn map_border_contour_encloses_the_free_space() {
        let text = "type octile\nheight 6\nwidth 8\nmap\n\
                    @@@@@@@@\n@......@\n@..@@..@\n@..@@..@\n@......@\n@@@@@@@@\n";
        let world = MovingAiMap::parse(text, "t.map").unwrap().to_world();
        let p = Point::new;
        agrees_with_visgraph(
            &world,
            &[
                (p(1.5, 1.5), p(6.5, 4.5)),
                (p(1.5, 3.0), p(6.5, 3.0)),
                (p(3.0, 1.0), p(5.0, 5.0)),
            ],
        );
    }

    #[test]
    fn nested_pockets_are_parts_of_their_own() {
        // A ring wall (pocket 4..16) holding a ring wall (pocket 8..12) holding a block.
        let outer = Obstacle::with_holes(square(10., 10., 8.), vec![square(10., 10., 6.)]);
        let inner = Obstacle::with_holes(square(10., 10., 4.), vec![square(10., 10., 2.)]);
        let block = Obstacle::new(square(10., 10., 0.5));
        let obstacles = vec![outer.unwrap(), inner.unwrap(), block.unwrap()];
        let world = World::new(20., 20., 1., obstacles).unwrap();
        let p = Point::new;
        let (outside, pocket, core) = (p(1., 1.), p(5., 5.), p(8.5, 8.5));
        agrees_with_visgraph(
            &world,
            &[
                (outside, p(19., 19.)),
                (pocket, p(15., 15.)),
                (core, p(11.5, 11.5)),
                (outside, pocket),
                (pocket, core),
            ],
        );
    }

    #[test]
    fn workspace_filled_by_an_obstacle_has_no_mesh_outside_its_pockets() {
        let wall = Obstacle::with_holes(square(5., 5., 5.), vec![square(5., 5., 2.)]).unwrap();
        let world = World::new(10., 10., 1., vec![wall]).unwrap();
        let mesh = build_mesh(&world);
        let (a, b) = (Point::new(4., 4.), Point::new(6., 6.5));
        assert_eq!(plan(&mesh, a, b), Outcome::Path(vec![a, b]));
        let off = plan(&mesh, Point::new(1., 1.), b);
        assert_eq!(off, Outcome::Failed("start_off_mesh"));
    }
}
