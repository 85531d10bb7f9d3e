//! Connected-component labelling of a row-major boolean grid by runs: each row is cut into
//! maximal runs of equal cells, runs of neighbouring rows that touch are joined by union-find,
//! and every run gets its component's label. Work is linear in the number of cells for the scan
//! and in the number of runs for the joins, with no per-cell neighbour probing.

/// A maximal run of selected cells `s..e` (exclusive) in row `j`, and its component label.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Run {
    /// Row.
    pub j: u32,
    /// First column.
    pub s: u32,
    /// One past the last column.
    pub e: u32,
    /// Component label, `0..count` in order of each component's first cell (row-major).
    pub label: u32,
}

/// Labels the components of the cells of `cells` (`cols x rows`, row-major) equal to `want`:
/// 8-connected when `diagonal`, else 4-connected. Returns the runs in row-major order and the
/// number of components.
pub fn label_runs(
    cells: &[bool],
    cols: usize,
    rows: usize,
    want: bool,
    diagonal: bool,
) -> (Vec<Run>, u32) {
    let mut runs: Vec<Run> = Vec::new();
    let mut parent: Vec<u32> = Vec::new();
    let reach = u32::from(diagonal);
    let mut prev = 0..0;
    for j in 0..rows {
        let row = &cells[j * cols..(j + 1) * cols];
        let here = runs.len();
        let mut i = 0;
        while i < cols {
            if row[i] != want {
                i += 1;
                continue;
            }
            let s = i;
            while i < cols && row[i] == want {
                i += 1;
            }
            let id = runs.len() as u32;
            runs.push(Run {
                j: j as u32,
                s: s as u32,
                e: i as u32,
                label: id,
            });
            parent.push(id);
        }
        // Join with the previous row's runs that touch (two-pointer sweep).
        let mut p = prev.start;
        for r in here..runs.len() {
            let (s, e) = (runs[r].s, runs[r].e);
            while p < prev.end && runs[p].e + reach <= s {
                p += 1;
            }
            let mut q = p;
            while q < prev.end && runs[q].s < e + reach {
                union(&mut parent, q as u32, r as u32);
                q += 1;
            }
        }
        prev = here..runs.len();
    }
    // Relabel roots densely in order of first appearance.
    let mut dense = vec![u32::MAX; runs.len()];
    let mut count = 0;
    for (r, run) in runs.iter_mut().enumerate() {
        let root = find(&mut parent, r as u32) as usize;
        if dense[root] == u32::MAX {
            dense[root] = count;
            count += 1;
        }
        run.label = dense[root];
    }
    (runs, count)
}

fn find(parent: &mut [u32], mut x: u32) -> u32 {
    while parent[x as usize] != x {
        let up = parent[parent[x as usize] as usize];
        parent[x as usize] = up;
        x = up;
    }
    x
}

fn union(parent: &mut [u32], a: u32, b: u32) {
    let (ra, rb) = (find(parent, a), find(parent, b));
    if ra != rb {
        let (lo, hi) = (ra.min(rb), ra.max(rb));
        parent[hi as usize] = lo;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid(rows: &[&str]) -> (Vec<bool>, usize, usize) {
        let cols = rows[0].len();
        // rows[0] is row 0 (the bottom).
        let cells = rows
            .iter()
            .flat_map(|r| r.bytes().map(|b| b == b'#'))
            .collect();
        (cells, cols, rows.len())
    }

    #[test]
    fn diagonal_joins_only_when_asked() {
        let (cells, cols, rows) = grid(&["#...", ".#..", "...#", "#..."]);
        let (runs, n8) = label_runs(&cells, cols, rows, true, true);
        assert_eq!(runs.len(), 4);
        assert_eq!(n8, 3);
        let (_, n4) = label_runs(&cells, cols, rows, true, false);
        assert_eq!(n4, 4);
    }

    #[test]
    fn u_shape_merges_late() {
        let (cells, cols, rows) = grid(&["#.#", "#.#", "###"]);
        let (runs, n) = label_runs(&cells, cols, rows, true, false);
        assert_eq!(n, 1);
        assert!(runs.iter().all(|r| r.label == 0));
        let (free, nf) = label_runs(&cells, cols, rows, false, false);
        assert_eq!((free.len(), nf), (2, 1));
    }
}
