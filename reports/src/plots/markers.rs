//! Point markers, filled or hollow (a point that rests on fewer than [`FEW`] runs), and the
//! legend that line panels draw beside their plot, never over it.

use plotters::coord::CoordTranslate;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use planners::catalogue::Marker;

use super::render::{DrawResult, text};

/// Points resting on fewer runs than this get a hollow marker.
pub const FEW: u64 = 10;

/// The legend line explaining hollow markers.
pub const FEW_NOTE: &str = "hollow marker: n < 10 runs";

/// Draws on `area` the marker `shape` at `at` in `colour`: filled, or an outline when `hollow`.
pub fn marker<DB, CT>(
    area: &DrawingArea<DB, CT>,
    at: CT::From,
    shape: Marker,
    colour: RGBColor,
    hollow: bool,
) -> DrawResult
where
    DB: DrawingBackend,
    DB::ErrorType: 'static,
    CT: CoordTranslate,
    CT::From: Clone,
{
    let line = colour.stroke_width(2);
    let fill = if hollow {
        WHITE.filled()
    } else {
        colour.filled()
    };
    match shape {
        Marker::Circle => {
            area.draw(&(EmptyElement::at(at.clone()) + Circle::new((0, 0), 5, fill)))?;
            area.draw(&(EmptyElement::at(at) + Circle::new((0, 0), 5, line)))?;
        }
        Marker::Cross if !hollow => {
            let cross = Cross::new((0, 0), 5, colour.stroke_width(3));
            area.draw(&(EmptyElement::at(at) + cross))?;
        }
        _ => {
            let corners = corners(shape);
            let mut closed = corners.clone();
            closed.push(corners[0]);
            area.draw(&(EmptyElement::at(at.clone()) + Polygon::new(corners, fill)))?;
            area.draw(&(EmptyElement::at(at) + PathElement::new(closed, line)))?;
        }
    }
    Ok(())
}

/// The corners of a polygon marker, in pixels around its point (a circle has none: it is drawn
/// as a circle).
fn corners(shape: Marker) -> Vec<(i32, i32)> {
    match shape {
        Marker::Square => vec![(-4, -4), (4, -4), (4, 4), (-4, 4)],
        Marker::Triangle => vec![(0, -6), (6, 4), (-6, 4)],
        Marker::Diamond => vec![(0, -6), (6, 0), (0, 6), (-6, 0)],
        Marker::Cross | Marker::Circle => cross(),
    }
}

/// The outline of an X with arms 7 pixels long and 4 wide.
fn cross() -> Vec<(i32, i32)> {
    let (s, w) = (5.0, 1.5);
    let plus = [
        (-w, -s),
        (w, -s),
        (w, -w),
        (s, -w),
        (s, w),
        (w, w),
        (w, s),
        (-w, s),
        (-w, w),
        (-s, w),
        (-s, -w),
        (-w, -w),
    ];
    let turn = |(x, y): (f64, f64)| {
        let r = std::f64::consts::FRAC_1_SQRT_2;
        (
            ((x - y) * r * 1.4).round() as i32,
            ((x + y) * r * 1.4).round() as i32,
        )
    };
    plus.into_iter().map(turn).collect()
}

/// One legend line: a sample of the line (dashed or not) with its marker, and the name.
#[derive(Debug, Clone)]
pub struct Entry {
    /// The text.
    pub name: String,
    /// Line colour; `None` for a note without a line sample.
    pub colour: Option<RGBColor>,
    /// Dashed line sample.
    pub dashed: bool,
    /// The marker drawn on the sample.
    pub marker: Option<Marker>,
    /// That marker hollow.
    pub hollow: bool,
}

/// The width a legend of `entries` needs on `area`, at most a third of the area.
pub fn width<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, entries: &[Entry]) -> u32 {
    let widest = entries
        .iter()
        .filter_map(|e| area.estimate_text_size(&e.name, &text(14)).ok())
        .map(|(w, _)| w)
        .max()
        .unwrap_or(0);
    (widest + 50).min(area.dim_in_pixel().0 / 3)
}

/// Draws `entries` top down on `area`, starting `top` pixels below its top edge.
pub fn draw<DB>(area: &DrawingArea<DB, Shift>, entries: &[Entry], top: i32) -> DrawResult
where
    DB: DrawingBackend,
    DB::ErrorType: 'static,
{
    let left = 6;
    for (k, e) in entries.iter().enumerate() {
        let y = top + 22 * k as i32;
        if let Some(c) = e.colour {
            let style = c.stroke_width(2);
            if e.dashed {
                area.draw(&PathElement::new(vec![(left, y), (left + 10, y)], style))?;
                area.draw(&PathElement::new(
                    vec![(left + 16, y), (left + 28, y)],
                    style,
                ))?;
            } else {
                area.draw(&PathElement::new(vec![(left, y), (left + 28, y)], style))?;
            }
            if let Some(m) = e.marker {
                marker(area, (left + 14, y), m, c, e.hollow)?;
            }
        }
        let style = text(14).pos(Pos::new(HPos::Left, VPos::Center));
        area.draw(&Text::new(e.name.clone(), (left + 36, y), style))?;
    }
    Ok(())
}
