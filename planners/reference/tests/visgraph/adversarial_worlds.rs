//! The fixed worlds of `adversarial.rs`, each named after what it tries to break (the
//! seeded and parametrised ones are in `adversarial_gen.rs`).

use std::f64::consts::PI;

use scenarios::{Obstacle, Point, World};

/// Named worlds.
pub type Worlds = Vec<(String, World)>;

/// The offsets the near-degenerate worlds use.
pub const EPS: [f64; 6] = [1e-12, 1e-10, 1e-9, 1e-8, 1e-7, 1e-6];

pub fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Option<Obstacle> {
    Obstacle::rectangle(x0, y0, x1, y1).ok()
}

pub fn poly(v: &[(f64, f64)]) -> Option<Obstacle> {
    Obstacle::new(v.iter().map(|&(x, y)| Point::new(x, y)).collect()).ok()
}

/// A `w x h` world (cell `w / 10`) of the obstacles that validated.
pub fn world(w: f64, h: f64, obs: Vec<Option<Obstacle>>) -> World {
    World::new(w, h, w / 10.0, obs.into_iter().flatten().collect()).unwrap()
}

/// Vertices `eps` off another obstacle's edge, off the line through two other vertices, off
/// the extension of an edge, off another vertex, and gaps of `eps` between parallel edges;
/// `eps` of both signs (the negative ones overlap and take the fallback).
pub fn near_edge_worlds() -> Worlds {
    let mut out = Vec::new();
    for e in EPS {
        for s in [1.0, -1.0] {
            let d = s * e;
            let tag = |what: &str| format!("{what} {d:e}");
            let obs = vec![
                rect(2., 2., 5., 5.),
                poly(&[(3.5, 5. + d), (4.5, 8.), (2.5, 8.)]),
            ];
            out.push((tag("apex on an edge"), world(10., 10., obs)));
            let obs = vec![
                rect(1., 1., 2., 2.),
                rect(8., 8., 9., 9.),
                poly(&[(5. + d, 5.), (7., 4.), (7., 6.)]),
                poly(&[(3., 3. + 2. * d), (2., 5.), (1., 4.)]),
            ];
            out.push((tag("apex on a bitangent line"), world(10., 10., obs)));
            let obs = vec![rect(2., 2., 4., 4.), rect(6., 4. + d, 8., 6.)];
            out.push((tag("corner on an edge's extension"), world(10., 10., obs)));
            let obs = vec![
                rect(2., 2., 4., 4.),
                rect(4. + e, 2., 6., 4.),
                rect(4. + e, 4. + d, 6., 6.),
                rect(2., 4. + e, 4., 5.),
            ];
            out.push((tag("gaps between parallel edges"), world(10., 10., obs)));
            let obs = vec![
                rect(2., 2., 4., 4.),
                rect(4. + e, 4. + d, 6., 6.),
                poly(&[(4. - e, 4. + e), (3., 7.), (1., 6.)]),
            ];
            out.push((tag("corners near corners"), world(10., 10., obs)));
        }
    }
    out
}

/// Nearly and float-collinear chains of squares, slivers, and 1e-6 obstacles beside big ones.
pub fn chain_sliver_tiny_worlds() -> Worlds {
    let mut out = Vec::new();
    for e in EPS {
        let chain = (0..18)
            .map(|k| {
                let (x, y) = (0.5 + 0.5 * k as f64, 5. + (k * 7 % 3) as f64 * e);
                rect(x, y, x + 0.3, y + 0.3)
            })
            .collect();
        out.push((format!("chain noise {e:e}"), world(10., 10., chain)));
        let tilted = (0..18)
            .map(|k| {
                let t = 0.1 * k as f64;
                let (x, y) = (0.5 + 3. * t, 0.5 + 2. * t + e * (k % 2) as f64);
                poly(&[(x, y), (x + 0.1, y - 0.05), (x + 0.05, y + 0.1)])
            })
            .collect();
        out.push((format!("tilted chain {e:e}"), world(10., 10., tilted)));
        let slivers = vec![
            poly(&[(1., 1.), (9., 1. + e), (5., 1. + 2. * e)]),
            poly(&[(1., 3.), (9., 3.), (9., 3. + e), (1., 3. + e)]),
            poly(&[
                (1., 3. + 2. * e),
                (9., 3. + 2. * e),
                (9., 3. + 3. * e),
                (1., 3. + 3. * e),
            ]),
            poly(&[(1., 5.), (9., 9.), (9. - e, 9. + e)]),
            poly(&[(2., 9.8), (6., 9.5), (6., 9.5 + e)]),
        ];
        out.push((format!("slivers {e:e}"), world(10., 10., slivers)));
        let t = 1e-6;
        let tiny = vec![
            rect(3., 3., 7., 7.),
            rect(7. + e, 5., 7. + e + t, 5. + t),
            rect(5., 7. + e, 5. + t, 7. + e + t),
            rect(7. + e, 7. + e, 7. + e + t, 7. + e + t),
            rect(3. - e - t, 3. - e - t, 3. - e, 3. - e),
            poly(&[(5., 3. - e), (5. + t, 3. - e - t), (5. - t, 3. - e - t)]),
            rect(1., 1., 1. + t, 1. + t),
            rect(9., 9., 9. + t, 9. + t),
        ];
        out.push((format!("tiny beside big {e:e}"), world(10., 10., tiny)));
    }
    out
}

/// A mixed 10 x 10 layout with contacts and near-contacts, scaled by `s`.
fn layout(s: f64, e: f64) -> World {
    let r = |a: f64, b: f64, c: f64, d: f64| rect(a * s, b * s, c * s, d * s);
    let e = e / s;
    let p = |v: &[(f64, f64)]| poly(&v.iter().map(|&(x, y)| (x * s, y * s)).collect::<Vec<_>>());
    let obs = vec![
        r(0., 2., 1., 3.),
        r(e, 4., 1., 5.),
        r(9., 4., 10. - e, 5.),
        r(9., 6., 10., 7.),
        r(3., 10. - e, 4., 10.),
        r(3., 0., 4., e),
        r(9., 9., 10., 10.),
        r(2., 2., 5., 5.),
        p(&[(3.5, 5. + 1e-6), (4.5, 8.), (2.5, 8.)]),
        p(&[(6. + 1e-6, 6.), (8., 5.), (8., 7.)]),
    ];
    world(10. * s, 10. * s, obs)
}

/// Obstacles on, touching and 1e-12..1e-6 off the border, in worlds of size 1e-3 to 1e6.
pub fn scaled_worlds() -> Worlds {
    let mut out = Vec::new();
    for s in [1e-4, 1e-3, 1.0, 1e3, 1e5] {
        for e in [1e-12, 1e-9, 1e-6] {
            out.push((format!("layout x{s:e}, border gap {e:e}"), layout(s, e)));
        }
    }
    out
}

/// Integer grids of squares, checkerboards, cocircular corners, shared and partly shared
/// edges, T-junctions, vertices on edges, border contacts.
pub fn exact_worlds() -> Worlds {
    let mut out = Vec::new();
    let grid = (0..10)
        .flat_map(|i| (0..10).map(move |j| (i as f64, j as f64)))
        .map(|(i, j)| rect(2. * i + 1., 2. * j + 1., 2. * i + 2., 2. * j + 2.))
        .collect();
    out.push(("grid of squares".into(), world(22., 22., grid)));
    let board = (0..10)
        .flat_map(|i| (0..10).map(move |j| (i, j)))
        .filter(|(i, j)| (i + j) % 2 == 0)
        .map(|(i, j)| rect(i as f64 + 1., j as f64 + 1., i as f64 + 2., j as f64 + 2.))
        .collect();
    out.push(("checkerboard".into(), world(12., 12., board)));
    let circle = [
        (3, 4),
        (4, 3),
        (5, 0),
        (0, 5),
        (-3, 4),
        (-4, 3),
        (-5, 0),
        (0, -5),
    ];
    let circ = circle
        .iter()
        .flat_map(|&(a, b)| [(a, b), (-a, -b)])
        .map(|(a, b)| {
            let (x, y) = (10. + a as f64, 10. + b as f64);
            poly(&[
                (x, y),
                (x + (b as f64) * 0.1, y - (a as f64) * 0.1),
                (x + a as f64 * 0.1, y + b as f64 * 0.1),
            ])
        })
        .collect();
    out.push(("cocircular vertices".into(), world(20., 20., circ)));
    let cases: Vec<(&str, Vec<Option<Obstacle>>)> = vec![
        (
            "shared edge",
            vec![rect(2., 2., 4., 4.), rect(4., 2., 6., 4.)],
        ),
        (
            "partly shared edge",
            vec![rect(2., 2., 4., 4.), rect(4., 3., 6., 5.)],
        ),
        (
            "T-junction",
            vec![rect(2., 2., 6., 3.), rect(3., 3., 4., 6.)],
        ),
        (
            "vertex touch",
            vec![rect(2., 2., 4., 4.), rect(4., 4., 6., 6.)],
        ),
        (
            "vertex on a slanted edge",
            vec![
                poly(&[(2., 2.), (6., 2.), (4., 5.)]),
                poly(&[(5., 3.5), (8., 3.), (8., 5.)]),
            ],
        ),
        (
            "border contacts",
            vec![
                rect(0., 0., 2., 2.),
                rect(3., 0., 5., 1.),
                rect(9., 4., 10., 6.),
                poly(&[(0., 5.), (2., 6.), (0., 7.)]),
                poly(&[(5., 10.), (6., 8.), (7., 10.)]),
            ],
        ),
        (
            "fan of triangles at one vertex",
            (0..8)
                .map(|k| {
                    let (a, b) = (k as f64 * PI / 4.0, (k as f64 + 0.5) * PI / 4.0);
                    poly(&[
                        (5., 5.),
                        (5. + 3. * a.cos(), 5. + 3. * a.sin()),
                        (5. + 3. * b.cos(), 5. + 3. * b.sin()),
                    ])
                })
                .collect(),
        ),
        (
            "staircase of shared edges",
            (0..6)
                .map(|k| rect(1. + k as f64, 1. + k as f64, 2. + k as f64, 3. + k as f64))
                .collect(),
        ),
    ];
    for (name, obs) in cases {
        out.push((name.to_string(), world(10., 10., obs)));
    }
    out
}

pub fn pts(v: &[(f64, f64)]) -> Vec<Point> {
    v.iter().map(|&(x, y)| Point::new(x, y)).collect()
}

fn square(c: (f64, f64), r: f64) -> Vec<Point> {
    pts(&[
        (c.0 - r, c.1 - r),
        (c.0 + r, c.1 - r),
        (c.0 + r, c.1 + r),
        (c.0 - r, c.1 + r),
    ])
}

/// Holes, obstacles nested in holes, stars, combs and a spiral.
pub fn shape_worlds() -> Worlds {
    let mut out = Vec::new();
    let c = (10., 10.);
    let nested = vec![
        Obstacle::with_holes(square(c, 8.), vec![square(c, 6.)]).ok(),
        Obstacle::with_holes(square(c, 5.), vec![square(c, 3.)]).ok(),
        Obstacle::with_holes(square(c, 2.), vec![square(c, 1.)]).ok(),
        rect(9.5, 9.5, 10.5, 10.5),
        rect(3., 3., 4., 4.),
    ];
    out.push((
        "nested holes, one overlap".into(),
        world(20., 20., nested.clone()),
    ));
    out.push(("nested holes".into(), world(20., 20., nested[..4].to_vec())));
    let inner = vec![
        Obstacle::with_holes(
            square(c, 8.),
            vec![square((7., 7.), 2.), square((13., 13.), 2.)],
        )
        .ok(),
        rect(6., 6., 8., 7.),
        poly(&[(13., 11.), (15., 13.), (13., 15.), (11., 13.)]),
    ];
    out.push((
        "obstacles touching their hole".into(),
        world(20., 20., inner),
    ));
    let touching = vec![
        Obstacle::with_holes(
            square(c, 8.),
            vec![pts(&[(2., 10.), (10., 4.), (18., 10.), (10., 16.)])],
        )
        .ok(),
        Obstacle::with_holes(square(c, 4.), vec![square(c, 2.), square((10., 13.), 1.)]).ok(),
        poly(&[(10., 4.), (11., 5.), (9., 5.)]),
    ];
    out.push(("holes touching rings".into(), world(20., 20., touching)));
    let star: Vec<(f64, f64)> = (0..20)
        .map(|k| {
            let (a, r) = (k as f64 * PI / 10.0, if k % 2 == 0 { 8. } else { 2. });
            (10. + r * a.cos(), 10. + r * a.sin())
        })
        .collect();
    out.push(("star".into(), world(20., 20., vec![poly(&star)])));
    let mut comb = vec![(1., 1.), (19., 1.), (19., 3.)];
    for k in (0..9).rev() {
        let x = 2. + 2. * k as f64;
        comb.extend([(x + 1., 3.), (x + 1., 18.), (x, 18.), (x, 3.)]);
    }
    comb.push((1., 3.));
    out.push((
        "comb".into(),
        world(20., 20., vec![poly(&comb), rect(3.25, 10., 3.75, 12.)]),
    ));
    let arm = |r0: f64| -> Vec<(f64, f64)> {
        (0..=80)
            .map(|k| {
                let t = k as f64 * 4.0 * PI / 80.0;
                let r = r0 + 0.6 * t;
                (20. + r * t.cos(), 20. + r * t.sin())
            })
            .collect()
    };
    let mut spiral = arm(1.5);
    spiral.extend(arm(0.8).into_iter().rev());
    out.push((
        "spiral".into(),
        world(40., 40., vec![poly(&spiral), rect(19.7, 19.7, 20.3, 20.3)]),
    ));
    out
}
