//! A coarse uniform grid over the graph nodes, for linking the start of a `visgraph` query
//! lazily: a cell's nodes enter the open list only when the open list's best `f` reaches a
//! lower bound of `|start - v| + |v - goal|` over the cell, so the many start edges far off the
//! start-goal ellipse are never built.

use std::cmp::Ordering;

use scenarios::Point;

/// Nodes bucketed by cell, with each cell's bounding box (compressed rows of node ids).
#[derive(Debug, Clone)]
pub struct NodeCells {
    boxes: Vec<(Point, Point)>,
    offsets: Vec<u32>,
    items: Vec<u32>,
}

/// A cell waiting to be opened, keyed by its lower bound (smallest first in a max-heap).
#[derive(Debug, Clone, Copy)]
pub struct Pending {
    /// A lower bound of `|start - v| + |v - goal|` for every node `v` of the cell, below the
    /// floating-point value of that sum.
    pub bound: f64,
    /// The cell.
    pub cell: u32,
}

impl PartialEq for Pending {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl Eq for Pending {}
impl PartialOrd for Pending {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Pending {
    fn cmp(&self, other: &Self) -> Ordering {
        other.bound.total_cmp(&self.bound)
    }
}

impl NodeCells {
    /// Buckets `points` into about `points.len() / 16` cells (about 16 nodes a cell: fewer
    /// cells make the per-query bounds cheaper, more make them tighter) over their bounding box.
    pub fn new(points: &[Point]) -> Self {
        let side = ((points.len() as f64 / 16.0).sqrt().ceil() as usize).max(1);
        let (mut lo, mut hi) = (
            Point::new(f64::MAX, f64::MAX),
            Point::new(f64::MIN, f64::MIN),
        );
        for p in points {
            lo = Point::new(lo.x.min(p.x), lo.y.min(p.y));
            hi = Point::new(hi.x.max(p.x), hi.y.max(p.y));
        }
        let span = |a: f64, b: f64| ((b - a) / side as f64).max(f64::MIN_POSITIVE);
        let (w, h) = (span(lo.x, hi.x), span(lo.y, hi.y));
        let cell_of = |p: &Point| {
            let c = (((p.x - lo.x) / w) as usize).min(side - 1);
            let r = (((p.y - lo.y) / h) as usize).min(side - 1);
            r * side + c
        };
        let mut offsets = vec![0u32; side * side + 1];
        for p in points {
            offsets[cell_of(p) + 1] += 1;
        }
        for k in 0..side * side {
            offsets[k + 1] += offsets[k];
        }
        let mut next = offsets[..side * side].to_vec();
        let mut items = vec![0u32; points.len()];
        let mut boxes = vec![
            (
                Point::new(f64::MAX, f64::MAX),
                Point::new(f64::MIN, f64::MIN)
            );
            side * side
        ];
        for (k, p) in points.iter().enumerate() {
            let c = cell_of(p);
            items[next[c] as usize] = k as u32;
            next[c] += 1;
            let b = &mut boxes[c];
            b.0 = Point::new(b.0.x.min(p.x), b.0.y.min(p.y));
            b.1 = Point::new(b.1.x.max(p.x), b.1.y.max(p.y));
        }
        NodeCells {
            boxes,
            offsets,
            items,
        }
    }

    /// Appends to `out` every non-empty cell with its bound for the query `start -> goal`.
    pub fn pending(&self, start: Point, goal: Point, out: &mut Vec<Pending>) {
        for (k, &(lo, hi)) in self.boxes.iter().enumerate() {
            if self.offsets[k] == self.offsets[k + 1] {
                continue;
            }
            let dist = |p: Point| {
                let dx = (lo.x - p.x).max(p.x - hi.x).max(0.0);
                let dy = (lo.y - p.y).max(p.y - hi.y).max(0.0);
                (dx * dx + dy * dy).sqrt()
            };
            // The true sum is at least the box distances; the factor covers rounding.
            let bound = (dist(start) + dist(goal)) * (1.0 - 1e-9);
            out.push(Pending {
                bound,
                cell: k as u32,
            });
        }
    }

    /// The node ids of cell `k`.
    pub fn nodes(&self, k: u32) -> &[u32] {
        let k = k as usize;
        &self.items[self.offsets[k] as usize..self.offsets[k + 1] as usize]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_node_is_in_one_cell_and_bounds_are_below_the_sum() {
        let pts: Vec<Point> = (0..97)
            .map(|k| Point::new((k * 37 % 101) as f64, (k * 53 % 89) as f64 * 0.7))
            .collect();
        let cells = NodeCells::new(&pts);
        let (s, g) = (Point::new(-5.0, 3.0), Point::new(40.0, 80.0));
        let mut pending = Vec::new();
        cells.pending(s, g, &mut pending);
        let mut seen = vec![0; pts.len()];
        for c in &pending {
            for &v in cells.nodes(c.cell) {
                seen[v as usize] += 1;
                let p = pts[v as usize];
                assert!(c.bound <= (s - p).norm() + (p - g).norm());
            }
        }
        assert!(seen.iter().all(|&n| n == 1));
    }
}
