//! Small multiples: a chart of several [`Panel`]s in rows and columns, and the per-family
//! split that gives a multi-family sweep one panel (or one row of panels) per family instead of
//! one line pooling every family.
//!
//! Decisions: the panels of one column share their y range, so families compare at a glance;
//! a sweep of one family keeps the single-panel (960 x 620) and two-panel (1500 x 620) sizes.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::lines::Panel;
use super::render::{Chart, DrawResult};
use crate::record::RunRecord;
use crate::summary::{SummaryRow, by_family, pooled};

/// The width and height of one panel of a grid of more than one row.
pub const PANEL_PX: (u32, u32) = (750, 480);

/// Panels laid out `cols` to a row, in order.
pub struct Grid {
    /// The panels, row by row.
    pub panels: Vec<Panel>,
    /// Panels per row (at least 1).
    pub cols: usize,
}

impl Grid {
    /// `panels`, `cols` to a row; the panels `kinds` apart (panel `k`, `k + kinds`, ...: the
    /// same statistic of each group) share the y range that fits them all, unless one of them
    /// fixes its own.
    pub fn new(mut panels: Vec<Panel>, cols: usize, kinds: usize) -> Grid {
        let cols = cols.max(1);
        let kinds = kinds.max(1);
        for c in 0..kinds {
            let column: Vec<usize> = (c..panels.len()).step_by(kinds).collect();
            if column.len() < 2 || column.iter().any(|k| panels[*k].y_range.is_some()) {
                continue;
            }
            let fits = column.iter().map(|k| panels[*k].y_fit());
            let (lo, hi) = fits.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), (l, h)| {
                (a.min(l), b.max(h))
            });
            for k in column {
                panels[k].y_range = Some((lo, hi));
            }
        }
        Grid { panels, cols }
    }

    fn rows(&self) -> usize {
        self.panels.len().div_ceil(self.cols).max(1)
    }
}

impl Chart for Grid {
    fn size(&self) -> (u32, u32) {
        match (self.rows(), self.cols.min(self.panels.len().max(1))) {
            (1, 1) => (960, 620),
            (1, c) => (750 * c as u32, 620),
            (r, c) => (PANEL_PX.0 * c as u32, PANEL_PX.1 * r as u32),
        }
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        self.draw_hover(root, false)
    }

    fn draw_hover<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        hover: bool,
    ) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let cols = self.cols.min(self.panels.len().max(1));
        let areas = root.split_evenly((self.rows(), cols));
        for (panel, area) in self.panels.iter().zip(&areas) {
            panel.draw(area, hover)?;
        }
        Ok(())
    }
}

/// The rows the obstacle-count charts draw from `records` (scenarios of generated families):
/// one `(Some(family), rows)` per family, in the families table's order, when there are
/// several; else one `(None, pooled rows)`.
pub fn family_rows(records: &[RunRecord]) -> Vec<(Option<String>, Vec<SummaryRow>)> {
    let mut families: Vec<&str> = records.iter().map(|r| r.family.as_str()).collect();
    families.sort_by_key(|f| (family_order(f), *f));
    families.dedup();
    if families.len() <= 1 {
        return vec![(None, pooled(records))];
    }
    let rows = by_family(records);
    families
        .into_iter()
        .map(|f| {
            let mine = rows.iter().filter(|r| r.family == f).cloned().collect();
            (Some(f.to_string()), mine)
        })
        .collect()
}

/// The position of `family` in the families table (after every listed family when unlisted).
fn family_order(family: &str) -> usize {
    let names = scenarios::generators::families::names();
    names
        .iter()
        .position(|n| *n == family)
        .unwrap_or(names.len())
}

/// One chart of `groups` ([`family_rows`]): `panels` gives a group's panels (one row of the
/// grid); with a family, each panel title starts with it and each hover text names it.
pub fn per_family(
    groups: &[(Option<String>, Vec<SummaryRow>)],
    panels: impl Fn(&[SummaryRow]) -> Vec<Panel>,
) -> Grid {
    let mut all = Vec::new();
    let mut kinds = 1;
    for (family, rows) in groups {
        let mut mine = panels(rows);
        kinds = mine.len();
        if let Some(f) = family {
            for p in &mut mine {
                p.title = format!("{f}: {}", p.title);
                for s in &mut p.series {
                    s.x_text = format!("{f}, {}", s.x_text);
                }
            }
        }
        all.extend(mine);
    }
    let cols = if kinds == 1 && groups.len() > 1 {
        2
    } else {
        kinds
    };
    Grid::new(all, cols, kinds)
}
