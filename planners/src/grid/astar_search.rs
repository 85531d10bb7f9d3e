//! The A* search core of [`crate::grid::astar`]: exact integer octile costs, an open list of packed
//! keys ([`crate::grid::astar_queue`], a bucket queue on `f`), and generation-stamped flat node
//! arrays so a query never clears the grid.
//!
//! Costs: a straight move costs [`STRAIGHT`] = 470832, a diagonal one [`DIAGONAL`] = 665857.
//! `665857 / 470832` is a continued-fraction convergent of sqrt(2) (`665857^2 - 2 * 470832^2
//! = 1`), so by the best-approximation property two move mixes `(a, b)` and `(a', b')` (straight,
//! diagonal) compare in integers exactly as `a + b sqrt2` and `a' + b' sqrt2` do whenever their
//! diagonal counts differ by less than 470832, and never tie falsely. The reported cost is
//! computed from the move counts, `(straight + diagonal * sqrt2) * c`, never by scaling `g`.
//!
//! Key order (min first): lowest `f` first and, among equal `f`, the lowest `h` (the largest
//! `g`) first, then the lowest index, so the search is deterministic. Two packings ([`Layout`]),
//! chosen per lattice: `u64` keys holding `f`'s offset within its bucket, `h` and the node
//! ([`Narrow`], for grids whose `h` and node fit 49 bits, 768 x 768 included), which halve the
//! bytes the open list moves and sort with no repacking; and `u128` keys `f << 80 | h << 32 |
//! node` ([`Wide`]) for every other grid. Both give the same pops.
//!
//! Expansion: the eight neighbour states are loaded before any is tested (`improvable`), so
//! their cache misses overlap instead of each waiting behind the unpredictable branch on the
//! previous one; the successors are then pushed in direction order, as testing them one at a
//! time would.
//!
//! Stale keys: a node is pushed again whenever its `g` improves, so the open list holds keys of
//! nodes already closed or reached at a lower `g` (the key's `g` is its `f - h`). A pop skips
//! them; the open list also drops them when their bucket becomes current, which gives the same
//! expansions in the same order.

use crate::cancel::Poll;
use crate::grid::astar_queue::{Key, OpenList, WIDTH};
use crate::grid::lattice::{DIRECTIONS, Lattice, is_diagonal};

/// Integer cost of a straight move.
pub const STRAIGHT: u64 = 470_832;
/// Integer cost of a diagonal move (`DIAGONAL / STRAIGHT` approximates sqrt(2) to 1.6e-12).
pub const DIAGONAL: u64 = 665_857;

const COST: [u64; 8] = [
    STRAIGHT, DIAGONAL, STRAIGHT, DIAGONAL, STRAIGHT, DIAGONAL, STRAIGHT, DIAGONAL,
];

/// One node's search state packed in a `u64`: `tag << 50 | g << 3 | dir` (`tag` =
/// `STAMP_MASK - generation`, 14 bits; `g` < 2^47; the 3-bit direction of the move that reached
/// it). The state belongs to the current search only when its tag is the current generation's;
/// a closed node keeps its tag and direction with `g` = 0. So a move reaching a node at `g`
/// improves it exactly when the state is above [`Node::bound`] (an older generation has a
/// larger tag, an untouched cell is `u64::MAX`): one comparison per neighbour. Eight bytes a
/// cell halve the memory traffic of a struct.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Node(u64);

const STAMP_BITS: u32 = 14;
const STAMP_MASK: u64 = (1 << STAMP_BITS) - 1;
/// The `g` field below the tag.
const G_MASK: u64 = (1 << 47) - 1;

impl Node {
    /// An untouched cell: above every bound.
    const FRESH: Node = Node(u64::MAX);

    fn new(generation: u32, g: u64, dir: usize) -> Self {
        Node(((STAMP_MASK - generation as u64) << 50) | (g << 3) | dir as u64)
    }
    /// The largest state a move reaching the node at `g` in `generation` does not improve:
    /// that generation's state with this `g` and any direction.
    fn bound(generation: u32, g: u64) -> u64 {
        Node::new(generation, g, 7).0
    }
    /// True when the node is open in `generation` at exactly `g` (a closed node has `g` = 0;
    /// only the start is reached at `g` = 0, and it has a single key).
    fn open_at(self, generation: u32, g: u64) -> bool {
        self.0 >> 3 == Node::new(generation, g, 0).0 >> 3
    }
    /// The node closed: tag and direction kept, `g` = 0.
    fn closed(self) -> Self {
        Node(self.0 & !(G_MASK << 3))
    }
    fn dir(self) -> usize {
        (self.0 & 7) as usize
    }
}

/// Reusable search state: per-cell nodes tagged with a generation (a query bumps the
/// generation instead of clearing), the open list, and the last query's expansion count.
#[derive(Debug, Clone, Default)]
pub struct SearchBuffers {
    nodes: Vec<Node>,
    generation: u32,
    /// The open list of grids that fit `u64` keys ([`Narrow`]).
    narrow: OpenList<u64>,
    /// The open list of the other grids ([`Wide`]).
    wide: OpenList<u128>,
    expansions: u64,
}

impl SearchBuffers {
    /// Empty buffers; they size themselves to the lattice on first use.
    pub fn new() -> Self {
        Self::default()
    }

    /// Nodes popped from the open list and expanded by the last search (the goal's pop counts).
    pub fn expansions(&self) -> u64 {
        self.expansions
    }

    /// Starts a new generation over `len` cells and returns it (1 to `STAMP_MASK - 1`).
    fn begin(&mut self, len: usize) -> u32 {
        if self.nodes.len() != len || self.generation + 1 >= STAMP_MASK as u32 {
            self.nodes.clear();
            self.nodes.resize(len, Node::FRESH);
            self.generation = 0;
        }
        self.generation += 1;
        self.expansions = 0;
        self.generation
    }
}

/// Integer octile distance between cells, the A* heuristic (consistent with [`COST`]).
fn octile(i: i64, j: i64, gi: i64, gj: i64) -> u64 {
    let (dx, dy) = ((i - gi).unsigned_abs(), (j - gj).unsigned_abs());
    let (lo, hi) = if dx < dy { (dx, dy) } else { (dy, dx) };
    // `STRAIGHT * (hi - lo) + DIAGONAL * lo`, one subtraction fewer.
    STRAIGHT * hi + (DIAGONAL - STRAIGHT) * lo
}

/// How the search packs a key `(f, h, node)` for the open list: into a bucket number
/// `f / WIDTH` and a [`Key`] that orders as `(f, h, node)` within the bucket.
trait Layout: Copy {
    type K: Key;
    /// The packed key of `(f, h, node)` and its bucket.
    fn pack(self, f: u64, h: u64, node: usize) -> (u64, Self::K);
    /// The node and the `g` (`f - h`) of the key `key` of bucket `n`.
    fn unpack(self, n: u64, key: Self::K) -> (usize, u64);
    /// The open list of these keys: `narrow` or `wide`.
    fn open<'a>(
        narrow: &'a mut OpenList<u64>,
        wide: &'a mut OpenList<u128>,
    ) -> &'a mut OpenList<Self::K>;
}

/// `u128` keys `f << 80 | h << 32 | node`: they fit every grid (`f` and `h` stay below 2^47
/// on grids of at most `MAX_GRID_CELLS` cells).
#[derive(Debug, Clone, Copy)]
struct Wide;

impl Layout for Wide {
    type K = u128;
    #[inline(always)]
    fn pack(self, f: u64, h: u64, node: usize) -> (u64, u128) {
        (
            f / WIDTH,
            ((f as u128) << 80) | ((h as u128) << 32) | node as u128,
        )
    }
    #[inline(always)]
    fn unpack(self, _: u64, key: u128) -> (usize, u64) {
        let g = ((key >> 80) as u64) - (((key >> 32) as u64) & ((1 << 48) - 1));
        (key as u32 as usize, g)
    }
    fn open<'a>(_: &'a mut OpenList<u64>, wide: &'a mut OpenList<u128>) -> &'a mut OpenList<u128> {
        wide
    }
}

/// The bits of a [`Narrow`] key below its `f` offset.
const LOW_BITS: u32 = 64 - WIDTH.trailing_zeros();

/// `u64` keys `f % WIDTH << 49 | h << node_bits | node`, the bucket holding the rest of `f`:
/// for grids whose largest `h` and node index need at most 49 bits together ([`Narrow::of`]),
/// 768 x 768 included. The `f` offset sits at a fixed shift, so packing and unpacking shift by
/// a variable amount once each.
#[derive(Debug, Clone, Copy)]
struct Narrow {
    node_bits: u32,
    node_mask: u64,
}

impl Narrow {
    /// The layout of `lattice`'s keys, `None` when its `h` and node fields need more than
    /// [`LOW_BITS`] bits.
    fn of(lattice: &Lattice) -> Option<Self> {
        let bits = |x: u64| 64 - x.leading_zeros();
        let (cols, rows) = (lattice.cols() as i64, lattice.rows() as i64);
        let node_bits = bits(lattice.len().saturating_sub(1) as u64);
        let h_bits = bits(octile(0, 0, cols - 1, rows - 1));
        (node_bits + h_bits <= LOW_BITS).then_some(Narrow {
            node_bits,
            node_mask: (1 << node_bits) - 1,
        })
    }
}

impl Layout for Narrow {
    type K = u64;
    #[inline(always)]
    fn pack(self, f: u64, h: u64, node: usize) -> (u64, u64) {
        let offset = f % WIDTH;
        (
            f / WIDTH,
            (offset << LOW_BITS) | (h << self.node_bits) | node as u64,
        )
    }
    #[inline(always)]
    fn unpack(self, n: u64, key: u64) -> (usize, u64) {
        let f = n * WIDTH + (key >> LOW_BITS);
        let h = (key & ((1 << LOW_BITS) - 1)) >> self.node_bits;
        ((key & self.node_mask) as usize, f - h)
    }
    fn open<'a>(narrow: &'a mut OpenList<u64>, _: &'a mut OpenList<u128>) -> &'a mut OpenList<u64> {
        narrow
    }
}

/// Division by a fixed `u32` divisor `d` as a multiplication (Lemire, Kaser and Kurz, "Faster
/// remainder by direct computation", 2019): `n / d` is `M * n` shifted right by 64, `M =
/// floor((2^64 - 1) / d) + 1` (2^64 when `d` = 1), for every `u32` `n`. One multiplication instead of a division
/// whose latency the expansion would wait on.
#[derive(Debug, Clone, Copy)]
struct Divisor {
    d: u32,
    m: u128,
}

impl Divisor {
    /// The divisor `d` (positive).
    fn new(d: u32) -> Self {
        Divisor {
            d,
            m: u128::from(u64::MAX / u64::from(d)) + 1,
        }
    }
    /// `(n % d, n / d)`.
    #[inline(always)]
    fn rem_quot(self, n: u32) -> (u32, u32) {
        let q = ((self.m * u128::from(n)) >> 64) as u32;
        (n - q * self.d, q)
    }
}

/// A* from cell `start` to cell `goal` on `lattice` (8-connected, no corner cutting, octile
/// heuristic). Returns the octile cost of the cell path (straight moves cost `c`, diagonal
/// `sqrt2 c`, `c` the cell size) and the cells from `start` to `goal`, both included; `start ==
/// goal` gives `(0.0, [start])`. `None` when no path exists, or when `start` or `goal` is
/// outside the grid or blocked, or when the thread's cancellation flag is set during the
/// search ([`crate::cancel`], polled every [`Poll::EVERY`] pops). `buffers` may be reused
/// across lattices; after the call, [`SearchBuffers::expansions`] tells the work done.
pub fn grid_search(
    lattice: &Lattice,
    start: (usize, usize),
    goal: (usize, usize),
    buffers: &mut SearchBuffers,
) -> Option<(f64, Vec<(usize, usize)>)> {
    match Narrow::of(lattice) {
        Some(narrow) => search(narrow, lattice, start, goal, buffers),
        None => search(Wide, lattice, start, goal, buffers),
    }
}

/// [`grid_search`] with the open list's keys packed by `layout`.
fn search<L: Layout>(
    layout: L,
    lattice: &Lattice,
    start: (usize, usize),
    goal: (usize, usize),
    buffers: &mut SearchBuffers,
) -> Option<(f64, Vec<(usize, usize)>)> {
    let s = lattice.free_index(start)?;
    let t = lattice.free_index(goal)?;
    let generation = buffers.begin(lattice.len());
    let SearchBuffers {
        nodes,
        narrow,
        wide,
        expansions,
        ..
    } = buffers;
    let open = L::open(narrow, wide);
    let offsets = lattice.offsets();
    let (gi, gj) = (goal.0 as i64, goal.1 as i64);
    let cols = Divisor::new(lattice.cols() as u32);
    let h0 = octile(start.0 as i64, start.1 as i64, gi, gj);
    nodes[s] = Node::new(generation, 0, 0);
    let (n0, k0) = layout.pack(h0, h0, s);
    open.restart(n0, k0);
    let mut poll = Poll::new();
    loop {
        // A key is live when its node is open at the key's `g` (its `f - h`); any other key
        // is stale (its node closed, or reached again at a lower `g`) and would be skipped
        // when popped, so the queue may drop it.
        let view: &[Node] = nodes;
        let live = move |n: u64, key: L::K| {
            let (node, g) = layout.unpack(n, key);
            view[node].open_at(generation, g)
        };
        let Some((n, top)) = open.pop(live) else {
            break;
        };
        if poll.stop() {
            return None;
        }
        let (k, g) = layout.unpack(n, top);
        let node = nodes[k];
        if !node.open_at(generation, g) {
            continue;
        }
        nodes[k] = node.closed();
        *expansions += 1;
        if k == t {
            return Some(reconstruct(lattice, nodes, s, t, g));
        }
        // Indices and columns stay below 2^27.
        let (ci, cj) = cols.rem_quot(k as u32);
        let (ci, cj) = (i64::from(ci), i64::from(cj));
        let mut mask = improvable(
            nodes,
            k,
            lattice.moves(k),
            &offsets,
            [
                Node::bound(generation, g + STRAIGHT),
                Node::bound(generation, g + DIAGONAL),
            ],
        );
        while mask != 0 {
            let d = mask.trailing_zeros() as usize;
            mask &= mask - 1;
            let n = k.wrapping_add_signed(offsets[d]);
            let ng = g + COST[d];
            nodes[n] = Node::new(generation, ng, d);
            let (di, dj) = DIRECTIONS[d];
            let h = octile(ci + di, cj + dj, gi, gj);
            let (bucket, key) = layout.pack(ng + h, h, n);
            open.push(bucket, key);
        }
    }
    None
}

/// The moves of `moves` (a move mask of cell `k`) whose target the move improves: whose state
/// is above `bounds[d % 2]`, the [`Node::bound`] of the move's `g` (straight, diagonal). The
/// eight neighbour states are read first, with no branch on their values, so their loads
/// overlap; the decisions are those of testing each move in turn, since the eight targets are
/// distinct cells.
#[inline(always)]
fn improvable(nodes: &[Node], k: usize, moves: u8, offsets: &[isize; 8], bounds: [u64; 2]) -> u8 {
    // An index outside the grid (a border cell's offset) reads as 0, which never improves;
    // its move bit is clear anyway.
    let states: [u64; 8] = std::array::from_fn(|d| {
        let n = k.wrapping_add_signed(offsets[d]);
        nodes.get(n).map_or(0, |node| node.0)
    });
    let mut better = 0u8;
    for (d, &state) in states.iter().enumerate() {
        better |= u8::from(state > bounds[d % 2]) << d;
    }
    better & moves
}

/// Walks the parent directions back from `t` to `s`, counting straight and diagonal moves.
fn reconstruct(
    lattice: &Lattice,
    nodes: &[Node],
    s: usize,
    t: usize,
    g: u64,
) -> (f64, Vec<(usize, usize)>) {
    let offsets = lattice.offsets();
    let (mut straight, mut diagonal) = (0u64, 0u64);
    let mut cells = vec![lattice.cell_of(t)];
    let mut k = t;
    while k != s {
        let d = nodes[k].dir();
        if is_diagonal(d) {
            diagonal += 1;
        } else {
            straight += 1;
        }
        k = k.wrapping_add_signed(-offsets[d]);
        cells.push(lattice.cell_of(k));
    }
    cells.reverse();
    debug_assert_eq!(g, straight * STRAIGHT + diagonal * DIAGONAL);
    let cost = (straight as f64 + diagonal as f64 * std::f64::consts::SQRT_2) * lattice.cell_size();
    (cost, cells)
}

#[cfg(test)]
mod tests {
    use super::*;
    use scenarios::Grid;

    #[test]
    fn costs_are_a_pell_convergent() {
        assert_eq!((DIAGONAL as u128).pow(2), 2 * (STRAIGHT as u128).pow(2) + 1);
    }

    #[test]
    fn open_grid_cost_and_reuse() {
        let lattice = Lattice::new(&Grid::new(10, 7, 2.0)).expect("small grid");
        let mut buf = SearchBuffers::new();
        for _ in 0..3 {
            let (cost, cells) = grid_search(&lattice, (0, 0), (9, 3), &mut buf).expect("open");
            let want = (6.0 + 3.0 * std::f64::consts::SQRT_2) * 2.0;
            assert!((cost - want).abs() < 1e-12, "{cost} vs {want}");
            assert_eq!(cells.len(), 10);
            // Octile heuristic with large-g tie-breaking walks straight to the goal.
            assert_eq!(buf.expansions(), 10);
        }
    }

    /// The multiplicative division agrees with `/` and `%` at the `u32` extremes and on a
    /// seeded sample.
    #[test]
    fn divisor_matches_division() {
        let mut state = 0x2545_F491_4F6C_DD1Du64;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state as u32
        };
        let mut divisors = vec![1, 2, 3, 7, 768, 1000, 1 << 27, u32::MAX];
        divisors.extend((0..200).map(|_| next() >> (next() % 32)).filter(|&d| d > 0));
        for d in divisors {
            let div = Divisor::new(d);
            for n in [
                0,
                1,
                d - 1,
                d,
                u32::MAX - 1,
                u32::MAX,
                next(),
                next() >> 5,
                next() >> 12,
            ] {
                assert_eq!(div.rem_quot(n), (n % d, n / d), "{n} / {d}");
            }
        }
    }

    /// The `u64` and `u128` key layouts give the same cells, cost and expansions.
    #[test]
    fn layouts_search_alike() {
        let mut grid = Grid::new(120, 90, 1.0);
        let mut state = 0x9E37_79B9_7F4A_7C15u64;
        for j in 0..90 {
            for i in 0..120 {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                grid.set_blocked(i, j, state.is_multiple_of(4));
            }
        }
        let lattice = Lattice::new(&grid).expect("small grid");
        let narrow = Narrow::of(&lattice).expect("a small grid fits u64 keys");
        let (mut a, mut b) = (SearchBuffers::new(), SearchBuffers::new());
        let mut searched = 0;
        for q in 0..40 {
            let (s, t) = (
                ((q * 7) % 40, (q * 13) % 90),
                (119 - (q * 3) % 40, (q * 29) % 90),
            );
            let want = search(Wide, &lattice, s, t, &mut a);
            assert_eq!(
                search(narrow, &lattice, s, t, &mut b),
                want,
                "{s:?} -> {t:?}"
            );
            assert_eq!(a.expansions(), b.expansions(), "{s:?} -> {t:?}");
            searched += usize::from(want.is_some() && a.expansions() > 100);
        }
        assert!(searched > 10, "{searched} long searches");
    }

    /// Grids up to 768 x 768 fit `u64` keys; a 1000 x 1000 one and a long single row do not.
    #[test]
    fn narrow_keys_fit_up_to_768_square() {
        let fits = |cols, rows| Narrow::of(&Lattice::new(&Grid::new(cols, rows, 1.0)).unwrap());
        assert!(fits(768, 768).is_some());
        assert!(fits(1, 1).is_some());
        assert!(fits(1000, 1000).is_none());
        assert!(fits(1 << 22, 1).is_none());
    }

    #[test]
    fn generation_wraps_without_stale_state() {
        let lattice = Lattice::new(&Grid::new(4, 4, 1.0)).expect("small grid");
        let mut buf = SearchBuffers::new();
        grid_search(&lattice, (0, 0), (3, 3), &mut buf).expect("open");
        buf.generation = STAMP_MASK as u32 - 3;
        // The first search's nodes carry generation 1's tag, the largest, so the generations
        // up to the wrap read them as untouched; then the wrap resets every node.
        for _ in 0..3 {
            let (cost, _) = grid_search(&lattice, (3, 0), (0, 3), &mut buf).expect("open");
            assert!((cost - 3.0 * std::f64::consts::SQRT_2).abs() < 1e-12);
        }
    }
}
