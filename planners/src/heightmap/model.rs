//! What both height-map planners share: the prepared model (raster, [`HeightMap`], free-space
//! components), the endpoint check, the segment check that lists the regions a segment meets,
//! and the side-of-line arithmetic of Eq. 2 and Operation 3.
//!
//! Free-space components are 4-connected components of free cells: two free cells that share
//! only a corner, with both other cells blocked, meet at a pinch a path may not pass, and if one
//! of the other cells is free the pair is 4-connected through it. So two points are joined by a
//! valid grid path exactly when some free cell holding the one and some free cell holding the
//! other lie in one component; when none do, `NoPath` is proven (for the grid model).

use crate::heightmap::map::HeightMap;
use crate::heightmap::runs::label_both;
use crate::heightmap::supercover::{Occupancy, walk};
use crate::planner::Counters;
use scenarios::{Point, World, rasterise};

/// The prepared environment model of a height-map planner.
#[derive(Debug, Clone)]
pub struct Model {
    /// The three-dimensional-like map.
    pub hm: HeightMap,
    comp: Vec<u32>,
    /// Distance tolerance in world units: `1e-9 x max(W, H)` of the grid.
    pub tol: f64,
}

const NONE: u32 = u32::MAX;

impl Model {
    /// Rasterises `world` and builds its height map and free-space components (one labelling
    /// scan gives the blocked regions and the free components).
    pub fn new(world: &World) -> Model {
        let grid = rasterise(world);
        let (cols, rows) = (grid.cols(), grid.rows());
        let [(free, _), (blocked, count)] =
            label_both(grid.cells(), cols, rows, [false, true], [true, true]);
        let hm = HeightMap::from_runs(&grid, &blocked, count);
        let tol = 1e-9 * (cols.max(rows) as f64) * hm.cell_size();
        let mut comp = vec![NONE; cols * rows];
        for run in &free {
            let row = run.j as usize * cols;
            comp[row + run.s as usize..row + run.e as usize].fill(run.label);
        }
        Model { hm, comp, tol }
    }

    /// The components of the free cells whose closed square holds `p` (up to four, `NONE`
    /// padded).
    fn components_of(&self, p: Point) -> [u32; 4] {
        let mut out = [NONE; 4];
        let c = self.hm.cell_size();
        let (fx, fy) = (p.x / c, p.y / c);
        if !(fx.is_finite() && fy.is_finite()) {
            return out;
        }
        let (ix, iy) = (fx.floor() as i64, fy.floor() as i64);
        let mut n = 0;
        for j in [iy - 1, iy] {
            for i in [ix - 1, ix] {
                let holds = fx >= i as f64
                    && fx <= (i + 1) as f64
                    && fy >= j as f64
                    && fy <= (j + 1) as f64;
                if holds && !self.hm.blocked(i, j) {
                    out[n] = self.comp[j as usize * self.hm.cols() + i as usize];
                    n += 1;
                }
            }
        }
        out
    }

    /// True when `start` and `goal` lie in closed free cells of one free-space component.
    pub fn connected(&self, start: Point, goal: Point) -> bool {
        let (a, b) = (self.components_of(start), self.components_of(goal));
        a.iter().any(|&x| x != NONE && b.contains(&x))
    }

    /// True when the grid vertex at world point `p` is a corner of at least one free cell (so a
    /// path can stand on it).
    pub fn corner_is_free(&self, p: Point) -> bool {
        let c = self.hm.cell_size();
        let (i, j) = ((p.x / c).round() as i64, (p.y / c).round() as i64);
        [(i - 1, j - 1), (i, j - 1), (i - 1, j), (i, j)]
            .iter()
            .any(|&(a, b)| !self.hm.blocked(a, b))
    }
}

/// Reusable segment-check state: the regions the last checked segment met, in travel order.
#[derive(Debug, Clone, Default)]
pub struct Scan {
    stamp: Vec<u32>,
    now: u32,
    /// Regions met by the last [`Scan::check`], each once, in the order met.
    pub met: Vec<u32>,
    /// True when the last segment met the outside of the grid.
    pub outside: bool,
}

impl Scan {
    /// Checks the segment `a -> b` (world units). With `all` it walks the whole segment and
    /// lists every region met; without, it stops at the first. Counts one segment check and the
    /// cells walked. Returns true when the segment is clear.
    pub fn check(&mut self, m: &Model, a: Point, b: Point, all: bool, k: &mut Counters) -> bool {
        let n = m.hm.regions().len();
        if self.stamp.len() != n {
            self.stamp = vec![0; n];
            self.now = 0;
        }
        self.now = self.now.wrapping_add(1);
        if self.now == 0 {
            self.stamp.iter_mut().for_each(|s| *s = 0);
            self.now = 1;
        }
        self.met.clear();
        self.outside = false;
        let c = m.hm.cell_size();
        let (met, stamp, now, outside) =
            (&mut self.met, &mut self.stamp, self.now, &mut self.outside);
        let stats = walk(&m.hm, (a.x / c, a.y / c), (b.x / c, b.y / c), |i, j| {
            match m.hm.region_at(i, j) {
                Some(r) if stamp[r] != now => {
                    stamp[r] = now;
                    met.push(r as u32);
                }
                Some(_) => {}
                None => *outside = true,
            }
            all
        });
        k.segment_checks += 1;
        k.cells_walked += stats.cells;
        self.met.is_empty() && !self.outside
    }
}

/// Per-query marks over a fixed set of items (regions, corners): `mark` says whether the item was
/// new this query.
#[derive(Debug, Clone, Default)]
pub struct Marks {
    stamp: Vec<u32>,
    now: u32,
    fresh: u64,
}

impl Marks {
    /// Starts a new query over `n` items.
    pub fn reset(&mut self, n: usize) {
        if self.stamp.len() != n || self.now == u32::MAX {
            self.stamp = vec![0; n];
            self.now = 0;
        }
        self.now += 1;
        self.fresh = 0;
    }

    /// Marks item `x` (below `n`); true when it was not marked yet this query.
    pub fn mark(&mut self, x: usize) -> bool {
        let fresh = self.stamp[x] != self.now;
        self.stamp[x] = self.now;
        self.fresh += u64::from(fresh);
        fresh
    }

    /// How many items were marked this query.
    pub fn count(&self) -> u64 {
        self.fresh
    }

    /// True when item `x` is marked this query.
    pub fn is_marked(&self, x: usize) -> bool {
        self.stamp[x] == self.now
    }
}

/// Which side of the directed line `a -> b` the region's peak is on (Eq. 2's second factor):
/// the sign of `orient(a, b, highest)`, or, when the peak lies on the line (within `tol`), minus
/// the side holding fewer of the region's cells, so that the inferior side (the opposite sign) is
/// the side with fewer cells (ties: the right side is inferior).
pub fn peak_side(m: &Model, r: usize, a: Point, b: Point) -> f64 {
    let reg = &m.hm.regions()[r];
    let len = (b - a).norm();
    let o = scenarios::math::orient(a, b, reg.highest);
    if o.abs() > m.tol * len {
        return o.signum();
    }
    let c = m.hm.cell_size();
    let mut balance = 0i64;
    for j in reg.jmin..=reg.jmax {
        for i in reg.imin..=reg.imax {
            if m.hm.region_at(i64::from(i), i64::from(j)) == Some(r) {
                let p = Point::new((f64::from(i) + 0.5) * c, (f64::from(j) + 0.5) * c);
                balance += scenarios::math::orient(a, b, p).signum() as i64;
            }
        }
    }
    if balance < 0 { -1.0 } else { 1.0 }
}

#[cfg(test)]
mod tests {
    use super::*;
    use scenarios::Obstacle;

    fn model(obstacles: Vec<Obstacle>) -> Model {
        Model::new(&World::new(20.0, 20.0, 1.0, obstacles).unwrap())
    }

    fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Obstacle {
        Obstacle::rectangle(x0, y0, x1, y1).unwrap()
    }

    #[test]
    fn marks_count_fresh_items_per_query() {
        let mut m = Marks::default();
        m.reset(3);
        assert!(m.mark(1) && !m.mark(1) && m.mark(2));
        assert_eq!(m.count(), 2);
        m.reset(3);
        assert!(!m.is_marked(1) && m.mark(1));
        assert_eq!(m.count(), 1);
    }

    #[test]
    fn components_and_corners() {
        let m = model(vec![rect(-1.0, 8.0, 21.0, 10.0), rect(4.0, 2.0, 6.0, 4.0)]);
        assert!(!m.connected(Point::new(2.0, 2.0), Point::new(2.0, 15.0)));
        assert!(m.connected(Point::new(2.0, 2.0), Point::new(15.0, 5.0)));
        assert!(
            !m.connected(Point::new(5.0, 3.0), Point::new(15.0, 5.0)),
            "inside a block"
        );
        assert!(m.corner_is_free(Point::new(4.0, 2.0)));
        assert!(!m.corner_is_free(Point::new(5.0, 3.0)));
        assert!(
            !m.corner_is_free(Point::new(0.0, 9.0)),
            "buried in the wall and the border"
        );
    }

    #[test]
    fn scan_lists_regions_in_the_order_met() {
        let m = model(vec![rect(12.0, 4.0, 14.0, 6.0), rect(4.0, 4.0, 6.0, 6.0)]);
        let (a, b) = (Point::new(1.0, 5.5), Point::new(19.0, 5.5));
        let mut scan = Scan::default();
        let mut k = Counters::default();
        assert!(!scan.check(&m, a, b, true, &mut k));
        let first = m.hm.region_at(4, 5).unwrap() as u32;
        let second = m.hm.region_at(12, 5).unwrap() as u32;
        assert_eq!(scan.met, [first, second]);
        assert!(!scan.check(&m, b, a, false, &mut k));
        assert_eq!(scan.met, [second]);
        assert!(scan.check(&m, a, Point::new(1.0, 19.0), true, &mut k));
        assert_eq!(k.segment_checks, 3);
    }

    #[test]
    fn peak_on_the_line_puts_the_inferior_side_where_fewer_cells_are() {
        // An upside-down L; the horizontal line through its highest point has more of its
        // cells above than below.
        let m = model(vec![rect(4.0, 2.0, 6.0, 12.0), rect(6.0, 10.0, 12.0, 12.0)]);
        let peak = m.hm.regions()[0].highest;
        let (a, b) = (Point::new(0.0, peak.y), Point::new(20.0, peak.y));
        assert!(peak.y < 9.0, "{peak:?}");
        // More cells lie above (left of a -> b) than below, so the peak counts as left (+1).
        let above = scenarios::math::orient(a, b, Point::new(9.0, 11.0)).signum();
        assert_eq!(peak_side(&m, 0, a, b), above);
        assert_eq!(peak_side(&m, 0, b, a), -above);
    }
}
