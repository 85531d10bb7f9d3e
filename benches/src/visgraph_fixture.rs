//! The `visgraph` bench fixture: seeded non-overlapping rectangles in a 1000 x 1000 workspace
//! and free query pairs, shared by the criterion bench and the profiling driver.

use scenarios::{Obstacle, Point, World};

/// SplitMix64: a tiny seeded generator, so the fixtures need no extra dependency.
struct SplitMix(u64);

impl SplitMix {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }

    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

/// `count` non-overlapping rectangles (sides 10 to 60, at least 2 apart) and 32 free queries.
pub fn fixture(count: usize, seed: u64) -> (World, Vec<(Point, Point)>) {
    let mut rng = SplitMix(seed);
    let mut boxes: Vec<[f64; 4]> = Vec::new();
    while boxes.len() < count {
        let (w, h) = (rng.range(10.0, 60.0), rng.range(10.0, 60.0));
        let (x, y) = (rng.range(0.0, 1000.0 - w), rng.range(0.0, 1000.0 - h));
        let b = [x, y, x + w, y + h];
        let apart = |o: &[f64; 4]| {
            b[0] > o[2] + 2.0 || o[0] > b[2] + 2.0 || b[1] > o[3] + 2.0 || o[1] > b[3] + 2.0
        };
        if boxes.iter().all(apart) {
            boxes.push(b);
        }
    }
    let obstacles = boxes
        .iter()
        .map(|b| Obstacle::rectangle(b[0], b[1], b[2], b[3]).expect("valid rectangle"))
        .collect();
    let world = World::new(1000.0, 1000.0, 1.0, obstacles).expect("valid world");
    let mut free = || loop {
        let p = Point::new(rng.range(0.0, 1000.0), rng.range(0.0, 1000.0));
        if world.is_free(p) {
            return p;
        }
    };
    let queries = (0..32).map(|_| (free(), free())).collect();
    (world, queries)
}

/// A warehouse-like world of 801 overlapping rectangles on 321 x 123 (the size of the MovingAI
/// `warehouse-20-40-10-2-2` map): 10 x 20 shelf blocks, each 4 rectangles of 6 x 2 overlapping
/// their neighbour by 1 unit (a 21 x 2 block), 31 units apart in x and 6 in y, plus one wall of
/// 3 x 60 overlapping the shelves of column 5; and 32 free queries (`seed`).
pub fn warehouse(seed: u64) -> (World, Vec<(Point, Point)>) {
    let mut obstacles = Vec::with_capacity(801);
    for row in 0..20 {
        for col in 0..10 {
            let (x0, y0) = (5.0 + 31.0 * col as f64, 2.0 + 6.0 * row as f64);
            for k in 0..4 {
                let x = x0 + 5.0 * k as f64;
                obstacles.push(Obstacle::rectangle(x, y0, x + 6.0, y0 + 2.0).expect("valid"));
            }
        }
    }
    obstacles.push(Obstacle::rectangle(158.0, 3.0, 161.0, 63.0).expect("valid"));
    let world = World::new(321.0, 123.0, 1.0, obstacles).expect("valid world");
    let queries = free_queries(&world, &mut SplitMix(seed));
    (world, queries)
}

/// The fig14 preset's densest world: 100 `mixed` obstacles (overlapping rectangles, convex
/// polygons and circles) on 100 x 100, and 32 free queries (`seed`).
pub fn fig14(seed: u64) -> (World, Vec<(Point, Point)>) {
    use scenarios::generators::{Family, GenParams, generate};
    let world = generate(&GenParams::new(Family::Mixed, 100, seed))
        .expect("100 mixed obstacles on 100 x 100")
        .world;
    let queries = free_queries(&world, &mut SplitMix(seed));
    (world, queries)
}

/// 32 uniform free start/goal pairs of `world`.
fn free_queries(world: &World, rng: &mut SplitMix) -> Vec<(Point, Point)> {
    let (w, h) = (world.width(), world.height());
    let mut free = || loop {
        let p = Point::new(rng.range(0.0, w), rng.range(0.0, h));
        if world.is_free(p) {
            return p;
        }
    };
    (0..32).map(|_| (free(), free())).collect()
}
