//! The benchmark model both export formats are written from: a run folder's records grouped
//! into OMPL's experiments (scenarios), planners and runs, with the run properties of
//! [`RUN_PROPERTIES`] and the best cost over time of `progress.csv`.

use std::collections::BTreeMap;
use std::path::Path;

use reports::{RunRecord, Status};

use crate::Error;
use crate::manifest::Manifest;

/// One property value of a run, typed as OMPL's log types it.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// `REAL`.
    Real(f64),
    /// `INTEGER`, `BOOLEAN` or `ENUM`.
    Int(i64),
    /// `VARCHAR(...)`.
    Text(String),
}

/// OMPL's `status` enum, as `ompl::base::PlannerStatus` names its values, in value order.
pub const STATUS_ENUM: [&str; 10] = [
    "Unknown status",
    "Invalid start",
    "Invalid goal",
    "Unrecognized goal type",
    "Timeout",
    "Approximate solution",
    "Exact solution",
    "Crash",
    "Abort",
    "Infeasible",
];

/// The properties of every run: OMPL's `time`, `solved`, `status` and `length`, then ours. Each
/// is `(name, OMPL type)`; the database column is the name.
pub const RUN_PROPERTIES: [(&str, &str); 12] = [
    ("time", "REAL"),
    ("solved", "BOOLEAN"),
    ("status", "ENUM"),
    ("length", "REAL"),
    ("optimal", "REAL"),
    ("ratio", "REAL"),
    ("query", "INTEGER"),
    ("seed_run", "INTEGER"),
    ("time_first", "REAL"),
    ("expansions", "INTEGER"),
    ("segment_checks", "INTEGER"),
    ("waypoints", "INTEGER"),
];

/// The progress properties of a run with best-cost data: `time` and `best cost` (the column
/// `best_cost`).
pub const PROGRESS_PROPERTIES: [(&str, &str); 2] = [("time", "REAL"), ("best cost", "REAL")];

/// A run folder as OMPL benchmark experiments.
#[derive(Debug, Clone)]
pub struct Benchmark {
    /// `pathbench X.Y.Z`, the log's library and version line.
    pub version: String,
    /// The host (the manifest's CPU, no spaces: the log reads the line's last word).
    pub hostname: String,
    /// The manifest's CPU description.
    pub cpuinfo: String,
    /// When the run started (UTC).
    pub date: String,
    /// The sweep's base seed.
    pub seed: u64,
    /// The per-run time limit, seconds.
    pub time_limit: f64,
    /// The experiments, one per scenario, in the order of their ids' file stems.
    pub experiments: Vec<Experiment>,
}

/// One scenario.
#[derive(Debug, Clone)]
pub struct Experiment {
    /// The scenario id.
    pub name: String,
    /// Its family and obstacle count (experiment properties).
    pub family: String,
    /// The obstacle count it was generated with.
    pub obstacles: usize,
    /// Seconds all its runs took (sum of the run times).
    pub total_time: f64,
    /// Its planners, in record order.
    pub planners: Vec<PlannerRuns>,
}

/// One planner's runs on one scenario.
#[derive(Debug, Clone)]
pub struct PlannerRuns {
    /// The record name (`ompl-rrtstar`, `potential:k_rep=2`).
    pub name: String,
    /// Its resolved settings, `key = value` lines.
    pub settings: Vec<String>,
    /// Per run, the values of [`RUN_PROPERTIES`] (`None`: empty).
    pub runs: Vec<Vec<Option<Value>>>,
    /// Per run, `(time, best cost)` samples; `None` when the planner has no progress data.
    pub progress: Option<Vec<Vec<(f64, f64)>>>,
}

impl Benchmark {
    /// Reads `dir`'s manifest, `runs.csv` and, when there is one, `progress.csv`.
    pub fn read(dir: &Path) -> Result<Benchmark, Error> {
        let manifest = Manifest::read(dir)?;
        let records = reports::read_runs(&dir.join("runs.csv"))?;
        let progress = read_progress(&dir.join("progress.csv"))?;
        let mut order: Vec<String> = manifest.scenarios.clone();
        for r in &records {
            if !order.contains(&r.scenario) {
                order.push(r.scenario.clone());
            }
        }
        order.sort_by_key(|id| scenarios::files::file_stem(id));
        let experiments = order
            .iter()
            .filter_map(|id| {
                let rows: Vec<&RunRecord> = records.iter().filter(|r| &r.scenario == id).collect();
                (!rows.is_empty()).then(|| experiment(id, &rows, &manifest, &progress))
            })
            .collect();
        Ok(Benchmark {
            version: format!("pathbench {}", manifest.version),
            hostname: manifest
                .cpu
                .split_whitespace()
                .collect::<Vec<_>>()
                .join("_"),
            cpuinfo: manifest.cpu.clone(),
            date: manifest.started.clone(),
            seed: manifest.seed,
            time_limit: manifest.config.timeout_s,
            experiments,
        })
    }

    /// Runs per planner when every planner of every experiment has the same number, else
    /// `None` (the log then leaves the line out and both databases say -1).
    pub fn runs_per_planner(&self) -> Option<usize> {
        let mut counts = self
            .experiments
            .iter()
            .flat_map(|e| e.planners.iter().map(|p| p.runs.len()));
        let first = counts.next()?;
        counts.all(|c| c == first).then_some(first)
    }
}

/// `(scenario, query, planner, seed_run)` to its `(time_s, best_cost)` samples.
type ProgressMap = BTreeMap<(String, usize, String, Option<u64>), Vec<(f64, f64)>>;

fn read_progress(path: &Path) -> Result<ProgressMap, Error> {
    let mut map = ProgressMap::new();
    if !path.exists() {
        return Ok(map);
    }
    let mut reader = csv::Reader::from_path(path).map_err(|e| Error::input(path, e.to_string()))?;
    for (k, row) in reader.records().enumerate() {
        let line = k + 2;
        let bad = |field: &str| Error::Input {
            file: path.to_path_buf(),
            line: Some(line),
            field: Some(field.to_string()),
            message: "not a valid value".into(),
        };
        let row = row.map_err(|e| Error::input(path, e.to_string()))?;
        let get = |i: usize| row.get(i).unwrap_or_default();
        let query = get(1).parse().map_err(|_| bad("query"))?;
        let seed = match get(3) {
            "" => None,
            s => Some(s.parse().map_err(|_| bad("seed_run"))?),
        };
        let t: f64 = get(4).parse().map_err(|_| bad("time_s"))?;
        let c: f64 = get(5).parse().map_err(|_| bad("best_cost"))?;
        map.entry((get(0).to_string(), query, get(2).to_string(), seed))
            .or_default()
            .push((t, c));
    }
    Ok(map)
}

fn experiment(
    id: &str,
    rows: &[&RunRecord],
    manifest: &Manifest,
    progress: &ProgressMap,
) -> Experiment {
    let mut names: Vec<&str> = Vec::new();
    for r in rows {
        if !names.contains(&r.planner.as_str()) {
            names.push(&r.planner);
        }
    }
    let planners = names
        .into_iter()
        .map(|name| {
            let mine: Vec<&&RunRecord> = rows.iter().filter(|r| r.planner == name).collect();
            let config = manifest
                .planner_configs
                .get(name)
                .cloned()
                .unwrap_or_else(|| mine[0].planner_config.clone());
            let settings = config
                .split(',')
                .filter_map(|kv| kv.split_once('='))
                .map(|(k, v)| format!("{k} = {v}"))
                .collect();
            let samples: Vec<Vec<(f64, f64)>> = mine
                .iter()
                .map(|r| {
                    let key = (r.scenario.clone(), r.query, r.planner.clone(), r.seed_run);
                    progress.get(&key).cloned().unwrap_or_default()
                })
                .collect();
            let has_progress = samples.iter().any(|s| !s.is_empty());
            PlannerRuns {
                name: name.to_string(),
                settings,
                runs: mine.iter().map(|r| run_values(r)).collect(),
                progress: has_progress.then_some(samples),
            }
        })
        .collect();
    Experiment {
        name: id.to_string(),
        family: rows[0].family.clone(),
        obstacles: rows[0].obstacles,
        total_time: rows.iter().map(|r| run_time(r)).sum(),
        planners,
    }
}

/// A run's time, seconds: the planner's own measurement when it made one, else the harness's.
fn run_time(r: &RunRecord) -> f64 {
    r.own_query_ns.unwrap_or(r.query_ns) as f64 * 1e-9
}

/// OMPL's status value of a record's status.
fn status_value(s: Status) -> i64 {
    let name = match s {
        Status::Ok => "Exact solution",
        Status::Timeout => "Timeout",
        Status::NoPath | Status::Unsolvable => "Infeasible",
        Status::Panic => "Crash",
        _ => "Unknown status",
    };
    STATUS_ENUM.iter().position(|&n| n == name).unwrap_or(0) as i64
}

fn run_values(r: &RunRecord) -> Vec<Option<Value>> {
    let real = |v: Option<f64>| v.filter(|x| x.is_finite()).map(Value::Real);
    let int = |v: u64| Some(Value::Int(v as i64));
    vec![
        real(Some(run_time(r))),
        Some(Value::Int(i64::from(r.status == Status::Ok))),
        Some(Value::Int(status_value(r.status))),
        real(r.length),
        real(r.optimal),
        real(r.ratio),
        int(r.query as u64),
        r.seed_run.map(|s| Value::Int(s as i64)),
        real(r.time_first_s),
        int(r.expansions),
        int(r.segment_checks),
        int(r.waypoints as u64),
    ]
}
