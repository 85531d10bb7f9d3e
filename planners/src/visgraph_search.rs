//! The graph and the query search of [`crate::visgraph`]: a compressed adjacency of the
//! bitangent visibility edges between convex vertices, and a lazy A* that links the start and
//! goal on the fly (a start or goal edge is checked only when its entry leaves the open list).

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use scenarios::Point;

use crate::planner::{Counters, Outcome};
use crate::visgraph::Node;
use crate::visgraph_build::build_rows;
use crate::visibility::{Sight, Visibility};

/// How many recent blocking edges a query tries before a full start or goal segment check.
const BLOCKERS: usize = 4;

/// The visibility graph between vertex nodes (compressed adjacency rows, Euclidean costs).
#[derive(Debug, Clone)]
pub struct Graph {
    nodes: Vec<Node>,
    offsets: Vec<u32>,
    targets: Vec<(u32, f64)>,
}

impl Graph {
    /// Links every pair of `nodes` that is bitangent at both ends and mutually visible.
    pub fn build(nodes: Vec<Node>, vis: &mut Visibility) -> Self {
        let n = nodes.len();
        let rows = build_rows(&nodes, vis);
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
    pub fn nodes(&self) -> &[Node] {
        &self.nodes
    }

    /// Undirected edge count.
    pub fn edge_count(&self) -> usize {
        self.targets.len() / 2
    }

    fn row(&self, k: usize) -> &[(u32, f64)] {
        &self.targets[self.offsets[k] as usize..self.offsets[k + 1] as usize]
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
pub struct Search {
    best: Vec<f64>,
    parent: Vec<u32>,
    seen: Vec<u32>,
    closed: Vec<u32>,
    stamp: u32,
    heap: BinaryHeap<Entry>,
    blockers: [Blockers; 2],
}

/// The last few edges that blocked a start edge (or a goal edge) in this query: segments
/// sharing an end point are often blocked by the same obstacle, and a proper crossing of any
/// edge blocks, so testing these first never changes a verdict.
#[derive(Debug, Clone, Copy)]
struct Blockers {
    edges: [u32; BLOCKERS],
    next: usize,
}

impl Blockers {
    const EMPTY: Blockers = Blockers {
        edges: [u32::MAX; BLOCKERS],
        next: 0,
    };

    /// The verdict of [`Visibility::segment_is_free`] on a start or goal edge `p q`, trying
    /// the cached edges first; `ends` flags which ends are graph nodes (at which the segment
    /// is bitangent: only such entries are pushed).
    fn sees(&mut self, vis: &mut Visibility, p: Point, q: Point, ends: (bool, bool)) -> bool {
        if self
            .edges
            .iter()
            .any(|&e| e != u32::MAX && vis.crosses(e, p, q))
        {
            return false;
        }
        match vis.check_tangent(p, q, ends.0, ends.1) {
            Sight::Free => true,
            Sight::Crossed(e) => {
                self.edges[self.next] = e;
                self.next = (self.next + 1) % BLOCKERS;
                false
            }
            Sight::Touched => false,
        }
    }
}

impl Search {
    /// Buffers for a graph of `n` vertex nodes.
    pub fn new(n: usize) -> Self {
        Search {
            best: vec![f64::INFINITY; n + 2],
            parent: vec![0; n + 2],
            seen: vec![0; n + 2],
            closed: vec![0; n + 2],
            stamp: 0,
            heap: BinaryHeap::new(),
            blockers: [Blockers::EMPTY; 2],
        }
    }

    /// Runs A* from `start` to `goal` (distinct free points) over `graph`.
    pub fn run(
        &mut self,
        graph: &Graph,
        vis: &mut Visibility,
        start: Point,
        goal: Point,
        counters: &mut Counters,
    ) -> Outcome {
        let n = graph.nodes.len();
        let (s, t) = (n as u32, n as u32 + 1);
        self.blockers = [Blockers::EMPTY; 2];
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
                let side = usize::from(e.node == t);
                let (p, q) = (pos(e.parent), pos(e.node));
                let ends = (e.parent != s, e.node != t);
                if !self.blockers[side].sees(vis, p, q, ends) {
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn open_list_pops_smallest_f_then_largest_g() {
        let e = |f, g| Entry {
            f,
            g,
            node: 0,
            parent: 0,
            checked: true,
        };
        let mut heap = BinaryHeap::from(vec![e(3.0, 1.0), e(2.0, 0.5), e(2.0, 1.5)]);
        assert_eq!(heap.pop().map(|x| x.g), Some(1.5));
        assert_eq!(heap.pop().map(|x| x.g), Some(0.5));
        assert_eq!(heap.pop().map(|x| x.f), Some(3.0));
    }
}
