//! The last-resort fallback of `heightmap+`: A* over the model's free cells, 8-connected
//! without corner cutting (a diagonal step needs both cells beside it free), from the free
//! cells holding the start to one holding the goal. The path runs start, cell centres, goal;
//! each of its segments lies in one closed free cell or crosses the shared edge or the free
//! vertex of two neighbouring free cells, so it passes the segment check.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use crate::cancel;
use crate::heightmap::model::Model;
use crate::heightmap::supercover::Occupancy;
use crate::planner::Counters;
use scenarios::Point;

/// No parent.
const NONE: u32 = u32::MAX;

/// Reusable per-query state of the grid search.
#[derive(Debug, Clone, Default)]
pub struct GridSearch {
    stamp: Vec<u32>,
    now: u32,
    g: Vec<f64>,
    parent: Vec<u32>,
    closed: Vec<bool>,
    heap: BinaryHeap<Item>,
}

/// A queue item: cell `cell` at cost `g` with `f = g + h`.
#[derive(Debug, Clone, Copy)]
struct Item {
    f: f64,
    g: f64,
    cell: u32,
}

impl PartialEq for Item {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}

impl Eq for Item {}

impl PartialOrd for Item {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Item {
    /// Smallest `f` first, then largest `g`, then lowest cell (a max-heap order).
    fn cmp(&self, o: &Self) -> Ordering {
        o.f.total_cmp(&self.f)
            .then(self.g.total_cmp(&o.g))
            .then(o.cell.cmp(&self.cell))
    }
}

impl GridSearch {
    /// A path from `start` to `goal` (world units) through free cell centres, or `None` when
    /// none exists or the search was cancelled. Counts closed cells as `expansions`.
    pub fn run(
        &mut self,
        m: &Model,
        start: Point,
        goal: Point,
        k: &mut Counters,
    ) -> Option<Vec<Point>> {
        let (cols, rows) = (m.hm.cols(), m.hm.rows());
        let c = m.hm.cell_size();
        self.reset(cols * rows);
        let centre = |n: u32| {
            let (i, j) = (n as usize % cols, n as usize / cols);
            Point::new((i as f64 + 0.5) * c, (j as f64 + 0.5) * c)
        };
        let h = |n: u32| (goal - centre(n)).norm() / c;
        for n in holding(m, start) {
            self.open(n, NONE, 0.0, h(n));
        }
        let targets = holding(m, goal);
        let mut polls = 0u32;
        while let Some(it) = self.heap.pop() {
            let n = it.cell as usize;
            if self.closed[n] {
                continue;
            }
            polls = polls.wrapping_add(1);
            if polls.is_multiple_of(1024) && cancel::requested() {
                return None;
            }
            self.closed[n] = true;
            k.expansions += 1;
            if targets.contains(&it.cell) {
                let mut out = vec![goal];
                let mut at = it.cell;
                while at != NONE {
                    out.push(centre(at));
                    at = self.parent[at as usize];
                }
                out.push(start);
                out.reverse();
                return Some(out);
            }
            let (i, j) = ((n % cols) as i64, (n / cols) as i64);
            for (di, dj) in NEIGHBOURS {
                let (a, b) = (i + di, j + dj);
                if m.hm.blocked(a, b) || m.hm.blocked(a, j) || m.hm.blocked(i, b) {
                    continue;
                }
                let next = (b as usize * cols + a as usize) as u32;
                let step = if di != 0 && dj != 0 {
                    std::f64::consts::SQRT_2
                } else {
                    1.0
                };
                self.open(next, it.cell, it.g + step, h(next));
            }
        }
        None
    }

    fn reset(&mut self, cells: usize) {
        if self.stamp.len() != cells || self.now == u32::MAX {
            self.stamp = vec![0; cells];
            self.g = vec![0.0; cells];
            self.parent = vec![NONE; cells];
            self.closed = vec![false; cells];
            self.now = 0;
        }
        self.now += 1;
        self.heap.clear();
    }

    /// Queues cell `n` reached from `parent` at cost `g` if that is cheaper than before.
    fn open(&mut self, n: u32, parent: u32, g: f64, h: f64) {
        let i = n as usize;
        if self.stamp[i] != self.now {
            self.stamp[i] = self.now;
            self.closed[i] = false;
        } else if self.closed[i] || g >= self.g[i] {
            return;
        }
        self.g[i] = g;
        self.parent[i] = parent;
        self.heap.push(Item {
            f: g + h,
            g,
            cell: n,
        });
    }
}

/// The eight neighbour steps.
const NEIGHBOURS: [(i64, i64); 8] = [
    (1, 0),
    (-1, 0),
    (0, 1),
    (0, -1),
    (1, 1),
    (1, -1),
    (-1, 1),
    (-1, -1),
];

/// The free cells (row-major indices) whose closed square holds `p`.
fn holding(m: &Model, p: Point) -> Vec<u32> {
    let c = m.hm.cell_size();
    let (fx, fy) = (p.x / c, p.y / c);
    let cols = m.hm.cols();
    let mut out = Vec::new();
    if !(fx.is_finite() && fy.is_finite()) {
        return out;
    }
    let (ix, iy) = (fx.floor() as i64, fy.floor() as i64);
    for j in [iy - 1, iy] {
        for i in [ix - 1, ix] {
            let holds =
                fx >= i as f64 && fx <= (i + 1) as f64 && fy >= j as f64 && fy <= (j + 1) as f64;
            if holds && !m.hm.blocked(i, j) {
                out.push((j as usize * cols + i as usize) as u32);
            }
        }
    }
    out
}
