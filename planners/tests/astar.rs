//! `astar` against the MovingAI development set (octile optima, both directions), against an
//! independent Dijkstra on random grids, and on the edge cases of the Planner interface.

use std::collections::BinaryHeap;
use std::path::{Path, PathBuf};

use planners::{AStar, AStarGrid, Outcome, Planner};
use proptest::prelude::*;
use scenarios::movingai::{MovingAiMap, read_scen};
use scenarios::{Grid, Obstacle, Point, World};

const FIXTURES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../fixtures/movingai");

fn scen_files() -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(FIXTURES)
        .expect("fixtures/movingai exists")
        .map(|e| e.expect("readable entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "scen"))
        .collect();
    files.sort();
    files
}

#[test]
fn movingai_octile_optima_match_every_scenario() {
    let files = scen_files();
    assert_eq!(files.len(), 7, "the development set has 7 .scen files");
    let (mut checked, mut unreachable) = (0, 0);
    for scen in files {
        let entries = read_scen(&scen).expect("valid .scen");
        let text = std::fs::read_to_string(&scen).expect("readable .scen");
        let lines: Vec<&str> = text.lines().collect();
        assert!(!entries.is_empty(), "{}", scen.display());
        let map = MovingAiMap::read(&Path::new(FIXTURES).join(&entries[0].map)).expect("map");
        let mut search = AStarGrid::new(&map.to_grid()).expect("small map");
        let h = map.height;
        for e in &entries {
            assert_eq!((e.map_width, e.map_height), (map.width, map.height));
            let s = (e.start.0, h - 1 - e.start.1);
            let g = (e.goal.0, h - 1 - e.goal.1);
            let got = search.octile_cost(s, g);
            let line = format!("{}:{}", scen.display(), e.line);
            if e.optimal == 0.0 && e.start != e.goal {
                assert_eq!(got, None, "{line}: unreachable pair");
                unreachable += 1;
            } else {
                let cost = got.unwrap_or_else(|| panic!("{line}: no path found"));
                assert!(
                    (cost - e.optimal).abs() <= tolerance(lines[e.line - 1]),
                    "{line}: {cost} vs {}",
                    e.optimal
                );
            }
            checked += 1;
        }
    }
    assert_eq!(checked, 3735);
    assert_eq!(unreachable, 2);
}

/// 1e-4, or the rounding of the printed optimum where the file prints too few digits for 1e-4:
/// rmtst01.map.scen prints 6 significant digits (`102.456`), so its lengths of 100 and more are
/// only known to 5e-4. That cannot hide a wrong path: two octile lengths `a + b sqrt2` closer
/// than 5e-4 differ by at least 985 diagonal moves (`985 sqrt2 - 1393 = -5.1e-4`), far more than
/// rmtst01's paths (under 190) hold.
fn tolerance(line: &str) -> f64 {
    let printed = line.split('\t').next_back().unwrap_or("").trim();
    let decimals = printed.split_once('.').map_or(0, |(_, d)| d.len()) as i32;
    let value: f64 = printed.parse().unwrap_or(0.0);
    let magnitude = if value >= 1.0 {
        value.log10().floor() as i32
    } else {
        0
    };
    let half_unit = (0.5 * 10f64.powi(-decimals)).min(0.5 * 10f64.powi(magnitude - 5));
    half_unit.max(1e-4) + 1e-12
}

/// Plain Dijkstra on f64 costs with its own move rule, independent of the crate's lattice.
fn dijkstra(grid: &Grid, s: (usize, usize), t: (usize, usize)) -> Option<f64> {
    let (cols, rows) = (grid.cols(), grid.rows());
    let free = |i: i64, j: i64| !grid.is_blocked(i, j);
    let mut dist = vec![f64::INFINITY; cols * rows];
    let mut heap = BinaryHeap::new();
    dist[s.1 * cols + s.0] = 0.0;
    heap.push((std::cmp::Reverse(OrdF64(0.0)), s));
    while let Some((std::cmp::Reverse(OrdF64(d)), (i, j))) = heap.pop() {
        if (i, j) == t {
            return Some(d);
        }
        if d > dist[j * cols + i] {
            continue;
        }
        for di in -1i64..=1 {
            for dj in -1i64..=1 {
                let (ni, nj) = (i as i64 + di, j as i64 + dj);
                let diagonal = di != 0 && dj != 0;
                if (di, dj) == (0, 0) || !free(ni, nj) {
                    continue;
                }
                if diagonal && !(free(ni, j as i64) && free(i as i64, nj)) {
                    continue;
                }
                let nd = d + if diagonal {
                    std::f64::consts::SQRT_2
                } else {
                    1.0
                };
                let k = nj as usize * cols + ni as usize;
                if nd < dist[k] {
                    dist[k] = nd;
                    heap.push((std::cmp::Reverse(OrdF64(nd)), (ni as usize, nj as usize)));
                }
            }
        }
    }
    None
}

#[derive(PartialEq)]
struct OrdF64(f64);
impl Eq for OrdF64 {}
impl PartialOrd for OrdF64 {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for OrdF64 {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.0.total_cmp(&other.0)
    }
}

fn random_grid() -> impl Strategy<Value = (Grid, (usize, usize), (usize, usize))> {
    (2usize..24, 2usize..24, 0.0f64..0.45).prop_flat_map(|(cols, rows, density)| {
        let cells = prop::collection::vec(prop::bool::weighted(density), cols * rows);
        (cells, 0..cols, 0..rows, 0..cols, 0..rows).prop_map(move |(cells, si, sj, gi, gj)| {
            let mut grid = Grid::new(cols, rows, 1.0);
            for (k, b) in cells.into_iter().enumerate() {
                grid.set_blocked(k % cols, k / cols, b);
            }
            grid.set_blocked(si, sj, false);
            grid.set_blocked(gi, gj, false);
            (grid, (si, sj), (gi, gj))
        })
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn octile_cost_equals_dijkstra((grid, s, g) in random_grid()) {
        let mut search = AStarGrid::new(&grid).expect("small grid");
        let want = dijkstra(&grid, s, g);
        for (a, b) in [(s, g), (g, s)] {
            let got = search.search(a, b);
            match (got.as_ref(), want) {
                (Some((cost, cells)), Some(w)) => {
                    prop_assert!((cost - w).abs() < 1e-9, "{} vs {}", cost, w);
                    prop_assert_eq!((cells[0], cells[cells.len() - 1]), (a, b));
                }
                (None, None) => {}
                _ => prop_assert!(false, "astar {:?} vs dijkstra {:?}", got.map(|x| x.0), want),
            }
        }
    }
}

fn world(obstacles: Vec<Obstacle>) -> World {
    World::new(8.0, 8.0, 1.0, obstacles).expect("valid world")
}

fn cell(i: usize, j: usize) -> Obstacle {
    let (x, y) = (i as f64, j as f64);
    Obstacle::rectangle(x, y, x + 1.0, y + 1.0).expect("valid square")
}

#[test]
fn diagonal_squeeze_between_two_blocked_cells_is_refused() {
    // Column 3 is blocked below row 4 and column 4 from row 4 up: the only link between the
    // two sides is the diagonal (3, 4) -> (4, 3) between the blocked (3, 3) and (4, 4).
    let obstacles: Vec<Obstacle> = (0..4)
        .map(|j| cell(3, j))
        .chain((4..8).map(|j| cell(4, j)))
        .collect();
    let grid = scenarios::rasterise(&world(obstacles.clone()));
    let mut search = AStarGrid::new(&grid).expect("small grid");
    assert_eq!(search.octile_cost((2, 4), (5, 3)), None);
    let mut p = AStar.prepare(&world(obstacles));
    let r = p.query(Point::new(2.5, 4.5), Point::new(5.5, 3.5));
    assert_eq!(r.outcome, Outcome::NoPath);
}

#[test]
fn start_equal_goal_and_same_cell() {
    let mut search = AStarGrid::new(&Grid::new(3, 3, 1.0)).expect("small grid");
    assert_eq!(search.search((1, 1), (1, 1)), Some((0.0, vec![(1, 1)])));
    assert_eq!(search.expansions(), 1);
    let mut p = AStar.prepare(&world(vec![]));
    let a = Point::new(1.25, 1.75);
    assert_eq!(p.query(a, a).outcome, Outcome::Path(vec![a, a]));
}

#[test]
fn blocked_or_outside_endpoints_give_none() {
    let mut grid = Grid::new(3, 3, 1.0);
    grid.set_blocked(1, 1, true);
    let mut search = AStarGrid::new(&grid).expect("small grid");
    assert_eq!(search.octile_cost((1, 1), (0, 0)), None);
    assert_eq!(search.octile_cost((0, 0), (3, 0)), None);
    assert_eq!(search.octile_cost((0, 0), (2, 2)), Some(4.0));
}
