//! A memo of the passage rule at contact points of axis-parallel segments, for the contact
//! rules of [`crate::visgraph::contacts::contacts_allow`].
//!
//! On warehouse-like maps most segment checks that reach the contact rules run along a row of
//! collinear shelf edges, and the many pairs of nodes on one such line pass the same vertices
//! again and again. For a segment `p q` with `p.y == q.y` (or `p.x == q.x`), the verdict of
//! the passage rule at a contact point `x` strictly inside it depends on `x` and on the
//! segment's direction (`+x`, `-x`, `+y` or `-y`) only, so it is computed once per point and
//! direction and looked up afterwards:
//! - `d = q - p` has one exact zero component, so every `orient` and cross product the rules
//!   evaluate against `d` (`orient(p, q, v)`, `cross(d, r)`, `d . r`, and `orient(a, b, p)` of
//!   an edge with a vertex at `x`) is one product of two coordinate differences minus an exact
//!   zero: its sign is exact as long as the product neither underflows to zero nor overflows.
//!   That holds when every coordinate involved is `0` or has a magnitude in
//!   `[1e-140, 1e140]` ([`in_range`]): a non-zero difference of two such numbers is at least
//!   about `2e-156`, so a product of two is at least about `4e-312`, still a (subnormal)
//!   non-zero, and at most about `4e280`. The world's coordinates are checked once, the
//!   segment's ends per segment.
//! - With exact signs, the edges that give rays at such an `x` are exactly the edges with a
//!   vertex at `x` (each a contact whatever the segment, as `x` lies strictly between `p` and
//!   `q` on their line) and the edges along the line through `x` (collinear, each touching
//!   every segment of the line through `x`); an edge through `x` at an angle has both
//!   vertices off the line and gives no ray there. So the rays at `x`, hence the rule's
//!   verdict, are the same for every such segment.
//!
//! The contact rules return the conjunction of the rules at all contact points (the first
//! failing point ends the scan), so a looked-up verdict gives the same answer as a computed
//! one.

use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

use scenarios::Point;

/// The smallest and largest magnitude of a non-zero coordinate for which the memo is exact.
const LOW: f64 = 1e-140;
const HIGH: f64 = 1e140;

/// True when `c` is `0` or its magnitude lies in `[1e-140, 1e140]`.
pub fn in_range(c: f64) -> bool {
    c == 0.0 || (c.abs() >= LOW && c.abs() <= HIGH)
}

/// The direction class of segment `p q` when it is axis-parallel and its ends are in range
/// ([`in_range`]): `0` for `+x`, `1` for `-x`, `2` for `+y`, `3` for `-y`; `None` otherwise.
pub fn axis_class(p: Point, q: Point) -> Option<u8> {
    if !(in_range(p.x) && in_range(p.y) && in_range(q.x) && in_range(q.y)) {
        return None;
    }
    if p.y == q.y && p.x != q.x {
        Some(u8::from(q.x < p.x))
    } else if p.x == q.x && p.y != q.y {
        Some(2 + u8::from(q.y < p.y))
    } else {
        None
    }
}

/// A multiplicative hash of the two coordinate words (the keys are exact bit patterns, so no
/// collision resistance is needed).
#[derive(Debug, Clone, Copy, Default)]
pub struct PointHasher(u64);

impl Hasher for PointHasher {
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.write_u64(u64::from(b));
        }
    }

    fn write_u64(&mut self, v: u64) {
        self.0 = (self.0.rotate_left(5) ^ v).wrapping_mul(0x517c_c1b7_2722_0a95);
    }

    fn finish(&self) -> u64 {
        self.0
    }
}

/// The passage verdicts found so far: per point, two bits per direction class (known,
/// blocked); and the same bits per edge end (`2 * edge + 0` for its start, `+ 1` for its
/// end), copied from the points on first use, so the bitangent checks read them without
/// hashing.
#[derive(Debug, Clone, Default)]
pub struct PassageMemo {
    pub(crate) verdicts: HashMap<(u64, u64), u8, BuildHasherDefault<PointHasher>>,
    /// The per-end bits, allocated on first use while recording.
    ends: Vec<u8>,
    /// The number of edges.
    edges: usize,
    /// Whether [`PassageMemo::set`] records (only while the graph is built).
    recording: bool,
}

/// The key of point `x`, with `-0.0` taken as `0.0` (they are the same point to every rule).
fn key(x: Point) -> (u64, u64) {
    ((x.x + 0.0).to_bits(), (x.y + 0.0).to_bits())
}

impl PassageMemo {
    /// An empty memo for `edges` edges.
    pub fn new(edges: usize) -> Self {
        PassageMemo {
            verdicts: HashMap::default(),
            ends: Vec::new(),
            edges,
            recording: false,
        }
    }

    /// Starts (`true`) or stops recording new verdicts; lookups work either way.
    pub fn record(&mut self, on: bool) {
        self.recording = on;
    }

    /// Whether new verdicts are recorded.
    pub fn recording(&self) -> bool {
        self.recording
    }

    /// [`PassageMemo::get`] at `x`, the start (`end == 0`) or end (`end == 1`) of edge `edge`.
    pub fn get_end(&mut self, edge: u32, end: usize, x: Point, class: u8) -> Option<bool> {
        if self.ends.is_empty() {
            // Outside a build nothing is allocated: the point verdicts are read as they are.
            if !self.recording {
                return self.get(x, class);
            }
            self.ends = vec![0; 2 * self.edges];
        }
        let slot = &mut self.ends[2 * edge as usize + end];
        let bits = *slot >> (2 * class);
        if bits & 1 == 1 {
            return Some(bits & 2 == 2);
        }
        let bits = self.verdicts.get(&key(x))? >> (2 * class);
        if bits & 1 == 0 {
            return None;
        }
        *slot |= (bits & 3) << (2 * class);
        Some(bits & 2 == 2)
    }

    /// Whether the passage rule blocks at `x` for direction class `class`, if known.
    pub fn get(&self, x: Point, class: u8) -> Option<bool> {
        let bits = self.verdicts.get(&key(x))? >> (2 * class);
        (bits & 1 == 1).then_some(bits & 2 == 2)
    }

    /// Records that the passage rule at `x` blocks (or not) for direction class `class`, when
    /// recording.
    pub fn set(&mut self, x: Point, class: u8, blocked: bool) {
        if !self.recording {
            return;
        }
        let bits = (1 | (u8::from(blocked) << 1)) << (2 * class);
        *self.verdicts.entry(key(x)).or_insert(0) |= bits;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn classes_and_ranges() {
        let p = Point::new;
        assert_eq!(axis_class(p(1., 2.), p(3., 2.)), Some(0));
        assert_eq!(axis_class(p(3., 2.), p(1., 2.)), Some(1));
        assert_eq!(axis_class(p(1., 2.), p(1., 5.)), Some(2));
        assert_eq!(axis_class(p(1., 5.), p(1., 2.)), Some(3));
        assert_eq!(axis_class(p(1., 2.), p(3., 4.)), None);
        assert_eq!(axis_class(p(1., 2.), p(1., 2.)), None);
        assert_eq!(axis_class(p(1e-200, 2.), p(3., 2.)), None);
        assert_eq!(axis_class(p(0., 2e200), p(3., 2e200)), None);
        assert!(in_range(0.0) && in_range(-0.0) && in_range(-1e-140) && !in_range(1e-141));
    }

    #[test]
    fn memo_keeps_each_class_apart_and_merges_signed_zeros() {
        let mut m = PassageMemo::new(0);
        let x = Point::new(0.0, 4.0);
        m.set(x, 0, true);
        assert_eq!(m.get(x, 0), None, "not recording");
        m.record(true);
        m.set(x, 0, true);
        m.set(Point::new(-0.0, 4.0), 3, false);
        assert_eq!(m.get(x, 0), Some(true));
        assert_eq!(m.get(x, 3), Some(false));
        assert_eq!(m.get(x, 1), None);
        assert_eq!(m.get(Point::new(-0.0, 4.0), 0), Some(true));
    }

    #[test]
    fn edge_ends_read_the_point_verdicts() {
        let mut m = PassageMemo::new(3);
        let x = Point::new(2.0, 4.0);
        assert_eq!(m.get_end(1, 1, x, 2), None);
        assert!(m.ends.is_empty(), "nothing allocated outside a build");
        m.record(true);
        assert_eq!(m.get_end(1, 1, x, 2), None);
        m.set(x, 2, false);
        m.set(x, 1, true);
        assert_eq!(m.get_end(1, 1, x, 2), Some(false));
        assert_eq!(m.get_end(1, 1, x, 1), Some(true));
        assert_eq!(m.get_end(1, 1, x, 0), None);
        assert_eq!(m.get_end(2, 0, x, 1), Some(true));
        assert_eq!(m.ends[3], 0b01_11_00, "classes 1 and 2 copied to the slot");
    }
}
