//! [`report_dir`]: re-creates `summary.csv`, `plots/` and `index.html` of a sweep folder from
//! its files alone (`pathbench report DIR`).
//!
//! Decisions: the gallery is drawn when both `paths.jsonl` and `scenarios/` are present; no
//! height map is stored in a sweep folder, so [`report_dir`] draws it without shading (the legend
//! says so) and [`report_dir_with`] takes the height field from its caller.
//! With at most [`GALLERY_ALL`] map-query pairs every one is drawn (the `typical` preset),
//! ordered by family and obstacle count; otherwise one pair per family and obstacle count (the
//! hardest: the longest optimum), the worst-ratio pairs and some failed ones
//! ([`select_gallery`]).
//! Within a map the height-map planners' paths come first (drawn on top of the legend list).

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

use crate::error::ReportError;
use crate::gallery::{GalleryItem, draw_gallery};
use crate::paths::{PathLine, for_each_head};
use crate::record::{RunRecord, read_runs};
use crate::run_folder::{Manifest, manifest_file, scenario_file};
use crate::{failures, html, maps, paired, plots, summary};
use scenarios::Scenario;

/// Up to this many map-query pairs, the gallery shows all of them.
pub const GALLERY_ALL: usize = 24;
/// Above [`GALLERY_ALL`], this many pairs with the worst length ratios join the gallery.
pub const GALLERY_WORST: usize = 4;
/// Above [`GALLERY_ALL`], this many pairs that some planner failed join the gallery.
pub const GALLERY_FAILED: usize = 4;

/// The height field drawn under a gallery map: `(cols, rows, heights row-major)`, or `None`.
pub type Shading<'a> = &'a dyn Fn(&Scenario) -> Option<(usize, usize, Vec<u32>)>;

/// Reads `dir/runs.csv` (and `dir/manifest.json`, `dir/paths.jsonl`, `dir/scenarios/*.json` if
/// present) and writes `dir/summary.csv`, `dir/plots/` and `dir/index.html`; gallery maps are
/// drawn without height shading.
pub fn report_dir(dir: &Path) -> Result<(), ReportError> {
    report_dir_with(dir, &|_| None)
}

/// [`report_dir`], with `shade` giving each gallery map's height field (the harness passes the
/// height-map planner's model, which this crate does not know).
pub fn report_dir_with(dir: &Path, shade: Shading<'_>) -> Result<(), ReportError> {
    let records = read_runs(&dir.join("runs.csv"))?;
    let manifest = if manifest_file(dir).exists() {
        Some(<Manifest>::read(dir)?)
    } else {
        None
    };
    let rows = summary::summarise(&records);
    let summary_path = dir.join("summary.csv");
    summary::write_summary(&rows, &summary_path)
        .map_err(|e| ReportError::io(&summary_path, "cannot write", e))?;
    let mut files = plots::draw_all(&records, dir)?;
    let paths_file = dir.join("paths.jsonl");
    if paths_file.exists() && dir.join("scenarios").is_dir() {
        let items = gallery_items(dir, &records, &paths_file, shade)?;
        files.extend(draw_gallery(&items, dir)?);
    }
    let mut order = plots::planner_names(&records);
    order.sort_by_key(|p| (planners::catalogue::order(p), p.clone()));
    let compared = html::Compared {
        headlines: paired::headlines(&records, &order),
        paired: paired::paired(&records, &order),
    };
    let paired_path = dir.join("paired.csv");
    paired::write_paired(&compared.paired, &paired_path)
        .map_err(|e| ReportError::io(&paired_path, "cannot write", e))?;
    let reasons_path = dir.join("reasons.csv");
    failures::write_reasons(&failures::reason_counts(&records), &reasons_path)
        .map_err(|e| ReportError::io(&reasons_path, "cannot write", e))?;
    let anytime = crate::progress::read_progress(dir)?;
    if let Some(panel) = plots::progress::progress_panel(&records, &anytime, &order) {
        files.extend(plots::render(
            &plots::Single(panel),
            &dir.join("plots/progress"),
        )?);
    }
    let anytime_rows = crate::progress::anytime_rows(&records, &anytime, &order);
    // The anytime table stands just after the charts, before the failure table.
    let failure_html =
        crate::progress::anytime_section(&anytime_rows) + &failures::failure_section(&records, dir);
    let map_html = maps::map_section(&maps::bucket_rows(&records));
    let index = dir.join("index.html");
    html::write_index(
        dir,
        manifest.as_ref(),
        &rows,
        &compared,
        &map_html,
        &failure_html,
        &files,
    )
    .map_err(|e| ReportError::io(&index, "cannot write", e))
}

/// A map-query pair: scenario id and query index.
type PairKey = (String, usize);
/// A family and obstacle count.
type Stratum = (String, usize);

/// What the gallery knows of one drawn map-query pair.
#[derive(Debug, Clone, Default)]
struct PairFacts {
    family: String,
    obstacles: usize,
    optimal: f64,
    worst_ratio: f64,
    failed: bool,
}

/// The gallery's map-query pairs among those with paths (`groups`): all of them when there are
/// at most [`GALLERY_ALL`]; otherwise, per family and obstacle count in numeric order, the
/// pair with the longest optimum (the hardest query of the stratum, which for a MovingAI map is
/// its hardest `.scen` row), then the [`GALLERY_WORST`] pairs with the worst length ratio and
/// the [`GALLERY_FAILED`] first pairs some planner failed, each drawn once.
fn select_gallery(records: &[RunRecord], groups: &BTreeSet<PairKey>) -> Vec<PairKey> {
    let mut facts: BTreeMap<(String, usize), PairFacts> = BTreeMap::new();
    for r in records {
        let f = facts.entry((r.scenario.clone(), r.query)).or_default();
        f.family.clone_from(&r.family);
        f.obstacles = r.obstacles;
        f.optimal = f.optimal.max(r.optimal.unwrap_or(0.0));
        if r.status == crate::record::Status::Ok {
            f.worst_ratio = f.worst_ratio.max(r.ratio.unwrap_or(0.0));
        } else if r.status != crate::record::Status::Unsolvable {
            f.failed = true;
        }
    }
    let drawn: Vec<(&(String, usize), PairFacts)> = groups
        .iter()
        .map(|k| (k, facts.get(k).cloned().unwrap_or_default()))
        .collect();
    let stratum = |f: &PairFacts| (f.family.clone(), f.obstacles);
    let mut ordered = drawn.clone();
    ordered.sort_by(|a, b| stratum(&a.1).cmp(&stratum(&b.1)).then(a.0.cmp(b.0)));
    if ordered.len() <= GALLERY_ALL {
        return ordered.into_iter().map(|(k, _)| k.clone()).collect();
    }
    let mut chosen: Vec<(String, usize)> = Vec::new();
    let mut best: BTreeMap<Stratum, (&PairKey, f64)> = BTreeMap::new();
    for (k, f) in &ordered {
        let e = best.entry(stratum(f)).or_insert((k, f.optimal));
        if f.optimal > e.1 {
            *e = (k, f.optimal);
        }
    }
    chosen.extend(best.into_values().map(|(k, _)| k.clone()));
    let mut worst = ordered.clone();
    worst.sort_by(|a, b| {
        b.1.worst_ratio
            .total_cmp(&a.1.worst_ratio)
            .then(a.0.cmp(b.0))
    });
    let extra = worst
        .iter()
        .filter(|(_, f)| f.worst_ratio > 1.0 + 1e-9)
        .take(GALLERY_WORST);
    let failed = ordered
        .iter()
        .filter(|(_, f)| f.failed)
        .take(GALLERY_FAILED);
    for (k, _) in extra.chain(failed) {
        if !chosen.contains(k) {
            chosen.push((*k).clone());
        }
    }
    chosen
}

/// The gallery's map-query pairs (selected as [`select_gallery`] says), each scenario read from
/// `dir/scenarios/<id stem>.json`. `paths_file` is read twice, a line at a time: once for the
/// pairs that have paths, once for the chosen pairs' paths, so only those are held.
fn gallery_items(
    dir: &Path,
    records: &[RunRecord],
    paths_file: &Path,
    shade: Shading<'_>,
) -> Result<Vec<GalleryItem>, ReportError> {
    // Two passes over the heads: which pairs have paths, then the chosen pairs' whole lines.
    let mut with_paths: BTreeSet<PairKey> = BTreeSet::new();
    for_each_head(
        paths_file,
        |_| false,
        |h, _| {
            with_paths.insert((h.scenario, h.query));
        },
    )?;
    let chosen = select_gallery(records, &with_paths);
    drop(with_paths);
    let wanted: BTreeSet<(&str, usize)> = chosen.iter().map(|(s, q)| (s.as_str(), *q)).collect();
    let mut groups: BTreeMap<PairKey, Vec<PathLine>> = BTreeMap::new();
    for_each_head(
        paths_file,
        |h| wanted.contains(&(h.scenario.as_str(), h.query)),
        |h, line| {
            if let Some(l) = line {
                groups.entry((h.scenario, h.query)).or_default().push(l);
            }
        },
    )?;
    let planners = plots::planner_names(records);
    let mut items = Vec::new();
    for key in chosen {
        let mut group = groups.remove(&key).unwrap_or_default();
        group.sort_by_key(|l| (planners::catalogue::order(&l.planner), l.planner.clone()));
        let file = scenario_file(dir, &key.0).ok_or_else(|| ReportError::Parse {
            file: dir.join("paths.jsonl").display().to_string(),
            line: 0,
            message: format!("scenario id {:?} names no file inside scenarios/", key.0),
        })?;
        let scenario = scenarios::json::read_scenario(&file)?;
        items.push(GalleryItem {
            heights: shade(&scenario),
            scenario,
            query: key.1,
            paths: group
                .into_iter()
                .map(|l| (l.planner, l.status, l.length, l.path))
                .collect(),
            planners: planners.clone(),
        });
    }
    Ok(items)
}
