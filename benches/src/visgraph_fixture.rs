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
