//! The open list of the grid A* ([`crate::grid::astar_search`]): a circular bucket queue on
//! `f`, buckets of [`WIDTH`] units, whose current bucket is a sorted stack.
//!
//! A key is pushed with its bucket number `f / WIDTH`; within a bucket, keys pop lowest first
//! (the search packs `f`, `h` and the node so that a key orders as its `(f, h, node)`; see
//! [`Key`]). The heuristic is consistent and a move costs at most `DIAGONAL`, so every key
//! pushed has an `f` at least the `f` of the last pop and at most `2 * DIAGONAL` above it (`h`
//! changes by at most the move's cost). So the live keys span fewer than [`BUCKETS`] buckets,
//! and a circular array of them never wraps onto a live one. A key pushed for a later bucket
//! waits, unsorted, in that bucket's vector; when every lower bucket is empty, the keys of the
//! vector that the caller's `live` test accepts are sorted (lowest at the end) and become the
//! stack that pops come from. A key pushed into the current bucket is placed by insertion from
//! the top of the stack.
//!
//! Decisions:
//! - Width: an octile move changes `f` by 0 or by at least `2 * STRAIGHT - DIAGONAL` (275807),
//!   so with `WIDTH` = 2^15 a key pushed into the current bucket has the popped key's `f` and a
//!   lower `h`, and lands at or near the top of the stack. Wider buckets hold more keys per sort
//!   and fewer vectors in flight (fewer cache misses on their ends); 2^16 and 2^17 measure no
//!   faster on 768 x 768 maps, and 2^15 leaves the 49 bits below a `u64` key's in-bucket `f`
//!   for `h` and the node on grids up to 768 x 768.
//! - Keys: `u64` keys ([`Key`] for `u64`) hold the `f` offset within the bucket, so they fit
//!   grids whose `h` and node index need at most 49 bits together and sort with no packing;
//!   `u128` keys hold the whole `f` and fit every grid, and their sort narrows each bucket to
//!   `u64`s when its field ranges allow ([`sort_keys`]).
//! - Dropping: the search passes a test that a key is stale (its node closed or reached again
//!   at a lower `g`). Such a key would be skipped when popped; dropping it before the sort
//!   shrinks the sort and the pops, and batches the node loads of a whole bucket.
//! - Each key is moved once, and the keys popped are, in order, those one binary heap on
//!   `(bucket, key)` pops, less dropped ones.

use std::fmt::Debug;
use std::ops::Not;

use crate::grid::astar_search::DIAGONAL;

/// The `f` range of one bucket.
pub const WIDTH: u64 = 1 << 15;
/// The buckets in the circle, one bit each in a `u64` occupancy word (above
/// `2 * DIAGONAL / WIDTH + 2`, the most buckets live keys span).
const BUCKETS: u64 = 64;
const _: () = assert!(2 * DIAGONAL / WIDTH + 2 < BUCKETS);

/// A key of one bucket: unsigned, ordered as the search's `(f, h, node)` within a bucket.
pub trait Key: Copy + Ord + Not<Output = Self> + Debug {
    /// Sorts `keys` ascending; `scratch` is reusable space.
    fn sort(keys: &mut [Self], scratch: &mut Vec<u64>);
}

impl Key for u64 {
    fn sort(keys: &mut [u64], _: &mut Vec<u64>) {
        if keys.len() <= SMALL {
            insertion_sort(keys);
        } else {
            keys.sort_unstable();
        }
    }
}

impl Key for u128 {
    /// `keys` are bit-inverted `f << 80 | h << 32 | node` keys ([`sort_keys`]).
    fn sort(keys: &mut [u128], scratch: &mut Vec<u64>) {
        sort_keys(keys, scratch);
    }
}

/// The min-first open list of keys; see the module doc.
#[derive(Debug, Clone)]
pub struct OpenList<K> {
    /// The number (`f / WIDTH`) of the current bucket, whose keys are in `stack`.
    current: u64,
    /// The current bucket's keys bit-inverted, sorted ascending (the lowest key on top, at
    /// the end).
    stack: Vec<K>,
    /// `buckets[n % BUCKETS]`: the waiting keys of bucket `n`, for `n > current`, bit-inverted.
    /// An array, so that a slot index needs no bounds test.
    buckets: [Vec<K>; BUCKETS as usize],
    /// Bit `s` set when slot `s` of `buckets` is non-empty.
    occupied: u64,
    /// Scratch space of [`Key::sort`].
    scratch: Vec<u64>,
}

impl<K> Default for OpenList<K> {
    fn default() -> Self {
        OpenList {
            current: 0,
            stack: Vec::new(),
            buckets: std::array::from_fn(|_| Vec::new()),
            occupied: 0,
            scratch: Vec::new(),
        }
    }
}

impl<K: Key> OpenList<K> {
    /// Empties the list, keeping its allocations, and makes `key` its only key, in bucket `n`
    /// (any), which becomes the current one.
    pub fn restart(&mut self, n: u64, key: K) {
        self.stack.clear();
        while self.occupied != 0 {
            self.buckets[self.occupied.trailing_zeros() as usize].clear();
            self.occupied &= self.occupied - 1;
        }
        self.current = n;
        self.stack.push(!key);
    }

    /// Adds `key` to bucket `n` (`f / WIDTH` of the key's `f`). That `f` must be at least the
    /// `f` of the last pop (or of the [`OpenList::restart`] key) and at most `2 * DIAGONAL`
    /// above it.
    #[inline(always)]
    pub fn push(&mut self, n: u64, key: K) {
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
            self.occupied |= 1 << slot;
            self.buckets[slot].push(inverted);
        }
    }

    /// Removes the lowest `(bucket, key)` and returns it, `None` when the list is empty. When a
    /// bucket becomes current, its keys for which `live(bucket, key)` is false are dropped
    /// before it is sorted: a caller passes a test that a key would be discarded if popped, so
    /// the keys left pop in the same order.
    #[inline]
    pub fn pop(&mut self, mut live: impl FnMut(u64, K) -> bool) -> Option<(u64, K)> {
        loop {
            if let Some(k) = self.stack.pop() {
                return Some((self.current, !k));
            }
            self.advance(&mut live)?;
        }
    }

    /// Makes the next non-empty bucket the current one, its keys that pass `live` the sorted
    /// stack (possibly empty). `None` when every bucket is empty.
    #[cold]
    fn advance(&mut self, live: &mut impl FnMut(u64, K) -> bool) -> Option<()> {
        if self.occupied == 0 {
            return None;
        }
        // The slots after the current one in circular order, nearest in bit 0.
        let after = self
            .occupied
            .rotate_right(((self.current + 1) % BUCKETS) as u32);
        self.current += 1 + u64::from(after.trailing_zeros());
        let found = (self.current % BUCKETS) as usize;
        self.occupied &= !(1 << found);
        // The emptied stack's allocation becomes the bucket's.
        let spare = std::mem::take(&mut self.stack);
        self.stack = std::mem::replace(&mut self.buckets[found], spare);
        let n = self.current;
        retain_live(&mut self.stack, &mut |k| live(n, k));
        K::sort(&mut self.stack, &mut self.scratch);
        Some(())
    }
}

/// Keeps the keys of `stack` (bit-inverted) that pass `live`, in order. Branch-free: every key
/// is copied down and the write position advances only for a live one, so the loads `live`
/// makes for successive keys overlap instead of waiting behind a mispredicted branch.
fn retain_live<K: Key>(stack: &mut Vec<K>, live: &mut impl FnMut(K) -> bool) {
    let mut kept = 0;
    for read in 0..stack.len() {
        let k = stack[read];
        stack[kept] = k;
        kept += usize::from(live(!k));
    }
    stack.truncate(kept);
}

/// Buckets of at most this many keys are sorted by insertion, skipping the passes of the
/// general sorts, which cost more than they save on so few keys.
const SMALL: usize = 16;

/// Sorts `keys` ascending by insertion.
fn insertion_sort<K: Key>(keys: &mut [K]) {
    for i in 1..keys.len() {
        let key = keys[i];
        let mut j = i;
        while j > 0 && keys[j - 1] > key {
            keys[j] = keys[j - 1];
            j -= 1;
        }
        keys[j] = key;
    }
}

/// Sorts `keys` ascending. Each field of a packed key (`f`, `h`, node) is replaced by its
/// offset from the field's least value among `keys`; when the offsets' bit widths sum to at most
/// 64, the offsets packed in that field order form a `u64` that orders as the key does, and the
/// sort runs on those in `narrow` (a scratch buffer), moving half the bytes. Otherwise it sorts
/// the `u128`s.
fn sort_keys(keys: &mut [u128], narrow: &mut Vec<u64>) {
    if keys.len() <= SMALL {
        insertion_sort(keys);
        return;
    }
    let first = keys[0];
    let fields = |k: u128| {
        [
            (k >> 80) as u64,
            ((k >> 32) as u64) & ((1 << 48) - 1),
            k as u32 as u64,
        ]
    };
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

    /// A key's fields `(f, h, node)`.
    type Fields = (u64, u64, u32);

    fn key(f: u64, h: u64, node: u32) -> u128 {
        ((f as u128) << 80) | ((h as u128) << 32) | node as u128
    }

    /// The `u128` layout: the whole `f`, bucket `f / WIDTH`.
    fn wide((f, h, node): Fields) -> (u64, u128) {
        (f / WIDTH, key(f, h, node))
    }
    fn unwide(_: u64, k: u128) -> Fields {
        (
            (k >> 80) as u64,
            ((k >> 32) as u64) & ((1 << 48) - 1),
            k as u32,
        )
    }

    /// A `u64` layout: the `f` offset in its bucket above bit 49, `h` (below 2^29) above bit
    /// 20, the node (below 2^20) in the low bits.
    fn narrow((f, h, node): Fields) -> (u64, u64) {
        (f / WIDTH, ((f % WIDTH) << 49) | (h << 20) | u64::from(node))
    }
    fn unnarrow(n: u64, k: u64) -> Fields {
        (
            n * WIDTH + (k >> 49),
            (k >> 20) & ((1 << 29) - 1),
            (k & ((1 << 20) - 1)) as u32,
        )
    }

    /// A seeded xorshift stream: each call returns the next value below its `bound`.
    fn xorshift(mut state: u64) -> impl FnMut(u64) -> u64 {
        move |bound| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state % bound
        }
    }

    /// Runs searches of monotone pushes and pops on an [`OpenList`] of keys packed by `pack`
    /// (read back by `unpack`), popping with `live`, and on a plain binary heap of their
    /// fields: each starts from one key, then every pop (of a key `live` accepts, the others
    /// skipped in both) is followed by pushes whose `f` is at least the popped one, until the
    /// lists run out or 20000 pops. `h` stays below `h_bound`, the node below 2^20. Asserts
    /// that the pops agree; returns the pops of each, skipped ones included.
    fn against_a_binary_heap<K: Key>(
        pack: fn(Fields) -> (u64, K),
        unpack: fn(u64, K) -> Fields,
        h_bound: u64,
        live: fn(Fields) -> bool,
    ) -> (usize, usize) {
        let mut rand = xorshift(0x9E37_79B9_7F4A_7C15u64);
        let (mut open, mut plain) = (OpenList::<K>::default(), BinaryHeap::new());
        let (mut open_pops, mut plain_pops) = (0, 0);
        for round in 0..3u32 {
            plain.clear();
            let start = (1 << 20, 1, (1 << 20) - 1);
            let (n, k) = pack(start);
            open.restart(n, k);
            plain.push(std::cmp::Reverse(start));
            for step in 0..20_000u32 {
                let got = std::iter::from_fn(|| open.pop(|n, k| live(unpack(n, k))))
                    .inspect(|_| open_pops += 1)
                    .map(|(n, k)| unpack(n, k))
                    .find(|&k| live(k));
                let want = std::iter::from_fn(|| plain.pop().map(|r| r.0))
                    .inspect(|_| plain_pops += 1)
                    .find(|&k| live(k));
                assert_eq!(got, want, "round {round}, step {step}");
                let Some((last, _, _)) = want else {
                    break;
                };
                for _ in 0..1 + rand(4) {
                    let f = last + rand(3) * rand(1 << (round * 8 + 3));
                    let fields = (f, rand(h_bound), step % (1 << 20));
                    let (n, k) = pack(fields);
                    open.push(n, k);
                    plain.push(std::cmp::Reverse(fields));
                }
            }
        }
        (open_pops, plain_pops)
    }

    /// With every key live, the list pops exactly what a plain binary heap pops, in both key
    /// layouts.
    #[test]
    fn pops_like_a_binary_heap() {
        let (open_pops, plain_pops) = against_a_binary_heap(wide, unwide, 1 << 40, |_| true);
        assert_eq!(open_pops, plain_pops);
        let (open_pops, plain_pops) = against_a_binary_heap(narrow, unnarrow, 1 << 29, |_| true);
        assert_eq!(open_pops, plain_pops);
    }

    /// Keys that fail `live` are dropped when their bucket becomes current (so fewer pops), and
    /// the live keys keep the heap's order, in both key layouts.
    #[test]
    fn dead_keys_are_dropped_and_live_ones_keep_the_order() {
        let live = |(f, h, _): Fields| (f ^ h) % 3 != 0;
        let (open_pops, plain_pops) = against_a_binary_heap(wide, unwide, 1 << 40, live);
        assert!(open_pops < plain_pops, "{open_pops} vs {plain_pops}");
        let (open_pops, plain_pops) = against_a_binary_heap(narrow, unnarrow, 1 << 29, live);
        assert!(open_pops < plain_pops, "{open_pops} vs {plain_pops}");
    }

    /// The narrow sort of one `f`'s keys, and the wide fallback (two `f`s, or low bits spanning
    /// more than 2^64), both order keys as a plain sort does; so does the `u64` keys' sort.
    #[test]
    fn sorts_match_a_plain_sort() {
        let mut rand = xorshift(0x2545_F491_4F6C_DD1Du64);
        let mut scratch = Vec::new();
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
            sort_keys(&mut keys, &mut scratch);
            assert_eq!(keys, want, "case {case}");
            let mut keys: Vec<u64> = keys.iter().map(|&k| (k >> 32) as u64 ^ k as u64).collect();
            let mut want = keys.clone();
            want.sort_unstable();
            u64::sort(&mut keys, &mut scratch);
            assert_eq!(keys, want, "case {case}");
        }
    }
}
