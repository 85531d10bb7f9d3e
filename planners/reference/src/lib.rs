//! A frozen copy of the plain `visgraph` (graph build by pairwise bitangent checks with a
//! blocker cache, lazy A* over all start edges), kept only as the oracle the fast
//! [`planners::VisGraph`] is tested against: every length must agree within 1e-9 and every
//! status exactly. Not for benchmarking lists; a dev-only crate (its tests are `visgraph`'s
//! oracle tests). It shares the segment predicate of `visgraph` (itself checked against an
//! independent brute force in the tests), reached through
//! `planners::reference_support`.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use scenarios::Point;

use planners::reference_support::{Ray, Sight, Visibility, convex_hull_sector};
use planners::visgraph::Node;
use planners::{Counters, Outcome};
use planners::{Planner, Prepared, QueryResult};
use scenarios::{World, math::Location};

/// How many recent blocking edges the build tries before a full segment check.
const BLOCKERS: usize = 4;

/// The visibility graph between vertex nodes (compressed adjacency rows, Euclidean costs).
#[derive(Debug, Clone)]
struct Graph {
    nodes: Vec<Node>,
    offsets: Vec<u32>,
    targets: Vec<(u32, f64)>,
}

impl Graph {
    /// Links every pair of `nodes` that is bitangent at both ends and mutually visible.
    fn build(nodes: Vec<Node>, vis: &mut Visibility) -> Self {
        let n = nodes.len();
        let mut rows: Vec<Vec<(u32, f64)>> = vec![Vec::new(); n];
        let mut cands: Vec<(f64, u32)> = Vec::new();
        for i in 0..n {
            let (a, pa) = (&nodes[i], nodes[i].pos);
            cands.clear();
            for (j, b) in nodes.iter().enumerate().skip(i + 1) {
                let r = b.pos - pa;
                if a.is_tangent(r) && b.is_tangent(r) {
                    cands.push((pseudo_angle(r.x, r.y), j as u32));
                }
            }
            // In angular order around `a`, consecutive candidates tend to share their blocker.
            cands.sort_unstable_by_key(|c| c.0.to_bits());
            let mut blockers = [u32::MAX; BLOCKERS];
            let mut next = 0;
            for &(_, j) in &cands {
                let pb = nodes[j as usize].pos;
                if blockers
                    .iter()
                    .any(|&e| e != u32::MAX && vis.crosses(e, pa, pb))
                {
                    continue;
                }
                match vis.check(pa, pb) {
                    Sight::Free => {
                        let c = (pb - pa).norm();
                        rows[i].push((j, c));
                        rows[j as usize].push((i as u32, c));
                    }
                    Sight::Crossed(e) => {
                        blockers[next] = e;
                        next = (next + 1) % BLOCKERS;
                    }
                    Sight::Touched => {}
                }
            }
        }
        let mut offsets = Vec::with_capacity(n + 1);
        offsets.push(0u32);
        let mut targets = Vec::new();
        for row in rows {
            targets.extend(row);
            offsets.push(targets.len() as u32);
        }
        Graph {
            nodes,
            offsets,
            targets,
        }
    }

    /// The vertex nodes.
    fn nodes(&self) -> &[Node] {
        &self.nodes
    }

    fn row(&self, k: usize) -> &[(u32, f64)] {
        &self.targets[self.offsets[k] as usize..self.offsets[k + 1] as usize]
    }
}

/// A monotone stand-in for the angle of `(x, y)` in `[0, 4)` (the "diamond angle"), cheaper
/// than `atan2`; only used to order candidates.
fn pseudo_angle(x: f64, y: f64) -> f64 {
    let t = y / (x.abs() + y.abs());
    if x < 0.0 {
        2.0 - t
    } else if t < 0.0 {
        4.0 + t
    } else {
        t + 0.0 // turns -0.0 into 0.0, so the bit patterns sort like the values
    }
}

/// An open-list entry; `checked` is false for a start or goal edge not yet tested.
#[derive(Debug, Clone, Copy)]
struct Entry {
    f: f64,
    g: f64,
    node: u32,
    parent: u32,
    checked: bool,
}

impl PartialEq for Entry {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl Eq for Entry {}
impl PartialOrd for Entry {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Entry {
    /// Smallest `f` first (max-heap reversed), ties towards larger `g`.
    fn cmp(&self, other: &Self) -> Ordering {
        other.f.total_cmp(&self.f).then(self.g.total_cmp(&other.g))
    }
}

/// Reusable A* buffers for one graph (nodes `0..n`, then start `n` and goal `n + 1`).
#[derive(Debug, Clone)]
struct Search {
    best: Vec<f64>,
    parent: Vec<u32>,
    seen: Vec<u32>,
    closed: Vec<u32>,
    stamp: u32,
    heap: BinaryHeap<Entry>,
}

impl Search {
    /// Buffers for a graph of `n` vertex nodes.
    fn new(n: usize) -> Self {
        Search {
            best: vec![f64::INFINITY; n + 2],
            parent: vec![0; n + 2],
            seen: vec![0; n + 2],
            closed: vec![0; n + 2],
            stamp: 0,
            heap: BinaryHeap::new(),
        }
    }

    /// Runs A* from `start` to `goal` (distinct free points) over `graph`.
    fn run(
        &mut self,
        graph: &Graph,
        vis: &mut Visibility,
        start: Point,
        goal: Point,
        counters: &mut Counters,
    ) -> Outcome {
        let n = graph.nodes.len();
        let (s, t) = (n as u32, n as u32 + 1);
        self.stamp = self.stamp.wrapping_add(1);
        if self.stamp == 0 {
            self.seen.fill(0);
            self.closed.fill(0);
            self.stamp = 1;
        }
        let pos = |k: u32| match k as usize {
            k if k < n => graph.nodes[k].pos,
            k if k == n => start,
            _ => goal,
        };
        let h = |p: Point| (goal - p).norm();
        // All start edges at once: heapify is linear, pushing one by one is not.
        let mut open = std::mem::take(&mut self.heap).into_vec();
        open.clear();
        let entry = |node, g: f64, h: f64| Entry {
            f: g + h,
            g,
            node,
            parent: s,
            checked: false,
        };
        open.push(entry(t, h(start), 0.0));
        for (v, node) in graph.nodes.iter().enumerate() {
            let r = start - node.pos;
            if node.pos != start && node.is_tangent(r) {
                open.push(entry(v as u32, r.norm(), h(node.pos)));
            }
        }
        self.heap = BinaryHeap::from(open);
        self.closed[s as usize] = self.stamp;
        while let Some(e) = self.heap.pop() {
            let k = e.node as usize;
            if self.closed[k] == self.stamp {
                continue;
            }
            if !e.checked {
                counters.segment_checks += 1;
                if !vis.segment_is_free(pos(e.parent), pos(e.node)) {
                    continue;
                }
            }
            self.closed[k] = self.stamp;
            self.parent[k] = e.parent;
            counters.expansions += 1;
            if e.node == t {
                return Outcome::Path(self.trace(t, s, pos));
            }
            self.expand(graph, e, goal);
        }
        Outcome::NoPath
    }

    fn expand(&mut self, graph: &Graph, e: Entry, goal: Point) {
        let k = e.node as usize;
        let here = graph.nodes[k].pos;
        for &(w, c) in graph.row(k) {
            let wi = w as usize;
            let g = e.g + c;
            if self.closed[wi] == self.stamp || (self.seen[wi] == self.stamp && g >= self.best[wi])
            {
                continue;
            }
            self.seen[wi] = self.stamp;
            self.best[wi] = g;
            self.push(w, e.node, g, (goal - graph.nodes[wi].pos).norm(), true);
        }
        let r = goal - here;
        if (r.x != 0.0 || r.y != 0.0) && graph.nodes[k].is_tangent(r) {
            let t = graph.nodes.len() as u32 + 1;
            self.push(t, e.node, e.g + r.norm(), 0.0, false);
        }
    }

    fn push(&mut self, node: u32, parent: u32, g: f64, h: f64, checked: bool) {
        self.heap.push(Entry {
            f: g + h,
            g,
            node,
            parent,
            checked,
        });
    }

    fn trace(&self, t: u32, s: u32, pos: impl Fn(u32) -> Point) -> Vec<Point> {
        let mut path = vec![pos(t)];
        let mut k = t;
        while k != s {
            k = self.parent[k as usize];
            path.push(pos(k));
        }
        path.reverse();
        path
    }
}

/// The frozen plain visibility-graph planner (the oracle of the fast one).
#[derive(Debug, Clone, Copy, Default)]
pub struct ReferenceVisGraph;

impl Planner for ReferenceVisGraph {
    fn name(&self) -> &'static str {
        "visgraph-reference"
    }

    fn prepare(&self, world: &World) -> Box<dyn Prepared> {
        let mut vis = Visibility::new(world);
        let nodes = convex_nodes(world, &mut vis);
        let graph = Graph::build(nodes, &mut vis);
        let search = Search::new(graph.nodes().len());
        Box::new(ReferencePrepared {
            world: world.clone(),
            boxes: world.obstacles().iter().map(|o| o.bbox()).collect(),
            vis,
            graph,
            search,
        })
    }
}

struct ReferencePrepared {
    world: World,
    boxes: Vec<(Point, Point)>,
    vis: Visibility,
    graph: Graph,
    search: Search,
}

impl Prepared for ReferencePrepared {
    fn query(&mut self, start: Point, goal: Point) -> QueryResult {
        let mut counters = Counters {
            corner_points: self.graph.nodes().len() as u64,
            ..Counters::default()
        };
        let free = |p: Point| {
            p.x.is_finite()
                && p.y.is_finite()
                && self.world.in_workspace(p)
                && !inside_any(&self.world, &self.boxes, p)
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
        QueryResult { outcome, counters }
    }
}

fn inside_any(world: &World, boxes: &[(Point, Point)], p: Point) -> bool {
    boxes.iter().enumerate().any(|(k, (lo, hi))| {
        p.x > lo.x
            && p.x < hi.x
            && p.y > lo.y
            && p.y < hi.y
            && world.obstacles()[k].locate(p) == Location::Inside
    })
}

fn convex_nodes(world: &World, vis: &mut Visibility) -> Vec<Node> {
    let mut points: Vec<Point> = world
        .obstacles()
        .iter()
        .flat_map(|ob| ob.rings().flat_map(|r| r.iter().copied()))
        .filter(|&p| world.in_workspace(p))
        .collect();
    points.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    points.dedup();
    let boxes: Vec<(Point, Point)> = world.obstacles().iter().map(|o| o.bbox()).collect();
    let mut rays: Vec<Ray> = Vec::new();
    let mut nodes = Vec::new();
    for p in points {
        if inside_any(world, &boxes, p) {
            continue;
        }
        vis.rays_at(p, &mut rays);
        if let Some(hull) = convex_hull_sector(&rays) {
            nodes.push(Node { pos: p, hull });
        }
    }
    nodes
}
