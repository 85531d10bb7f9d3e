//! The corner search of `heightmap+`: best-first on `g + h` over the start, the goal and the
//! exact free-space vertices of the obstacles met, generated lazily (see the module doc of
//! [`crate::heightmap::plus`]).
//!
//! Decisions taken for speed, none of which changes what is queued or the order entries leave
//! the queue (the queue's order is total, so the order they are pushed in does not matter):
//!
//! - A segment's verdict is memoised per query by its ordered pair of search nodes (its ends
//!   and the tangency known there are functions of the pair), so the eager pass does not
//!   re-test the edges the lazy pass tested. A verdict found in the memo counts as the test it
//!   stands for (one segment check and the cells its walk read), so the counters describe the
//!   search, not the memo, and the check budget counts the same.
//! - Before the tangent tests, a corner offer is dropped when its entry could not be queued
//!   anyway: its node is closed, or a lower bound of its `f` is at or above the bound on `f`.
//!   The bound is `g` plus the corner's distance to the goal (cached per query) for one corner,
//!   and `g` plus the distance to the region's box plus the least such distance for a whole
//!   region. Floating-point addition, multiplication and square root are monotone, so each
//!   bound is at most the `f` that [`Search::push`] would compute.
//! - A region's corners come in compact blocks ([`super::tangents`]); a block is skipped whole
//!   when the same lower bound of `f` (its box and least distance to the goal) is at or above
//!   the bound, or when it lies wholly where the origin's turn rule refuses a corner (on the
//!   side a taut path cannot turn to, or inside the origin's material sector or its
//!   opposite). The other blocks pass through the branch-free tangent filter (the offer's
//!   own tangent tests over a struct of arrays); the offer repeats the tests on the corners
//!   it keeps.
//! - The `(node, region)` and edge memos hash a packed pair with [`super::pairs`].

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use crate::cancel;
use crate::heightmap::model::{Marks, Model};
use crate::planner::Counters;
use crate::visgraph::node::Node;
use crate::visgraph::sectors::cross;
use scenarios::{Point, Vector};

use super::CHECK_BUDGET;
use super::corners::{self, Corners};
use super::pairs::{PairMap, PairSet, key};
use super::segments::{Ends, Segments, Verdict};
use super::tangents::Turn;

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
    /// The model whose raster walk is the segment test's first stage.
    pub model: &'a Model,
    /// The obstacle vertices and free-space nodes.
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

/// A closed node that corners are offered from: where it is, its cost, and its turn rule
/// ([`Search::turn_rule`]).
struct Origin<'c> {
    node: u32,
    pos: Point,
    g: f64,
    turn: Option<(&'c Node, Vector, f64)>,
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
    generated: PairSet,
    /// The verdicts of the edges tested in this query, by `(parent, node)`, with the cells
    /// their raster walks read.
    verdicts: PairMap<(Verdict, u64)>,
    /// Per corner (index into the corners' nodes): its distance to the goal, set when one of
    /// its regions is first generated in this query.
    to_goal: Vec<f64>,
    /// Per region: the least distance to the goal of its corners, set with `to_goal`.
    region_to_goal: Vec<f64>,
    /// Per block of corners ([`Corners::blocks`]): the same least distance, set with
    /// `to_goal`.
    block_to_goal: Vec<f64>,
    /// How many edges the last pass took (tested, or found in `verdicts`).
    taken: u64,
    /// The corners the tangent filter kept for one offer origin.
    picked: Vec<u32>,
    /// The regions generated in this query, in order.
    known: Vec<u32>,
    /// Entries of `f` at or above this are not queued.
    bound: f64,
    /// The obstacles a blocked segment touches.
    touched: Vec<u32>,
    start: Point,
    goal: Point,
}

impl Search {
    /// Runs the corner search from `start` to `goal` on `ctx`, checking segments with `seg`
    /// and marking in `handled` the regions whose corners it generates; counts its work in
    /// `k`. A lazy pass generates, from each node, only the regions its blocked segments run
    /// into first and its own obstacles, so it may miss the region a shortest path bends
    /// round. An eager pass follows, in which every node closed generates every region found
    /// so far: after a lazy path of length `L` it queues only entries with `f < L` and keeps
    /// the lazy path when it finds nothing shorter; when the lazy pass ran dry it searches
    /// without a bound. Neither pass is exact: a region no segment runs into is never found.
    pub fn run(
        &mut self,
        ctx: &Context,
        seg: &mut Segments,
        handled: &mut Marks,
        start: Point,
        goal: Point,
        k: &mut Counters,
    ) -> Found {
        self.known.clear();
        self.verdicts.clear();
        self.to_goal.resize(ctx.corners.nodes.len(), 0.0);
        self.region_to_goal
            .resize(ctx.model.hm.regions().len(), f64::INFINITY);
        self.block_to_goal
            .resize(ctx.corners.block_count(), f64::INFINITY);
        self.bound = f64::INFINITY;
        match self.pass(ctx, seg, handled, start, goal, false, k) {
            // The queue ran dry (the budget was not spent): some corner was never generated.
            // Then the eager pass searches all that is found; after a path, it looks only
            // for a shorter one.
            Found::Nothing if self.taken < CHECK_BUDGET => {
                self.pass(ctx, seg, handled, start, goal, true, k)
            }
            Found::Path(path) => {
                self.bound = length(&path) - ctx.model.tol;
                match self.pass(ctx, seg, handled, start, goal, true, k) {
                    Found::Path(better) => Found::Path(better),
                    Found::Cancelled => Found::Cancelled,
                    Found::Nothing => Found::Path(path),
                }
            }
            found => found,
        }
    }

    /// One pass of the search. With `eager`, every node closed also generates every region
    /// generated so far in this query (by either pass), as a visibility graph over the
    /// corners discovered would connect them.
    #[allow(clippy::too_many_arguments)]
    fn pass(
        &mut self,
        ctx: &Context,
        seg: &mut Segments,
        handled: &mut Marks,
        start: Point,
        goal: Point,
        eager: bool,
        k: &mut Counters,
    ) -> Found {
        self.reset(2 * ctx.corners.nodes.len() + 2, start, goal);
        self.taken = 0;
        self.push(START, start, NONE, 0.0);
        while let Some(e) = self.heap.pop() {
            if cancel::requested() {
                return Found::Cancelled;
            }
            if self.is_closed(e.node) {
                continue;
            }
            if e.parent != NONE {
                if self.taken >= CHECK_BUDGET {
                    return Found::Nothing;
                }
                self.taken += 1;
                let (a, b) = (self.point(ctx, e.parent), self.point(ctx, e.node));
                match self.verdict(ctx, seg, e.parent, e.node, k) {
                    Verdict::Clear => {}
                    Verdict::Crossing(ob) => {
                        self.generate(ctx, handled, e.parent, ob, k);
                        continue;
                    }
                    Verdict::Blocked => {
                        let mut touched = std::mem::take(&mut self.touched);
                        touched.clear();
                        seg.touching(a, b, &mut touched);
                        for &ob in &touched {
                            self.generate(ctx, handled, e.parent, ob, k);
                        }
                        self.touched = touched;
                        continue;
                    }
                }
            }
            self.close(e.node, e.parent, e.g);
            k.expansions += u64::from(e.node > GOAL);
            if e.node == GOAL {
                return Found::Path(self.path(ctx));
            }
            if e.node > GOAL {
                self.wrap(ctx, e.node, k);
            }
            if eager {
                for i in 0..self.known.len() {
                    self.generate_region(ctx, handled, e.node, self.known[i], k);
                }
            }
            let p = self.point(ctx, e.node);
            self.push(GOAL, goal, e.node, e.g + (goal - p).norm());
        }
        Found::Nothing
    }

    /// The segment test's verdict on the edge `parent -> node`, memoised for the query; counts
    /// one segment check and its walk's cells either way.
    fn verdict(
        &mut self,
        ctx: &Context,
        seg: &mut Segments,
        parent: u32,
        node: u32,
        k: &mut Counters,
    ) -> Verdict {
        let pair = key(parent, node);
        if let Some(&(v, cells)) = self.verdicts.get(&pair) {
            k.segment_checks += 1;
            k.cells_walked += cells;
            return v;
        }
        let (a, b) = (self.point(ctx, parent), self.point(ctx, node));
        // An edge to a corner is pushed only when tangent there, and at its first end too when
        // that is a corner; the edges to the goal have no such test.
        let ends = Ends {
            a_tangent: parent > GOAL && node > GOAL,
            b_tangent: node > GOAL,
        };
        let walked = k.cells_walked;
        let v = seg.test(ctx.model, a, b, ends, k);
        self.verdicts.insert(pair, (v, k.cells_walked - walked));
        v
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

    /// True when node `n` is closed in this pass (without touching it).
    fn closed_now(&self, n: u32) -> bool {
        self.stamp[n as usize] == self.now && self.closed[n as usize]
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
        let f = g + (self.goal - p).norm();
        if self.closed[n as usize] || f >= self.bound {
            return;
        }
        self.heap.push(Entry {
            f,
            g,
            node: n,
            parent,
        });
    }

    /// Queues, from closed node `u`, the corners of the region of obstacle `ob` where a
    /// shortest path could bend, once per `(u, region)` (see [`Search::offer`]), and from
    /// `u`'s parent as well, since a corner that cannot be reached round `u` may be reached
    /// straight from there.
    fn generate(&mut self, ctx: &Context, handled: &mut Marks, u: u32, ob: u32, k: &mut Counters) {
        let r = ctx.corners.region_of[ob as usize];
        if r != corners::NONE {
            self.generate_region(ctx, handled, u, r, k);
        }
    }

    /// [`Search::generate`] for region `r`.
    fn generate_region(
        &mut self,
        ctx: &Context,
        handled: &mut Marks,
        u: u32,
        r: u32,
        k: &mut Counters,
    ) {
        if !self.generated.insert(key(u, r)) {
            return;
        }
        if handled.mark(r as usize) {
            self.known.push(r);
            self.learn(ctx, r);
        }
        let here = Some(self.origin(ctx, u)).filter(|o| self.may_reach(ctx, o, r));
        // The parent gets the region too, unless it has had it: that is all it could offer.
        let parent = (u > GOAL)
            .then(|| self.parent[u as usize])
            .filter(|&p| self.generated.insert(key(p, r)))
            .map(|p| self.origin(ctx, p))
            .filter(|o| self.may_reach(ctx, o, r));
        k.corner_points += ctx.corners.of_region(r).len() as u64;
        let mut picked = std::mem::take(&mut self.picked);
        for origin in [here, parent].iter().flatten() {
            let turn = origin.turn.map(|(at, dir, side)| Turn {
                hull: at.hull,
                dir,
                side,
            });
            picked.clear();
            let (first, blocks) = ctx.corners.blocks(r);
            for (i, b) in blocks.iter().enumerate() {
                let below = origin.g + b.distance_below(origin.pos) + self.block_to_goal[first + i];
                if below < self.bound && !turn.is_some_and(|t| b.refused_by(origin.pos, &t)) {
                    ctx.corners.tangent_from(b, origin.pos, turn, &mut picked);
                }
            }
            for &n in &picked {
                if self.may_queue(ctx, origin, n) {
                    self.offer(ctx, origin, n);
                }
            }
        }
        self.picked = picked;
    }

    /// Caches, for region `r` first generated in this query, its corners' distances to the
    /// goal and their least, over the region and over each of its blocks.
    fn learn(&mut self, ctx: &Context, r: u32) {
        let mut least = f64::INFINITY;
        let (first, blocks) = ctx.corners.blocks(r);
        for (i, b) in blocks.iter().enumerate() {
            let mut in_block = f64::INFINITY;
            for &n in ctx.corners.of_block(b) {
                let h = (self.goal - ctx.corners.nodes[n as usize].pos).norm();
                self.to_goal[n as usize] = h;
                in_block = in_block.min(h);
            }
            self.block_to_goal[first + i] = in_block;
            least = least.min(in_block);
        }
        self.region_to_goal[r as usize] = least;
    }

    /// False when no corner of region `r` (learnt) offered from `o` could be queued: `o`'s
    /// cost plus the distance to the region's box plus the region's least distance to the goal
    /// is at or above the bound. The box distance is shrunk by a relative `1e-9` so that it
    /// stays below every corner's distance whatever the rounding.
    fn may_reach(&self, ctx: &Context, o: &Origin, r: u32) -> bool {
        let (lo, hi) = ctx.corners.region_box(r);
        if lo.x > hi.x {
            return false;
        }
        let p = o.pos;
        let gap = Vector::new(
            (lo.x - p.x).max(p.x - hi.x).max(0.0),
            (lo.y - p.y).max(p.y - hi.y).max(0.0),
        );
        o.g + gap.norm() * (1.0 - 1e-9) + self.region_to_goal[r as usize] < self.bound
    }

    /// False when the offer of corner `n` (of a learnt region) from `o` could not be queued:
    /// `o`'s cost plus `n`'s distance to the goal is at or above the bound, or the node the
    /// offer would queue is closed.
    fn may_queue(&self, ctx: &Context, o: &Origin, n: u32) -> bool {
        if o.g + self.to_goal[n as usize] >= self.bound {
            return false;
        }
        let c = &ctx.corners.nodes[n as usize];
        let right = cross(c.pos - o.pos, c.hull.0 + c.hull.1) < 0.0;
        !self.closed_now(2 * n + 2 + u32::from(right))
    }

    /// Queues, from the closed corner node `u`, the vertices of its own obstacles where a taut
    /// path may go on round them: those that are nodes and tangent points of their obstacle
    /// seen from `u` (see [`Search::offer`]; the parent as in [`Search::generate`]).
    fn wrap(&mut self, ctx: &Context, u: u32, k: &mut Counters) {
        let (here, parent) = self.origins(ctx, u);
        for ob in ctx.corners.owners((u - 2) / 2) {
            for v in ctx.corners.of(ob) {
                k.corner_points += 1;
                let d = v.pos - here.pos;
                if v.node == corners::NONE || (d.x == 0.0 && d.y == 0.0) || !v.is_own_tangent(d) {
                    continue;
                }
                if !self.offer(ctx, &here, v.node)
                    && let Some(p) = &parent
                {
                    self.offer(ctx, p, v.node);
                }
            }
        }
    }

    /// Closed node `u` and, when it is a corner, its parent, as origins of offers.
    fn origins<'c>(&self, ctx: &Context<'c>, u: u32) -> (Origin<'c>, Option<Origin<'c>>) {
        let parent = (u > GOAL).then(|| self.origin(ctx, self.parent[u as usize]));
        (self.origin(ctx, u), parent)
    }

    /// Queues corner node `n` reached from closed node `u` when a shortest path could go
    /// `u -> n`: tangent at `n`, and at a corner `u` tangent there and turning round `u`'s
    /// material. True when queued (or already closed).
    fn offer(&mut self, ctx: &Context, o: &Origin, n: u32) -> bool {
        let c = &ctx.corners.nodes[n as usize];
        let d = c.pos - o.pos;
        if (d.x == 0.0 && d.y == 0.0) || !c.is_tangent(d) {
            return false;
        }
        if let Some((at, dir, side)) = o.turn
            && (!at.is_tangent(d) || cross(dir, d) * side < 0.0)
        {
            return false;
        }
        let right = cross(d, c.hull.0 + c.hull.1) < 0.0;
        self.push(2 * n + 2 + u32::from(right), c.pos, o.node, o.g + d.norm());
        true
    }

    /// Closed node `u` as an origin of offers.
    fn origin<'c>(&self, ctx: &Context<'c>, u: u32) -> Origin<'c> {
        Origin {
            node: u,
            pos: self.point(ctx, u),
            g: self.g[u as usize],
            turn: self.turn_rule(ctx, u),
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

fn length(path: &[Point]) -> f64 {
    path.windows(2).map(|s| (s[1] - s[0]).norm()).sum()
}
