//! Local material around a boundary point: the angular sectors obstacles occupy next to a point
//! `x`, read from the obstacle edges through `x` (the rays), with exact `orient`-style sign tests.
//!
//! Each edge through `x` gives one or two [`Ray`]s from `x`, each with its obstacle's interior on
//! exactly one side (edges keep the interior on their left). Within one obstacle the rays at `x`
//! have distinct directions and the sector between two consecutive rays (counter-clockwise) is
//! material iff the first one has material on its counter-clockwise side. Material of several
//! obstacles is their union.

use scenarios::Vector;

/// A boundary ray leaving a point along an edge through it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ray {
    /// Direction (any positive length).
    pub dir: Vector,
    /// The obstacle the edge belongs to.
    pub obstacle: u32,
    /// True when the material lies on the counter-clockwise side of the ray, false clockwise.
    pub ccw_material: bool,
}

/// `u x v`: positive when `v` is counter-clockwise of `u`.
pub fn cross(u: Vector, v: Vector) -> f64 {
    u.x * v.y - u.y * v.x
}

/// 0 for directions at counter-clockwise angle `[0, pi)` from `d`, 1 for `[pi, 2 pi)`.
fn half(d: Vector, r: Vector) -> u8 {
    let c = cross(d, r);
    if c > 0.0 || (c == 0.0 && d.dot(&r) > 0.0) {
        0
    } else {
        1
    }
}

/// True when `r1` comes strictly before `r2` counter-clockwise starting at `d` (inclusive).
pub fn ccw_before(d: Vector, r1: Vector, r2: Vector) -> bool {
    let (h1, h2) = (half(d, r1), half(d, r2));
    if h1 != h2 {
        h1 < h2
    } else {
        cross(r1, r2) > 0.0
    }
}

/// True when `r` points the same way as `d`.
pub fn same_direction(d: Vector, r: Vector) -> bool {
    cross(d, r) == 0.0 && d.dot(&r) > 0.0
}

/// For one obstacle's rays at a point: is there material just counter-clockwise of direction
/// `d`, and just clockwise of it? `rays` must be non-empty and of a single obstacle.
pub fn side_material(rays: &[Ray], d: Vector) -> (bool, bool) {
    // `ccw_before` with each ray's half-plane computed once.
    let before = |h1: u8, r1: Vector, h2: u8, r2: Vector| {
        if h1 != h2 {
            h1 < h2
        } else {
            cross(r1, r2) > 0.0
        }
    };
    let (mut first, mut last) = (rays[0], rays[0]);
    let h0 = half(d, first.dir);
    let (mut h_first, mut h_last) = (h0, h0);
    for r in &rays[1..] {
        let h = half(d, r.dir);
        if before(h, r.dir, h_first, first.dir) {
            (first, h_first) = (*r, h);
        }
        if before(h_last, last.dir, h, r.dir) {
            (last, h_last) = (*r, h);
        }
    }
    let ccw = if same_direction(d, first.dir) {
        first.ccw_material
    } else {
        last.ccw_material
    };
    (ccw, !first.ccw_material)
}

/// Union over obstacles of [`side_material`]; `rays` sorted by obstacle.
pub fn union_side_material(rays: &[Ray], d: Vector) -> (bool, bool) {
    let (mut ccw, mut cw) = (false, false);
    for group in rays.chunk_by(|a, b| a.obstacle == b.obstacle) {
        let (a, b) = side_material(group, d);
        ccw |= a;
        cw |= b;
    }
    (ccw, cw)
}

/// The rule at a point strictly inside a segment of direction `d`: blocked when material lies
/// locally in both open half-planes of the segment's line. `rays` sorted by obstacle.
pub fn blocks_passage(rays: &[Ray], d: Vector) -> bool {
    let (mut left, mut right) = union_side_material(rays, d);
    for r in rays {
        let c = cross(d, r.dir);
        left |= c > 0.0;
        right |= c < 0.0;
    }
    left && right
}

/// The rule at a segment's end point, the segment leaving in direction `d`: blocked when
/// material lies just counter-clockwise and just clockwise of `d` (inside material, or along an
/// edge shared by two obstacles). `rays` sorted by obstacle.
pub fn blocks_departure(rays: &[Ray], d: Vector) -> bool {
    let (ccw, cw) = union_side_material(rays, d);
    ccw && cw
}

/// The material hull `(c1, c2)` of a boundary point when the free space around it contains a
/// sector wider than a half-plane: the material then lies within the sector from `c1`
/// counter-clockwise to `c2`, narrower than `pi`. `None` when no free sector is that wide (a
/// reflex or straight boundary point, a pinch, a point inside material) or `rays` is empty.
/// `rays` sorted by obstacle.
pub fn convex_hull_sector(rays: &[Ray]) -> Option<(Vector, Vector)> {
    let d0 = rays.first()?.dir;
    let mut dirs: Vec<Vector> = rays.iter().map(|r| r.dir).collect();
    dirs.sort_by(|a, b| {
        if ccw_before(d0, *a, *b) {
            std::cmp::Ordering::Less
        } else if ccw_before(d0, *b, *a) {
            std::cmp::Ordering::Greater
        } else {
            std::cmp::Ordering::Equal
        }
    });
    dirs.dedup_by(|a, b| same_direction(*a, *b));
    let n = dirs.len();
    let material: Vec<bool> = dirs
        .iter()
        .map(|&d| union_side_material(rays, d).0)
        .collect();
    let k0 = material.iter().position(|&m| m)?;
    // Walk the sectors from a material one; each maximal free run from dirs[s] to dirs[e].
    let mut k = 0;
    while k < n {
        let s = (k0 + k) % n;
        if material[s] {
            k += 1;
            continue;
        }
        let mut len = 0;
        while k + len < n && !material[(k0 + k + len) % n] {
            len += 1;
        }
        let e = (k0 + k + len) % n;
        let (fs, fe) = (dirs[s], dirs[e]);
        if cross(fs, fe) < 0.0 {
            return Some((fe, fs));
        }
        k += len;
    }
    None
}

/// True when direction `r` lies strictly inside the sector from `c1` counter-clockwise to `c2`
/// (narrower than `pi`).
pub fn strictly_inside(c1: Vector, c2: Vector, r: Vector) -> bool {
    cross(c1, r) > 0.0 && cross(r, c2) > 0.0
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ray(x: f64, y: f64, obstacle: u32, ccw_material: bool) -> Ray {
        Ray {
            dir: Vector::new(x, y),
            obstacle,
            ccw_material,
        }
    }

    /// Corner (0, 0) of the square [0, 1]^2: edges to (1, 0) and from (0, 1).
    fn square_corner() -> Vec<Ray> {
        vec![ray(1., 0., 0, true), ray(0., 1., 0, false)]
    }

    #[test]
    fn square_corner_material_is_the_first_quadrant() {
        let rays = square_corner();
        assert!(blocks_departure(&rays, Vector::new(1., 1.)));
        assert!(!blocks_departure(&rays, Vector::new(-1., 1.)));
        assert!(!blocks_departure(&rays, Vector::new(1., 0.)));
        assert!(!blocks_passage(&rays, Vector::new(1., -1.)));
        assert!(blocks_passage(&rays, Vector::new(1., 2.)));
        let (c1, c2) = convex_hull_sector(&rays).unwrap();
        assert!(strictly_inside(c1, c2, Vector::new(1., 1.)));
        assert!(!strictly_inside(c1, c2, Vector::new(-1., 1.)));
    }

    #[test]
    fn pinch_blocks_passage_but_not_departure() {
        let mut rays = square_corner();
        rays.extend([ray(-1., 0., 1, true), ray(0., -1., 1, false)]);
        assert!(blocks_passage(&rays, Vector::new(-1., 1.)));
        assert!(!blocks_departure(&rays, Vector::new(-1., 1.)));
        assert!(convex_hull_sector(&rays).is_none());
    }

    #[test]
    fn shared_edge_blocks_running_along_it() {
        // Point in the middle of the edge y = 0 shared by a block above and one below.
        let rays = vec![
            ray(1., 0., 0, true),
            ray(-1., 0., 0, false),
            ray(-1., 0., 1, true),
            ray(1., 0., 1, false),
        ];
        assert!(blocks_departure(&rays, Vector::new(1., 0.)));
        assert!(blocks_passage(&rays, Vector::new(1., 0.)));
        let single = &rays[..2];
        assert!(!blocks_departure(single, Vector::new(1., 0.)));
        assert!(!blocks_passage(single, Vector::new(1., 0.)));
        assert!(convex_hull_sector(single).is_none());
    }
}
