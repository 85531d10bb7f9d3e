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
    let mut diag = [false; 2];
    diag[usize::from(want)] = diagonal;
    let [free, blocked] = label_both(cells, cols, rows, diag, [!want, want]);
    if want { blocked } else { free }
}

/// Labels the free (`false`) and the blocked (`true`) cells in one scan of `cells`: index 0 of
/// `diagonal` and of the result is for free cells, index 1 for blocked ones; a kind whose
/// `wanted` flag is false gets no runs and a count of 0.
pub fn label_both(
    cells: &[bool],
    cols: usize,
    rows: usize,
    diagonal: [bool; 2],
    wanted: [bool; 2],
) -> [(Vec<Run>, u32); 2] {
    let mut kinds = diagonal.map(|d| Labeller::new(d, rows));
    for j in 0..rows {
        let row = &cells[j * cols..(j + 1) * cols];
        kinds.iter_mut().for_each(Labeller::start_row);
        let mut s = 0;
        while s < cols {
            let v = row[s];
            let e = (row[s..].iter().position(|&b| b != v)).map_or(cols, |n| s + n);
            if wanted[usize::from(v)] {
                kinds[usize::from(v)].push(j as u32, s as u32, e as u32);
            }
            s = e;
        }
        kinds.iter_mut().for_each(Labeller::end_row);
    }
    kinds.map(Labeller::finish)
}

/// The union-find state of one kind of cell while the rows are scanned.
struct Labeller {
    runs: Vec<Run>,
    parent: Vec<u32>,
    reach: u32,
    prev: std::ops::Range<usize>,
    here: usize,
}

impl Labeller {
    fn new(diagonal: bool, rows: usize) -> Self {
        Labeller {
            runs: Vec::with_capacity(4 * rows),
            parent: Vec::with_capacity(4 * rows),
            reach: u32::from(diagonal),
            prev: 0..0,
            here: 0,
        }
    }

    fn start_row(&mut self) {
        self.here = self.runs.len();
    }

    fn push(&mut self, j: u32, s: u32, e: u32) {
        let id = self.runs.len() as u32;
        self.runs.push(Run { j, s, e, label: id });
        self.parent.push(id);
    }

    /// Joins this row's runs with the previous row's runs that touch (two-pointer sweep).
    fn end_row(&mut self) {
        let mut p = self.prev.start;
        for r in self.here..self.runs.len() {
            let (s, e) = (self.runs[r].s, self.runs[r].e);
            while p < self.prev.end && self.runs[p].e + self.reach <= s {
                p += 1;
            }
            let mut q = p;
            while q < self.prev.end && self.runs[q].s < e + self.reach {
                union(&mut self.parent, q as u32, r as u32);
                q += 1;
            }
        }
        self.prev = self.here..self.runs.len();
    }

    /// Relabels roots densely in order of first appearance.
    fn finish(mut self) -> (Vec<Run>, u32) {
        let mut dense = vec![u32::MAX; self.runs.len()];
        let mut count = 0;
        for (r, run) in self.runs.iter_mut().enumerate() {
            let root = find(&mut self.parent, r as u32) as usize;
            if dense[root] == u32::MAX {
                dense[root] = count;
                count += 1;
            }
            run.label = dense[root];
        }
        (self.runs, count)
    }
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
        let [f, b] = label_both(&cells, cols, rows, [false, false], [true, true]);
        assert_eq!(f, (free, nf));
        assert_eq!(b, (runs, n));
    }
}
