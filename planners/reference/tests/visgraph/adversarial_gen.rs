//! The seeded and parametrised worlds of `adversarial.rs`: large random rectangle and convex
//! worlds, near-collinear triangles kept while the world meshes, zippers (corridors as wide as
//! the apex offsets) and translated copies of small worlds.

use std::f64::consts::PI;

use scenarios::{Obstacle, Point, World};

use super::adversarial_worlds::{EPS, Worlds, poly, pts, rect, world};

/// SplitMix64 in `[0, 1)`.
fn unit(state: &mut u64) -> f64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
}

/// One obstacle per cell of a square grid over 1000 x 1000 (`n` cells used), made by `shape`
/// from the cell's corner, its size and the generator.
fn per_cell(
    n: usize,
    seed: u64,
    shape: impl Fn(f64, f64, f64, &mut u64) -> Option<Obstacle>,
) -> World {
    let k = (n as f64).sqrt().ceil() as usize;
    let c = 1000.0 / k as f64;
    let mut st = seed;
    let obs: Vec<Option<Obstacle>> = (0..n)
        .map(|m| shape((m % k) as f64 * c, (m / k) as f64 * c, c, &mut st))
        .collect();
    World::new(1000., 1000., 1.0, obs.into_iter().flatten().collect()).unwrap()
}

/// `n` rectangles in 1000 x 1000, one per grid cell; a fraction `touch` of the sides lie `gap` inside the cell's
/// border (with `gap` 0 neighbours touch, share edge parts and meet at T-junctions).
pub fn random_rectangles(n: usize, seed: u64, touch: f64, gap: f64) -> World {
    per_cell(n, seed, |x, y, c, st| {
        let mut lo = |o: f64| {
            if unit(st) < touch {
                o + gap
            } else {
                o + 0.4 * c * unit(st)
            }
        };
        let (x0, y0) = (lo(x), lo(y));
        let mut hi = |o: f64, l: f64| {
            if unit(st) < touch {
                o + c
            } else {
                l + (0.1 + 0.5 * unit(st)) * (o + c - l)
            }
        };
        rect(x0, y0, hi(x, x0), hi(y, y0))
    })
}

/// `n` random convex polygons (5 to 9 vertices) in 1000 x 1000, one inside each grid cell's
/// inscribed circle.
pub fn random_convex(n: usize, seed: u64) -> World {
    per_cell(n, seed, |x, y, c, st| {
        let m = 5 + (unit(st) * 5.0) as usize;
        let mut a: Vec<f64> = (0..m).map(|_| unit(st) * 2.0 * PI).collect();
        a.sort_by(f64::total_cmp);
        let r = c * (0.1 + 0.4 * unit(st));
        let (cx, cy) = (x + c / 2.0, y + c / 2.0);
        poly(
            &a.iter()
                .map(|t| (cx + r * t.cos(), cy + r * t.sin()))
                .collect::<Vec<_>>(),
        )
    })
}

/// Up to `n` triangles in a 12 x 12 world, added one by one only while the world still
/// meshes (no crossings or overlaps): lattice triangles, triangles with a vertex `eps` off the
/// segment between two vertices already there (possibly of different obstacles), and
/// triangles with a vertex `eps` from one already there.
pub fn near_collinear_world(seed: u64, n: usize) -> World {
    let mut st = seed;
    let mut obs: Vec<Obstacle> = Vec::new();
    let mut verts: Vec<Point> = pts(&[(0., 0.), (12., 0.), (12., 12.), (0., 12.)]);
    for _ in 0..n * 6 {
        if obs.len() == n {
            break;
        }
        let eps =
            EPS[(unit(&mut st) * 6.0) as usize] * if unit(&mut st) < 0.5 { 1.0 } else { -1.0 };
        let pick = |st: &mut u64| verts[(unit(st) * verts.len() as f64) as usize];
        let a = match (unit(&mut st) * 3.0) as usize {
            0 => Point::new(
                (unit(&mut st) * 11.0).floor(),
                (unit(&mut st) * 11.0).floor(),
            ),
            1 => {
                let (p, q) = (pick(&mut st), pick(&mut st));
                let t = 0.2 + 0.6 * unit(&mut st);
                let d = q - p;
                let len = d.norm().max(1e-300);
                p + d * t + scenarios::Vector::new(-d.y, d.x) * (eps / len)
            }
            _ => pick(&mut st) + scenarios::Vector::new(eps, eps * (unit(&mut st) - 0.5)),
        };
        let r = 0.3 + 1.5 * unit(&mut st);
        let (u, v) = (unit(&mut st) * 2.0 * PI, 0.4 + 2.0 * unit(&mut st));
        let b = a + scenarios::Vector::new(r * u.cos(), r * u.sin());
        let c = a + scenarios::Vector::new(r * (u + v).cos(), r * (u + v).sin());
        let inside = |p: Point| (0.0..=12.0).contains(&p.x) && (0.0..=12.0).contains(&p.y);
        if !(inside(a) && inside(b) && inside(c)) {
            continue;
        }
        let Ok(o) = Obstacle::new(vec![a, b, c]) else {
            continue;
        };
        obs.push(o);
        let w = World::new(12., 12., 1., obs.clone()).unwrap();
        if planners::reference_support::Mesh::new(&w).is_none() {
            obs.pop();
        } else {
            verts.extend([a, b, c]);
        }
    }
    World::new(12., 12., 1., obs).unwrap()
}

/// `world`'s obstacles moved by `(dx, dy)` into a `w x h` workspace (cell `w / 10`); the
/// obstacles that no longer validate after rounding are dropped.
pub fn shifted(world: &World, dx: f64, dy: f64, w: f64, h: f64) -> World {
    let mv = |r: &[Point]| {
        r.iter()
            .map(|p| Point::new(p.x + dx, p.y + dy))
            .collect::<Vec<_>>()
    };
    let obs: Vec<Option<Obstacle>> = world
        .obstacles()
        .iter()
        .map(|o| {
            Obstacle::with_holes(mv(o.outer()), o.holes().iter().map(|r| mv(r)).collect()).ok()
        })
        .collect();
    self::world(w, h, obs)
}

/// A zipper: `n` teeth below and `n` above a line of slope `slope` through `(0.5, 5)`, apexes
/// off the line by `delta(k)` (lower teeth below, upper above; 0 puts them on it), so that
/// visibility along the line runs through a corridor as wide as the offsets.
pub fn zipper(n: usize, slope: f64, delta: impl Fn(usize) -> f64) -> World {
    let mut obs = Vec::new();
    let step = 9.0 / n as f64;
    let line = |x: f64| 5.0 + slope * (x - 0.5);
    for k in 0..n {
        let x = 0.5 + step * k as f64;
        let (xu, d) = (x + step / 2.0, delta(k));
        obs.push(poly(&[
            (x - step / 4.0, line(x) - 1.0),
            (x + step / 4.0, line(x) - 1.0),
            (x, line(x) - d),
        ]));
        obs.push(poly(&[
            (xu + step / 4.0, line(xu) + 1.0),
            (xu - step / 4.0, line(xu) + 1.0),
            (xu, line(xu) + delta(k + n)),
        ]));
    }
    world(10., 10., obs)
}

/// Zippers with apex offsets `d` (fixed, varying by tooth 0..4 d, or mixed with 1e-12 and
/// 1e-9) for each `d` in `deltas`, level and tilted.
pub fn zipper_worlds(deltas: &[f64]) -> Worlds {
    let mut out = Vec::new();
    for slope in [0.0, 0.3, -0.1 / 3.0] {
        for &d in deltas {
            out.push((
                format!("zipper slope {slope} delta {d:e}"),
                zipper(20, slope, |_| d),
            ));
            let vary = move |k: usize| d * ((k * 7 % 5) as f64);
            out.push((
                format!("zipper slope {slope} varying delta {d:e}"),
                zipper(25, slope, vary),
            ));
            let mixed = move |k: usize| [0.0, d, 1e-12, 1e-9][k % 4];
            out.push((
                format!("zipper slope {slope} mixed {d:e}"),
                zipper(30, slope, mixed),
            ));
        }
    }
    out
}

/// A 10 x 10 grid of near-unit squares at odd integer corners in 22 x 22, each corner moved
/// by `d` times 0..4 (a pattern of period 5 in its indices, with multiplier `m`), so square
/// sides in one row or column are nearly collinear.
pub fn perturbed_grid(d: f64, m: usize) -> World {
    let obs = (0..10)
        .flat_map(|i| (0..10).map(move |j| (i, j)))
        .filter_map(|(i, j)| {
            let (x, y) = (2. * i as f64 + 1., 2. * j as f64 + 1.);
            let o = |k: usize| d * ((k * m % 5) as f64);
            Obstacle::new(pts(&[
                (x, y + o(i + 3 * j)),
                (x + 1. + o(i * j + 1), y + o(i + 3 * j + 1)),
                (x + 1. + o(i + j + 2), y + 1. + o(2 * i + j)),
                (x + o(i + 5 * j), y + 1. + o(i + j + 4)),
            ]))
            .ok()
        })
        .collect();
    World::new(22., 22., 1., obs).unwrap()
}

/// `world` rotated by `angle` (radians, in `[0, pi/2]`) about the origin and moved into the
/// workspace rectangle that holds it, every coordinate then rounded to a multiple of `1 / scale`
/// (as a text file with that many decimals would); obstacles that no longer validate are
/// dropped.
pub fn rotated(world: &World, angle: f64, scale: f64) -> World {
    let (c, s) = (angle.cos(), angle.sin());
    let (w, h) = (world.width(), world.height());
    let rot = |p: &Point| {
        let (x, y) = (p.x * c - p.y * s + h * s, p.x * s + p.y * c);
        Point::new((x * scale).round() / scale, (y * scale).round() / scale)
    };
    let ring = |r: &[Point]| r.iter().map(rot).collect::<Vec<_>>();
    let obs: Vec<Obstacle> = world
        .obstacles()
        .iter()
        .filter_map(|o| {
            Obstacle::with_holes(ring(o.outer()), o.holes().iter().map(|r| ring(r)).collect()).ok()
        })
        .collect();
    World::new(w * c + h * s, w * s + h * c, 1.0, obs).unwrap()
}

/// A 10 x 10 grid of unit squares at odd integer corners in 22 x 22, every corner moved by
/// independent uniform offsets in `[-d, d]` (SplitMix64 from `seed`).
pub fn jittered_grid(d: f64, seed: u64) -> World {
    let mut st = seed;
    let mut j = || (unit(&mut st) - 0.5) * 2.0 * d;
    let mut obs = Vec::new();
    for i in 0..10 {
        for k in 0..10 {
            let (x, y) = (2. * i as f64 + 1., 2. * k as f64 + 1.);
            let v = [(x, y), (x + 1., y), (x + 1., y + 1.), (x, y + 1.)];
            obs.push(poly(&v.map(|(a, b)| (a + j(), b + j()))));
        }
    }
    World::new(22., 22., 1., obs.into_iter().flatten().collect()).unwrap()
}
