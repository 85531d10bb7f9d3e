//! `mazes`: a perfect maze of wall rectangles on a coarse `k x k` lattice.
//!
//! `obstacles` sets the lattice: `k = ceil(sqrt(obstacles)) + 1`, and a perfect maze on `k x k`
//! lattice cells keeps exactly `(k - 1)^2` of its `2 k (k - 1)` inner walls, so the scenario
//! holds `(k - 1)^2` wall rectangles, the smallest square count `>= obstacles` (0 gives an empty
//! 1 x 1 maze). The maze is a seeded recursive backtracker (iterative, with an explicit stack)
//! from lattice cell (0, 0). Each wall is a rectangle along its lattice edge, `t = max(c, 15%
//! of the lattice pitch)` thick and `t / 2` longer at each end, so walls meeting at a lattice
//! node overlap and seal it; a wall that ends on the workspace border goes one cell past it
//! (docs/design.md). The workspace border is the maze's outer wall. Every lattice cell is reachable
//! from every other (a spanning tree), and corridors must be at least `2 q + 2 (c + e)` wide (`q`
//! the query clearance, `e` the cell reach of [`GenParams::cell_reach`], 0 for a point robot) (else the request is impossible), so every query is solvable, in the polygon world and
//! on the conservative grid alike. Queries are drawn as in every family, after the walls.

use crate::obstacle::Obstacle;

use super::{Built, Ctx, GenError, queries};

/// The lattice side for `obstacles`: `ceil(sqrt(obstacles)) + 1`.
pub fn lattice_side(obstacles: usize) -> usize {
    let mut m = 0usize;
    while m * m < obstacles {
        m += 1;
    }
    m + 1
}

/// Builds the walls and the queries.
pub(crate) fn build(ctx: &mut Ctx<'_>) -> Result<Built, GenError> {
    let k = lattice_side(ctx.p.obstacles);
    let (w, h, c) = (ctx.p.width, ctx.p.height, ctx.p.cell_size);
    let (px, py) = (w / k as f64, h / k as f64);
    let t = c.max(0.15 * px.min(py));
    let corridor = px.min(py) - t;
    let need = 2.0 * ctx.p.query_clearance() + 2.0 * (c + ctx.p.cell_reach());
    if k > 1 && corridor < need {
        return Err(ctx.impossible(format!(
            "a {k} x {k} maze leaves corridors {corridor} wide, less than {need}{}",
            super::queries::robot_note(ctx.p)
        )));
    }
    let open = carve(ctx, k);
    let mut walls = Vec::with_capacity((k - 1) * (k - 1));
    let ext = |at: usize, lo: bool| {
        let border = if lo { at == 0 } else { at + 1 == k };
        if border { c } else { t / 2.0 }
    };
    for j in 0..k {
        for i in 0..k {
            if i + 1 < k && !open.east[j * k + i] {
                let x = (i + 1) as f64 * px;
                let (y0, y1) = (
                    j as f64 * py - ext(j, true),
                    (j + 1) as f64 * py + ext(j, false),
                );
                walls.push(wall(x - t / 2.0, y0, x + t / 2.0, y1)?);
            }
            if j + 1 < k && !open.north[j * k + i] {
                let y = (j + 1) as f64 * py;
                let (x0, x1) = (
                    i as f64 * px - ext(i, true),
                    (i + 1) as f64 * px + ext(i, false),
                );
                walls.push(wall(x0, y - t / 2.0, x1, y + t / 2.0)?);
            }
        }
    }
    let queries = queries::sample(ctx, &walls)?;
    Ok((walls, queries))
}

fn wall(x0: f64, y0: f64, x1: f64, y1: f64) -> Result<Obstacle, GenError> {
    Obstacle::rectangle(x0, y0, x1, y1).map_err(|e| GenError::Impossible {
        family: super::Family::Mazes,
        what: format!("wall [{x0}, {x1}] x [{y0}, {y1}]: {e}"),
    })
}

/// Which passages the maze opened: `east[j k + i]` joins cell `(i, j)` to `(i + 1, j)`,
/// `north[j k + i]` joins it to `(i, j + 1)`.
struct Passages {
    east: Vec<bool>,
    north: Vec<bool>,
}

/// Carves a perfect maze with the recursive backtracker, choosing among unvisited neighbours
/// uniformly with the scenario's stream.
fn carve(ctx: &mut Ctx<'_>, k: usize) -> Passages {
    let mut open = Passages {
        east: vec![false; k * k],
        north: vec![false; k * k],
    };
    let mut visited = vec![false; k * k];
    let mut stack = vec![(0usize, 0usize)];
    visited[0] = true;
    while let Some(&(i, j)) = stack.last() {
        let mut next: Vec<(usize, usize)> = Vec::with_capacity(4);
        if i + 1 < k && !visited[j * k + i + 1] {
            next.push((i + 1, j));
        }
        if i > 0 && !visited[j * k + i - 1] {
            next.push((i - 1, j));
        }
        if j + 1 < k && !visited[(j + 1) * k + i] {
            next.push((i, j + 1));
        }
        if j > 0 && !visited[(j - 1) * k + i] {
            next.push((i, j - 1));
        }
        if next.is_empty() {
            stack.pop();
            continue;
        }
        let (ni, nj) = ctx.rng.pick(&next);
        match (ni.cmp(&i), nj.cmp(&j)) {
            (std::cmp::Ordering::Greater, _) => open.east[j * k + i] = true,
            (std::cmp::Ordering::Less, _) => open.east[j * k + ni] = true,
            (_, std::cmp::Ordering::Greater) => open.north[j * k + i] = true,
            _ => open.north[nj * k + i] = true,
        }
        visited[nj * k + ni] = true;
        stack.push((ni, nj));
    }
    open
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::generators::rng::GenRng;
    use crate::generators::{Family, GenParams};

    #[test]
    fn carving_opens_a_spanning_tree() {
        let p = GenParams::new(Family::Mazes, 50, 8);
        let mut ctx = Ctx {
            p: &p,
            rng: GenRng::new(8),
        };
        let k = 8;
        let open = carve(&mut ctx, k);
        let opened = open.east.iter().chain(&open.north).filter(|&&o| o).count();
        assert_eq!(opened, k * k - 1);
        let mut seen = vec![false; k * k];
        let mut stack = vec![0usize];
        seen[0] = true;
        while let Some(c) = stack.pop() {
            let (i, j) = (c % k, c / k);
            let mut step = |n: usize| {
                if !seen[n] {
                    seen[n] = true;
                    stack.push(n);
                }
            };
            if open.east[c] {
                step(c + 1);
            }
            if i > 0 && open.east[c - 1] {
                step(c - 1);
            }
            if open.north[c] {
                step(c + k);
            }
            if j > 0 && open.north[c - k] {
                step(c - k);
            }
        }
        assert!(seen.iter().all(|&s| s));
    }

    #[test]
    fn lattice_side_is_the_smallest_square_root_plus_one() {
        let sides: Vec<usize> = [0, 1, 2, 4, 5, 9, 10, 60].map(lattice_side).to_vec();
        assert_eq!(sides, vec![1, 2, 3, 3, 4, 4, 5, 9]);
    }
}
