//! The height map drawn as shading: higher cells darker and warmer (light yellow to dark red),
//! free cells (height 0) left white. Cells are merged into runs of one shade along each row so
//! an SVG of a 100 x 100 map stays small.

use plotters::prelude::*;

/// Number of shades the heights are binned into.
pub const LEVELS: u32 = 12;

/// The colour of shade `level` (`1..=LEVELS`), from light yellow to dark red.
pub fn shade(level: u32) -> RGBColor {
    let t = (level.clamp(1, LEVELS) - 1) as f64 / (LEVELS - 1) as f64;
    let lerp = |a: f64, b: f64| (a + t * (b - a)).round() as u8;
    RGBColor(lerp(255.0, 128.0), lerp(237.0, 0.0), lerp(160.0, 38.0))
}

/// The shade level of height `h` when the highest cell is `max` (0 for free cells).
pub fn level(h: u32, max: u32) -> u32 {
    if h == 0 || max == 0 {
        0
    } else {
        ((h as u64 * LEVELS as u64).div_ceil(max as u64) as u32).clamp(1, LEVELS)
    }
}

/// One run of equally shaded cells: world rectangle `[x0, x1] x [y0, y1]` and its shade level.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Run {
    /// Lower-left corner.
    pub x0: f64,
    /// Lower edge.
    pub y0: f64,
    /// Right edge.
    pub x1: f64,
    /// Upper edge.
    pub y1: f64,
    /// Shade level, `1..=LEVELS`.
    pub level: u32,
}

/// The shaded runs of a `cols x rows` height field (row-major, `j * cols + i`, row `j` up) with
/// cell size `cell`. A field whose length is not `cols * rows` gives no runs (nothing is drawn
/// rather than something wrong).
pub fn runs(cols: usize, rows: usize, heights: &[u32], cell: f64) -> Vec<Run> {
    if heights.len() != cols * rows {
        return Vec::new();
    }
    let max = heights.iter().copied().max().unwrap_or(0);
    let mut out = Vec::new();
    for j in 0..rows {
        let row = &heights[j * cols..(j + 1) * cols];
        let mut i = 0;
        while i < cols {
            let l = level(row[i], max);
            let start = i;
            while i < cols && level(row[i], max) == l {
                i += 1;
            }
            if l > 0 {
                out.push(Run {
                    x0: start as f64 * cell,
                    y0: j as f64 * cell,
                    x1: i as f64 * cell,
                    y1: (j + 1) as f64 * cell,
                    level: l,
                });
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equal_neighbours_merge_and_free_cells_vanish() {
        // 3 x 2: row 0 = [0, 5, 5], row 1 = [10, 0, 0]
        let r = runs(3, 2, &[0, 5, 5, 10, 0, 0], 2.0);
        assert_eq!(r.len(), 2);
        assert_eq!((r[0].x0, r[0].x1, r[0].y0, r[0].y1), (2.0, 6.0, 0.0, 2.0));
        assert_eq!(r[1].level, LEVELS);
        assert!(r[0].level < r[1].level);
    }

    #[test]
    fn wrong_length_draws_nothing() {
        assert!(runs(3, 3, &[1, 2], 1.0).is_empty());
    }

    #[test]
    fn higher_is_darker() {
        let sum = |c: RGBColor| c.0 as u32 + c.1 as u32 + c.2 as u32;
        assert!(sum(shade(LEVELS)) < sum(shade(1)));
    }
}
