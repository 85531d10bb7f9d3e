//! The free-space triangulation that the triangular-expansion build of `visgraph`
//! ([`crate::visgraph::tea`]) walks: a constrained triangulation ([`crate::visgraph::cdt`],
//! exact orientation signs) of every obstacle vertex plus the four workspace corners, with every
//! obstacle edge a constraint, in flat arrays.
//!
//! Each triangle is free (outside every obstacle) or material; a triangle edge is *passable*
//! when it is no constraint and both its triangles are free, so a segment of free space crosses
//! only passable edges. Triangles joined by non-constraint edges form components that are
//! wholly free or wholly material (no constraint runs through them). A component is material
//! when one of its triangles lies left of an obstacle edge (inside that obstacle); any other
//! is decided by one point-in-obstacle test.
//!
//! The mesh is only built when every obstacle vertex lies in the closed workspace (so the
//! triangulation's hull is the workspace rectangle). [`Mesh::new`] describes the world exactly
//! and refuses one where two obstacle edges cross properly (decided exactly, before
//! triangulating). [`Mesh::cutting_crossings`] cuts both edges at each proper crossing, a new
//! vertex (a reflex corner of the material; the parts of edges inside other obstacles become
//! constraints between material triangles): at the exact point when a pair of `f64`
//! coordinates is one (always so for axis-parallel edges, as on warehouse-like maps), else at
//! the rounded point, which moves the material boundary by up to a bounded slack
//! ([`crate::visgraph::mesh_input`]). It refuses a world where another vertex lies so near a
//! rounded point that the slack, seen from that vertex, is not far below the expansion's
//! angular margin, where a vertex coincides with one, or where a vertex lies within twice the
//! slack of an edge cut there: otherwise every sight line the rounding could misjudge passes
//! within the margin of a cone boundary, and the expansion checks it exactly
//! ([`crate::visgraph::tea`]).
//! Edges that touch, run along each other or pass through another vertex are split at the
//! shared points; the mesh then says [`Mesh::split`], as it does when crossings were cut.
//! Nested obstacles are fine. Otherwise both return `None` and `visgraph` builds its graph
//! pairwise.

use scenarios::{Point, World};

use crate::visgraph::cdt::{Cdt, OUT};
use crate::visgraph::mesh_input::{MeshInput, RingCorner, index_of};

/// "No triangle": the outside of the workspace, or an edge that is not passable.
pub const NONE: u32 = u32::MAX;

/// One triangle as the expansion reads it.
#[derive(Debug, Clone, Copy)]
#[repr(align(64))]
pub struct Cell {
    /// `corners[k]`: the position of vertex `k`.
    pub corners: [Point; 3],
    /// `links[k]`: `4 * across[k] + back[k]` for a passable edge `k`, else [`NONE`].
    pub links: [u32; 3],
}

/// The triangulated free space of one world.
#[derive(Debug, Clone)]
pub struct Mesh {
    /// Vertex positions: the distinct vertices sorted by `(x, y)`.
    pub points: Vec<Point>,
    /// The obstacle rings through each vertex.
    pub corners_of: Vec<RingCorner>,
    /// True when some obstacle edge passes through another vertex or crosses another edge (the
    /// triangulation split it there).
    pub split: bool,
    /// Triangle `t`'s vertices, counter-clockwise.
    pub tris: Vec<[u32; 3]>,
    /// `across[t][k]`: the triangle across edge `k` (from vertex `k` to `k + 1`) when that
    /// edge is passable, else [`NONE`].
    pub across: Vec<[u32; 3]>,
    /// `nbr[t][k]`: the triangle across edge `k` whatever the edge (`0`, the outer face, on
    /// the workspace border).
    pub nbr: Vec<[u32; 3]>,
    /// `back[t][k]`: the index of the same edge in the triangle `nbr[t][k]`.
    pub back: Vec<[u8; 3]>,
    /// Whether triangle `t` is free space.
    pub free: Vec<bool>,
    /// What the expansion reads of each triangle, in one cache line.
    pub cells: Vec<Cell>,
    /// The free triangles at vertex `v` with `v`'s local index in each: compressed rows.
    star_offsets: Vec<u32>,
    star_items: Vec<(u32, u8)>,
}

impl Mesh {
    /// Triangulates `world`'s free space, or `None` when the triangulation would not describe
    /// it exactly (an obstacle vertex outside the workspace, crossing or overlapping obstacle
    /// edges, coordinates the triangulation rejects).
    pub fn new(world: &World) -> Option<Mesh> {
        Self::build(world, false)
    }

    /// [`Mesh::new`], but edges that cross properly are cut at their crossing point, exact or
    /// rounded (`None` when another vertex lies near a rounded one, see the module doc).
    pub fn cutting_crossings(world: &World) -> Option<Mesh> {
        Self::build(world, true)
    }

    fn build(world: &World, cut: bool) -> Option<Mesh> {
        let input = MeshInput::new(world, cut)?;
        let (w, h) = (world.width(), world.height());
        let corner = |x: f64, y: f64| index_of(&input.points, Point::new(x, y));
        let corners = [
            corner(0.0, 0.0)?,
            corner(w, 0.0)?,
            corner(w, h)?,
            corner(0.0, h)?,
        ];
        let cdt = Cdt::new(&input.points, corners, &input.constraints)?;
        let (mut mesh, evidence) = Self::copy(&cdt, input);
        mesh.classify(world, &evidence);
        mesh.index_stars();
        Some(mesh)
    }

    /// Flat copies of the triangles (shifted by one: triangle `0` stands for the outside) and
    /// their neighbours (any non-constraint edge, for now), and for each triangle whether one
    /// of its constraint edges is an obstacle edge running counter-clockwise round it (the
    /// triangle is then inside that obstacle).
    fn copy(cdt: &Cdt, input: MeshInput) -> (Mesh, Vec<bool>) {
        let faces = cdt.tris.len() + 1;
        let mut tris = vec![[0u32; 3]; faces];
        let mut across = vec![[NONE; 3]; faces];
        let mut nbr = vec![[0u32; 3]; faces];
        let mut evidence = vec![false; faces];
        for (c, tri) in cdt.tris.iter().enumerate() {
            let t = c + 1;
            tris[t] = *tri;
            for k in 0..3 {
                let (from, to) = (tri[k], tri[(k + 1) % 3]);
                let other = cdt.nbr[c][k];
                nbr[t][k] = if other == OUT { 0 } else { other + 1 };
                if cdt.fixed[c][k] {
                    evidence[t] |= input.is_obstacle_edge(from, to);
                } else if other != OUT {
                    across[t][k] = other + 1;
                }
            }
        }
        let mut back = vec![[0u8; 3]; faces];
        for t in 1..faces {
            for k in 0..3 {
                let u = nbr[t][k];
                if u != 0 {
                    let (a, b) = (tris[t][k], tris[t][(k + 1) % 3]);
                    // The edge runs `b -> a` in `u`, from `b`'s place there (`b` is in `u`
                    // once); found without a branch per place.
                    let n = tris[u as usize];
                    let m = u8::from(n[1] == b) + 2 * u8::from(n[2] == b);
                    debug_assert!(n[m as usize] == b && n[(m as usize + 1) % 3] == a);
                    back[t][k] = m;
                }
            }
        }
        let mesh = Mesh {
            points: input.points,
            corners_of: input.corners,
            split: cdt.split || input.split,
            tris,
            across,
            nbr,
            back,
            free: vec![false; faces],
            cells: Vec::new(),
            star_offsets: Vec::new(),
            star_items: Vec::new(),
        };
        (mesh, evidence)
    }

    /// Marks each component of triangles (joined across non-constraint edges) free or material:
    /// material when one of its triangles lies left of an obstacle edge (inside that obstacle),
    /// else as the centroid of its largest triangle is; then cuts the edges out of material
    /// triangles.
    fn classify(&mut self, world: &World, evidence: &[bool]) {
        let faces = self.tris.len();
        let mut seen = vec![false; faces];
        seen[0] = true; // the outer face
        let mut stack = Vec::new();
        let mut component = Vec::new();
        for root in 1..faces {
            if seen[root] {
                continue;
            }
            seen[root] = true;
            stack.push(root);
            component.clear();
            let mut inside = false;
            let (mut largest, mut area) = (root, f64::MIN);
            while let Some(t) = stack.pop() {
                component.push(t);
                inside |= evidence[t];
                let [a, b, c] = self.tris[t].map(|v| self.points[v as usize]);
                let twice = (b - a).perp(&(c - a));
                if twice > area {
                    (largest, area) = (t, twice);
                }
                for &u in &self.across[t] {
                    if u != NONE && !seen[u as usize] {
                        seen[u as usize] = true;
                        stack.push(u as usize);
                    }
                }
            }
            if !inside {
                let [a, b, c] = self.tris[largest].map(|v| self.points[v as usize]);
                let g = Point::new((a.x + b.x + c.x) / 3.0, (a.y + b.y + c.y) / 3.0);
                inside = world.obstacle_containing(g).is_some();
            }
            for &t in &component {
                self.free[t] = !inside;
            }
        }
        self.cut_and_flatten();
    }

    /// Cuts the edges out of material triangles (see [`Mesh::classify`]) and fills
    /// [`Mesh::cells`], in one pass.
    fn cut_and_flatten(&mut self) {
        let mut cells = Vec::with_capacity(self.tris.len());
        for t in 0..self.tris.len() {
            let mut links = [NONE; 3];
            for (k, link) in links.iter_mut().enumerate() {
                let u = self.across[t][k];
                if !self.free[t] || (u != NONE && !self.free[u as usize]) {
                    self.across[t][k] = NONE;
                } else if u != NONE {
                    *link = 4 * u + self.back[t][k] as u32;
                }
            }
            let corners = self.tris[t].map(|v| self.points[v as usize]);
            cells.push(Cell { corners, links });
        }
        self.cells = cells;
    }

    /// Lists the free triangles around every vertex.
    fn index_stars(&mut self) {
        let mut offsets = vec![0u32; self.points.len() + 1];
        let free_tris = || (0..self.tris.len()).filter(|&t| self.free[t]);
        for t in free_tris() {
            for v in self.tris[t] {
                offsets[v as usize + 1] += 1;
            }
        }
        for k in 0..self.points.len() {
            offsets[k + 1] += offsets[k];
        }
        let mut next = offsets[..self.points.len()].to_vec();
        let mut items = vec![(0u32, 0u8); offsets[self.points.len()] as usize];
        for t in free_tris() {
            for (k, v) in self.tris[t].iter().enumerate() {
                let slot = &mut next[*v as usize];
                items[*slot as usize] = (t as u32, k as u8);
                *slot += 1;
            }
        }
        self.star_offsets = offsets;
        self.star_items = items;
    }

    /// The free triangles at vertex `v`, each with `v`'s local index in it.
    pub fn star(&self, v: u32) -> &[(u32, u8)] {
        let v = v as usize;
        &self.star_items[self.star_offsets[v] as usize..self.star_offsets[v + 1] as usize]
    }

    /// The vertex at exactly `p`, if there is one.
    pub fn vertex_at(&self, p: Point) -> Option<u32> {
        index_of(&self.points, p)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use scenarios::Obstacle;

    fn world(obstacles: Vec<Obstacle>) -> World {
        World::new(10.0, 10.0, 1.0, obstacles).unwrap()
    }

    #[test]
    fn one_square_has_two_material_triangles_and_free_stars() {
        let m = Mesh::new(&world(vec![Obstacle::rectangle(4., 4., 6., 6.).unwrap()])).unwrap();
        assert_eq!(m.points.len(), 8);
        let material = (1..m.tris.len()).filter(|&t| !m.free[t]).count();
        assert_eq!(material, 2);
        let corner = m.vertex_at(Point::new(4., 4.)).unwrap();
        assert!(!m.star(corner).is_empty());
        for &(t, k) in m.star(corner) {
            assert!(m.free[t as usize]);
            assert_eq!(m.tris[t as usize][k as usize], corner);
        }
        // No passable edge leads into the square.
        for t in 1..m.tris.len() {
            for &u in &m.across[t] {
                assert!(u == NONE || (m.free[t] && m.free[u as usize]));
            }
        }
    }

    #[test]
    fn crossing_or_outside_obstacles_are_refused_nested_ones_meshed() {
        let overlap = world(vec![
            Obstacle::rectangle(2., 2., 6., 6.).unwrap(),
            Obstacle::rectangle(4., 4., 8., 8.).unwrap(),
        ]);
        assert!(Mesh::new(&overlap).is_none(), "crossing edges");
        let nested = world(vec![
            Obstacle::rectangle(1., 1., 9., 9.).unwrap(),
            Obstacle::rectangle(3., 3., 5., 5.).unwrap(),
        ]);
        let m = Mesh::new(&nested).unwrap();
        let material = material_area(&m);
        assert_eq!(material, 64.0, "the outer square, the inner one included");
        let outside = world(vec![Obstacle::rectangle(8., 8., 12., 9.).unwrap()]);
        assert!(Mesh::new(&outside).is_none());
        let touching = world(vec![
            Obstacle::rectangle(2., 2., 5., 5.).unwrap(),
            Obstacle::rectangle(5., 5., 8., 8.).unwrap(),
        ]);
        assert!(Mesh::new(&touching).is_some());
    }

    /// The summed area of the mesh's material (not free) triangles.
    fn material_area(m: &Mesh) -> f64 {
        (1..m.tris.len())
            .filter(|&t| !m.free[t])
            .map(|t| {
                let [a, b, c] = m.tris[t].map(|v| m.points[v as usize]);
                (b - a).perp(&(c - a)) / 2.0
            })
            .sum()
    }

    /// Two overlapping squares: their edges cross at (6, 4) and (4, 6), where both are cut;
    /// the material is the union (28 square units) and the two crossing points are vertices.
    /// A crossing with no exact point is cut at its rounded point, unless another vertex lies
    /// near it or on one of its edges.
    #[test]
    fn crossings_are_cut_and_the_union_is_material() {
        let overlap = world(vec![
            Obstacle::rectangle(2., 2., 6., 6.).unwrap(),
            Obstacle::rectangle(4., 4., 8., 8.).unwrap(),
        ]);
        let m = Mesh::cutting_crossings(&overlap).expect("axis-parallel crossings are exact");
        assert!(m.split);
        assert!(m.vertex_at(Point::new(6., 4.)).is_some());
        assert!(m.vertex_at(Point::new(4., 6.)).is_some());
        let material = material_area(&m);
        assert_eq!(material, 28.0);
        let p = Point::new;
        let skew = |extra: Vec<Obstacle>| {
            let mut obstacles = vec![
                Obstacle::rectangle(2., 2., 6., 6.).unwrap(),
                Obstacle::new(vec![p(5., 1.), p(9., 2.), p(8., 5.)]).unwrap(),
            ];
            obstacles.extend(extra);
            world(obstacles)
        };
        let m = Mesh::cutting_crossings(&skew(vec![])).expect("a rounded crossing at (6, 7/3)");
        assert!(
            m.points
                .iter()
                .any(|q| q.x == 6.0 && (q.y - 7.0 / 3.0).abs() < 1e-12)
        );
        let near = Obstacle::new(vec![p(6.5, 9.), p(6.000001, 2.3333334), p(7.5, 9.)]).unwrap();
        assert!(Mesh::cutting_crossings(&skew(vec![near])).is_none());
        // A vertex on an edge with a rounded cut: the rounded pieces could miss it.
        let on_edge = Obstacle::rectangle(6., 4., 7., 5.).unwrap();
        assert!(Mesh::cutting_crossings(&skew(vec![on_edge])).is_none());
    }
}
