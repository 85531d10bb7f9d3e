//! `visgraph`: the visibility graph plus A*, the exact Euclidean optimum in the polygon world
//! (docs/design.md, "Baselines"); every other planner's length is divided by its length.
//!
//! Decisions the design leaves open:
//! - Nodes are obstacle vertices (deduplicated by exact coordinates) that lie in the closed
//!   workspace, in no obstacle's interior, and around which the free space holds a sector wider
//!   than a half-plane (material of all obstacles and the border combined, see
//!   [`crate::visgraph::sectors::convex_hull_sector`]). Reflex and collinear vertices, vertices inside
//!   another obstacle, pinch points of touching obstacles and workspace corners are not nodes:
//!   a taut path never bends there.
//! - Edges are bitangent only: the line through two nodes must not pass through the material
//!   hull of either (a taut path bending at a node keeps the material on one side). This also
//!   keeps a path from bending at a node through a notch between touching obstacles.
//! - The graph between vertex nodes is built once in `prepare`. When the world's obstacles lie
//!   in the workspace without crossing, it is triangulated ([`crate::visgraph::mesh`]) and each
//!   node's visible vertices are swept through the triangles ([`crate::visgraph::tea`],
//!   triangular expansion: work in proportion to what a node sees; the exact checks of
//!   vertices near a cone's boundary share the pairwise build's passage memo). The mesh can
//!   also describe overlapping obstacles, cutting crossing edges at their crossing points
//!   ([`Build::Expansion`]), but on such fields the pairwise build measured faster, so
//!   `prepare` ([`Build::Auto`]) keeps it for them. Otherwise the pairwise
//!   build of [`crate::visgraph::build`] runs: all pairs, culled by a vectorised bitangent test,
//!   visited in angular order per node with caches of recent blocking edges tried before the
//!   segment predicate of [`crate::visgraph::visibility`] (its fast path for bitangent node ends;
//!   along an axis it remembers, during this build, the passage rule's verdict at each contact
//!   point and direction, [`crate::visgraph::passage`], which warehouse-like rows of collinear
//!   shelf edges repeat). Both
//!   give the same rows, bit for bit (tested). A query links start and goal lazily: A*
//!   (Euclidean heuristic, consistent) pushes the start edges of a cell of nodes
//!   ([`crate::visgraph::cells`]) once the best `f` reaches the cell's lower bound and, when a
//!   node is expanded, its goal edge unchecked, and checks the segment only when the entry is
//!   popped (recent blockers of start and of goal edges first). Start and goal edges need no
//!   bitangent test at the start or goal end. Every verdict equals the plain implementation's
//!   (kept as the dev-only `visgraph-reference` crate, the oracle of the tests).
//! - Start and goal must be free points; otherwise the query fails with `endpoint_not_free`.
//!   `start == goal` returns the two-point path of length 0.
//! - Counters: `expansions` = nodes closed, `segment_checks` = segment predicates evaluated in
//!   the query (the graph's own are done in `prepare`), `corner_points` = graph nodes.
//! - Cancellation ([`crate::cancel`]): the triangulation, the node scans, both graph builds
//!   (once per node) and the query search poll the flag; a cancelled query fails as
//!   `cancelled` and a cancelled prepare gives a state that fails every query so.

pub(crate) mod blockers;
pub(crate) mod build;
pub(crate) mod cdt;
pub(crate) mod cells;
pub(crate) mod contacts;
pub(crate) mod edge_grid;
pub(crate) mod mesh;
pub(crate) mod mesh_input;
pub(crate) mod node;
pub(crate) mod passage;
pub(crate) mod search;
pub(crate) mod sectors;
pub(crate) mod tea;
pub(crate) mod visibility;

use scenarios::{Point, World};

use crate::cancel;
use crate::planner::{Counters, Outcome, Planner, Prepared, QueryResult};
use crate::visgraph::mesh::Mesh;
use crate::visgraph::node::convex_nodes;
use crate::visgraph::search::{Graph, Search};
use crate::visgraph::tea::mesh_nodes;
use crate::visgraph::visibility::Visibility;

pub use node::Node;

/// The visibility-graph planner.
#[derive(Debug, Clone, Copy, Default)]
pub struct VisGraph;

impl Planner for VisGraph {
    fn name(&self) -> &'static str {
        "visgraph"
    }

    fn prepare(&self, world: &World) -> Box<dyn Prepared> {
        cancel::prepared(Box::new(VisGraphPrepared::new(world)))
    }
}

/// Which graph build [`VisGraphPrepared::with_build`] runs; every one gives the same graph.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Build {
    /// The planner's own choice: triangular expansion when no two obstacle edges cross,
    /// pairwise otherwise (on overlapping fields the pairwise build measured faster: see
    /// docs/design.md, "Baselines").
    #[default]
    Auto,
    /// Triangular expansion wherever the mesh can describe the world, crossing edges cut at
    /// their crossing points ([`Mesh::cutting_crossings`]); pairwise elsewhere.
    Expansion,
    /// Pairwise on every world.
    Pairwise,
}

/// The visibility graph of one world, ready for queries.
#[derive(Debug, Clone)]
pub struct VisGraphPrepared {
    world: World,
    vis: Visibility,
    graph: Graph,
    search: Search,
}

impl VisGraphPrepared {
    /// Builds the node set and the bitangent visibility graph of `world`.
    pub fn new(world: &World) -> Self {
        Self::with_build(world, Build::Auto)
    }

    /// [`VisGraphPrepared::new`] through the graph build `build`.
    pub fn with_build(world: &World, build: Build) -> Self {
        let mut vis = Visibility::new(world);
        let mesh = match build {
            Build::Auto => Mesh::new(world),
            Build::Expansion => Mesh::cutting_crossings(world),
            Build::Pairwise => None,
        };
        let nodes = match &mesh {
            Some(mesh) if !mesh.split => mesh_nodes(world, mesh, &mut vis),
            _ => convex_nodes(world, &mut vis),
        };
        let graph = Graph::build(mesh, nodes, &mut vis);
        let search = Search::new(graph.nodes().len());
        VisGraphPrepared {
            world: world.clone(),
            vis,
            graph,
            search,
        }
    }

    /// The graph nodes.
    pub fn nodes(&self) -> &[Node] {
        self.graph.nodes()
    }

    /// The graph neighbours of node `k` (an index into [`VisGraphPrepared::nodes`]) with the
    /// edge lengths; empty when `k` is out of range.
    pub fn neighbours(&self, k: usize) -> &[(u32, f64)] {
        self.graph.neighbours(k)
    }

    /// The number of undirected graph edges.
    pub fn edge_count(&self) -> usize {
        self.graph.edge_count()
    }
}

impl Prepared for VisGraphPrepared {
    fn query(&mut self, start: Point, goal: Point) -> QueryResult {
        let mut counters = Counters {
            corner_points: self.graph.nodes().len() as u64,
            ..Counters::default()
        };
        let free = |p: Point| {
            p.x.is_finite()
                && p.y.is_finite()
                && self.world.in_workspace(p)
                && self.world.obstacle_containing(p).is_none()
        };
        if !free(start) || !free(goal) {
            return QueryResult {
                outcome: Outcome::Failed("endpoint_not_free"),
                counters,
            };
        }
        if start == goal {
            return QueryResult {
                outcome: Outcome::Path(vec![start, goal]),
                counters,
            };
        }
        let outcome = self
            .search
            .run(&self.graph, &mut self.vis, start, goal, &mut counters);
        cancel::checked(QueryResult { outcome, counters })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use scenarios::Obstacle;

    fn prepared(obstacles: Vec<Obstacle>) -> VisGraphPrepared {
        VisGraphPrepared::new(&World::new(10.0, 10.0, 1.0, obstacles).unwrap())
    }

    #[test]
    fn square_gives_four_nodes_and_its_sides() {
        let p = prepared(vec![Obstacle::rectangle(4., 4., 6., 6.).unwrap()]);
        assert_eq!(p.nodes().len(), 4);
        assert_eq!(p.edge_count(), 4, "diagonals cross the square");
    }

    #[test]
    fn overlap_drops_inside_vertices_and_border_corners_are_not_nodes() {
        let p = prepared(vec![
            Obstacle::rectangle(2., 2., 6., 6.).unwrap(),
            Obstacle::rectangle(4., 4., 8., 8.).unwrap(),
            Obstacle::rectangle(0., 0., 1., 1.).unwrap(),
        ]);
        let has = |x, y| p.nodes().iter().any(|n| n.pos == Point::new(x, y));
        assert!(!has(4., 4.) && !has(6., 6.), "inside the other square");
        assert!(!has(6., 4.) && !has(4., 6.), "reflex corners of the union");
        assert!(has(2., 2.) && has(8., 8.) && has(1., 1.));
        assert!(!has(0., 0.) && !has(1., 0.) && !has(0., 1.));
    }

    #[test]
    fn query_counts_and_failures() {
        let mut p = prepared(vec![Obstacle::rectangle(4., 4., 6., 6.).unwrap()]);
        let r = p.query(Point::new(5., 1.), Point::new(5., 9.));
        let Outcome::Path(path) = &r.outcome else {
            panic!("expected a path, got {:?}", r.outcome);
        };
        let len: f64 = path.windows(2).map(|w| (w[1] - w[0]).norm()).sum();
        assert_eq!(path.len(), 4);
        assert!((len - (2.0 + 2.0 * 10f64.sqrt())).abs() < 1e-12);
        assert!(r.counters.expansions >= 3 && r.counters.segment_checks >= 2);
        let bad = p.query(Point::new(5., 5.), Point::new(1., 1.)).outcome;
        assert_eq!(bad, Outcome::Failed("endpoint_not_free"));
    }
}
