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

    /// Draws the chart like [`Chart::draw`]; with `hover`, brackets each data point with the
    /// placeholders of [`super::hover`] that [`render`] turns into SVG tooltips. Charts without
    /// hover text keep this default.
    fn draw_hover<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        hover: bool,
    ) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let _ = hover;
        self.draw(root)
    }
}

/// `stem` with `.ext` appended (not replacing: scenario ids may contain dots).
pub fn with_ext(stem: &Path, ext: &str) -> PathBuf {
    let mut s = stem.as_os_str().to_owned();
    s.push(".");
    s.push(ext);
    PathBuf::from(s)
}

/// Draws `chart` to `<stem>.svg` and `<stem>.png`, creating the folder; returns both paths. The
/// SVG gets the chart's hover text as `<title>`s.
/// Each image is drawn in memory and written whole ([`scenarios::files::write_atomic`]), so a
/// reader never sees half a chart.
pub fn render(chart: &impl Chart, stem: &Path) -> Result<Vec<PathBuf>, ReportError> {
    if let Some(dir) = stem.parent() {
        std::fs::create_dir_all(dir)
            .map_err(|e| ReportError::io(dir, "cannot create the folder", e))?;
    }
    let svg = with_ext(stem, "svg");
    let png = with_ext(stem, "png");
    if !font::ensure_registered() {
        return Err(ReportError::draw(&png, "the embedded font did not load"));
    }
    let (w, h) = chart.size();
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, (w, h)).into_drawing_area();
        draw_on(chart, &root, true).map_err(|e| ReportError::draw(&svg, e))?;
    }
    write_file(&svg, super::hover::finish(&text).as_bytes())?;
    let mut pixels = vec![0u8; w as usize * h as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut pixels, (w, h)).into_drawing_area();
        draw_on(chart, &root, false).map_err(|e| ReportError::draw(&png, e))?;
    }
    write_file(
        &png,
        &png_bytes(pixels, (w, h)).map_err(|e| ReportError::draw(&png, e))?,
    )?;
    Ok(vec![svg, png])
}

/// The PNG file of an RGB pixel buffer `size` wide and high.
fn png_bytes(pixels: Vec<u8>, (w, h): (u32, u32)) -> Result<Vec<u8>, String> {
    let image = image::RgbImage::from_raw(w, h, pixels).ok_or("the pixel buffer is too small")?;
    let mut bytes = std::io::Cursor::new(Vec::new());
    image
        .write_to(&mut bytes, image::ImageOutputFormat::Png)
        .map_err(|e| e.to_string())?;
    Ok(bytes.into_inner())
}

/// Writes a whole chart file atomically.
fn write_file(path: &Path, bytes: &[u8]) -> Result<(), ReportError> {
    scenarios::files::write_atomic(path, bytes)
        .map_err(|e| ReportError::io(path, "cannot write", e))
}

fn draw_on<DB: DrawingBackend>(
    chart: &impl Chart,
    root: &DrawingArea<DB, Shift>,
    hover: bool,
) -> DrawResult
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    chart.draw_hover(root, hover)?;
    root.present()?;
    Ok(())
}

/// The colour of `planner`: a built-in planner's from [`planners::catalogue`], so charts and
/// gallery agree; a colour of [`PALETTE`] (none of which a built-in planner has) for the rest
/// (external and added planners, and configurations of a built-in such as `potential:k_rep=2`,
/// which must not share their planner's colour) by their position `index` in the sorted list of
/// planners.
pub fn planner_colour(planner: &str, index: usize) -> RGBColor {
    match planners::catalogue::find(planner) {
        Some(e) => RGBColor(e.colour.0, e.colour.1, e.colour.2),
        None => PALETTE[index % PALETTE.len()],
    }
}

/// The colours of planners outside the catalogue: distinct from every catalogue colour.
pub const PALETTE: [RGBColor; 6] = [
    RGBColor(227, 119, 194),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
    RGBColor(127, 127, 127),
    RGBColor(0, 128, 128),
    RGBColor(219, 161, 58),
];

/// The marker of `planner`'s points: its catalogue entry's (a configuration such as
/// `potential:k_rep=2` keeps its planner's shape), a circle for planners not in the catalogue.
pub fn planner_marker(planner: &str) -> planners::catalogue::Marker {
    planners::catalogue::entry_of(planner).map_or(planners::catalogue::Marker::Circle, |e| e.marker)
}

/// The text style of titles, labels and legends at `size` pixels.
pub fn text(size: u32) -> TextStyle<'static> {
    (font::FAMILY, size).into_font().color(&BLACK)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A chart that draws a little, then fails.
    struct Failing;

    impl Chart for Failing {
        fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
        where
            DB::ErrorType: 'static,
        {
            root.fill(&BLUE)?;
            Err("the data ran out".into())
        }
    }

    /// A chart that fills its area.
    struct Filled;

    impl Chart for Filled {
        fn size(&self) -> (u32, u32) {
            (40, 30)
        }

        fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
        where
            DB::ErrorType: 'static,
        {
            root.fill(&BLUE)?;
            Ok(())
        }
    }

    #[test]
    fn a_failed_drawing_leaves_the_old_files_whole() {
        let dir = tempfile::tempdir().unwrap();
        let stem = dir.path().join("chart");
        std::fs::write(with_ext(&stem, "svg"), "old svg").unwrap();
        std::fs::write(with_ext(&stem, "png"), "old png").unwrap();
        let err = render(&Failing, &stem).unwrap_err().to_string();
        assert!(err.contains("the data ran out"), "{err}");
        let read = |ext| std::fs::read_to_string(with_ext(&stem, ext)).unwrap();
        assert_eq!(
            (read("svg"), read("png")),
            ("old svg".into(), "old png".into())
        );
    }

    #[test]
    fn both_images_are_written_whole() {
        let dir = tempfile::tempdir().unwrap();
        let stem = dir.path().join("chart");
        let files = render(&Filled, &stem).unwrap();
        let svg = std::fs::read_to_string(&files[0]).unwrap();
        assert!(svg.trim_end().ends_with("</svg>"), "{svg}");
        let png = std::fs::read(&files[1]).unwrap();
        assert!(png.starts_with(b"\x89PNG\r\n\x1a\n"));
        let names: Vec<_> = std::fs::read_dir(dir.path()).unwrap().flatten().collect();
        assert_eq!(names.len(), 2, "no temporary file is left: {names:?}");
    }
}
