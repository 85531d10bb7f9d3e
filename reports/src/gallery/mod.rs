//! The gallery (the paper's Fig. 13 and Fig. 15): each map with its height map as shading
//! (higher is darker and warmer), the obstacle outlines, start and goal, and every planner's path
//! in its own colour, with a legend giving each length and status. One chart per map and query:
//! `plots/gallery/<scenario>-q<query>.svg` and `.png`.
//!
//! Decisions: the caller computes the height field (this crate does not depend on the planners);
//! without one, obstacles are filled flat grey and the legend says no height map was available.
//! Overlapping paths stay visible: the first drawn is the widest and each later one narrower
//! ([`path_width`]), each is shifted a pixel or two from the next ([`path_offset_px`]), and the
//! exact optimum (`visgraph`) is drawn dashed. The axes are in world units, ticked at round
//! values of the world's own coordinates. Each planner has its chart colour
//! ([`GalleryItem::planners`]). Characters of a
//! scenario id outside `[A-Za-z0-9_-]` are escaped as `%XX` in the file name
//! ([`scenarios::files::file_stem`]), so every map and query has a file of its own.

pub mod shading;

use std::path::{Path, PathBuf};

use plotters::coord::Shift;
use plotters::prelude::*;
use scenarios::{Point, Scenario};

use crate::error::ReportError;
use crate::plots::lines::legend_sample;
use crate::plots::render::{Chart, DrawResult, planner_colour, render, text};
use crate::plots::ticks::{self, AxisFormat};
use crate::record::Status;

/// One map and query of the gallery.
#[derive(Debug, Clone)]
pub struct GalleryItem {
    /// The scenario (world and queries).
    pub scenario: Scenario,
    /// Which query of the scenario the paths answer.
    pub query: usize,
    /// The height field `(cols, rows, heights)`, row-major `j * cols + i`, row `j` up, on the
    /// scenario's grid; `None` when not available.
    pub heights: Option<(usize, usize, Vec<u32>)>,
    /// Every planner's `(planner, status, length, path)`; the path may be empty.
    pub paths: Vec<(String, Status, Option<f64>, Vec<Point>)>,
    /// The sweep's planners, sorted as the charts list them ([`crate::plots::planner_names`]):
    /// a planner outside the catalogue takes its chart colour from its position here; empty
    /// means the order of `paths`.
    pub planners: Vec<String>,
}

/// The stroke width in pixels of the `k`-th of `n` paths drawn: the first the widest, each
/// later one a pixel narrower, down to 2, so a path drawn over an equal one leaves its edges
/// showing.
pub fn path_width(k: usize, n: usize) -> u32 {
    2 + n.saturating_sub(k + 1).min(5) as u32
}

/// How far, in pixels right and up, the `k`-th of `n` paths is shifted: 1.5 px per step,
/// centred on 0, so equal paths run side by side.
pub fn path_offset_px(k: usize, n: usize) -> f64 {
    1.5 * (k as f64 - n.saturating_sub(1) as f64 / 2.0)
}

const MAP_PX: u32 = 820;
const LEGEND_PX: u32 = 430;

/// The file stem of `item` under `out_dir`: `plots/gallery/<id stem>-q<query>`, the id mapped by
/// [`scenarios::files::file_stem`] so two scenarios never share a file.
pub fn stem(item: &GalleryItem, out_dir: &Path) -> PathBuf {
    let id = scenarios::files::file_stem(&item.scenario.id);
    out_dir
        .join("plots")
        .join("gallery")
        .join(format!("{id}-q{}", item.query))
}

/// Draws every item into `out_dir/plots/gallery/`; returns the files written.
pub fn draw_gallery(items: &[GalleryItem], out_dir: &Path) -> Result<Vec<PathBuf>, ReportError> {
    let mut files = Vec::new();
    for item in items {
        files.extend(render(item, &stem(item, out_dir))?);
    }
    Ok(files)
}

impl Chart for GalleryItem {
    fn size(&self) -> (u32, u32) {
        (MAP_PX + LEGEND_PX, MAP_PX)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let (map, legend) = root.split_horizontally(MAP_PX);
        self.draw_map(&map)?;
        self.draw_legend(&legend)
    }
}

impl GalleryItem {
    fn colour(&self, k: usize) -> RGBColor {
        let name = &self.paths[k].0;
        let index = self.planners.iter().position(|p| p == name).unwrap_or(k);
        planner_colour(name, index)
    }

    fn draw_map<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let world = &self.scenario.world;
        let (w, h) = (world.width(), world.height());
        let (units, (ox, oy)) = map_frame(&self.scenario.metadata);
        // Keep the aspect ratio: shrink the longer side's margin.
        // Plot area = map area - margins - label areas (45 and 55 px) - caption (about 35 px).
        let side = (MAP_PX - 135) as f64;
        let (pw, ph) = if w >= h {
            (side, side * h / w)
        } else {
            (side * w / h, side)
        };
        let mut chart = ChartBuilder::on(area)
            .caption(
                format!("{} (query {})", self.scenario.id, self.query),
                text(20),
            )
            .margin_left(10)
            .margin_top(10)
            .margin_right((MAP_PX as f64 - 65.0 - pw).max(10.0) as u32)
            .margin_bottom((MAP_PX as f64 - 90.0 - ph).max(10.0) as u32)
            .x_label_area_size(45)
            .y_label_area_size(55)
            .build_cartesian_2d(
                ticks::linear(0.0..w, frame_ticks(ox, w)),
                ticks::linear(0.0..h, frame_ticks(oy, h)),
            )?;
        // Tick labels in the map's own frame (world point + offset), on round values there.
        let x_format = AxisFormat::of(&ticks::round_ticks(ox, ox + w, 8));
        let y_format = AxisFormat::of(&ticks::round_ticks(oy, oy + h, 8));
        let unit = units.unwrap_or("world units");
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(format!("x ({unit})"))
            .y_desc(format!("y ({unit})"))
            .axis_desc_style(text(14))
            .x_label_formatter(&|v| x_format.label(round_label(*v + ox)))
            .y_label_formatter(&|v| y_format.label(round_label(*v + oy)))
            .label_style(text(13))
            .draw()?;
        if let Some((cols, rows, heights)) = &self.heights {
            let runs = shading::runs(*cols, *rows, heights, world.cell_size());
            chart.draw_series(runs.iter().map(|r| {
                Rectangle::new(
                    [(r.x0, r.y0), (r.x1, r.y1)],
                    shading::shade(r.level).filled(),
                )
            }))?;
        }
        let outline = RGBColor(60, 60, 60);
        for o in world.obstacles() {
            if self.heights.is_none() {
                let pts: Vec<(f64, f64)> = o.outer().iter().map(|p| (p.x, p.y)).collect();
                chart.draw_series([Polygon::new(pts, RGBColor(200, 200, 200).filled())])?;
            }
            for ring in o.rings() {
                let mut pts: Vec<(f64, f64)> = ring.iter().map(|p| (p.x, p.y)).collect();
                pts.extend(pts.first().copied());
                chart.draw_series([PathElement::new(pts, outline.stroke_width(1))])?;
            }
        }
        let units_per_px = w / pw;
        let n = self.paths.len();
        for (k, (planner, _, _, path)) in self.paths.iter().enumerate() {
            let d = path_offset_px(k, n) * units_per_px;
            let pts: Vec<(f64, f64)> = path.iter().map(|p| (p.x + d, p.y + d)).collect();
            let style = self.colour(k).stroke_width(path_width(k, n));
            if planners::catalogue::entry_of(planner).is_some_and(|e| e.dashed) {
                chart.draw_series(DashedLineSeries::new(pts, 9, 6, style))?;
            } else {
                chart.draw_series(LineSeries::new(pts, style))?;
            }
        }
        if let Some(q) = self.scenario.queries.get(self.query) {
            let (s, g) = ((q.start.x, q.start.y), (q.goal.x, q.goal.y));
            chart.draw_series([Circle::new(s, 7, START.filled())])?;
            chart.draw_series([Cross::new(g, 8, GOAL.stroke_width(3))])?;
        }
        Ok(())
    }

    fn draw_legend<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let world = &self.scenario.world;
        let mut y = 40;
        let line = |s: String, y: &mut i32, size: u32| -> DrawResult {
            area.draw(&Text::new(s, (10, *y), text(size)))?;
            *y += size as i32 + 8;
            Ok(())
        };
        line(format!("family: {}", self.scenario.family), &mut y, 16)?;
        let n = world.obstacles().len();
        line(
            format!(
                "{n} obstacles, {} x {} world units (cell {})",
                round_label(world.width()),
                round_label(world.height()),
                round_label(world.cell_size())
            ),
            &mut y,
            16,
        )?;
        y += 10;
        line("paths (planner: status, length)".into(), &mut y, 16)?;
        for (k, (planner, status, length, _)) in self.paths.iter().enumerate() {
            let len = length.map_or("no length".to_string(), |l| format!("{l:.2}"));
            let c = self.colour(k);
            let dashed = planners::catalogue::entry_of(planner).is_some_and(|e| e.dashed);
            let [a, b] = legend_sample(c, dashed);
            area.draw(&(EmptyElement::at((14, y + 8)) + a + b))?;
            area.draw(&Text::new(
                format!("{planner}: {}, {len}", status.name()),
                (50, y),
                text(15),
            ))?;
            y += 24;
        }
        line(
            "drawn widest first, each shifted 1.5 px,".into(),
            &mut y,
            13,
        )?;
        line("so overlapping paths stay visible".into(), &mut y, 13)?;
        y += 10;
        area.draw(&Circle::new((22, y + 8), 7, START.filled()))?;
        area.draw(&Text::new("start", (50, y), text(15)))?;
        y += 24;
        area.draw(&Cross::new((22, y + 8), 8, GOAL.stroke_width(3)))?;
        area.draw(&Text::new("goal", (50, y), text(15)))?;
        y += 40;
        self.draw_height_key(area, y)
    }

    fn draw_height_key<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        y: i32,
    ) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let Some((_, _, heights)) = &self.heights else {
            area.draw(&Text::new("no height map available:", (10, y), text(15)))?;
            area.draw(&Text::new("drawn without shading,", (10, y + 20), text(15)))?;
            area.draw(&Text::new("obstacles filled grey", (10, y + 40), text(15)))?;
            return Ok(());
        };
        let max = heights.iter().copied().max().unwrap_or(0);
        area.draw(&Text::new(
            "height map: higher is darker and warmer",
            (10, y),
            text(15),
        ))?;
        let y = y + 24;
        for l in 1..=shading::LEVELS {
            let x = 10 + (l as i32 - 1) * 26;
            area.draw(&Rectangle::new(
                [(x, y), (x + 26, y + 20)],
                shading::shade(l).filled(),
            ))?;
        }
        area.draw(&Text::new("low", (10, y + 26), text(14)))?;
        let hi = format!("high ({max})");
        area.draw(&Text::new(
            hi,
            (10 + 26 * shading::LEVELS as i32 - 80, y + 26),
            text(14),
        ))?;
        area.draw(&Text::new(
            "white: free cells (height 0)",
            (10, y + 50),
            text(14),
        ))?;
        Ok(())
    }
}

const START: RGBColor = RGBColor(0, 150, 0);
const GOAL: RGBColor = RGBColor(190, 0, 190);

/// The units and the offset to the map's own frame an imported scenario's metadata records
/// (`units`, `offset`); none and `(0, 0)` for other scenarios.
fn map_frame(meta: &scenarios::Metadata) -> (Option<&str>, (f64, f64)) {
    let units = meta.get("units").and_then(|u| u.as_str());
    let at = |k: usize| {
        meta.get("offset")
            .and_then(|o| o.get(k))
            .and_then(|v| v.as_f64())
            .unwrap_or(0.0)
    };
    (units, (at(0), at(1)))
}

/// Round ticks over the map frame's `offset..offset + size`, as world coordinates.
fn frame_ticks(offset: f64, size: f64) -> Vec<f64> {
    ticks::round_ticks(offset, offset + size, 8)
        .into_iter()
        .map(|t| t - offset)
        .collect()
}

/// An axis value rounded to 4 significant decimals, so an offset does not print as
/// `25.900000000000002`.
fn round_label(v: f64) -> f64 {
    (v * 1e4).round() / 1e4
}
