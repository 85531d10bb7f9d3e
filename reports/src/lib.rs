//! Reports of pathbench runs.
//!
//! - [`record`]: the `runs.csv` record ([`RunRecord`]) and its [`Status`], written by the
//!   harness and read by every report; [`read_runs`] checks the header and names the line and
//!   field of a bad row.
//! - [`stats`]: quantiles (type 7), IQR, mean, the Wilson interval, a least-squares slope.
//! - [`summary`]: `summary.csv`, one row per family x obstacle count x planner
//!   ([`summary_csv`] holds its columns).
//! - [`plots`]: every chart of a sweep, as SVG and PNG, text in an embedded font ([`font`]).
//! - [`gallery`]: each map with its height map, obstacles and every planner's path.
//! - [`html`]: `index.html`, one self-contained page; [`claims`] tests the paper's claims.
//! - [`paired`]: the common-success set, paired planner comparisons (`paired.csv`) and the
//!   performance profile.
//! - [`paths`]: `paths.jsonl` ([`PathLine`]), the returned paths, written by the harness and
//!   read for resume, merge and the gallery.
//! - [`run_folder`]: `manifest.json` ([`Manifest`]) and where a scenario's file lies in a run
//!   folder.
//! - [`console`]: the per-planner table the commands print at the end.
//! - [`maps`]: MovingAI and imported maps grouped by map and `.scen` bucket.
//! - [`failures`]: reasons by kind (`reasons.csv`), their glossary and the failure table.
//! - [`compare`]: baseline comparison, exact for deterministic results, time as ratios to a
//!   calibration measured in the same run.
//! - [`report_dir`]: re-creates summary, plots and page of a sweep folder from its files.

pub mod claims;
pub mod compare;
pub mod console;
pub mod error;
pub mod failures;
pub mod font;
pub mod gallery;
pub mod html;
pub mod maps;
pub mod paired;
pub mod paths;
pub mod plots;
pub mod progress;
pub mod record;
pub mod report;
pub mod run_folder;
pub mod stats;
pub mod summary;
pub mod summary_csv;

pub use error::ReportError;
pub use paths::PathLine;
pub use record::{
    ADDED_COLUMNS, COLUMNS, OptimalStatus, RecordError, RunRecord, Status, read_runs,
};
pub use report::{report_dir, report_dir_with};
pub use run_folder::{Manifest, RecordedConfig};

#[cfg(test)]
mod test_records;
