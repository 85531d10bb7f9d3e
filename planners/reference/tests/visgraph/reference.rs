//! The fast `visgraph` against the frozen plain implementation
//! (the `visgraph-reference` crate): identical statuses and lengths within 1e-9 on seeded
//! 1000 x 1000 rectangle worlds (10 to 200 rectangles), on every generator family at 40
//! obstacles, and on small degenerate integer worlds (touching, collinear, past the border).

use planners::{Outcome, Planner, VisGraph};
use proptest::prelude::*;
use scenarios::generators::{Family, GenParams, generate};
use scenarios::{Obstacle, Point, World};
use visgraph_reference::ReferenceVisGraph;

/// Runs both planners on every query; `Err` names the first disagreement.
pub fn agree(world: &World, queries: &[(Point, Point)]) -> Result<(), String> {
    let mut fast = VisGraph.prepare(world);
    let mut slow = ReferenceVisGraph.prepare(world);
    let length = |p: &[Point]| p.windows(2).map(|w| (w[1] - w[0]).norm()).sum::<f64>();
    for &(s, g) in queries {
        let (a, b) = (fast.query(s, g).outcome, slow.query(s, g).outcome);
        let same = match (&a, &b) {
            (Outcome::Path(p), Outcome::Path(q)) => {
                p[0] == s && p[p.len() - 1] == g && (length(p) - length(q)).abs() <= 1e-9
            }
            _ => a == b,
        };
        if !same {
            return Err(format!("{s:?} -> {g:?}: fast {a:?}, reference {b:?}"));
        }
    }
    Ok(())
}

/// SplitMix64 in `[0, 1)`.
fn unit(state: &mut u64) -> f64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
}

/// `count` non-overlapping rectangles (sides 10 to 50) in 1000 x 1000 and `queries` free pairs;
/// with `snap` the coordinates are integers and rectangles may touch (degenerate contacts).
pub fn rectangles(
    count: usize,
    queries: usize,
    seed: u64,
    snap: bool,
) -> (World, Vec<(Point, Point)>) {
    let mut st = seed;
    let mut r = |lo: f64, hi: f64| {
        let v = lo + (hi - lo) * unit(&mut st);
        if snap { v.round() } else { v }
    };
    let mut boxes: Vec<[f64; 4]> = Vec::new();
    for _ in 0..count * 20 {
        if boxes.len() == count {
            break;
        }
        let (w, h) = (r(10.0, 50.0), r(10.0, 50.0));
        let (x, y) = (r(0.0, 1000.0 - w), r(0.0, 1000.0 - h));
        let b = [x, y, x + w, y + h];
        if boxes
            .iter()
            .all(|o| b[0] >= o[2] || o[0] >= b[2] || b[1] >= o[3] || o[1] >= b[3])
        {
            boxes.push(b);
        }
    }
    let obstacles = boxes
        .iter()
        .map(|b| Obstacle::rectangle(b[0], b[1], b[2], b[3]).unwrap())
        .collect();
    let world = World::new(1000.0, 1000.0, 1.0, obstacles).unwrap();
    let mut pairs = Vec::new();
    let mut pts: Vec<Point> = boxes.iter().map(|b| Point::new(b[0], b[1])).collect();
    while pairs.len() < queries {
        let p = Point::new(r(0.0, 1000.0), r(0.0, 1000.0));
        if world.is_free(p) {
            // Every third query starts at a vertex, so endpoints on the boundary are covered.
            let s = if pairs.len() % 3 == 2 {
                pts.pop().unwrap_or(p)
            } else {
                p
            };
            pairs.push((s, p));
        }
    }
    (world, pairs)
}

#[test]
fn seeded_rectangle_worlds_agree() {
    for k in 0..20u64 {
        let count = [10, 50, 100, 200][k as usize % 4];
        let (world, queries) = rectangles(count, 10, 1000 + k, k % 2 == 1);
        agree(&world, &queries).unwrap_or_else(|e| panic!("seed {k}, {count} rectangles: {e}"));
    }
}

#[test]
fn every_family_at_40_obstacles_agrees() {
    for fam in Family::ALL {
        for seed in 0..3 {
            let mut p = GenParams::new(fam, 40, seed);
            p.queries = 10;
            let Ok(sc) = generate(&p) else { continue };
            let q: Vec<_> = sc.queries.iter().map(|q| (q.start, q.goal)).collect();
            agree(&sc.world, &q).unwrap_or_else(|e| panic!("{}: {e}", sc.id));
        }
    }
}

/// A rectangle or a triangle on integer coordinates, possibly past the border.
pub fn obstacle() -> impl Strategy<Value = Option<Obstacle>> {
    let rect = (-1i32..12, -1i32..12, 1i32..7, 1i32..7).prop_map(|(x, y, w, h)| {
        let (x, y) = (x as f64, y as f64);
        Obstacle::rectangle(x, y, x + w as f64, y + h as f64).ok()
    });
    let tri = proptest::collection::vec((-1i32..13, -1i32..13), 3).prop_map(|v| {
        Obstacle::new(
            v.iter()
                .map(|&(x, y)| Point::new(x as f64, y as f64))
                .collect(),
        )
        .ok()
    });
    prop_oneof![2 => rect, 1 => tri]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn small_degenerate_worlds_agree(obs in proptest::collection::vec(obstacle(), 1..=10),
                                     cands in proptest::collection::vec((0i32..=24, 0i32..=24), 12)) {
        let world = World::new(12.0, 12.0, 1.0, obs.into_iter().flatten().collect()).unwrap();
        let free: Vec<Point> = cands
            .into_iter()
            .map(|(x, y)| Point::new(x as f64 / 2.0, y as f64 / 2.0))
            .filter(|&p| world.is_free(p))
            .collect();
        let q: Vec<_> = free.windows(2).map(|w| (w[0], w[1])).collect();
        if let Err(e) = agree(&world, &q) {
            prop_assert!(false, "{e}\nworld: {:?}", world.obstacles());
        }
    }

    #[test]
    fn random_rectangle_worlds_agree(count in 1usize..=200, seed in any::<u64>(), snap in any::<bool>()) {
        let (world, queries) = rectangles(count, 4, seed, snap);
        if let Err(e) = agree(&world, &queries) {
            prop_assert!(false, "{count} rectangles, seed {seed}, snap {snap}: {e}");
        }
    }
}
