//! The graph and the query search of [`crate::visgraph`]: a compressed adjacency of the
//! bitangent visibility edges between convex vertices, and a lazy A* that links the start and
//! goal on the fly (a start or goal edge is checked only when its entry leaves the open list).

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use scenarios::Point;

use crate::cancel::{self, Poll};
use crate::planner::{Counters, Outcome};
use crate::visgraph::Node;
use crate::visgraph::build::{Blockers, build_rows};
use crate::visgraph::cells::{NodeCells, Pending};
use crate::visgraph::mesh::Mesh;
use crate::visgraph::tea::tea_rows;
use crate::visgraph::visibility::{Sight, Visibility};

/// The visibility graph between vertex nodes (compressed adjacency rows, Euclidean costs).
#[derive(Debug, Clone)]
pub struct Graph {
    nodes: Vec<Node>,
    cells: NodeCells,
    offsets: Vec<u32>,
    targets: Vec<(u32, f64)>,
}

impl Graph {
    /// Links every pair of `nodes` that is bitangent at both ends and mutually visible: by
    /// triangular expansion over the world's free-space `mesh` when there is one
    /// ([`crate::visgraph::tea`]), else pairwise ([`crate::visgraph::build`]).
    pub fn build(mesh: Option<Mesh>, nodes: Vec<Node>, vis: &mut Visibility) -> Self {
        let rows = mesh.and_then(|mesh| tea_rows(&nodes, mesh, vis));
        let (offsets, targets) = rows.unwrap_or_else(|| build_rows(&nodes, vis));
        Graph {
            cells: NodeCells::new(&nodes.iter().map(|n| n.pos).collect::<Vec<_>>()),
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

    /// The neighbours of node `k` with the edge lengths (empty when `k` is out of range).
    pub fn neighbours(&self, k: usize) -> &[(u32, f64)] {
        if k < self.nodes.len() {
            self.row(k)
        } else {
            &[]
        }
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
    pending: BinaryHeap<Pending>,
    blockers: [Blockers; 2],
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
            pending: BinaryHeap::new(),
            blockers: [Blockers::default(), Blockers::default()],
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
        self.blockers.iter_mut().for_each(Blockers::clear);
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
        // Start edges enter the open list a cell of nodes at a time, when the best `f` reaches
        // the cell's lower bound; every entry not yet built has `f` at or above that bound.
        self.heap.clear();
        self.heap.push(Entry {
            f: h(start),
            g: h(start),
            node: t,
            parent: s,
            checked: false,
        });
        let mut pending = std::mem::take(&mut self.pending).into_vec();
        pending.clear();
        graph.cells.pending(start, goal, &mut pending);
        self.pending = BinaryHeap::from(pending);
        self.closed[s as usize] = self.stamp;
        let mut poll = Poll::new();
        loop {
            if poll.stop() {
                return Outcome::Failed(cancel::CANCELLED);
            }
            if let Some(c) = self.pending.peek().copied()
                && self.heap.peek().is_none_or(|e| e.f >= c.bound)
            {
                self.pending.pop();
                self.open_cell(graph, c.cell, start, goal);
                continue;
            }
            let Some(e) = self.heap.pop() else { break };
            let k = e.node as usize;
            if self.closed[k] == self.stamp {
                continue;
            }
            if !e.checked {
                counters.segment_checks += 1;
                let (p, q) = (pos(e.parent), pos(e.node));
                if !self.sees(vis, p, q, e.parent != s, e.node == t) {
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

    /// The verdict of [`Visibility::segment_is_free`] on a start edge `p q` (`p` the start)
    /// or, with `to_goal`, a goal edge (`q` the goal, `p` a node unless `p_node` is false),
    /// trying the edges that blocked earlier segments from the same fixed end first. The node
    /// end is bitangent (only such entries are pushed).
    fn sees(
        &mut self,
        vis: &mut Visibility,
        p: Point,
        q: Point,
        p_node: bool,
        to_goal: bool,
    ) -> bool {
        let (cache, fixed, other) = if to_goal {
            (&mut self.blockers[1], q, p)
        } else {
            (&mut self.blockers[0], p, q)
        };
        if cache.blocks(p, q, other) {
            return false;
        }
        match vis.check_tangent(p, q, p_node, !to_goal) {
            Sight::Free => true,
            Sight::Crossed(e) => {
                cache.insert(&vis.grid().edges()[e as usize], fixed);
                false
            }
            Sight::Touched => false,
        }
    }

    /// Pushes the start edge of every node of `cell` that is bitangent towards `start`.
    fn open_cell(&mut self, graph: &Graph, cell: u32, start: Point, goal: Point) {
        let s = graph.nodes.len() as u32;
        for &v in graph.cells.nodes(cell) {
            let node = &graph.nodes[v as usize];
            let r = start - node.pos;
            if node.pos != start && node.is_tangent(r) {
                self.push(v, s, r.norm(), (goal - node.pos).norm(), false);
            }
        }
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
