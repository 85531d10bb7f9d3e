//! `theta-star`: Basic Theta* (Nash, Daniel, Koenig and Felner, AAAI 2007), an any-angle A* on
//! the world's conservative raster ([`scenarios::rasterise`]).
//!
//! Nodes are free cells, placed at their centres, except that the start's and the goal's cells
//! sit at the query's start and goal. Moves go to the 8 neighbours (a diagonal move needs both
//! side cells free). When expanding `u`, a neighbour `v` takes `u`'s parent as its own if the
//! segment between them is clear ("path 2" of the paper), else `u` if the segment `u`-`v` is;
//! costs are Euclidean, the heuristic is the straight distance to the goal.
//!
//! A segment is clear when every cell whose closed square it meets is free; since a blocked
//! cell is one whose closed square meets an obstacle's interior, such a segment never enters
//! an obstacle, so every path is valid in the polygon world. Cell ranges are widened by a
//! relative 1e-9 of the cell size, so rounding can only make the test stricter.
//!
//! Counters: `expansions` = nodes closed, `segment_checks` = clearance tests,
//! `cells_walked` = cells those tests read. Outcomes: `NoPath` when the open list empties
//! (complete on the raster), `Failed("start_cell_blocked" / "goal_cell_blocked")` when an end
//! has no free cell, `Failed("cancelled")` when the harness's time limit passed.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use planners::cancel::{self, Poll};
use planners::{Counters, Outcome, Planner, Prepared, QueryResult};
use scenarios::{Grid, Point, World, rasterise};

/// Basic Theta* on the conservative raster.
pub struct ThetaStar;

impl Planner for ThetaStar {
    fn name(&self) -> &'static str {
        "theta-star"
    }

    fn prepare(&self, world: &World) -> Box<dyn Prepared> {
        Box::new(ThetaPrepared {
            grid: rasterise(world),
        })
    }
}

/// The raster of one world.
struct ThetaPrepared {
    grid: Grid,
}

/// An open-list entry, ordered so the heap pops the lowest `f` (ties: the highest `g`).
#[derive(Clone, Copy, PartialEq)]
struct Open {
    f: f64,
    g: f64,
    node: usize,
}

impl Eq for Open {}

impl Ord for Open {
    fn cmp(&self, other: &Self) -> Ordering {
        other.f.total_cmp(&self.f).then(self.g.total_cmp(&other.g))
    }
}

impl PartialOrd for Open {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

/// One query's search state.
struct Search<'a> {
    grid: &'a Grid,
    start: (usize, Point),
    goal: (usize, Point),
    g: Vec<f64>,
    parent: Vec<usize>,
    closed: Vec<bool>,
    counters: Counters,
}

impl Prepared for ThetaPrepared {
    fn query(&mut self, start: Point, goal: Point) -> QueryResult {
        let grid = &self.grid;
        let Some(s) = grid.free_cell_of(start) else {
            return failed("start_cell_blocked");
        };
        let Some(t) = grid.free_cell_of(goal) else {
            return failed("goal_cell_blocked");
        };
        let n = grid.cols() * grid.rows();
        let mut search = Search {
            grid,
            start: (grid.index(s.0, s.1), start),
            goal: (grid.index(t.0, t.1), goal),
            g: vec![f64::INFINITY; n],
            parent: vec![usize::MAX; n],
            closed: vec![false; n],
            counters: Counters::default(),
        };
        let outcome = search.run();
        QueryResult {
            outcome,
            counters: search.counters,
        }
    }
}

fn failed(why: &'static str) -> QueryResult {
    QueryResult {
        outcome: Outcome::Failed(why),
        counters: Counters::default(),
    }
}

impl Search<'_> {
    fn run(&mut self) -> Outcome {
        let (s, goal) = (self.start.0, self.goal.0);
        self.g[s] = 0.0;
        self.parent[s] = s;
        let mut open = BinaryHeap::new();
        open.push(Open {
            f: self.h(s),
            g: 0.0,
            node: s,
        });
        let mut poll = Poll::new();
        while let Some(Open { g, node: u, .. }) = open.pop() {
            if poll.stop() {
                return Outcome::Failed(cancel::CANCELLED);
            }
            if self.closed[u] || g > self.g[u] {
                continue;
            }
            self.closed[u] = true;
            self.counters.expansions += 1;
            if u == goal {
                return Outcome::Path(self.path());
            }
            for v in self.neighbours(u) {
                if !self.closed[v] {
                    self.relax(u, v, &mut open);
                }
            }
        }
        Outcome::NoPath
    }

    /// Path 2 through `u`'s parent if it sees `v`, else path 1 through `u` if `u` sees `v`.
    fn relax(&mut self, u: usize, v: usize, open: &mut BinaryHeap<Open>) {
        let p = self.parent[u];
        let via = if self.clear(p, v) {
            p
        } else if self.clear(u, v) {
            u
        } else {
            return;
        };
        let g = self.g[via] + dist(self.pos(via), self.pos(v));
        if g < self.g[v] {
            self.g[v] = g;
            self.parent[v] = via;
            open.push(Open {
                f: g + self.h(v),
                g,
                node: v,
            });
        }
    }

    fn h(&self, node: usize) -> f64 {
        dist(self.pos(node), self.goal.1)
    }

    /// Where a node sits: the query's start or goal in their cells, else the cell's centre.
    fn pos(&self, node: usize) -> Point {
        if node == self.start.0 {
            return self.start.1;
        }
        if node == self.goal.0 {
            return self.goal.1;
        }
        let cols = self.grid.cols();
        self.grid.cell_centre(node % cols, node / cols)
    }

    /// The free 8-neighbours of `node`, diagonals only between two free side cells.
    fn neighbours(&self, node: usize) -> Vec<usize> {
        let cols = self.grid.cols();
        let (i, j) = ((node % cols) as i64, (node / cols) as i64);
        let free = |di: i64, dj: i64| !self.grid.is_blocked(i + di, j + dj);
        let mut out = Vec::with_capacity(8);
        for (di, dj) in [
            (1, 0),
            (1, 1),
            (0, 1),
            (-1, 1),
            (-1, 0),
            (-1, -1),
            (0, -1),
            (1, -1),
        ] {
            let side_cells_free = di == 0 || dj == 0 || (free(di, 0) && free(0, dj));
            if free(di, dj) && side_cells_free {
                let (ni, nj) = ((i + di) as usize, (j + dj) as usize);
                out.push(self.grid.index(ni, nj));
            }
        }
        out
    }

    /// Whether the segment between nodes `a` and `b` meets only free closed squares.
    fn clear(&mut self, a: usize, b: usize) -> bool {
        self.counters.segment_checks += 1;
        let (p, q) = (self.pos(a), self.pos(b));
        let c = self.grid.cell_size();
        let slack = 1e-9;
        let (x0, x1) = (p.x.min(q.x) / c, p.x.max(q.x) / c);
        let first = (x0 - slack).floor() as i64;
        let last = (x1 + slack).floor() as i64;
        for i in first..=last {
            // The part of the segment over column i's closed x-range.
            let (lo, hi) = ((i as f64).max(x0), ((i + 1) as f64).min(x1));
            let (y0, y1) = y_range(p, q, lo * c, hi * c);
            let (y0, y1) = (y0 / c, y1 / c);
            for j in (y0 - slack).floor() as i64..=(y1 + slack).floor() as i64 {
                self.counters.cells_walked += 1;
                if self.grid.is_blocked(i, j) {
                    return false;
                }
            }
        }
        true
    }

    /// The waypoints from the start to the goal along the parents.
    fn path(&self) -> Vec<Point> {
        let mut nodes = vec![self.goal.0];
        while let Some(&n) = nodes.last() {
            if n == self.start.0 {
                break;
            }
            nodes.push(self.parent[n]);
        }
        nodes.iter().rev().map(|&n| self.pos(n)).collect()
    }
}

/// The least and greatest y of the segment `p`-`q` over `x` in `[lo, hi]`.
fn y_range(p: Point, q: Point, lo: f64, hi: f64) -> (f64, f64) {
    if p.x == q.x {
        return (p.y.min(q.y), p.y.max(q.y));
    }
    let y_at = |x: f64| {
        let t = ((x - p.x) / (q.x - p.x)).clamp(0.0, 1.0);
        p.y + t * (q.y - p.y)
    };
    let (a, b) = (y_at(lo), y_at(hi));
    (a.min(b), a.max(b))
}

fn dist(a: Point, b: Point) -> f64 {
    (a - b).norm()
}
