//! Drawing one chart into both formats: the [`Chart`] trait (draw onto any plotters backend)
//! and [`render`], which writes `<stem>.svg` and `<stem>.png` with the embedded font.

use std::path::{Path, PathBuf};

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::error::ReportError;
use crate::font;

/// What a chart's drawing code returns: any plotters error, boxed.
pub type DrawResult = Result<(), Box<dyn std::error::Error>>;

/// A chart that can draw itself on any backend.
pub trait Chart {
    /// The image size in pixels (SVG user units).
    fn size(&self) -> (u32, u32) {
        (960, 620)
    }

    /// Draws the chart on `root` (already filled white).
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static;
}

/// `stem` with `.ext` appended (not replacing: scenario ids may contain dots).
pub fn with_ext(stem: &Path, ext: &str) -> PathBuf {
    let mut s = stem.as_os_str().to_owned();
    s.push(".");
    s.push(ext);
    PathBuf::from(s)
}

/// Draws `chart` to `<stem>.svg` and `<stem>.png`, creating the folder; returns both paths.
pub fn render(chart: &impl Chart, stem: &Path) -> Result<Vec<PathBuf>, ReportError> {
    if let Some(dir) = stem.parent() {
        std::fs::create_dir_all(dir).map_err(|e| ReportError::io(dir, e))?;
    }
    let svg = with_ext(stem, "svg");
    let png = with_ext(stem, "png");
    if !font::ensure_registered() {
        return Err(ReportError::draw(&png, "the embedded font did not load"));
    }
    let size = chart.size();
    {
        let root = SVGBackend::new(&svg, size).into_drawing_area();
        draw_on(chart, &root).map_err(|e| ReportError::draw(&svg, e))?;
    }
    {
        let root = BitMapBackend::new(&png, size).into_drawing_area();
        draw_on(chart, &root).map_err(|e| ReportError::draw(&png, e))?;
    }
    Ok(vec![svg, png])
}

fn draw_on<DB: DrawingBackend>(chart: &impl Chart, root: &DrawingArea<DB, Shift>) -> DrawResult
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    chart.draw(root)?;
    root.present()?;
    Ok(())
}

/// The colour of `planner`: a built-in planner's from [`planners::catalogue`], so charts and
/// gallery agree; a palette for the rest (external and added planners, and configurations of a
/// built-in such as `potential:k_rep=2`, which must not share their planner's colour) by their
/// position `index` in the sorted list of planners.
pub fn planner_colour(planner: &str, index: usize) -> RGBColor {
    match planners::catalogue::find(planner) {
        Some(e) => RGBColor(e.colour.0, e.colour.1, e.colour.2),
        None => {
            const PALETTE: [RGBColor; 6] = [
                RGBColor(255, 127, 14),
                RGBColor(148, 103, 189),
                RGBColor(140, 86, 75),
                RGBColor(227, 119, 194),
                RGBColor(188, 189, 34),
                RGBColor(23, 190, 207),
            ];
            PALETTE[index % PALETTE.len()]
        }
    }
}

/// The marker of `planner`'s points: its catalogue entry's (a configuration such as
/// `potential:k_rep=2` keeps its planner's shape), a circle for planners not in the catalogue.
pub fn planner_marker(planner: &str) -> planners::catalogue::Marker {
    planners::catalogue::entry_of(planner).map_or(planners::catalogue::Marker::Circle, |e| e.marker)
}

/// The text style of titles, labels and legends at `size` pixels.
pub fn text(size: u32) -> TextStyle<'static> {
    (font::FAMILY, size).into_font().color(&BLACK)
}
