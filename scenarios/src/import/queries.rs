//! Queries on an imported world: seeded random free pairs in one connected free component
//! ([`random_queries`]), or pairs given in a file ([`read_queries_file`]).
//!
//! Components come from the world's conservative raster ([`rasterise`]): a cell is free only
//! when its closed square meets no obstacle's interior, and free cells sharing an edge are
//! joined (4-connectivity). Two points in the open interiors of free cells of one component are
//! joined by a path through those squares and their shared edges, which meets no interior and
//! no point where two obstacles touch (such a point would put both obstacles' interiors in a
//! free square), so the pair is connected in the exact world. For a world traced from a raster
//! (ROS maps, images) rasterising gives the occupancy grid back exactly, and a diagonal contact
//! of two occupied cells is a sealed pinch in the exact world just as it is no 4-neighbour
//! here, so the components are exactly the exact world's. For polygon worlds (and rotated ROS
//! maps) the raster is an under-approximation: every pair drawn is connected, though some
//! connected places (narrow gaps thinner than a cell) are never drawn.
//!
//! Endpoints are drawn uniformly over the free cells, at a uniform point of the middle half of
//! the cell; the goal from the start's component, at least `min_distance` away (default: a
//! quarter of the diagonal of the free cells' bounding box).

use std::path::Path;

use crate::generators::rng::GenRng;
use crate::grid::Grid;
use crate::load_error::{LoadError, read_text};
use crate::math::Point;
use crate::rasterise;
use crate::world::{Query, World};

/// Goal draws per start before another start is drawn.
const GOALS_PER_START: usize = 64;

/// Start draws per requested query before giving up.
const STARTS_PER_QUERY: usize = 200;

/// The free cells of `grid`, with a 4-connected component label for each.
struct Components {
    /// Free cells as `(i, j)`.
    cells: Vec<(u32, u32)>,
    /// The label of each of `cells`.
    label: Vec<u32>,
    /// The cells of each label, as indexes into `cells`.
    members: Vec<Vec<u32>>,
}

impl Components {
    fn new(grid: &Grid) -> Self {
        let (cols, rows) = (grid.cols(), grid.rows());
        let mut index = vec![u32::MAX; cols * rows];
        let mut cells = Vec::new();
        for j in 0..rows {
            for i in 0..cols {
                if !grid.is_blocked(i as i64, j as i64) {
                    index[j * cols + i] = cells.len() as u32;
                    cells.push((i as u32, j as u32));
                }
            }
        }
        let mut label = vec![u32::MAX; cells.len()];
        let mut members = Vec::new();
        let mut stack = Vec::new();
        for seed in 0..cells.len() {
            if label[seed] != u32::MAX {
                continue;
            }
            let l = members.len() as u32;
            let mut group = Vec::new();
            label[seed] = l;
            stack.push(seed as u32);
            while let Some(k) = stack.pop() {
                group.push(k);
                let (i, j) = cells[k as usize];
                let (i, j) = (i as i64, j as i64);
                for (di, dj) in [(1, 0), (-1, 0), (0, 1), (0, -1)] {
                    let (ni, nj) = (i + di, j + dj);
                    if !grid.in_bounds(ni, nj) {
                        continue;
                    }
                    let n = index[nj as usize * cols + ni as usize];
                    if n != u32::MAX && label[n as usize] == u32::MAX {
                        label[n as usize] = l;
                        stack.push(n);
                    }
                }
            }
            members.push(group);
        }
        Components {
            cells,
            label,
            members,
        }
    }
}

/// The default `min_distance` of [`random_queries`]: a quarter of the diagonal of the bounding
/// box of the free cells of `world`'s raster (0 when none is free).
pub fn default_min_distance(world: &World) -> f64 {
    let grid = rasterise(world);
    let c = world.cell_size();
    let (mut lo, mut hi) = ((u32::MAX, u32::MAX), (0, 0));
    for j in 0..grid.rows() {
        for i in 0..grid.cols() {
            if !grid.is_blocked(i as i64, j as i64) {
                let (i, j) = (i as u32, j as u32);
                lo = (lo.0.min(i), lo.1.min(j));
                hi = (hi.0.max(i), hi.1.max(j));
            }
        }
    }
    if lo.0 > hi.0 {
        return 0.0;
    }
    let (dx, dy) = (
        f64::from(hi.0 - lo.0 + 1) * c,
        f64::from(hi.1 - lo.1 + 1) * c,
    );
    0.25 * dx.hypot(dy)
}

/// `count` start/goal pairs on `world`, drawn from the stream of `seed`, each pair in one
/// 4-connected free component of the world's raster and at least `min_distance` apart
/// (finite, non-negative). The error says how many pairs were found and what to change.
pub fn random_queries(
    world: &World,
    count: usize,
    seed: u64,
    min_distance: f64,
) -> Result<Vec<Query>, String> {
    let comps = Components::new(&rasterise(world));
    if comps.cells.is_empty() {
        return Err("the map has no free cell".into());
    }
    let c = world.cell_size();
    let mut rng = GenRng::new(seed);
    let point = |(i, j): (u32, u32), rng: &mut GenRng| {
        Point::new(
            (f64::from(i) + rng.range(0.25, 0.75)) * c,
            (f64::from(j) + rng.range(0.25, 0.75)) * c,
        )
    };
    let mut queries = Vec::with_capacity(count);
    let mut starts = 0;
    while queries.len() < count {
        if starts >= STARTS_PER_QUERY * count.max(1) {
            return Err(format!(
                "found {} of {count} pairs at least {min_distance} apart in one free component \
                 after {starts} tries; lower the minimum distance or ask for fewer queries",
                queries.len()
            ));
        }
        starts += 1;
        let s = rng.below(comps.cells.len() as u64) as usize;
        let group = &comps.members[comps.label[s] as usize];
        let start = point(comps.cells[s], &mut rng);
        for _ in 0..GOALS_PER_START {
            let g = group[rng.below(group.len() as u64) as usize] as usize;
            let goal = point(comps.cells[g], &mut rng);
            if (goal - start).norm() >= min_distance && g != s {
                queries.push(Query { start, goal });
                break;
            }
        }
    }
    Ok(queries)
}

/// Reads start/goal pairs from `path`: one `sx sy gx gy` a line in the map's frame (numbers
/// separated by spaces or commas), blank lines and `#` comments skipped. Each point is moved
/// into the world by subtracting `offset`. Errors name the file, the line and the column.
pub fn read_queries_file(path: &Path, offset: [f64; 2]) -> Result<Vec<Query>, LoadError> {
    let text = read_text(path)?;
    let file = path.display().to_string();
    let mut queries = Vec::new();
    for (k, line) in text.lines().enumerate() {
        let body = line.split('#').next().unwrap_or("").trim();
        if body.is_empty() {
            continue;
        }
        let words: Vec<&str> = body
            .split(|c: char| c == ',' || c.is_whitespace())
            .filter(|w| !w.is_empty())
            .collect();
        if words.len() != 4 {
            return Err(LoadError::parse(
                &file,
                k + 1,
                "query",
                format!("expected `sx sy gx gy`, got {} numbers", words.len()),
            ));
        }
        let mut v = [0.0; 4];
        for (n, w) in words.iter().enumerate() {
            v[n] = w
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| {
                    let names = ["sx", "sy", "gx", "gy"];
                    LoadError::parse(&file, k + 1, names[n], format!("\"{w}\" is not a number"))
                })?;
        }
        queries.push(Query {
            start: Point::new(v[0] - offset[0], v[1] - offset[1]),
            goal: Point::new(v[2] - offset[0], v[3] - offset[1]),
        });
    }
    if queries.is_empty() {
        return Err(LoadError::parse(
            &file,
            1,
            "query",
            "the file holds no query",
        ));
    }
    Ok(queries)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::obstacle::Obstacle;

    #[test]
    fn pairs_stay_in_one_component_and_apart() {
        // A wall splits the world into a left and a right room.
        let wall = Obstacle::rectangle(4.0, 0.0, 6.0, 10.0).unwrap();
        let world = World::new(10.0, 10.0, 1.0, vec![wall]).unwrap();
        let qs = random_queries(&world, 50, 7, 2.0).unwrap();
        assert_eq!(qs.len(), 50);
        for q in &qs {
            assert!(world.is_free(q.start) && world.is_free(q.goal));
            assert_eq!(q.start.x < 5.0, q.goal.x < 5.0, "{q:?} crosses the wall");
            assert!((q.goal - q.start).norm() >= 2.0);
        }
        assert_eq!(qs, random_queries(&world, 50, 7, 2.0).unwrap());
        assert_ne!(qs, random_queries(&world, 50, 8, 2.0).unwrap());
    }

    #[test]
    fn an_impossible_distance_is_an_error() {
        let world = World::new(4.0, 4.0, 1.0, vec![]).unwrap();
        let e = random_queries(&world, 3, 1, 100.0).unwrap_err();
        assert!(
            e.starts_with("found 0 of 3 pairs at least 100 apart"),
            "{e}"
        );
    }

    #[test]
    fn a_diagonal_pinch_separates_components() {
        // Two blocked cells meeting at a corner seal the free cells on either side.
        let mut g = Grid::new(2, 2, 1.0);
        g.set_blocked(0, 0, true);
        g.set_blocked(1, 1, true);
        let comps = Components::new(&g);
        assert_eq!(comps.members.len(), 2);
    }

    #[test]
    fn queries_file_subtracts_the_offset_and_names_bad_lines() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("q.txt");
        std::fs::write(&p, "# sx sy gx gy\n1 2, 3 4\n\n").unwrap();
        let qs = read_queries_file(&p, [1.0, 1.0]).unwrap();
        assert_eq!(qs[0].start, Point::new(0.0, 1.0));
        assert_eq!(qs[0].goal, Point::new(2.0, 3.0));
        std::fs::write(&p, "1 2 3 x\n").unwrap();
        let e = read_queries_file(&p, [0.0, 0.0]).unwrap_err().to_string();
        assert!(e.ends_with("q.txt:1: gy: \"x\" is not a number"), "{e}");
    }
}
