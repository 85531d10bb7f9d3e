//! Hash sets and maps keyed by a pair of `u32` (a search node and a region, or the two ends of
//! an edge), for the corner search's per-query memos.
//!
//! The key is packed into one `u64` and hashed by one wide multiplication folded to 64 bits,
//! which spreads both halves over the low bits the table indexes by. The keys are node and
//! region indices of one prepared world, not adversarial input, so `std`'s DoS-resistant
//! SipHash buys nothing here and costs several times more per lookup. The hasher folds any
//! sequence of `u64` words the same way, so it also serves `prepare`'s map from a vertex's
//! coordinate bits to its node ([`super::corners`]).

use std::collections::{HashMap, HashSet};
use std::hash::{BuildHasherDefault, Hasher};

/// A set of `u32` pairs.
pub type PairSet = HashSet<u64, BuildHasherDefault<PairHasher>>;

/// A map from `u32` pairs to `V`.
pub type PairMap<V> = HashMap<u64, V, BuildHasherDefault<PairHasher>>;

/// The key of the pair `(a, b)`.
pub fn key(a: u32, b: u32) -> u64 {
    (u64::from(a) << 32) | u64::from(b)
}

/// A multiply-fold hasher for packed pair keys.
#[derive(Debug, Clone, Copy, Default)]
pub struct PairHasher(u64);

/// An odd constant with well-mixed bits (2^64 over the golden ratio).
const MIX: u64 = 0x9E37_79B9_7F4A_7C15;

impl Hasher for PairHasher {
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.write_u64(u64::from(b));
        }
    }

    fn write_u64(&mut self, x: u64) {
        let wide = u128::from(self.0 ^ x) * u128::from(MIX);
        self.0 = (wide as u64) ^ ((wide >> 64) as u64);
    }

    fn finish(&self) -> u64 {
        self.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pairs_differing_in_either_half_are_distinct_and_found() {
        let mut set = PairSet::default();
        for a in 0..40 {
            for b in 0..40 {
                assert!(set.insert(key(a, b)));
            }
        }
        assert_eq!(set.len(), 1600);
        assert!(!set.insert(key(3, 7)));
        assert!(set.contains(&key(39, 0)) && !set.contains(&key(40, 0)));
        assert_ne!(key(1, 2), key(2, 1));
    }

    #[test]
    fn the_hash_spreads_the_high_half_over_the_low_bits() {
        let low = |a: u32| {
            let mut h = PairHasher::default();
            h.write_u64(key(a, 5));
            h.finish() & 0xff
        };
        let distinct: HashSet<u64> = (0..64).map(low).collect();
        assert!(distinct.len() > 32, "{} distinct low bytes", distinct.len());
    }
}
