//! The graph build of [`crate::visgraph`]: every pair of convex vertices that is bitangent at
//! both ends and mutually visible becomes an edge.
//!
//! How it is fast, with every verdict equal to a plain pairwise check:
//! - The bitangent test runs over a structure-of-arrays copy of the nodes (position and material
//!   hull), with the same floating-point operations as [`crate::visgraph::Node::is_tangent`]
//!   but branch-free, so it vectorises; it rejects about three quarters of all pairs.
//! - The surviving candidates of a node are visited in angular order (a counting sort into 64
//!   sectors of the pseudo-angle), and before a full
//!   segment check each is tested against the few edges that most recently blocked a candidate
//!   of that node (a proper crossing of any edge blocks, so this shortcut never changes a
//!   verdict). Neighbouring directions are usually blocked by the same obstacle.
//! - A candidate that passes that cache is next tested against the edge whose crossing last
//!   blocked a segment ending at the same far node (found by an earlier node's segment check):
//!   the blocker is often near the far end, where the near-end cache cannot know it. A hit
//!   also enters the near-end cache, as the segment check's edge would have. This saves about
//!   an eighth of the segment checks on the peers' reference map.
//! - The segment check is [`Visibility::check_tangent`]: both ends are nodes and the pair is
//!   bitangent, so contacts at the ends need no analysis.
//! - The mask's survivors are compacted without a branch per pair (a quarter survive, in no
//!   predictable pattern, and mispredicted branches cost more than the unconditional stores).
//! - Segments are always checked from the lower to the higher node index, as the plain build
//!   does, so even near-degenerate `orient` signs are evaluated identically.
//! - The segment predicate records its passage verdicts along axes during the build
//!   ([`Visibility::record_passages`]), so rows of collinear edges are analysed once per point.

use crate::cancel;
use crate::visgraph::Node;
pub use crate::visgraph::blockers::Blockers;
use crate::visgraph::blockers::FarBlocker;
use crate::visgraph::visibility::{Sight, Visibility};

/// Node positions and hull directions as separate arrays.
struct Soa {
    x: Vec<f64>,
    y: Vec<f64>,
    ax: Vec<f64>,
    ay: Vec<f64>,
    bx: Vec<f64>,
    by: Vec<f64>,
}

impl Soa {
    fn new(nodes: &[Node]) -> Self {
        let col = |f: fn(&Node) -> f64| nodes.iter().map(f).collect::<Vec<f64>>();
        Soa {
            x: col(|n| n.pos.x),
            y: col(|n| n.pos.y),
            ax: col(|n| n.hull.0.x),
            ay: col(|n| n.hull.0.y),
            bx: col(|n| n.hull.1.x),
            by: col(|n| n.hull.1.y),
        }
    }

    /// Writes into `mask[j - i - 1]`, for every `j > i`, whether the pair `(i, j)` is
    /// bitangent at both ends (`Node::is_tangent` of `pos_j - pos_i` at `i` and at `j`), and
    /// returns how many entries it wrote. Contract: `mask` holds at least `n - i - 1` entries.
    fn tangent_mask(&self, i: usize, mask: &mut [bool]) -> usize {
        let (xi, yi) = (self.x[i], self.y[i]);
        let (ax, ay, bx, by) = (self.ax[i], self.ay[i], self.bx[i], self.by[i]);
        let s = i + 1;
        let len = self.x.len() - s;
        let mask = &mut mask[..len];
        let (x, y) = (&self.x[s..], &self.y[s..]);
        let (cx, cy, dx, dy) = (&self.ax[s..], &self.ay[s..], &self.bx[s..], &self.by[s..]);
        let (x, y, cx, cy, dx, dy) = (
            &x[..len],
            &y[..len],
            &cx[..len],
            &cy[..len],
            &dx[..len],
            &dy[..len],
        );
        for k in 0..len {
            let (rx, ry) = (x[k] - xi, y[k] - yi);
            // cross(c1, r) and cross(r, c2) at both ends; r is strictly inside the hull (or
            // its mirror, for -r) iff both are non-zero with one sign.
            let (s1, s2) = (ax * ry - ay * rx, rx * by - ry * bx);
            let (t1, t2) = (cx[k] * ry - cy[k] * rx, rx * dy[k] - ry * dx[k]);
            let bad_i = (s1 > 0.0) & (s2 > 0.0) | (s1 < 0.0) & (s2 < 0.0);
            let bad_j = (t1 > 0.0) & (t2 > 0.0) | (t1 < 0.0) & (t2 < 0.0);
            mask[k] = !(bad_i | bad_j);
        }
        len
    }
}

/// The bitangent visibility graph as compressed rows: `(offsets, targets)`, row `k` being
/// `targets[offsets[k]..offsets[k + 1]]` of (neighbour, Euclidean length), in the order the
/// plain build found them. When the thread's cancellation flag is set ([`crate::cancel`],
/// polled once per node) the build stops and the rows are incomplete.
pub fn build_rows(nodes: &[Node], vis: &mut Visibility) -> (Vec<u32>, Vec<(u32, f64)>) {
    let n = nodes.len();
    let soa = Soa::new(nodes);
    let mut pairs: Vec<(u32, u32, f64)> = Vec::new();
    let mut mask = vec![false; n];
    let mut hits = vec![0u32; n + 1];
    let mut cands: Vec<(u8, u32)> = Vec::new();
    let mut order: Vec<u32> = Vec::new();
    let mut far = vec![FarBlocker::default(); n];
    vis.record_passages(true);
    for i in 0..n {
        if cancel::requested() {
            break;
        }
        let pa = nodes[i].pos;
        let len = soa.tangent_mask(i, &mut mask);
        // Branch-free compaction of the surviving indices (the mask is unpredictable).
        let mut count = 0;
        for (k, &m) in mask[..len].iter().enumerate() {
            hits[count] = (i + 1 + k) as u32;
            count += usize::from(m);
        }
        cands.clear();
        cands.extend(hits[..count].iter().map(|&j| {
            let j = j as usize;
            let angle = pseudo_angle(soa.x[j] - pa.x, soa.y[j] - pa.y);
            (sector_of(angle), j as u32)
        }));
        sector_sort(&cands, &mut order);
        let mut blockers = Blockers::default();
        for &j in &order {
            let pb = nodes[j as usize].pos;
            let j = j as usize;
            if blockers.blocks(pa, pb, pb) {
                continue;
            }
            if far[j].blocks(pa, pb) {
                blockers.insert(&far[j].edge, pa);
                continue;
            }
            match vis.check_tangent(pa, pb, true, true) {
                Sight::Free => {
                    let c = (pb - pa).norm();
                    pairs.push((i as u32, j as u32, c));
                }
                Sight::Crossed(e) => {
                    let e = vis.grid().edges()[e as usize];
                    blockers.insert(&e, pa);
                    far[j] = FarBlocker::new(e, pb);
                }
                Sight::Touched => {}
            }
        }
    }
    vis.record_passages(false);
    compress(n, &pairs)
}

/// Compressed rows of the undirected edges `pairs` over `n` nodes (a counting sort).
pub fn compress(n: usize, pairs: &[(u32, u32, f64)]) -> (Vec<u32>, Vec<(u32, f64)>) {
    let mut offsets = vec![0u32; n + 1];
    for &(i, j, _) in pairs {
        offsets[i as usize + 1] += 1;
        offsets[j as usize + 1] += 1;
    }
    for k in 0..n {
        offsets[k + 1] += offsets[k];
    }
    let mut next = offsets[..n].to_vec();
    let mut targets = vec![(0u32, 0.0); pairs.len() * 2];
    let mut put = |from: u32, to: u32, c: f64| {
        let slot = &mut next[from as usize];
        targets[*slot as usize] = (to, c);
        *slot += 1;
    };
    for &(i, j, c) in pairs {
        put(i, j, c);
        put(j, i, c);
    }
    (offsets, targets)
}

/// How many angular sectors candidates are bucketed into (a counting sort by pseudo-angle).
const SECTORS: usize = 64;

/// The sector of pseudo-angle `angle` (in `[0, 4)`) that candidates are bucketed by.
pub fn sector_of(angle: f64) -> u8 {
    // `angle` is in [0, 4]; the `i32` cast is the cheapest saturating one.
    ((angle * 16.0) as i32).min(SECTORS as i32 - 1) as u8
}

/// Writes the candidates' node ids into `out` grouped by sector, sectors counter-clockwise.
fn sector_sort(cands: &[(u8, u32)], out: &mut Vec<u32>) {
    let mut start = [0u32; SECTORS + 1];
    for &(s, _) in cands {
        start[s as usize + 1] += 1;
    }
    for k in 0..SECTORS {
        start[k + 1] += start[k];
    }
    out.clear();
    out.resize(cands.len(), 0);
    for &(s, j) in cands {
        let slot = &mut start[s as usize];
        out[*slot as usize] = j;
        *slot += 1;
    }
}

/// A monotone stand-in for the angle of `(x, y)` in `[0, 4)` (the "diamond angle"), cheaper
/// than `atan2`; only used to order candidates.
pub fn pseudo_angle(x: f64, y: f64) -> f64 {
    let t = y / (x.abs() + y.abs());
    if x < 0.0 {
        2.0 - t
    } else if t < 0.0 {
        4.0 + t
    } else {
        t + 0.0 // turns -0.0 into 0.0, so the bit patterns sort like the values
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use scenarios::{Point, Vector};

    #[test]
    fn pseudo_angle_is_monotone_in_the_true_angle() {
        let mut last = -1.0;
        for k in 0..360 {
            let a = (k as f64).to_radians();
            let v = pseudo_angle(a.cos(), a.sin());
            assert!(v > last && (0.0..4.0).contains(&v), "{k}: {v}");
            last = v;
        }
    }

    #[test]
    fn tangent_mask_equals_is_tangent() {
        let node = |x: f64, y: f64, a: (f64, f64), b: (f64, f64)| Node {
            pos: Point::new(x, y),
            hull: (Vector::new(a.0, a.1), Vector::new(b.0, b.1)),
        };
        let mut nodes = Vec::new();
        for k in 0..40 {
            let (x, y) = ((k * 7 % 13) as f64, (k * 5 % 11) as f64);
            let hulls = [
                ((1., 0.), (0., 1.)),
                ((0., -1.), (1., 0.)),
                ((-1., 1.), (-1., -1.)),
            ];
            let (a, b) = hulls[k % 3];
            nodes.push(node(x, y + k as f64 * 0.01, a, b));
        }
        let soa = Soa::new(&nodes);
        let mut mask = vec![false; nodes.len()];
        for i in 0..nodes.len() {
            let len = soa.tangent_mask(i, &mut mask);
            assert_eq!(len, nodes.len() - i - 1);
            for (k, &m) in mask[..len].iter().enumerate() {
                let j = i + 1 + k;
                let r = nodes[j].pos - nodes[i].pos;
                assert_eq!(
                    m,
                    nodes[i].is_tangent(r) && nodes[j].is_tangent(r),
                    "{i} {j}"
                );
            }
        }
    }
}
