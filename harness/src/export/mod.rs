//! `pathbench export`: a run folder in OMPL's benchmark formats, so Planner Arena and OMPL's own
//! tools read pathbench's records. One experiment per scenario; in it, one planner per record
//! name and one run per `runs.csv` row (every query, and every seed of a randomised planner).
//!
//! - [`ompl_log`]: OMPL's benchmark log, the text `ompl_benchmark_statistics` converts. OMPL
//!   writes one experiment per log file and the converter reads one experiment per file, so a
//!   run of several scenarios becomes one log per scenario ([`ompl_log::files`]);
//! - [`arena`]: the SQLite database in the schema `ompl_benchmark_statistics` produces (tables
//!   `experiments`, `plannerConfigs`, `runs`, `progress`, `enums`), written directly.
//!
//! Both are built from one [`Benchmark`] model, so the database converted from the log and the
//! one written directly hold the same runs and values.

pub mod arena;
mod model;
pub mod ompl_log;

pub use model::{Benchmark, Experiment, PlannerRuns, RUN_PROPERTIES, STATUS_ENUM, Value};

use std::path::{Path, PathBuf};

use crate::Error;

/// What `pathbench export` writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// OMPL's benchmark log (`ompl-log`).
    OmplLog,
    /// Planner Arena's SQLite database (`planner-arena`).
    PlannerArena,
}

impl Format {
    /// The format a command-line word names (`ompl-log`, `planner-arena`).
    pub fn parse(word: &str) -> Result<Format, Error> {
        match word {
            "ompl-log" => Ok(Format::OmplLog),
            "planner-arena" => Ok(Format::PlannerArena),
            other => Err(Error::usage(format!(
                "export: unknown format `{other}` (known: ompl-log, planner-arena)"
            ))),
        }
    }
}

/// Exports the run folder `dir` as `format` to `out`, each file written whole under a temporary
/// name and renamed, so a reader never sees half a file; returns the files written (for
/// `ompl-log` with several scenarios, one per scenario beside `out`, see [`ompl_log::files`]).
pub fn export(format: Format, dir: &Path, out: &Path) -> Result<Vec<PathBuf>, Error> {
    // A folder (or a path ending in a separator) would put the per-scenario logs beside it.
    let text = out.as_os_str().to_string_lossy();
    if out.is_dir() || text.ends_with(std::path::MAIN_SEPARATOR) || text.ends_with('/') {
        return Err(Error::input(
            out,
            "--out names a folder; export writes a file (FILE, or FILE-<scenario>.log beside it)"
                .to_string(),
        ));
    }
    let bench = Benchmark::read(dir)?;
    if bench.experiments.is_empty() {
        return Err(Error::input(
            dir.join("runs.csv"),
            "no runs to export".to_string(),
        ));
    }
    match format {
        Format::OmplLog => {
            let files = ompl_log::files(&bench, out);
            for (path, text) in &files {
                crate::output::write_atomic(path, text.as_bytes())
                    .map_err(|e| Error::io(path, "cannot write", e))?;
            }
            Ok(files.into_iter().map(|(p, _)| p).collect())
        }
        Format::PlannerArena => arena::write(&bench, out).map(|()| vec![out.to_path_buf()]),
    }
}
