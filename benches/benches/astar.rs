//! `astar` throughput: one corner-to-corner search on seeded random grids (20% blocked) of
//! 100 x 100, 500 x 500 and 1000 x 1000 cells, and every scenario of each MovingAI `.scen`
//! file, plus the planner's prepare (rasterise and lattice) on random worlds. `astar/large768`
//! times 16 far-apart queries per iteration on two 768 x 768 maps, the size of the large
//! MovingAI game maps (the fixtures hold none that large): a seeded random grid with 20% of the
//! cells blocked, and the raster of a seeded `rectangles` world of 60 open-room obstacles.
//! Its pairs are drawn from a seeded walk and kept when a component labelling joins them, so
//! no search runs outside the timed one; that search is the non-inlined `large_queries`, whose
//! instructions `valgrind --tool=callgrind --toggle-collect=astar::large_queries` counts
//! (`--test astar/large768/<map>` runs it once untimed for each map, then once for `<map>`).
//! That group measures the thread's CPU time ([`benches::cpu_time`]), not wall time, so a
//! shared machine's other work does not count. Throughput is counted in expansions, so
//! criterion's "elem/s" is expansions per second and 1e9 / that is the time per expansion in
//! ns. Every fixture's answer is checked once before it is timed: MovingAI costs against the
//! `.scen` optimum.

use std::hint::black_box;
use std::path::Path;

use benches::cpu_time::CpuTime;
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use planners::grid::Lattice;
use planners::grid::astar::{SearchBuffers, grid_search};
use scenarios::Grid;
use scenarios::movingai::{MovingAiMap, read_scen};

const FIXTURES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../fixtures/movingai");

/// A `n x n` grid with each cell blocked with probability `density` (xorshift64*, `seed`),
/// the corners kept free.
fn random_grid(n: usize, density: f64, seed: u64) -> Grid {
    let mut state = seed.max(1);
    let mut grid = Grid::new(n, n, 1.0);
    for j in 0..n {
        for i in 0..n {
            state ^= state >> 12;
            state ^= state << 25;
            state ^= state >> 27;
            let r = state.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11;
            grid.set_blocked(i, j, (r as f64) < density * (1u64 << 53) as f64);
        }
    }
    grid.set_blocked(0, 0, false);
    grid.set_blocked(n - 1, n - 1, false);
    grid
}

/// The octile cost of a cell path (straight 1, diagonal sqrt 2).
fn path_cost(cells: &[(usize, usize)]) -> f64 {
    cells
        .windows(2)
        .map(|w| {
            let diagonal = w[0].0 != w[1].0 && w[0].1 != w[1].1;
            if diagonal {
                std::f64::consts::SQRT_2
            } else {
                1.0
            }
        })
        .sum()
}

fn random_grids(c: &mut Criterion) {
    let mut group = c.benchmark_group("astar/random20");
    for n in [100, 500, 1000] {
        let mut buffers = SearchBuffers::new();
        let (lattice, goal) = (1..)
            .map(|seed| Lattice::new(&random_grid(n, 0.2, seed)).expect("small grid"))
            .find_map(|l| {
                let found = grid_search(&l, (0, 0), (n - 1, n - 1), &mut buffers).is_some();
                found.then_some((l, (n - 1, n - 1)))
            })
            .expect("some seed connects the corners");
        let (cost, cells) = grid_search(&lattice, (0, 0), goal, &mut buffers).expect("connected");
        // A fast wrong answer must not pass: the octile cost is at least the octile distance of
        // the corners and equals the cost of the cells returned.
        let octile = (n - 1) as f64 * std::f64::consts::SQRT_2;
        assert!(cost >= octile - 1e-9, "{cost} < {octile}");
        assert!(
            (path_cost(&cells) - cost).abs() < 1e-6,
            "path cost differs from the reported one"
        );
        group.throughput(Throughput::Elements(buffers.expansions()));
        group.bench_function(format!("{n}x{n}"), |b| {
            b.iter(|| black_box(grid_search(&lattice, (0, 0), goal, &mut buffers)))
        });
    }
    group.finish();
}

fn movingai(c: &mut Criterion) {
    let mut group = c.benchmark_group("astar/movingai");
    group.sample_size(10);
    let mut files: Vec<_> = std::fs::read_dir(FIXTURES)
        .expect("fixtures")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "scen"))
        .collect();
    files.sort();
    for scen in files {
        let entries = read_scen(&scen).expect("valid .scen");
        let map = MovingAiMap::read(&Path::new(FIXTURES).join(&entries[0].map)).expect("map");
        let lattice = Lattice::new(&map.to_grid()).expect("small map");
        let h = map.height;
        let pairs: Vec<_> = entries
            .iter()
            .map(|e| ((e.start.0, h - 1 - e.start.1), (e.goal.0, h - 1 - e.goal.1)))
            .collect();
        let mut buffers = SearchBuffers::new();
        for (e, &(s, g)) in entries.iter().zip(&pairs) {
            let found = grid_search(&lattice, s, g, &mut buffers).map(|(cost, _)| cost);
            let unreachable = e.optimal == 0.0 && e.start != e.goal;
            match found {
                Some(cost) => assert!(
                    (cost - e.optimal).abs() <= 1e-4_f64.max(5e-6 * e.optimal),
                    "{}:{}: A* {cost} vs the file's {}",
                    scen.display(),
                    e.line,
                    e.optimal
                ),
                None => assert!(unreachable, "{}:{}: no path found", scen.display(), e.line),
            }
        }
        let run = |buffers: &mut SearchBuffers| {
            let mut expansions = 0;
            for &(s, g) in &pairs {
                black_box(grid_search(&lattice, s, g, buffers));
                expansions += buffers.expansions();
            }
            expansions
        };
        group.throughput(Throughput::Elements(run(&mut buffers)));
        let name = scen.file_name().map(|n| n.to_string_lossy().into_owned());
        group.bench_function(name.unwrap_or_default(), |b| b.iter(|| run(&mut buffers)));
    }
    group.finish();
}

/// A start cell and a goal cell, `(i, j)` each.
type Pair = ((usize, usize), (usize, usize));

/// The connected component of every cell of `lattice` under its moves (`usize::MAX` for a
/// blocked cell), by breadth-first flooding: the bench picks connected pairs without searching.
fn components(lattice: &Lattice) -> Vec<usize> {
    let offsets = lattice.offsets();
    let mut label = vec![usize::MAX; lattice.len()];
    let mut queue = std::collections::VecDeque::new();
    for seed in 0..lattice.len() {
        if label[seed] != usize::MAX || lattice.free_index(lattice.cell_of(seed)).is_none() {
            continue;
        }
        label[seed] = seed;
        queue.push_back(seed);
        while let Some(k) = queue.pop_front() {
            for (d, off) in offsets.iter().enumerate() {
                let n = k.wrapping_add_signed(*off);
                if lattice.moves(k) & (1 << d) != 0 && label[n] == usize::MAX {
                    label[n] = seed;
                    queue.push_back(n);
                }
            }
        }
    }
    label
}

/// Up to 16 far-apart free cell pairs of `grid` joined by a path, from a seeded walk over its
/// cells (start in the left third, goal in the right third).
fn far_pairs(lattice: &Lattice, grid: &Grid, seed: u64) -> Vec<Pair> {
    let (n, m) = (grid.cols(), grid.rows());
    let mut state = seed.max(1);
    let mut next = |bound: usize| {
        state ^= state >> 12;
        state ^= state << 25;
        state ^= state >> 27;
        (state.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 33) as usize % bound
    };
    let label = components(lattice);
    let mut pairs = Vec::new();
    for _ in 0..256 {
        let s = (next(n / 3), next(m));
        let g = (n - 1 - next(n / 3), next(m));
        let connected = match (lattice.free_index(s), lattice.free_index(g)) {
            (Some(a), Some(b)) => label[a] == label[b],
            _ => false,
        };
        if connected {
            pairs.push((s, g));
        }
        if pairs.len() == 16 {
            break;
        }
    }
    pairs
}

/// Searches every pair of `pairs` (all connected) on `lattice`; returns the expansions summed.
/// Not inlined, so that `valgrind --tool=callgrind --toggle-collect=astar::large_queries`
/// counts the instructions of these searches alone.
#[inline(never)]
fn large_queries(lattice: &Lattice, pairs: &[Pair], buffers: &mut SearchBuffers) -> u64 {
    let mut expansions = 0;
    for &(s, g) in pairs {
        let (cost, cells) = grid_search(lattice, s, g, buffers).expect("connected");
        debug_assert!((path_cost(&cells) - cost).abs() < 1e-6);
        black_box(cost);
        expansions += buffers.expansions();
    }
    expansions
}

fn large768(c: &mut Criterion<CpuTime>) {
    use scenarios::generators::{Family, GenParams, generate};
    let mut group = c.benchmark_group("astar/large768");
    group.sample_size(10);
    let mut params = GenParams::new(Family::Rectangles, 60, 3);
    (params.width, params.height) = (768.0, 768.0);
    let rooms = scenarios::rasterise(&generate(&params).expect("rectangles").world);
    for (name, grid) in [("random20", random_grid(768, 0.2, 5)), ("rooms60", rooms)] {
        let lattice = Lattice::new(&grid).expect("768 x 768 fits");
        let pairs = far_pairs(&lattice, &grid, 11);
        assert_eq!(pairs.len(), 16, "{name}: 16 connected far pairs");
        let mut buffers = SearchBuffers::new();
        let run = |buffers: &mut SearchBuffers| large_queries(&lattice, &pairs, buffers);
        let expansions = run(&mut buffers);
        eprintln!("astar/large768/{name}: {expansions} expansions per iteration");
        group.throughput(Throughput::Elements(expansions));
        group.bench_function(name, |b| b.iter(|| run(&mut buffers)));
    }
    group.finish();
}

fn prepare(c: &mut Criterion) {
    use planners::{AStar, Planner};
    use scenarios::generators::{Family, GenParams, generate};
    let mut group = c.benchmark_group("astar/prepare");
    for side in [100.0, 500.0, 1000.0] {
        let mut params = GenParams::new(Family::Rectangles, 100, 7);
        (params.width, params.height) = (side, side);
        let world = generate(&params).expect("rectangles").world;
        let mut prepared = AStar.prepare(&world);
        let q = generate(&params).expect("rectangles").queries[0];
        let outcome = prepared.query(q.start, q.goal).outcome;
        assert!(
            !matches!(outcome, planners::Outcome::Failed(_)),
            "{outcome:?}"
        );
        group.bench_function(criterion::BenchmarkId::from_parameter(side as usize), |b| {
            b.iter(|| black_box(AStar.prepare(&world)))
        });
    }
    group.finish();
}

criterion_group!(benches, random_grids, movingai, prepare);
criterion_group! {
    name = cpu;
    config = Criterion::default().with_measurement(CpuTime::default());
    targets = large768
}
criterion_main!(benches, cpu);
