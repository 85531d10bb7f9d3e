//! A line panel: one line per series against the number of obstacles, optionally with a shaded
//! band (IQR, Wilson interval) and a linear or logarithmic y axis. Every line chart of the report
//! is one or two such panels.

use plotters::coord::Shift;
use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::prelude::*;

use planners::catalogue::Marker;

use super::render::{DrawResult, text};

/// One line of a panel.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend text.
    pub name: String,
    /// Line colour.
    pub colour: RGBColor,
    /// `(x, y)` points, sorted by x.
    pub points: Vec<(f64, f64)>,
    /// `(x, lo, hi)` of a shaded band, sorted by x; empty for none.
    pub band: Vec<(f64, f64, f64)>,
    /// Drawn dashed (a second statistic of the same planner).
    pub dashed: bool,
    /// The marker of its points (the planner's, from the catalogue); `None` for a plain line.
    pub marker: Option<Marker>,
}

/// A titled panel of [`Series`].
#[derive(Debug, Clone)]
pub struct Panel {
    /// Caption above the panel.
    pub title: String,
    /// X axis label.
    pub x_label: String,
    /// Y axis label.
    pub y_label: String,
    /// Logarithmic y axis (non-positive values are clamped to the smallest positive one).
    pub log_y: bool,
    /// Fixed y range; `None` fits the data.
    pub y_range: Option<(f64, f64)>,
    /// The lines.
    pub series: Vec<Series>,
    /// Where the legend goes.
    pub legend: SeriesLabelPosition,
}

/// An axis label: integers without decimals, small or large numbers in scientific notation,
/// others with at most three decimals.
pub fn fmt_num(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 {
        "0".into()
    } else if !(1e-3..1e5).contains(&a) {
        format!("{v:.0e}")
    } else if (v - v.round()).abs() < 1e-9 {
        format!("{v:.0}")
    } else {
        let s = format!("{v:.3}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    }
}

/// The legend sample of a line, relative to its anchor: two halves, with a gap when dashed.
pub fn legend_sample(colour: RGBColor, dashed: bool) -> [PathElement<(i32, i32)>; 2] {
    let style = colour.stroke_width(2);
    let gap = if dashed { 5 } else { 0 };
    [
        PathElement::new(vec![(0, 0), (10, 0)], style),
        PathElement::new(vec![(10 + gap, 0), (24, 0)], style),
    ]
}

impl Panel {
    fn values(&self) -> impl Iterator<Item = f64> + '_ {
        self.series.iter().flat_map(|s| {
            let band = s.band.iter().flat_map(|b| [b.1, b.2]);
            s.points.iter().map(|p| p.1).chain(band)
        })
    }

    fn x_range(&self) -> (f64, f64) {
        let xs = self
            .series
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p.0));
        let (lo, hi) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(x), b.max(x))
        });
        if !lo.is_finite() {
            (0.0, 1.0)
        } else if hi - lo < 1e-9 {
            (lo - 1.0, hi + 1.0)
        } else {
            let pad = 0.03 * (hi - lo);
            (lo - pad, hi + pad)
        }
    }

    fn y_fit(&self) -> (f64, f64) {
        if let Some(r) = self.y_range {
            return r;
        }
        let finite = self
            .values()
            .filter(|v| v.is_finite() && (!self.log_y || *v > 0.0));
        let (lo, hi) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), y| {
            (a.min(y), b.max(y))
        });
        match (lo.is_finite(), self.log_y) {
            (false, true) => (1e-3, 1.0),
            (false, false) => (0.0, 1.0),
            (true, true) => (lo / 2.0, hi * 2.0),
            (true, false) if hi - lo < 1e-9 => (lo - 0.5, hi + 0.5),
            (true, false) => (lo - 0.05 * (hi - lo), hi + 0.08 * (hi - lo)),
        }
    }

    /// Draws the panel on `area`.
    pub fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let (x0, x1) = self.x_range();
        let (y0, y1) = self.y_fit();
        if self.log_y {
            self.draw_with(area, x0..x1, (y0..y1).log_scale(), y0)
        } else {
            self.draw_with(area, x0..x1, y0..y1, f64::NEG_INFINITY)
        }
    }

    fn draw_with<DB, Y>(
        &self,
        area: &DrawingArea<DB, Shift>,
        x: std::ops::Range<f64>,
        y: Y,
        floor: f64,
    ) -> DrawResult
    where
        DB: DrawingBackend,
        DB::ErrorType: 'static,
        Y: AsRangedCoord<Value = f64>,
        Y::CoordDescType: ValueFormatter<f64>,
    {
        let mut chart = ChartBuilder::on(area)
            .caption(&self.title, text(22))
            .margin(12)
            .x_label_area_size(48)
            .y_label_area_size(78)
            .build_cartesian_2d(x, y)?;
        chart
            .configure_mesh()
            .x_desc(&self.x_label)
            .y_desc(&self.y_label)
            .x_label_formatter(&|v| fmt_num(*v))
            .y_label_formatter(&|v| fmt_num(*v))
            .label_style(text(15))
            .axis_desc_style(text(17))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()?;
        let clamp = move |v: f64| v.max(floor);
        for s in &self.series {
            if s.band.len() >= 2 {
                let upper = s.band.iter().map(|b| (b.0, clamp(b.2)));
                let lower = s.band.iter().rev().map(|b| (b.0, clamp(b.1)));
                let outline: Vec<(f64, f64)> = upper.chain(lower).collect();
                chart.draw_series(std::iter::once(Polygon::new(outline, s.colour.mix(0.15))))?;
            }
            let pts: Vec<(f64, f64)> = s.points.iter().map(|p| (p.0, clamp(p.1))).collect();
            let colour = s.colour;
            let style = colour.stroke_width(2);
            let dashed = s.dashed;
            let legend = move |(x, y): (i32, i32)| {
                let [a, b] = legend_sample(colour, dashed);
                EmptyElement::at((x, y)) + a + b
            };
            if s.dashed {
                chart
                    .draw_series(DashedLineSeries::new(pts.clone(), 8, 5, style))?
                    .label(&s.name)
                    .legend(legend);
            } else {
                chart
                    .draw_series(LineSeries::new(pts.clone(), style))?
                    .label(&s.name)
                    .legend(legend);
            }
            let fill = colour.filled();
            let at = |p: &(f64, f64)| EmptyElement::at(*p);
            match s.marker {
                Some(Marker::Circle) => {
                    chart.draw_series(pts.iter().map(|p| Circle::new(*p, 3, fill)))?;
                }
                Some(Marker::Square) => {
                    let square = |p| at(p) + Rectangle::new([(-3, -3), (3, 3)], fill);
                    chart.draw_series(pts.iter().map(square))?;
                }
                Some(Marker::Triangle) => {
                    chart.draw_series(pts.iter().map(|p| TriangleMarker::new(*p, 4, fill)))?;
                }
                Some(Marker::Diamond) => {
                    let corners = vec![(0, -4), (4, 0), (0, 4), (-4, 0)];
                    let diamond = |p| at(p) + Polygon::new(corners.clone(), fill);
                    chart.draw_series(pts.iter().map(diamond))?;
                }
                Some(Marker::Cross) => {
                    let cross = |p: &(f64, f64)| Cross::new(*p, 4, colour.stroke_width(2));
                    chart.draw_series(pts.iter().map(cross))?;
                }
                None => {}
            }
        }
        chart
            .configure_series_labels()
            .label_font(text(15))
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(160, 160, 160))
            .position(self.legend.clone())
            .draw()?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axis_numbers_read_well() {
        assert_eq!(fmt_num(10.0), "10");
        assert_eq!(fmt_num(0.25), "0.25");
        assert_eq!(fmt_num(0.0), "0");
        assert_eq!(fmt_num(1e-5), "1e-5");
        assert_eq!(fmt_num(2.5e6), "2e6");
    }
}
