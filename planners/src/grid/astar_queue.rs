//! The open list of the grid A* ([`crate::grid::astar_search`]): a circular bucket queue on
//! `f`, buckets of [`WIDTH`] units, whose current bucket is a sorted stack.
//!
//! A key is the packed `f << 80 | h << 32 | node` of the search, popped lowest first. The
//! heuristic is consistent and a move costs at most `DIAGONAL`, so every key pushed has an `f`
//! at least the `f` of the last pop and at most `2 * DIAGONAL` above it (`h` changes by at most
//! the move's cost). So the live keys span fewer than [`BUCKETS`] buckets, and a circular array
//! of them never wraps onto a live one. A key pushed for a later bucket waits, unsorted, in that
//! bucket's vector; when every lower bucket is empty, the vector is sorted on the whole key
//! (lowest at the end) and becomes the stack that pops come from. A key pushed into the current
//! bucket is placed by insertion from the top of the stack: it nearly always has the popped
//! key's `f` and a lower `h` (a successor on an `f` plateau), so it lands at or near the top.
//! Each key is moved once, and the pop order is that of one binary heap on the whole key,
//! entry for entry.

use crate::grid::astar_search::DIAGONAL;

/// The `f` range of one bucket.
const WIDTH: u64 = 1 << 15;
/// The buckets in the circle (a multiple of 64 above `2 * DIAGONAL / WIDTH + 2`).
const BUCKETS: u64 = 64;
const _: () = assert!(2 * DIAGONAL / WIDTH + 2 < BUCKETS && BUCKETS.is_multiple_of(64));
/// The words of the occupancy bitmap.
const WORDS: usize = (BUCKETS / 64) as usize;

/// The `f` of a packed key.
fn f_of(key: u128) -> u64 {
    (key >> 80) as u64
}

/// The min-first open list of packed keys; see the module doc.
#[derive(Debug, Clone)]
pub struct OpenList {
    /// The number (`f / WIDTH`) of the current bucket, whose keys are in `stack`.
    current: u64,
    /// The current bucket's keys bit-inverted, sorted ascending (the lowest key on top, at
    /// the end).
    stack: Vec<u128>,
    /// `buckets[n % BUCKETS]`: the waiting keys of bucket `n`, for `n > current`, bit-inverted.
    buckets: Vec<Vec<u128>>,
    /// Bit `s % 64` of word `s / 64` set when slot `s` of `buckets` is non-empty.
    occupied: [u64; WORDS],
    /// How many slots are non-empty.
    waiting: usize,
    /// True before the first push after a clear (then `current` is set by that push).
    fresh: bool,
    /// Scratch space of [`sort_keys`].
    narrow: Vec<u64>,
}

impl Default for OpenList {
    fn default() -> Self {
        OpenList {
            current: 0,
            stack: Vec::new(),
            buckets: vec![Vec::new(); BUCKETS as usize],
            occupied: [0; WORDS],
            waiting: 0,
            fresh: true,
            narrow: Vec::new(),
        }
    }
}

impl OpenList {
    /// Empties the list, keeping its allocations.
    pub fn clear(&mut self) {
        self.stack.clear();
        for w in 0..WORDS {
            while self.occupied[w] != 0 {
                let bit = self.occupied[w].trailing_zeros() as usize;
                self.buckets[w * 64 + bit].clear();
                self.occupied[w] &= self.occupied[w] - 1;
            }
        }
        self.waiting = 0;
        self.fresh = true;
    }

    /// Adds `key`. Its `f` must be at least the `f` of the last pop and at most `2 * DIAGONAL`
    /// above it (any `f` for the first push after a clear).
    #[inline(always)]
    pub fn push(&mut self, key: u128) {
        let n = f_of(key) / WIDTH;
        if self.fresh {
            (self.current, self.fresh) = (n, false);
        }
        debug_assert!(n >= self.current && n - self.current < BUCKETS);
        let inverted = !key;
        if n == self.current {
            self.stack.push(inverted);
            let mut k = self.stack.len() - 1;
            while k > 0 && self.stack[k - 1] > inverted {
                self.stack.swap(k - 1, k);
                k -= 1;
            }
        } else {
            let slot = (n % BUCKETS) as usize;
            if self.buckets[slot].is_empty() {
                self.occupied[slot / 64] |= 1 << (slot % 64);
                self.waiting += 1;
            }
            self.buckets[slot].push(inverted);
        }
    }

    /// Removes and returns the lowest key, `None` when the list is empty.
    #[inline]
    pub fn pop(&mut self) -> Option<u128> {
        if let Some(k) = self.stack.pop() {
            return Some(!k);
        }
        self.advance()?;
        self.stack.pop().map(|k| !k)
    }

    /// Makes the next non-empty bucket the current one, its keys the sorted stack. `None` when
    /// every bucket is empty.
    #[cold]
    fn advance(&mut self) -> Option<()> {
        if self.waiting == 0 {
            return None;
        }
        let mut slot = ((self.current + 1) % BUCKETS) as usize;
        let found = loop {
            let word = self.occupied[slot / 64] >> (slot % 64);
            if word != 0 {
                break slot + word.trailing_zeros() as usize;
            }
            slot = (slot / 64 + 1) % WORDS * 64;
        };
        let step = (found as u64 + BUCKETS - self.current % BUCKETS) % BUCKETS;
        self.current += step;
        self.occupied[found / 64] &= !(1 << (found % 64));
        self.waiting -= 1;
        // The emptied stack's allocation becomes the bucket's.
        let spare = std::mem::take(&mut self.stack);
        self.stack = std::mem::replace(&mut self.buckets[found], spare);
        sort_keys(&mut self.stack, &mut self.narrow);
        Some(())
    }
}

/// Sorts `keys` ascending. Each field of a packed key (`f`, `h`, node) is replaced by its
/// offset from the field's least value among `keys`; when the offsets' bit widths sum to at most
/// 64, the offsets packed in that field order form a `u64` that orders as the key does, and the
/// sort runs on those in `narrow` (a scratch buffer), moving half the bytes. Otherwise it sorts
/// the `u128`s.
fn sort_keys(keys: &mut [u128], narrow: &mut Vec<u64>) {
    let Some(&first) = keys.first() else {
        return;
    };
    let fields = |k: u128| [(k >> 80) as u64, ((k >> 32) as u64) & ((1 << 48) - 1), k as u32 as u64];
    let (mut lo, mut hi) = (fields(first), fields(first));
    for &k in keys.iter() {
        let v = fields(k);
        for i in 0..3 {
            lo[i] = lo[i].min(v[i]);
            hi[i] = hi[i].max(v[i]);
        }
    }
    let bits = |i: usize| 64 - (hi[i] - lo[i]).leading_zeros();
    let (bh, bn) = (bits(1), bits(2));
    if bits(0) + bh + bn > 64 {
        keys.sort_unstable();
        return;
    }
    narrow.clear();
    narrow.extend(keys.iter().map(|&k| {
        let v = fields(k);
        ((v[0] - lo[0]) << bh << bn) | ((v[1] - lo[1]) << bn) | (v[2] - lo[2])
    }));
    narrow.sort_unstable();
    let mask = |b: u32| if b == 0 { 0 } else { u64::MAX >> (64 - b) };
    for (k, &c) in keys.iter_mut().zip(narrow.iter()) {
        let node = (c & mask(bn)) + lo[2];
        let h = ((c >> bn) & mask(bh)) + lo[1];
        let f = (c >> bn >> bh) + lo[0];
        *k = ((f as u128) << 80) | ((h as u128) << 32) | node as u128;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::BinaryHeap;

    fn key(f: u64, h: u64, node: u32) -> u128 {
        ((f as u128) << 80) | ((h as u128) << 32) | node as u128
    }

    /// A monotone run of pushes and pops (each push's `f` at least the last popped `f`) pops
    /// exactly what a plain binary heap of the same keys pops.
    #[test]
    fn pops_like_a_binary_heap() {
        let mut state = 0x9E37_79B9_7F4A_7C15u64;
        let mut rand = |bound: u64| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state % bound
        };
        let (mut open, mut plain) = (OpenList::default(), BinaryHeap::new());
        for round in 0..3 {
            let mut last = 0;
            for step in 0..20_000u32 {
                for _ in 0..rand(4) {
                    let f = last + rand(3) * rand(1 << (round * 8 + 3));
                    let k = key(f, rand(1 << 40), step);
                    open.push(k);
                    plain.push(std::cmp::Reverse(k));
                }
                let want = plain.pop().map(|r| r.0);
                assert_eq!(open.pop(), want);
                if let Some(k) = want {
                    last = f_of(k);
                }
            }
            open.clear();
            plain.clear();
            assert_eq!(open.pop(), None);
        }
    }

    /// The narrow sort of one `f`'s keys, and the wide fallback (two `f`s, or low bits spanning
    /// more than 2^64), both order keys as a plain sort does.
    #[test]
    fn sort_keys_matches_a_plain_sort() {
        let mut state = 0x2545_F491_4F6C_DD1Du64;
        let mut rand = |bound: u64| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state % bound
        };
        let mut narrow = Vec::new();
        for case in 0..400u64 {
            let len = rand(70) as usize;
            let h_range = [1 << 20, 1 << 31, 1 << 40][(case % 3) as usize];
            let f_range = if case % 4 == 0 { 2 } else { 1 };
            let mut keys: Vec<u128> = (0..len)
                .map(|_| key(1000 + rand(f_range), rand(h_range), rand(1 << 27) as u32))
                .collect();
            if case % 5 == 0 {
                keys.iter_mut().for_each(|k| *k = !*k);
            }
            let mut want = keys.clone();
            want.sort_unstable();
            sort_keys(&mut keys, &mut narrow);
            assert_eq!(keys, want, "case {case}");
        }
    }
}
