//! The records a run writes and every report reads: one [`RunRecord`] per (scenario, query,
//! planner), one row of `runs.csv`. The column names and order are the file format.

use serde::{Deserialize, Serialize};

/// The outcome of one planner run, as recorded.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Status {
    /// A path the exact validator accepts.
    Ok,
    /// The planner says no path exists, and the exact planner agrees or was not run.
    NoPath,
    /// The planner gave up; `reason` names why.
    Failed,
    /// The planner returned a path the exact validator rejects; `reason` says where.
    Invalid,
    /// The run exceeded the per-run time limit.
    Timeout,
    /// The planner panicked; the panic message is the `reason`.
    Panic,
    /// The exact planner proves no path exists (every planner's record says so).
    Unsolvable,
}

impl Status {
    /// Every status, in report order.
    pub const ALL: [Status; 7] = [
        Status::Ok,
        Status::NoPath,
        Status::Failed,
        Status::Invalid,
        Status::Timeout,
        Status::Panic,
        Status::Unsolvable,
    ];

    /// The name written in `runs.csv`.
    pub fn name(self) -> &'static str {
        match self {
            Status::Ok => "ok",
            Status::NoPath => "no_path",
            Status::Failed => "failed",
            Status::Invalid => "invalid",
            Status::Timeout => "timeout",
            Status::Panic => "panic",
            Status::Unsolvable => "unsolvable",
        }
    }
}

/// Whether the exact reference gave a row its `optimal`, and if not why.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum OptimalStatus {
    /// The reference's path was valid: `optimal` is its length.
    Ok,
    /// The reference proves no path exists (`optimal` is empty).
    Unsolvable,
    /// The reference (or the validation of its path) exceeded its limit.
    Timeout,
    /// The reference gave up on the query.
    Failed,
    /// The reference returned a path the validator rejects.
    Invalid,
    /// The reference panicked (or its thread ended).
    Panic,
    /// The reference was not run (`--reference-timeout 0`, or the run was interrupted).
    Skipped,
}

impl OptimalStatus {
    /// Every value, in report order.
    pub const ALL: [OptimalStatus; 7] = [
        OptimalStatus::Ok,
        OptimalStatus::Unsolvable,
        OptimalStatus::Timeout,
        OptimalStatus::Failed,
        OptimalStatus::Invalid,
        OptimalStatus::Panic,
        OptimalStatus::Skipped,
    ];

    /// The name written in `runs.csv`.
    pub fn name(self) -> &'static str {
        match self {
            OptimalStatus::Ok => "ok",
            OptimalStatus::Unsolvable => "unsolvable",
            OptimalStatus::Timeout => "timeout",
            OptimalStatus::Failed => "failed",
            OptimalStatus::Invalid => "invalid",
            OptimalStatus::Panic => "panic",
            OptimalStatus::Skipped => "skipped",
        }
    }

    /// True when the reference decided the query (an optimum, or proof of no path).
    pub fn decided(self) -> bool {
        matches!(self, OptimalStatus::Ok | OptimalStatus::Unsolvable)
    }
}

/// One row of `runs.csv`. Optional numbers are empty cells when they do not apply (no path, no
/// exact optimum).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunRecord {
    /// Scenario id (its file is `scenarios/<id stem>.json`, see `scenarios::files::file_stem`).
    pub scenario: String,
    /// Generator family, `file` or `movingai`.
    pub family: String,
    /// Number of obstacles the scenario was generated with (or holds).
    pub obstacles: usize,
    /// Grid cell size.
    pub cell_size: f64,
    /// Generator seed.
    pub seed: u64,
    /// Query index within the scenario.
    pub query: usize,
    /// Planner name.
    pub planner: String,
    /// Outcome.
    pub status: Status,
    /// Why a run failed, was invalid, timed out or panicked; empty otherwise.
    pub reason: String,
    /// Euclidean length of the returned path.
    pub length: Option<f64>,
    /// The exact optimum from `visgraph`.
    pub optimal: Option<f64>,
    /// `length / optimal` (1 when both are 0).
    pub ratio: Option<f64>,
    /// Number of waypoints in the path (0 without a path).
    pub waypoints: usize,
    /// Total absolute turning angle along the path, radians.
    pub turning: Option<f64>,
    /// Smallest distance from the path to an obstacle or the workspace border.
    pub clearance: Option<f64>,
    /// Prepare (environment modelling) time, median over repeats, nanoseconds.
    pub model_ns: u64,
    /// Query time, median over repeats, nanoseconds.
    pub query_ns: u64,
    /// Prepare time, mean over repeats (the paper averaged), nanoseconds.
    pub model_mean_ns: u64,
    /// Query time, mean over repeats, nanoseconds.
    pub query_mean_ns: u64,
    /// Timing repeats after the warm-up.
    pub repeats: u32,
    /// The planner's expansions counter.
    pub expansions: u64,
    /// Segment checks.
    pub segment_checks: u64,
    /// Obstacle regions dealt with (paper Fig. 15).
    pub obstacles_handled: u64,
    /// Corner points evaluated.
    pub corner_points: u64,
    /// Grid cells walked by segment checks.
    pub cells_walked: u64,
    /// Peak heap bytes allocated during one query, above what was live when it began; empty
    /// when the binary does not count allocations (`harness::count_allocations!`).
    pub peak_bytes: Option<u64>,
    /// The optimal octile length a MovingAI `.scen` file gives for this query, if any.
    pub scen_optimal: Option<f64>,
    /// The calibration workload's time measured just before this scenario's runs, on the same
    /// worker, ns (`compare` divides times by it; 0 when not measured).
    pub calibration_ns: u64,
    /// The planner's own measurement of its prepare step (median over repeats, ns), for planners
    /// that report one (external planners); `model_ns` is what the harness measured around it.
    #[serde(default)]
    pub own_model_ns: Option<u64>,
    /// The planner's own measurement of the query (median, ns); `query_ns` minus this is the
    /// harness's round-trip overhead.
    #[serde(default)]
    pub own_query_ns: Option<u64>,
    /// What the exact reference said about the query: `ok` when `optimal` holds its length,
    /// else why it is empty. Empty in files written before the column existed.
    #[serde(default)]
    pub optimal_status: Option<OptimalStatus>,
    /// How deep the returned path goes into an obstacle's interior or out of the workspace
    /// (0 when it stays in free space), whether or not the validator accepted it; empty without
    /// a path, and in files written before the column existed.
    #[serde(default)]
    pub max_penetration: Option<f64>,
    /// The planner's resolved settings, `key=value` joined by `,` (empty for a planner without
    /// keys, and in files written before the column existed). The `planner` column holds the
    /// spec it was named by (`potential:k_rep=2`), so each configuration has its own rows.
    #[serde(default)]
    pub planner_config: String,
    /// The least distance from the path to an obstacle or the border (the same as `clearance`,
    /// under its path-quality name); empty without a checked path and in older files.
    #[serde(default)]
    pub clearance_min: Option<f64>,
    /// The path's mean distance to the obstacles and the border, weighted by length.
    #[serde(default)]
    pub clearance_mean: Option<f64>,
    /// The total absolute turning (radians; the same as `turning`, under its quality name).
    #[serde(default)]
    pub turn_total_rad: Option<f64>,
    /// The sharpest single turn (radians).
    #[serde(default)]
    pub turn_max_rad: Option<f64>,
    /// Times the planner fell back to a slower complete search (`heightmap+`'s grid search);
    /// 0 for the others, and when empty or missing (files written before the column existed).
    #[serde(default, deserialize_with = "empty_is_zero")]
    pub fallbacks: u64,
    /// The radius of the disc robot planned for (0: a point robot, and when empty or in older
    /// files).
    #[serde(default, deserialize_with = "empty_is_zero")]
    pub robot_radius: f64,
    /// The difficulty bucket of the query's MovingAI `.scen` row (its first column); empty for
    /// queries not read from a `.scen` file, and in older files.
    #[serde(default)]
    pub scen_bucket: Option<u32>,
    /// The seed of this run of a randomised planner (an OMPL planner): each of `--repeats`
    /// is an independent seeded run and a row of its own. Empty for deterministic planners,
    /// whose row is the median of `repeats` timed repeats.
    #[serde(default)]
    pub seed_run: Option<u64>,
    /// Seconds from the start of the query to the planner's first solution, as the planner
    /// measured it (anytime planners); empty for the others and for runs that did not end `ok`.
    #[serde(default)]
    pub time_first_s: Option<f64>,
}

/// Reads a number that may be left empty: empty is the type's default, 0.
fn empty_is_zero<'de, D, T>(d: D) -> Result<T, D::Error>
where
    D: serde::Deserializer<'de>,
    T: std::str::FromStr + Default,
    T::Err: std::fmt::Display,
{
    let text: String = serde::Deserialize::deserialize(d)?;
    if text.is_empty() {
        return Ok(T::default());
    }
    text.parse().map_err(serde::de::Error::custom)
}

/// The key that identifies a run within a sweep: scenario, query, planner, and the seed of a
/// randomised planner's run (`None` for a deterministic planner, whose query has one row).
pub type RunKey = (String, usize, String, Option<u64>);

impl RunRecord {
    /// The run's [`RunKey`].
    pub fn key(&self) -> RunKey {
        (
            self.scenario.clone(),
            self.query,
            self.planner.clone(),
            self.seed_run,
        )
    }
}

/// The `runs.csv` column names, in order.
pub const COLUMNS: [&str; 42] = [
    "scenario",
    "family",
    "obstacles",
    "cell_size",
    "seed",
    "query",
    "planner",
    "status",
    "reason",
    "length",
    "optimal",
    "ratio",
    "waypoints",
    "turning",
    "clearance",
    "model_ns",
    "query_ns",
    "model_mean_ns",
    "query_mean_ns",
    "repeats",
    "expansions",
    "segment_checks",
    "obstacles_handled",
    "corner_points",
    "cells_walked",
    "peak_bytes",
    "scen_optimal",
    "calibration_ns",
    "own_model_ns",
    "own_query_ns",
    "optimal_status",
    "max_penetration",
    "planner_config",
    "clearance_min",
    "clearance_mean",
    "turn_total_rad",
    "turn_max_rad",
    "fallbacks",
    "robot_radius",
    "scen_bucket",
    "seed_run",
    "time_first_s",
];

/// Columns that a `runs.csv` written by an earlier version may lack: each is a trailing field
/// with a serde default, so older run folders (and the committed baselines) stay readable.
pub const ADDED_COLUMNS: &[&str] = &[
    "own_model_ns",
    "own_query_ns",
    "optimal_status",
    "max_penetration",
    "planner_config",
    "clearance_min",
    "clearance_mean",
    "turn_total_rad",
    "turn_max_rad",
    "fallbacks",
    "robot_radius",
    "scen_bucket",
    "seed_run",
    "time_first_s",
];

/// True when `header` is [`COLUMNS`] in order, with at most the [`ADDED_COLUMNS`] left out.
fn header_is_known(header: &csv::StringRecord) -> bool {
    let mut found = header.iter().peekable();
    for &column in &COLUMNS {
        if found.peek() == Some(&column) {
            found.next();
        } else if !ADDED_COLUMNS.contains(&column) {
            return false;
        }
    }
    found.next().is_none()
}

/// Why `runs.csv` could not be read.
#[derive(Debug, thiserror::Error)]
pub enum RecordError {
    /// The file could not be opened or read.
    #[error("{file}: {source}")]
    Io {
        /// The file.
        file: String,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The header is not the `runs.csv` header.
    #[error("{file}:1: header: expected the columns {expected}, found {found}")]
    Header {
        /// The file.
        file: String,
        /// The expected columns, comma-separated.
        expected: String,
        /// The columns found.
        found: String,
    },
    /// A row does not parse.
    #[error("{file}:{line}: {field}: {message}")]
    Row {
        /// The file.
        file: String,
        /// The 1-based line.
        line: u64,
        /// The column at fault (or `row`).
        field: String,
        /// What is wrong.
        message: String,
    },
}

/// Reads every record of a `runs.csv` file, checking the header and that no run
/// ([`RunRecord::key`]) is recorded twice.
pub fn read_runs(path: &std::path::Path) -> Result<Vec<RunRecord>, RecordError> {
    let file = path.display().to_string();
    let none = csv::StringRecord::new();
    let mut reader = csv::Reader::from_path(path).map_err(|e| io_or_row(&file, &none, e))?;
    let header = reader
        .headers()
        .map_err(|e| io_or_row(&file, &none, e))?
        .clone();
    if !header_is_known(&header) {
        return Err(RecordError::Header {
            file,
            expected: COLUMNS.join(","),
            found: header.iter().collect::<Vec<_>>().join(","),
        });
    }
    let mut out = Vec::new();
    let mut lines = std::collections::HashMap::new();
    for row in reader.records() {
        let row = row.map_err(|e| io_or_row(&file, &header, e))?;
        let record = row
            .deserialize::<RunRecord>(Some(&header))
            .map_err(|e| locate_field(io_or_row(&file, &header, e), &header, &row))?;
        let line = row.position().map_or(0, |p| p.line());
        if let Some(first) = lines.insert(record.key(), line) {
            return Err(RecordError::Row {
                file,
                line,
                field: "row".into(),
                message: format!(
                    "run ({}, query {}, {}{}) is recorded twice, first at line {first}",
                    record.scenario,
                    record.query,
                    record.planner,
                    record
                        .seed_run
                        .map_or(String::new(), |s| format!(", seed {s}"))
                ),
            });
        }
        out.push(record);
    }
    out.shrink_to_fit();
    Ok(out)
}

/// serde reports some errors (an unknown status name) without a column: find the column whose
/// value the message quotes.
fn locate_field(
    err: RecordError,
    header: &csv::StringRecord,
    row: &csv::StringRecord,
) -> RecordError {
    match err {
        RecordError::Row {
            file,
            line,
            field,
            message,
        } if field == "row" => {
            let line = row.position().map_or(line, |p| p.line());
            let quoted = message.split('`').nth(1).unwrap_or_default();
            let field = row
                .iter()
                .position(|v| !quoted.is_empty() && v == quoted)
                .and_then(|k| header.get(k))
                .map_or(field, |c| c.to_string());
            RecordError::Row {
                file,
                line,
                field,
                message,
            }
        }
        other => other,
    }
}

fn io_or_row(file: &str, header: &csv::StringRecord, e: csv::Error) -> RecordError {
    let line = e.position().map_or(0, |p| p.line());
    match e.into_kind() {
        csv::ErrorKind::Io(source) => RecordError::Io {
            file: file.to_string(),
            source,
        },
        csv::ErrorKind::Deserialize { err, .. } => RecordError::Row {
            file: file.to_string(),
            line,
            field: err
                .field()
                .and_then(|k| header.get(k as usize))
                .map_or("row".to_string(), |c| c.to_string()),
            message: err.kind().to_string(),
        },
        csv::ErrorKind::UnequalLengths {
            expected_len, len, ..
        } => RecordError::Row {
            file: file.to_string(),
            line,
            field: "row".into(),
            message: format!("has {len} fields, but the header has {expected_len}"),
        },
        csv::ErrorKind::Utf8 { err, .. } => RecordError::Row {
            file: file.to_string(),
            line,
            field: header
                .get(err.field())
                .map_or("row".to_string(), |c| c.to_string()),
            message: "is not valid UTF-8".into(),
        },
        _ => RecordError::Row {
            file: file.to_string(),
            line,
            field: "row".into(),
            message: "cannot be read as CSV".into(),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> RunRecord {
        RunRecord {
            scenario: "mixed-n5-s1".into(),
            family: "mixed".into(),
            obstacles: 5,
            cell_size: 1.0,
            seed: 1,
            query: 0,
            planner: "astar".into(),
            status: Status::Ok,
            reason: String::new(),
            length: Some(12.5),
            optimal: Some(12.0),
            ratio: Some(12.5 / 12.0),
            waypoints: 3,
            turning: Some(0.3),
            clearance: Some(0.0),
            model_ns: 10,
            query_ns: 20,
            model_mean_ns: 11,
            query_mean_ns: 21,
            repeats: 3,
            expansions: 40,
            segment_checks: 0,
            obstacles_handled: 0,
            corner_points: 0,
            cells_walked: 0,
            peak_bytes: Some(1024),
            scen_optimal: None,
            calibration_ns: 0,
            own_model_ns: None,
            own_query_ns: None,
            optimal_status: Some(OptimalStatus::Ok),
            max_penetration: Some(0.0),
            planner_config: "k=1".into(),
            clearance_min: Some(0.5),
            clearance_mean: Some(1.5),
            turn_total_rad: Some(0.25),
            turn_max_rad: Some(0.25),
            fallbacks: 0,
            robot_radius: 0.0,
            scen_bucket: Some(3),
            seed_run: Some(7),
            time_first_s: Some(0.125),
        }
    }

    #[test]
    fn round_trip_through_csv() {
        let dir = std::env::temp_dir().join(format!("pathbench-record-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("runs.csv");
        let mut w = csv::Writer::from_path(&path).unwrap();
        let mut other = sample();
        other.status = Status::Failed;
        other.reason = "local_minimum".into();
        other.length = None;
        other.seed_run = Some(8);
        w.serialize(sample()).unwrap();
        w.serialize(&other).unwrap();
        w.flush().unwrap();
        let back = read_runs(&path).unwrap();
        assert_eq!(back, vec![sample(), other]);
        let text = std::fs::read_to_string(&path).unwrap();
        assert_eq!(text.lines().next().unwrap(), COLUMNS.join(","));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn files_without_the_added_columns_still_read() {
        let dir = std::env::temp_dir().join(format!("pathbench-record-old-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("runs.csv");
        let old: Vec<&str> = COLUMNS
            .iter()
            .copied()
            .filter(|c| !ADDED_COLUMNS.contains(c))
            .collect();
        let mut text = old.join(",") + "\n";
        text += "s,f,5,1,1,0,astar,ok,,1,1,1,2,0,0,1,1,1,1,1,0,0,0,0,0,0,,0\n";
        std::fs::write(&path, text).unwrap();
        let back = read_runs(&path).unwrap();
        assert_eq!(back[0].optimal_status, None);
        assert_eq!(back[0].max_penetration, None);
        assert_eq!(back[0].status, Status::Ok);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn bad_row_names_line_and_field() {
        let dir = std::env::temp_dir().join(format!("pathbench-record-bad-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("runs.csv");
        let mut text = COLUMNS.join(",") + "\n";
        text +=
            "s,f,5,1,1,0,astar,flying,,1,1,1,2,0,0,1,1,1,1,1,0,0,0,0,0,0,,0,,,ok,,,,,,,0,0,,,\n";
        std::fs::write(&path, text).unwrap();
        let err = read_runs(&path).unwrap_err().to_string();
        assert!(err.contains("runs.csv:2: status:"), "{err}");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_run_recorded_twice_is_refused_at_its_second_line() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("runs.csv");
        let row = "s,f,5,1,1,0,astar,ok,,1,1,1,2,0,0,1,1,1,1,1,0,0,0,0,0,0,,0,,,ok,,,,,,,0,0,,,\n";
        let other = row.replacen(",astar,", ",visgraph,", 1);
        std::fs::write(&path, COLUMNS.join(",") + "\n" + row + &other + row).unwrap();
        let err = read_runs(&path).unwrap_err().to_string();
        assert!(
            err.ends_with(
                "runs.csv:4: row: run (s, query 0, astar) is recorded twice, first at line 2"
            ),
            "{err}"
        );
    }

    #[test]
    fn a_short_row_is_a_sentence_not_debug_text() {
        let dir =
            std::env::temp_dir().join(format!("pathbench-record-short-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("runs.csv");
        let text = COLUMNS.join(",") + "\ns,f,5\n";
        std::fs::write(&path, text).unwrap();
        let err = read_runs(&path).unwrap_err().to_string();
        let want = format!(
            "runs.csv:2: row: has 3 fields, but the header has {}",
            COLUMNS.len()
        );
        assert!(err.ends_with(&want), "{err}");
        assert!(!err.contains("UnequalLengths"), "{err}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
