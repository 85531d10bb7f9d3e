//! Drawing a run folder's reports (`summary.csv`, plots, gallery, `index.html`) from its files,
//! with each gallery map shaded by the height-map planner's model, which the reports crate does
//! not know. Used at the end of a sweep and by `pathbench report DIR`.

use std::path::Path;

use planners::heightmap::HeightMap;
use scenarios::Scenario;

use crate::Error;

/// Re-creates summary, plots, gallery and page in `dir` from `runs.csv`, `manifest.json`,
/// `paths.jsonl` and `scenarios/` (the last three optional). A `manifest.json` that does not
/// parse is an error naming the file and line.
pub fn draw_dir(dir: &Path) -> Result<(), Error> {
    if reports::run_folder::manifest_file(dir).exists() {
        crate::manifest::Manifest::read(dir)?;
    }
    Ok(reports::report_dir_with(dir, &heights)?)
}

/// The three-dimensional-like map of a scenario: `(cols, rows, heights row-major)`.
pub fn heights(scenario: &Scenario) -> Option<(usize, usize, Vec<u32>)> {
    let grid = scenarios::rasterise(&scenario.world);
    let hm = HeightMap::build(&grid);
    let (cols, rows) = (grid.cols(), grid.rows());
    let field = (0..rows)
        .flat_map(|j| (0..cols).map(move |i| (i, j)))
        .map(|(i, j)| hm.height(i, j))
        .collect();
    Some((cols, rows, field))
}
