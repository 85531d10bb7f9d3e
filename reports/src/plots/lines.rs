//! A line panel: one line per series against the number of obstacles, optionally with a shaded
//! band (IQR, Wilson interval) and a linear or logarithmic y axis. Every line chart of the report
//! is one or two such panels. Each marker carries its n as hover text in the SVG and is hollow
//! when n < 10; the legend stands beside the plot, so it never covers a line.

use plotters::coord::Shift;
use plotters::coord::ranged1d::Ranged;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

use planners::catalogue::Marker;

use super::hover;
use super::markers::{self, Entry, FEW, FEW_NOTE, marker};
use super::render::{DrawResult, text};
use super::ticks::{self, AxisFormat, Ticked};

/// One line of a panel.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend text.
    pub name: String,
    /// Line colour.
    pub colour: RGBColor,
    /// `(x, y)` points, sorted by x.
    pub points: Vec<(f64, f64)>,
    /// The number of runs each point rests on, parallel to `points`; empty when unknown (then
    /// the points get no hover text and filled markers).
    pub samples: Vec<u64>,
    /// The statistic plotted, for the hover text ("median total time").
    pub what: String,
    /// The unit of y after a value in the hover text (" ms", or empty).
    pub unit: String,
    /// `(x, lo, hi)` of a shaded band, sorted by x; empty for none.
    pub band: Vec<(f64, f64, f64)>,
    /// Drawn dashed (a second statistic of the same planner).
    pub dashed: bool,
    /// The marker of its points (the planner's, from the catalogue); `None` for a plain line.
    pub marker: Option<Marker>,
    /// How the hover text names a point's x: `{}` stands for the value (`"{} obstacles"`,
    /// `"bucket {}"`, `"tau {}"`).
    pub x_text: String,
    /// Markers (and their hover text) on every `marker_every`-th point and the last; 1 (or 0)
    /// marks every point, more keeps a dense curve readable.
    pub marker_every: usize,
}

impl Series {
    /// The hover text of point `k`: the series, x, the statistic with its value, and n;
    /// `None` when the n of the point is unknown.
    pub fn hover(&self, k: usize) -> Option<String> {
        let n = self.samples.get(k)?;
        let (x, y) = self.points.get(k)?;
        Some(format!(
            "{}, {}: {} {}{}, n = {n}",
            self.name,
            self.x_text.replace("{}", &fmt_num(*x)),
            self.what,
            fmt_sig(*y),
            self.unit
        ))
    }

    /// Point `k` rests on fewer than [`FEW`] runs.
    pub fn few(&self, k: usize) -> bool {
        self.samples.get(k).is_some_and(|n| *n < FEW)
    }

    /// Point `k` gets a marker: every [`Series::marker_every`]-th point and the last.
    pub fn marked(&self, k: usize) -> bool {
        k.is_multiple_of(self.marker_every.max(1)) || k + 1 == self.points.len()
    }
}

/// A titled panel of [`Series`], with its legend beside the plot.
#[derive(Debug, Clone)]
pub struct Panel {
    /// Caption above the panel.
    pub title: String,
    /// X axis label.
    pub x_label: String,
    /// Y axis label.
    pub y_label: String,
    /// The x axis counts (obstacles): integer ticks only.
    pub count_x: bool,
    /// Logarithmic y axis over whole decades (non-positive values are clamped to its bottom).
    pub log_y: bool,
    /// Fixed y range; `None` fits the data.
    pub y_range: Option<(f64, f64)>,
    /// Points equal to a point of an earlier series are drawn [`DODGE_PX`] pixels apart (so
    /// identical lines stay visible); the hover text keeps the true value.
    pub dodge: bool,
    /// The lines.
    pub series: Vec<Series>,
}

/// How far apart, in pixels, [`Panel::dodge`] draws coinciding points.
pub const DODGE_PX: f64 = 4.0;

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

/// A value with three significant digits (hover text): `0.213`, `21.3`, `1234`.
pub fn fmt_sig(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let digits = (2 - v.abs().log10().floor() as i32).clamp(0, 9) as usize;
    format!("{v:.digits$}")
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

/// The rank of each point among equal points of earlier series (0 when no earlier series has
/// it), per series and point.
fn coincidence(series: &[Series]) -> Vec<Vec<usize>> {
    let same = |a: (f64, f64), b: (f64, f64)| {
        (a.0 - b.0).abs() < 1e-9 && (a.1 - b.1).abs() <= 1e-9 * a.1.abs().max(1.0)
    };
    series
        .iter()
        .enumerate()
        .map(|(k, s)| {
            let earlier = &series[..k];
            let ranks = s.points.iter().map(|p| {
                let hits = earlier.iter().flat_map(|e| e.points.iter());
                hits.filter(|q| same(*p, **q)).count()
            });
            ranks.collect()
        })
        .collect()
}

/// The pixel offset of rank `r`: 0, +1, -1, +2, -2, ... times [`DODGE_PX`] (up first).
fn dodge_px(r: usize) -> f64 {
    let step = r.div_ceil(2) as f64 * DODGE_PX;
    if r % 2 == 1 { step } else { -step }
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

    /// The y range drawn: [`Panel::y_range`], or one that fits the data (whole decades on a
    /// log axis).
    pub fn y_fit(&self) -> (f64, f64) {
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
            (true, true) => ticks::log_range(lo, hi),
            (true, false) if hi - lo < 1e-9 => (lo - 0.5, hi + 0.5),
            (true, false) => (lo - 0.05 * (hi - lo), hi + 0.08 * (hi - lo)),
        }
    }

    /// The labelled x ticks: integers on a count axis.
    pub fn x_ticks(&self) -> Vec<f64> {
        let (x0, x1) = self.x_range();
        if self.count_x {
            ticks::integer_ticks(x0, x1, 10)
        } else {
            ticks::round_ticks(x0, x1, 10)
        }
    }

    /// The legend: one entry per series with points, then the notes that apply.
    fn legend(&self) -> Vec<Entry> {
        let mut out: Vec<Entry> = self
            .series
            .iter()
            .filter(|s| !s.points.is_empty())
            .map(|s| Entry {
                name: s.name.clone(),
                colour: Some(s.colour),
                dashed: s.dashed,
                marker: s.marker,
                hollow: false,
            })
            .collect();
        let few = |s: &Series| s.marker.is_some() && (0..s.points.len()).any(|k| s.few(k));
        if self.series.iter().any(few) {
            out.push(Entry {
                name: FEW_NOTE.into(),
                colour: Some(RGBColor(110, 110, 110)),
                dashed: false,
                marker: Some(Marker::Circle),
                hollow: true,
            });
        }
        let dodged = coincidence(&self.series).iter().flatten().any(|r| *r > 0);
        if self.dodge && dodged {
            out.push(Entry {
                name: format!("equal values drawn {DODGE_PX} px apart"),
                colour: None,
                dashed: false,
                marker: None,
                hollow: false,
            });
        }
        out
    }

    /// Draws the panel on `area`; with `hover`, each marker is bracketed by the placeholders of
    /// [`super::hover`] (for SVG output only).
    pub fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>, hover: bool) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let body = area.titled(&self.title, text(22))?;
        let legend = self.legend();
        let (w, _) = body.dim_in_pixel();
        let (plot, side) = body.split_horizontally(w - markers::width(&body, &legend));
        markers::draw(&side, &legend, 24)?;
        let (x0, x1) = self.x_range();
        let x = ticks::linear(x0..x1, self.x_ticks());
        let (y0, y1) = self.y_fit();
        if self.log_y {
            self.draw_with(&plot, x, ticks::log(y0..y1), y0, hover)
        } else {
            let y = ticks::linear(y0..y1, ticks::round_ticks(y0, y1, 8));
            self.draw_with(&plot, x, y, f64::NEG_INFINITY, hover)
        }
    }

    fn draw_with<DB, Y>(
        &self,
        area: &DrawingArea<DB, Shift>,
        x: Ticked<RangedCoordf64>,
        y: Ticked<Y>,
        floor: f64,
        hover: bool,
    ) -> DrawResult
    where
        DB: DrawingBackend,
        DB::ErrorType: 'static,
        Y: Ranged<ValueType = f64>,
    {
        let x_format = AxisFormat::of(x.ticks());
        let y_format = AxisFormat::of(y.ticks());
        let (y0, y1) = (y.range().start, y.range().end);
        let mut chart = ChartBuilder::on(area)
            .margin(12)
            .x_label_area_size(48)
            .y_label_area_size(78)
            .build_cartesian_2d(x, y)?;
        chart
            .configure_mesh()
            .x_desc(&self.x_label)
            .y_desc(&self.y_label)
            .x_label_formatter(&|v| x_format.label(*v))
            .y_label_formatter(&|v| y_format.label(*v))
            .label_style(text(15))
            .axis_desc_style(text(17))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()?;
        let height = chart.plotting_area().dim_in_pixel().1.max(1) as f64;
        let per_px = if self.log_y {
            (y1 / y0).log10() / height
        } else {
            (y1 - y0) / height
        };
        let log_y = self.log_y;
        let shift = move |v: f64, px: f64| {
            if log_y {
                v * 10f64.powf(px * per_px)
            } else {
                v + px * per_px
            }
        };
        let ranks = coincidence(&self.series);
        let clamp = move |v: f64| v.max(floor);
        for (s, ranks) in self.series.iter().zip(&ranks) {
            if s.band.len() >= 2 {
                let upper = s.band.iter().map(|b| (b.0, clamp(b.2)));
                let lower = s.band.iter().rev().map(|b| (b.0, clamp(b.1)));
                let outline: Vec<(f64, f64)> = upper.chain(lower).collect();
                chart.draw_series(std::iter::once(Polygon::new(outline, s.colour.mix(0.15))))?;
            }
            let moved = |(k, p): (usize, &(f64, f64))| {
                let px = if self.dodge { dodge_px(ranks[k]) } else { 0.0 };
                (p.0, shift(clamp(p.1), px))
            };
            let pts: Vec<(f64, f64)> = s.points.iter().enumerate().map(moved).collect();
            let style = s.colour.stroke_width(2);
            if s.dashed {
                chart.draw_series(DashedLineSeries::new(pts.clone(), 8, 5, style))?;
            } else {
                chart.draw_series(LineSeries::new(pts.clone(), style))?;
            }
            let Some(shape) = s.marker else {
                continue;
            };
            for (k, p) in pts.iter().enumerate().filter(|(k, _)| s.marked(*k)) {
                let title = s.hover(k).filter(|_| hover);
                let area = chart.plotting_area();
                if let Some(t) = &title {
                    hover::open(area, *p, t)?;
                }
                marker(area, *p, shape, s.colour, s.few(k))?;
                if title.is_some() {
                    hover::close(area, *p)?;
                }
            }
        }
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
