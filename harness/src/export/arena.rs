//! Planner Arena's SQLite database, written directly with `rusqlite` in the schema
//! `ompl_benchmark_statistics` produces from a log: the same tables and columns (the run and
//! progress properties become columns of `runs` and `progress`), the same values, and its two
//! views of the best planner configurations.

use std::path::Path;

use rusqlite::{Connection, params_from_iter, types::Value as Sql};

use super::model::{Benchmark, PROGRESS_PROPERTIES, RUN_PROPERTIES};
use super::ompl_log::setup;
use super::{STATUS_ENUM, Value};
use crate::Error;

/// The tables as `ompl_benchmark_statistics` creates them before it adds property columns.
const SCHEMA: &str = "CREATE TABLE IF NOT EXISTS experiments
    (id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512),
    totaltime REAL, timelimit REAL, memorylimit REAL, runcount INTEGER,
    version VARCHAR(128), hostname VARCHAR(1024), cpuinfo TEXT,
    date DATETIME, seed VARCHAR(24), setup TEXT);
    CREATE TABLE IF NOT EXISTS plannerConfigs
    (id INTEGER PRIMARY KEY AUTOINCREMENT,
    name VARCHAR(512) NOT NULL, settings TEXT);
    CREATE TABLE IF NOT EXISTS enums
    (name VARCHAR(512), value INTEGER, description TEXT,
    PRIMARY KEY (name, value));
    CREATE TABLE IF NOT EXISTS runs
    (id INTEGER PRIMARY KEY AUTOINCREMENT, experimentid INTEGER, plannerid INTEGER,
    FOREIGN KEY (experimentid) REFERENCES experiments(id) ON DELETE CASCADE,
    FOREIGN KEY (plannerid) REFERENCES plannerConfigs(id) ON DELETE CASCADE);
    CREATE TABLE IF NOT EXISTS progress
    (runid INTEGER, time REAL, PRIMARY KEY (runid, time),
    FOREIGN KEY (runid) REFERENCES runs(id) ON DELETE CASCADE)";

/// The views `ompl_benchmark_statistics` computes after reading a log.
const VIEWS: &str = "CREATE VIEW IF NOT EXISTS bestPlannerConfigsPerExperiment AS
    SELECT plannerid, experimentid, MIN(avg_solved) AS avg_solved, avg_total_time FROM
    (SELECT plannerid, plannerName, experimentid, AVG(solved) AS avg_solved,
     AVG(total_time) AS avg_total_time FROM
     (SELECT plannerid, plannerConfigs.name AS plannerName, experimentid, solved,
      time AS total_time FROM plannerConfigs INNER JOIN experiments INNER JOIN runs
      ON plannerConfigs.id=runs.plannerid AND experiments.id=runs.experimentid)
     GROUP BY plannerid, experimentid)
    GROUP BY plannerName, experimentid ORDER BY avg_solved DESC, avg_total_time ASC;
    CREATE VIEW IF NOT EXISTS bestPlannerConfigs AS
    SELECT plannerid, MIN(avg_solved) AS avg_solved, avg_total_time FROM
    (SELECT plannerid, plannerName, AVG(solved) AS avg_solved,
     AVG(total_time) AS avg_total_time FROM
     (SELECT plannerid, plannerConfigs.name AS plannerName, experimentid, solved,
      time AS total_time FROM plannerConfigs INNER JOIN experiments INNER JOIN runs
      ON plannerConfigs.id=runs.plannerid AND experiments.id=runs.experimentid)
     GROUP BY plannerid)
    GROUP BY plannerName ORDER BY avg_solved DESC, avg_total_time ASC";

/// Writes `bench` as a database at `out`: built under a temporary name beside it, then renamed,
/// so `out` is never a half-written database.
pub fn write(bench: &Benchmark, out: &Path) -> Result<(), Error> {
    let tmp = out.with_extension("db.part");
    let _ = std::fs::remove_file(&tmp);
    let result = build(bench, &tmp).map_err(|e| Error::io(out, "cannot write the database", e));
    if let Err(e) = result {
        let _ = std::fs::remove_file(&tmp);
        return Err(e);
    }
    std::fs::rename(&tmp, out).map_err(|e| Error::io(out, "cannot write", e))
}

fn build(bench: &Benchmark, path: &Path) -> std::io::Result<()> {
    let db = Connection::open(path).map_err(std::io::Error::other)?;
    fill(&db, bench).map_err(std::io::Error::other)
}

fn sql(v: &Option<Value>) -> Sql {
    match v {
        None => Sql::Null,
        Some(Value::Real(x)) => Sql::Real(*x),
        Some(Value::Int(i)) => Sql::Integer(*i),
        Some(Value::Text(t)) => Sql::Text(t.clone()),
    }
}

/// A property name as a column, the way the converter joins words with `_`.
fn column(name: &str) -> String {
    name.split_whitespace().collect::<Vec<_>>().join("_")
}

fn fill(db: &Connection, bench: &Benchmark) -> rusqlite::Result<()> {
    db.execute_batch("PRAGMA FOREIGN_KEYS = ON")?;
    db.execute_batch(SCHEMA)?;
    db.execute_batch(
        "ALTER TABLE experiments ADD family VARCHAR(128);
         ALTER TABLE experiments ADD obstacles INTEGER;",
    )?;
    for (name, kind) in RUN_PROPERTIES {
        db.execute_batch(&format!("ALTER TABLE runs ADD {} {kind}", column(name)))?;
    }
    for (name, kind) in PROGRESS_PROPERTIES.iter().skip(1) {
        db.execute_batch(&format!("ALTER TABLE progress ADD {} {kind}", column(name)))?;
    }
    let tx = db.unchecked_transaction()?;
    for (k, d) in STATUS_ENUM.iter().enumerate() {
        tx.execute(
            "INSERT INTO enums VALUES (?1, ?2, ?3)",
            rusqlite::params!["status", k as i64, d],
        )?;
    }
    let columns: Vec<String> = RUN_PROPERTIES.iter().map(|(n, _)| column(n)).collect();
    let holes = vec!["?"; columns.len() + 2].join(",");
    let insert_run = format!(
        "INSERT INTO runs (experimentid,plannerid,{}) VALUES ({holes})",
        columns.join(",")
    );
    let runcount = bench.runs_per_planner().map_or(-1, |n| n as i64);
    for e in &bench.experiments {
        tx.execute(
            "INSERT INTO experiments (name,totaltime,timelimit,memorylimit,runcount,version,\
             hostname,cpuinfo,date,seed,setup,family,obstacles) \
             VALUES (?1,?2,?3,?4,?5,?6,?7,?8,?9,?10,?11,?12,?13)",
            rusqlite::params![
                e.name,
                e.total_time,
                bench.time_limit,
                0.0,
                runcount,
                bench.version,
                bench.hostname,
                format!("{}\n", bench.cpuinfo),
                bench.date,
                bench.seed.to_string(),
                setup(e) + "\n",
                e.family,
                e.obstacles as i64
            ],
        )?;
        let experiment = tx.last_insert_rowid();
        for p in &e.planners {
            let settings: String = p.settings.iter().map(|s| format!("{s}\n;")).collect();
            let found: Option<i64> = tx
                .query_row(
                    "SELECT id FROM plannerConfigs WHERE (name=?1 AND settings=?2)",
                    rusqlite::params![p.name, settings],
                    |row| row.get(0),
                )
                .ok();
            let planner = match found {
                Some(id) => id,
                None => {
                    tx.execute(
                        "INSERT INTO plannerConfigs VALUES (NULL, ?1, ?2)",
                        rusqlite::params![p.name, settings],
                    )?;
                    tx.last_insert_rowid()
                }
            };
            for (k, run) in p.runs.iter().enumerate() {
                let mut values = vec![Sql::Integer(experiment), Sql::Integer(planner)];
                values.extend(run.iter().map(sql));
                tx.execute(&insert_run, params_from_iter(values))?;
                let id = tx.last_insert_rowid();
                let samples = p.progress.as_ref().and_then(|all| all.get(k));
                for (t, c) in samples.into_iter().flatten() {
                    tx.execute(
                        "INSERT OR IGNORE INTO progress (runid,time,best_cost) VALUES (?1,?2,?3)",
                        rusqlite::params![id, t, c],
                    )?;
                }
            }
        }
    }
    tx.execute_batch(VIEWS)?;
    tx.commit()
}
