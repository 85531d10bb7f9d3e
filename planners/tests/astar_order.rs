//! `astar`'s search order against a plain binary-heap A* with the same integer costs and tie
//! rule (lowest `f`, then lowest `h`, then lowest cell index): identical cells, cost and
//! expansion count on seeded random grids of several sizes, densities and shapes (one column
//! and one row included), on an open 300 x 300 grid with its long `f` plateaus, on 768 x 768
//! grids (random and rooms), and on an 8000 x 20 grid, too large for the `u64` keys.

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use planners::AStarGrid;
use planners::grid::astar::{DIAGONAL, STRAIGHT};
use scenarios::Grid;

const MOVES: [(i64, i64); 8] = [
    (1, 0),
    (1, 1),
    (0, 1),
    (-1, 1),
    (-1, 0),
    (-1, -1),
    (0, -1),
    (1, -1),
];

fn octile(a: (i64, i64), b: (i64, i64)) -> u64 {
    let (dx, dy) = ((a.0 - b.0).unsigned_abs(), (a.1 - b.1).unsigned_abs());
    STRAIGHT * dx.max(dy) - STRAIGHT * dx.min(dy) + DIAGONAL * dx.min(dy)
}

/// The plain A*: a binary heap of `(f, h, index)`, a closed flag and a best `g` per cell.
/// Returns the cells from `s` to `t` and the expansions (pops of cells not yet closed).
fn plain(grid: &Grid, s: (usize, usize), t: (usize, usize)) -> (Option<Vec<(usize, usize)>>, u64) {
    let (cols, rows) = (grid.cols() as i64, grid.rows() as i64);
    let free = |i: i64, j: i64| i >= 0 && j >= 0 && i < cols && j < rows && !grid.is_blocked(i, j);
    let index = |i: i64, j: i64| (j * cols + i) as usize;
    let n = (cols * rows) as usize;
    let (mut g, mut parent, mut closed) = (vec![u64::MAX; n], vec![usize::MAX; n], vec![false; n]);
    let (si, sj, ti, tj) = (s.0 as i64, s.1 as i64, t.0 as i64, t.1 as i64);
    if !free(si, sj) || !free(ti, tj) {
        return (None, 0);
    }
    let mut heap = BinaryHeap::new();
    let h0 = octile((si, sj), (ti, tj));
    g[index(si, sj)] = 0;
    heap.push(Reverse((h0, h0, index(si, sj))));
    let mut expansions = 0;
    while let Some(Reverse((_, _, k))) = heap.pop() {
        if closed[k] {
            continue;
        }
        closed[k] = true;
        expansions += 1;
        let (i, j) = (k as i64 % cols, k as i64 / cols);
        if (i, j) == (ti, tj) {
            let mut cells = vec![(i as usize, j as usize)];
            let mut at = k;
            while parent[at] != usize::MAX {
                at = parent[at];
                cells.push((at % cols as usize, at / cols as usize));
            }
            cells.reverse();
            return (Some(cells), expansions);
        }
        for (d, &(di, dj)) in MOVES.iter().enumerate() {
            let (ni, nj) = (i + di, j + dj);
            let diagonal = d % 2 == 1;
            if !free(ni, nj) || (diagonal && (!free(ni, j) || !free(i, nj))) {
                continue;
            }
            let m = index(ni, nj);
            let ng = g[k] + if diagonal { DIAGONAL } else { STRAIGHT };
            if closed[m] || g[m] <= ng {
                continue;
            }
            (g[m], parent[m]) = (ng, k);
            let h = octile((ni, nj), (ti, tj));
            heap.push(Reverse((ng + h, h, m)));
        }
    }
    (None, expansions)
}

/// A `cols x rows` grid, each cell blocked with probability `density` (xorshift, `seed`).
fn random_grid(cols: usize, rows: usize, density: f64, seed: u64) -> Grid {
    let mut state = seed | 1;
    let mut grid = Grid::new(cols, rows, 1.0);
    for j in 0..rows {
        for i in 0..cols {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            grid.set_blocked(i, j, (state % 1000) as f64 / 1000.0 < density);
        }
    }
    grid
}

/// A start and a goal cell.
type Pair = ((usize, usize), (usize, usize));

fn assert_same_order(grid: &Grid, pairs: &[Pair]) {
    let mut search = AStarGrid::new(grid).expect("small grid");
    for &(s, t) in pairs {
        let (want, want_expansions) = plain(grid, s, t);
        let got = search.search(s, t).map(|(_, cells)| cells);
        assert_eq!(got, want, "{s:?} -> {t:?}");
        let blocked = |c: (usize, usize)| grid.is_blocked(c.0 as i64, c.1 as i64);
        // A blocked endpoint returns before searching (no expansions to compare).
        if !blocked(s) && !blocked(t) {
            assert_eq!(search.expansions(), want_expansions, "{s:?} -> {t:?}");
        }
    }
}

#[test]
fn expansions_and_cells_match_a_plain_binary_heap_search() {
    let shapes = [(1, 40), (40, 1), (17, 23), (64, 64), (150, 90)];
    for (k, &(cols, rows)) in shapes.iter().enumerate() {
        for (d, density) in [0.0, 0.15, 0.3, 0.4].into_iter().enumerate() {
            let grid = random_grid(cols, rows, density, 7 + 13 * k as u64 + d as u64);
            let pairs: Vec<_> = (0..12)
                .map(|q| {
                    let s = ((q * 7) % cols, (q * 5) % rows);
                    (s, (cols - 1 - (q * 3) % cols, rows - 1 - (q * 11) % rows))
                })
                .collect();
            assert_same_order(&grid, &pairs);
        }
    }
}

#[test]
fn open_plateaus_keep_the_order() {
    let grid = random_grid(300, 300, 0.0, 1);
    assert_same_order(
        &grid,
        &[
            ((0, 0), (299, 299)),
            ((3, 250), (290, 10)),
            ((150, 0), (151, 299)),
        ],
    );
}

/// 768 x 768 grids, the size of the large MovingAI game maps (the bench's size): wide `h`
/// ranges, large buckets and many stale keys, on a 20% random grid and on the raster of a
/// world of 60 rectangular obstacles.
#[test]
fn large_maps_keep_the_order() {
    use scenarios::generators::{Family, GenParams, generate};
    let mut params = GenParams::new(Family::Rectangles, 60, 3);
    (params.width, params.height) = (768.0, 768.0);
    let rooms = scenarios::rasterise(&generate(&params).expect("rectangles").world);
    let pairs = [
        ((5, 700), (760, 40)),
        ((100, 3), (700, 760)),
        ((0, 384), (767, 380)),
    ];
    for grid in [random_grid(768, 768, 0.2, 5), rooms] {
        assert_same_order(&grid, &open_pairs(&grid, &pairs));
    }
}

/// The pairs of `pairs` whose start and goal cells are both free on `grid`; at least one.
fn open_pairs(grid: &Grid, pairs: &[Pair]) -> Vec<Pair> {
    let free = |&(s, t): &Pair| {
        let blocked = |c: (usize, usize)| grid.is_blocked(c.0 as i64, c.1 as i64);
        !blocked(s) && !blocked(t)
    };
    let open: Vec<Pair> = pairs.iter().copied().filter(free).collect();
    assert!(!open.is_empty(), "some pair has free endpoints");
    open
}

/// An 8000 x 20 grid: its largest `h` and its cell indices need more than the 49 bits of the
/// `u64` keys, so the search packs `u128` keys (`astar_search::Narrow::of`); they keep the order.
#[test]
fn wide_keys_keep_the_order() {
    let grid = random_grid(8000, 20, 0.2, 9);
    let pairs = [
        ((0, 3), (7999, 17)),
        ((40, 19), (7000, 0)),
        ((5000, 10), (10, 10)),
    ];
    let open = open_pairs(&grid, &pairs);
    assert_same_order(&grid, &open);
    let mut search = AStarGrid::new(&grid).expect("160000 cells");
    assert!(
        search.search(open[0].0, open[0].1).is_some(),
        "{:?} joined",
        open[0]
    );
    assert!(
        search.expansions() > 5000,
        "{} expansions",
        search.expansions()
    );
}
