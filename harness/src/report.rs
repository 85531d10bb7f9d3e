//! Drawing a run folder's reports: `summary.csv`, the plots, the gallery (with the height map
//! shaded, computed here because the reports crate does not know the planners) and
//! `index.html`. Used at the end of a sweep and by `pathbench report DIR`, from the files in the
//! folder alone.

use std::collections::BTreeMap;
use std::path::Path;

use planners::height_map::HeightMap;
use reports::gallery::{GalleryItem, draw_gallery};
use reports::{RunRecord, read_runs};

use crate::output::scenario_path;

/// Re-creates summary, plots, gallery and page in `dir` from `runs.csv`, `manifest.json`,
/// `paths.jsonl` and `scenarios/` (the last three optional).
pub fn draw_dir(dir: &Path) -> Result<(), String> {
    let records = read_runs(&dir.join("runs.csv")).map_err(|e| e.to_string())?;
    if records.is_empty() {
        return Err(format!(
            "{}: runs.csv holds no records",
            dir.join("runs.csv").display()
        ));
    }
    let manifest =
        std::fs::read_to_string(dir.join("manifest.json")).unwrap_or_else(|_| "{}".into());
    let per_count = serde_json::from_str::<serde_json::Value>(&manifest)
        .ok()
        .and_then(|m| m["config"]["gallery_per_count"].as_u64())
        .unwrap_or(1) as usize;
    let summary = reports::summary::summarise(&records);
    reports::summary::write_summary(&summary, &dir.join("summary.csv"))
        .map_err(|e| format!("{}: {e}", dir.join("summary.csv").display()))?;
    let mut plots = reports::plots::draw_all(&records, dir).map_err(|e| e.to_string())?;
    let items = gallery_items(dir, &records, per_count)?;
    plots.extend(draw_gallery(&items, dir).map_err(|e| e.to_string())?);
    reports::html::write_index(dir, &manifest, &summary, &plots)
        .map_err(|e| format!("{}: {e}", dir.join("index.html").display()))
}

/// The gallery's maps: the first `per_count` scenarios of each (family, obstacle count), query 0,
/// with every planner's path from `paths.jsonl`.
fn gallery_items(
    dir: &Path,
    records: &[RunRecord],
    per_count: usize,
) -> Result<Vec<GalleryItem>, String> {
    let paths_file = dir.join("paths.jsonl");
    if per_count == 0 || !paths_file.exists() {
        return Ok(Vec::new());
    }
    let mut chosen: BTreeMap<(String, usize), Vec<String>> = BTreeMap::new();
    for r in records.iter().filter(|r| r.query == 0) {
        let ids = chosen.entry((r.family.clone(), r.obstacles)).or_default();
        if !ids.contains(&r.scenario) && ids.len() < per_count {
            ids.push(r.scenario.clone());
        }
    }
    let lines = reports::paths::read_paths(&paths_file).map_err(|e| e.to_string())?;
    let mut items = Vec::new();
    for id in chosen.values().flatten() {
        let file = scenario_path(dir, id);
        let Ok(scenario) = scenarios::json::read_scenario(&file) else {
            continue;
        };
        let grid = scenarios::rasterise(&scenario.world);
        let hm = HeightMap::build(&grid);
        let heights = (0..grid.rows())
            .flat_map(|j| (0..grid.cols()).map(move |i| (i, j)))
            .map(|(i, j)| hm.height(i, j))
            .collect();
        let paths = lines
            .iter()
            .filter(|l| &l.scenario == id && l.query == 0)
            .map(|l| (l.planner.clone(), l.status, l.length, l.path.clone()))
            .collect();
        items.push(GalleryItem {
            scenario,
            query: 0,
            heights: Some((grid.cols(), grid.rows(), heights)),
            paths,
        });
    }
    Ok(items)
}
