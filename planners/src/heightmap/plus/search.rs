//! The corner search of `heightmap+`: best-first on `g + h` over the start, the goal and the
//! exact free-space vertices of the regions met, generated lazily (see the module doc of
//! [`crate::heightmap::plus`]).

use std::cmp::Ordering;
use std::collections::{BinaryHeap, HashSet};

use crate::cancel;
use crate::heightmap::model::{Marks, Model};
use crate::planner::Counters;
use crate::visgraph::node::Node;
use scenarios::{Point, Vector};

use super::CHECK_BUDGET;
use super::corners::Corners;
use super::segments::{Ends, Segments};

/// Node index of the start; the goal is [`GOAL`]; corner `n` is two nodes, `2 n + 2` when the
/// path wraps round it with its material on the left (a left turn) and `2 n + 3` on the right,
/// since the way a path wraps round a corner decides where it may go next.
const START: u32 = 0;
/// Node index of the goal.
const GOAL: u32 = 1;
/// No parent.
const NONE: u32 = u32::MAX;

/// What the search sees of the prepared model.
pub struct Context<'a> {
    /// The model whose raster walk lists the regions a segment meets.
    pub model: &'a Model,
    /// The free-space vertices, filed by region.
    pub corners: &'a Corners,
}

/// How a search ended.
#[derive(Debug, Clone, PartialEq)]
pub enum Found {
    /// The shortest path over the corners generated, start to goal.
    Path(Vec<Point>),
    /// No candidate left, or the budget spent: the caller falls back.
    Nothing,
    /// The harness's cancellation flag was set.
    Cancelled,
}

/// A queue entry: the node reached from `parent` at cost `g`, with `f = g + h`.
#[derive(Debug, Clone, Copy)]
struct Entry {
    f: f64,
    g: f64,
    node: u32,
    parent: u32,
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
    /// Smallest `f` first, then largest `g`, then lowest node and parent (a max-heap order).
    fn cmp(&self, o: &Self) -> Ordering {
        o.f.total_cmp(&self.f)
            .then(self.g.total_cmp(&o.g))
            .then(o.node.cmp(&self.node))
            .then(o.parent.cmp(&self.parent))
    }
}

/// The search's reusable per-query state.
#[derive(Debug, Clone, Default)]
pub struct Search {
    heap: BinaryHeap<Entry>,
    /// Per node: the query stamp it was last touched in, and once closed its parent and cost.
    stamp: Vec<u32>,
    g: Vec<f64>,
    parent: Vec<u32>,
    closed: Vec<bool>,
    now: u32,
    /// `(node, region)` pairs whose corners were generated from that node.
    generated: HashSet<(u32, u32)>,
    /// Regions every closed node generates (the second pass's).
    eager: Vec<u32>,
    /// The nodes that generated corners in this pass, each once.
    sources: Vec<u32>,
    start: Point,
    goal: Point,
}

impl Search {
    /// Runs the corner search from `start` to `goal` on `ctx`, checking segments with `seg`
    /// and marking in `handled` the regions whose corners it generates; counts its work in `k`.
    ///
    /// A first pass generates corners lazily. Its path, of length `L`, bounds every shorter
    /// one to the ellipse of points `x` with `|x - start| + |x - goal| <= L`; when some node
    /// that generated corners did not generate those of every region whose box meets that
    /// ellipse, a second pass runs in which every node closed generates the corners of every
    /// such region, and the shorter path is kept (the first when the second spends its
    /// budget).
    pub fn run(
        &mut self,
        ctx: &Context,
        seg: &mut Segments,
        handled: &mut Marks,
        start: Point,
        goal: Point,
        k: &mut Counters,
    ) -> Found {
        self.eager.clear();
        let first = self.pass(ctx, seg, handled, start, goal, k);
        let Found::Path(path) = first else {
            return first;
        };
        let bound = length(&path) + ctx.model.tol;
        let c = ctx.model.hm.cell_size();
        for (r, reg) in ctx.model.hm.regions().iter().enumerate() {
            let lo = Point::new(f64::from(reg.imin) * c, f64::from(reg.jmin) * c);
            let hi = Point::new(f64::from(reg.imax + 1) * c, f64::from(reg.jmax + 1) * c);
            if box_distance(start, lo, hi) + box_distance(goal, lo, hi) <= bound {
                self.eager.push(r as u32);
            }
        }
        let missed = self
            .sources
            .iter()
            .any(|&u| (self.eager.iter()).any(|&r| !self.generated.contains(&(u, r))));
        if !missed {
            return Found::Path(path);
        }
        match self.pass(ctx, seg, handled, start, goal, k) {
            Found::Path(second) if length(&second) < length(&path) => Found::Path(second),
            Found::Cancelled => Found::Cancelled,
            _ => Found::Path(path),
        }
    }

    /// One pass of the search; every node it closes generates the regions of `self.eager`.
    fn pass(
        &mut self,
        ctx: &Context,
        seg: &mut Segments,
        handled: &mut Marks,
        start: Point,
        goal: Point,
        k: &mut Counters,
    ) -> Found {
        self.reset(2 * ctx.corners.nodes.len() + 2, start, goal);
        let budget = k.segment_checks + CHECK_BUDGET;
        self.push(START, start, NONE, 0.0);
        while let Some(e) = self.heap.pop() {
            if cancel::requested() {
                return Found::Cancelled;
            }
            if self.is_closed(e.node) {
                continue;
            }
            if e.parent != NONE {
                if k.segment_checks >= budget {
                    return Found::Nothing;
                }
                let (a, b) = (self.point(ctx, e.parent), self.point(ctx, e.node));
                // An edge to a corner is pushed only when tangent there, and at its first end
                // too when that is a corner; the edges to the goal have no such test.
                let ends = Ends {
                    a_tangent: e.parent > GOAL && e.node > GOAL,
                    b_tangent: e.node > GOAL,
                };
                if !seg.clear(ctx.model, a, b, ends, k) {
                    for n in 0..seg.scan.met.len() {
                        self.generate(ctx, handled, e.parent, seg.scan.met[n], k);
                    }
                    continue;
                }
            }
            self.close(e.node, e.parent, e.g);
            k.expansions += u64::from(e.node > GOAL);
            if e.node == GOAL {
                return Found::Path(self.path(ctx));
            }
            for n in 0..self.eager.len() {
                self.generate(ctx, handled, e.node, self.eager[n], k);
            }
            let p = self.point(ctx, e.node);
            self.push(GOAL, goal, e.node, e.g + (goal - p).norm());
        }
        Found::Nothing
    }

    fn reset(&mut self, nodes: usize, start: Point, goal: Point) {
        if self.stamp.len() != nodes || self.now == u32::MAX {
            self.stamp = vec![0; nodes];
            self.g = vec![0.0; nodes];
            self.parent = vec![NONE; nodes];
            self.closed = vec![false; nodes];
            self.now = 0;
        }
        self.now += 1;
        self.heap.clear();
        self.generated.clear();
        self.sources.clear();
        self.start = start;
        self.goal = goal;
    }

    /// Brings node `n`'s state into this query.
    fn touch(&mut self, n: u32) {
        let n = n as usize;
        if self.stamp[n] != self.now {
            self.stamp[n] = self.now;
            self.parent[n] = NONE;
            self.closed[n] = false;
        }
    }

    fn is_closed(&mut self, n: u32) -> bool {
        self.touch(n);
        self.closed[n as usize]
    }

    fn close(&mut self, n: u32, parent: u32, g: f64) {
        self.touch(n);
        self.closed[n as usize] = true;
        self.parent[n as usize] = parent;
        self.g[n as usize] = g;
    }

    fn point(&self, ctx: &Context, n: u32) -> Point {
        match n {
            START => self.start,
            GOAL => self.goal,
            _ => ctx.corners.nodes[(n as usize - 2) / 2].pos,
        }
    }

    /// Queues node `n` (at point `p`) reached from `parent` at cost `g`, unless it is closed.
    /// Edges are checked only when taken, so a cheaper queued entry is no bound: its edge may
    /// still be refused.
    fn push(&mut self, n: u32, p: Point, parent: u32, g: f64) {
        self.touch(n);
        if self.closed[n as usize] {
            return;
        }
        self.heap.push(Entry {
            f: g + (self.goal - p).norm(),
            g,
            node: n,
            parent,
        });
    }

    /// Queues, from node `u`, the corners of region `r` where a shortest path could bend,
    /// once per `(u, r)`: the edge must be tangent at the corner (and at `u` when `u` is a
    /// corner), and at a corner `u` it must turn round `u`'s material.
    fn generate(&mut self, ctx: &Context, handled: &mut Marks, u: u32, r: u32, k: &mut Counters) {
        if !self.generated.insert((u, r)) {
            return;
        }
        if self.sources.last() != Some(&u) && !self.sources.contains(&u) {
            self.sources.push(u);
        }
        handled.mark(r as usize);
        let from = self.point(ctx, u);
        let turn = self.turn_rule(ctx, u);
        let g = self.g[u as usize];
        for &n in ctx.corners.of(r) {
            let c = &ctx.corners.nodes[n as usize];
            k.corner_points += 1;
            let d = c.pos - from;
            if (d.x == 0.0 && d.y == 0.0) || !c.is_tangent(d) {
                continue;
            }
            if let Some((node, dir, side)) = turn
                && (!node.is_tangent(d) || cross(dir, d) * side < 0.0)
            {
                continue;
            }
            let right = cross(d, c.hull.0 + c.hull.1) < 0.0;
            self.push(2 * n + 2 + u32::from(right), c.pos, u, g + d.norm());
        }
    }

    /// For a corner node `u` reached along `dir`: its node, `dir` and the side (sign of the
    /// cross product) its material lies on, which is the way a taut path must turn at `u`.
    fn turn_rule<'c>(&self, ctx: &Context<'c>, u: u32) -> Option<(&'c Node, Vector, f64)> {
        if u <= GOAL {
            return None;
        }
        let node = &ctx.corners.nodes[(u as usize - 2) / 2];
        let dir = node.pos - self.point(ctx, self.parent[u as usize]);
        let side = if u.is_multiple_of(2) { 1.0 } else { -1.0 };
        Some((node, dir, side))
    }

    /// The path from start to goal through the closed nodes' parents.
    fn path(&self, ctx: &Context) -> Vec<Point> {
        let mut out = Vec::new();
        let mut n = GOAL;
        while n != NONE {
            out.push(self.point(ctx, n));
            n = if n == START {
                NONE
            } else {
                self.parent[n as usize]
            };
        }
        out.reverse();
        out
    }
}

/// The distance from `p` to the box `[lo, hi]` (0 inside).
fn box_distance(p: Point, lo: Point, hi: Point) -> f64 {
    let dx = (lo.x - p.x).max(p.x - hi.x).max(0.0);
    let dy = (lo.y - p.y).max(p.y - hi.y).max(0.0);
    dx.hypot(dy)
}

fn length(path: &[Point]) -> f64 {
    path.windows(2).map(|s| (s[1] - s[0]).norm()).sum()
}

fn cross(a: Vector, b: Vector) -> f64 {
    a.x * b.y - a.y * b.x
}
