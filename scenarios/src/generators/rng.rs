//! The generators' only source of randomness: a PCG stream (`rand_pcg::Pcg64Mcg`, seeded with
//! `SeedableRng::seed_from_u64`) read through its raw `next_u64()`, with every derived draw
//! (uniform f64, bounded integers, picks, shuffles) defined here. Nothing goes through `rand`'s
//! distribution APIs, whose algorithms may change between versions, so a (family, params, seed)
//! triple yields bit-identical scenarios on any machine.

use rand_core::{Rng, SeedableRng};
use rand_pcg::Pcg64Mcg;

/// A seeded random stream with the few draws the generators need.
pub(crate) struct GenRng {
    inner: Pcg64Mcg,
}

/// 2^-53: the spacing of the uniform f64 grid in [0, 1).
const UNIT_STEP: f64 = 1.0 / 9_007_199_254_740_992.0;

impl GenRng {
    /// A stream seeded from `seed` (rand_core's documented, value-stable `seed_from_u64`).
    pub(crate) fn new(seed: u64) -> Self {
        GenRng {
            inner: Pcg64Mcg::seed_from_u64(seed),
        }
    }

    /// The next raw 64-bit word.
    pub(crate) fn next_u64(&mut self) -> u64 {
        self.inner.next_u64()
    }

    /// Uniform in `[0, 1)`: the top 53 bits of one word times 2^-53 (exact, no rounding).
    pub(crate) fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * UNIT_STEP
    }

    /// Uniform in `[lo, hi)` (`lo <= hi`, both finite); `lo` when they are equal.
    pub(crate) fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    /// Uniform integer in `[0, n)` by rejection (unbiased); 0 when `n == 0`.
    pub(crate) fn below(&mut self, n: u64) -> u64 {
        if n <= 1 {
            return 0;
        }
        let limit = (u64::MAX / n) * n;
        loop {
            let x = self.next_u64();
            if x < limit {
                return x % n;
            }
        }
    }

    /// Uniform integer in the inclusive range `[lo, hi]` (`lo <= hi`).
    pub(crate) fn int_in(&mut self, lo: usize, hi: usize) -> usize {
        lo + self.below((hi - lo) as u64 + 1) as usize
    }

    /// One element of a non-empty slice, uniformly.
    pub(crate) fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[self.below(items.len() as u64) as usize]
    }

    /// Shuffles in place (Fisher-Yates, from the back).
    pub(crate) fn shuffle<T>(&mut self, items: &mut [T]) {
        for k in (1..items.len()).rev() {
            let m = self.below(k as u64 + 1) as usize;
            items.swap(k, m);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_seed_same_stream_and_pinned_first_word() {
        let (mut a, mut b) = (GenRng::new(7), GenRng::new(7));
        let first = a.next_u64();
        // Pinned: a change here means rand_pcg changed its stream, and every scenario with it.
        assert_eq!(first, 12_726_360_963_827_698_830);
        assert_eq!(first, b.next_u64());
        assert_ne!(first, GenRng::new(8).next_u64());
    }

    #[test]
    fn unit_stays_in_range_and_below_is_bounded() {
        let mut r = GenRng::new(1);
        for _ in 0..10_000 {
            let u = r.unit();
            assert!((0.0..1.0).contains(&u));
            assert!(r.below(7) < 7);
            let k = r.int_in(3, 5);
            assert!((3..=5).contains(&k));
        }
        assert_eq!(r.below(0), 0);
        assert_eq!(r.below(1), 0);
    }

    #[test]
    fn below_covers_every_value() {
        let mut r = GenRng::new(2);
        let mut seen = [0usize; 5];
        for _ in 0..5_000 {
            seen[r.below(5) as usize] += 1;
        }
        assert!(seen.iter().all(|&c| c > 800), "{seen:?}");
    }

    #[test]
    fn shuffle_is_a_permutation() {
        let mut r = GenRng::new(3);
        let mut v: Vec<u32> = (0..50).collect();
        r.shuffle(&mut v);
        let mut sorted = v.clone();
        sorted.sort();
        assert_eq!(sorted, (0..50).collect::<Vec<_>>());
        assert_ne!(v, sorted);
    }
}
