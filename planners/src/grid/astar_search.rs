//! The A* search core of [`crate::grid::astar`]: exact integer octile costs, an open list of packed
//! `u128` keys ([`crate::grid::astar_queue`], a bucket queue on `f`), and generation-stamped flat
//! node arrays so a query never clears the grid.
//!
//! Costs: a straight move costs [`STRAIGHT`] = 470832, a diagonal one [`DIAGONAL`] = 665857.
//! `665857 / 470832` is a continued-fraction convergent of sqrt(2) (`665857^2 - 2 * 470832^2
//! = 1`), so by the best-approximation property two move mixes `(a, b)` and `(a', b')` (straight,
//! diagonal) compare in integers exactly as `a + b sqrt2` and `a' + b' sqrt2` do whenever their
//! diagonal counts differ by less than 470832, and never tie falsely. The reported cost is
//! computed from the move counts, `(straight + diagonal * sqrt2) * c`, never by scaling `g`.
//!
//! Heap key (min first): `f << 80 | h << 32 | node`: lowest `f` first and, among equal `f`, the
//! lowest `h` (the largest `g`) first, then the lowest index, so the search is deterministic.
//! `f` and `h` stay below 2^47 on grids of at most `MAX_GRID_CELLS` cells.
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
use crate::grid::astar_queue::OpenList;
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
    open: OpenList,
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
        self.open.clear();
        self.expansions = 0;
        self.generation
    }
}

/// Integer octile distance between cells, the A* heuristic (consistent with [`COST`]).
fn octile(i: i64, j: i64, gi: i64, gj: i64) -> u64 {
    let (dx, dy) = ((i - gi).unsigned_abs(), (j - gj).unsigned_abs());
    let (lo, hi) = if dx < dy { (dx, dy) } else { (dy, dx) };
    STRAIGHT * (hi - lo) + DIAGONAL * lo
}

fn key(f: u64, h: u64, node: usize) -> u128 {
    ((f as u128) << 80) | ((h as u128) << 32) | node as u128
}

/// The `g` of a packed key, `f - h`.
fn g_of(key: u128) -> u64 {
    ((key >> 80) as u64) - (((key >> 32) as u64) & ((1 << 48) - 1))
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
    let s = lattice.free_index(start)?;
    let t = lattice.free_index(goal)?;
    let generation = buffers.begin(lattice.len());
    let offsets = lattice.offsets();
    let (gi, gj) = (goal.0 as i64, goal.1 as i64);
    let cols = lattice.cols() as u32;
    let h0 = octile(start.0 as i64, start.1 as i64, gi, gj);
    buffers.nodes[s] = Node::new(generation, 0, 0);
    buffers.open.push(key(h0, h0, s));
    let mut poll = Poll::new();
    // A key is live when its node is open at the key's `g` (its `f - h`); any other key is
    // stale (its node closed, or reached again at a lower `g`) and would be skipped when
    // popped, so the queue may drop it.
    loop {
        let nodes = &buffers.nodes;
        let live = |key: u128| nodes[key as u32 as usize].open_at(generation, g_of(key));
        let Some(top) = buffers.open.pop(live) else {
            break;
        };
        if poll.stop() {
            return None;
        }
        let (k, g) = ((top as u32) as usize, g_of(top));
        let node = buffers.nodes[k];
        if !node.open_at(generation, g) {
            continue;
        }
        buffers.nodes[k] = node.closed();
        buffers.expansions += 1;
        if k == t {
            return Some(reconstruct(lattice, buffers, s, t, g));
        }
        // u32 division: indices and columns stay below 2^27.
        let (ci, cj) = ((k as u32 % cols) as i64, (k as u32 / cols) as i64);
        let mut mask = improvable(
            &buffers.nodes,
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
            buffers.nodes[n] = Node::new(generation, ng, d);
            let (di, dj) = DIRECTIONS[d];
            let h = octile(ci + di, cj + dj, gi, gj);
            buffers.open.push(key(ng + h, h, n));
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
    buffers: &SearchBuffers,
    s: usize,
    t: usize,
    g: u64,
) -> (f64, Vec<(usize, usize)>) {
    let offsets = lattice.offsets();
    let (mut straight, mut diagonal) = (0u64, 0u64);
    let mut cells = vec![lattice.cell_of(t)];
    let mut k = t;
    while k != s {
        let d = buffers.nodes[k].dir();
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
