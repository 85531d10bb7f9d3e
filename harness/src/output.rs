//! The output folder of a run: streaming, loss-free `runs.csv` and `paths.jsonl` (every row
//! written and flushed as its run finishes), `--resume` support, and whole-file outputs written
//! to a temporary name and renamed so a reader never sees half a file.

use std::collections::HashSet;
use std::fs::{File, OpenOptions};
use std::io::{BufRead, BufReader, Read, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};

use reports::{COLUMNS, PathLine, RunRecord};
use scenarios::Point;

use crate::Error;
use crate::manifest::Manifest;
use crate::runner::DoneSet;

pub use scenarios::files::write_atomic;

/// The files and folders a run folder holds besides `manifest.json`; finding one of them in a
/// folder without a manifest means the folder is not pathbench's, and nothing is written there.
const OUTPUT_NAMES: [&str; 7] = [
    "runs.csv",
    "progress.csv",
    "paths.jsonl",
    "summary.csv",
    "index.html",
    "plots",
    "scenarios",
];

/// Prepares an output folder: creates it (and `scenarios/`) and checks it is writable. Refuses
/// a folder that holds outputs but no pathbench `manifest.json`, one whose `manifest.json` does
/// not parse, and one that already holds records unless `resume` is set. `can_resume` says
/// whether the command printing the error has a `--resume` flag to suggest.
pub fn prepare_dir(dir: &Path, resume: bool, can_resume: bool) -> Result<(), Error> {
    let shown = dir.display();
    check_foreign(dir)?;
    create_dir(&dir.join("scenarios"))?;
    let probe = dir.join(".pathbench-write-test");
    File::create(&probe)
        .and_then(|_| std::fs::remove_file(&probe))
        .map_err(|e| Error::io(dir, "the output folder is not writable", e))?;
    if !resume && dir.join("runs.csv").exists() {
        let hint = if can_resume {
            "pass --resume to complete that run, or choose another --out"
        } else {
            "choose another --out"
        };
        return Err(Error::usage(format!(
            "{shown} already holds runs.csv: {hint}"
        )));
    }
    Ok(())
}

/// Creates the folder `dir` and its missing parents. Refuses a `..` that follows a folder that
/// does not exist (`a/../x`): creating the path would leave that folder behind, outside the
/// folder named.
pub fn create_dir(dir: &Path) -> Result<(), Error> {
    let mut prefix = PathBuf::new();
    for part in dir.components() {
        if part == std::path::Component::ParentDir
            && !prefix.as_os_str().is_empty()
            && !prefix.is_dir()
        {
            return Err(Error::usage(format!(
                "{}: {} does not exist, so the `..` after it cannot be followed without creating \
                 it: name the folder without it",
                dir.display(),
                prefix.display()
            )));
        }
        prefix.push(part);
    }
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, "cannot create the output folder", e))
}

/// Refuses a folder with pathbench output names but no manifest, or with a corrupt manifest.
fn check_foreign(dir: &Path) -> Result<(), Error> {
    if reports::run_folder::manifest_file(dir).exists() {
        return Manifest::read(dir).map(|_| ()).map_err(Error::from);
    }
    let found = OUTPUT_NAMES.iter().find(|name| {
        let p = dir.join(name);
        match std::fs::read_dir(&p) {
            Ok(mut entries) => entries.next().is_some(),
            Err(_) => p.exists() && !p.is_dir(),
        }
    });
    match found {
        Some(name) => Err(Error::usage(format!(
            "{}: holds {name} but no manifest.json, so it is not a pathbench run folder: choose \
             another --out",
            dir.display()
        ))),
        None => Ok(()),
    }
}

/// The streaming writers of `runs.csv` and `paths.jsonl`. A run's path line is written first
/// and its `runs.csv` row last, so the row is what commits the run: [`RecordSink::open`] drops
/// path lines without a row. After a failed write the sink refuses every further write, so a
/// partial line is never followed by more data.
pub struct RecordSink<W: Write = File> {
    runs: W,
    paths: W,
    broken: bool,
    /// The folder, where `progress.csv` is opened at the first run that has progress.
    dir: PathBuf,
    progress: Option<File>,
}

/// The header of `progress.csv`: an anytime planner's best cost over time, one line per
/// improvement, keyed like its `runs.csv` row (with the run's seed).
pub const PROGRESS_HEADER: &str = "scenario,query,planner,seed_run,time_s,best_cost";

impl RecordSink<File> {
    /// Opens (appending) the two files in `dir`, repaired first ([`repair`]); the header is
    /// written when `runs.csv` is new.
    pub fn open(dir: &Path) -> std::io::Result<RecordSink<File>> {
        RecordSink::open_with(dir, |f| f)
    }
}

impl<W: Write> RecordSink<W> {
    /// [`RecordSink::open`], each opened file passed through `wrap` (tests use it to fail
    /// writes).
    pub fn open_with(dir: &Path, mut wrap: impl FnMut(File) -> W) -> std::io::Result<Self> {
        repair(dir)?;
        let runs_path = dir.join("runs.csv");
        let fresh = std::fs::metadata(&runs_path).map_or(true, |m| m.len() == 0);
        let append = |p: PathBuf| OpenOptions::new().create(true).append(true).open(p);
        let mut sink = RecordSink {
            runs: wrap(append(runs_path)?),
            paths: wrap(append(dir.join("paths.jsonl"))?),
            broken: false,
            dir: dir.to_path_buf(),
            progress: None,
        };
        if fresh {
            let header = format!("{}\n", COLUMNS.join(","));
            sink.runs.write_all(header.as_bytes())?;
            sink.runs.flush()?;
        }
        Ok(sink)
    }

    /// Writes one run's path line, then its record, flushing each.
    pub fn write(&mut self, record: &RunRecord, path: Option<&[Point]>) -> std::io::Result<()> {
        if self.broken {
            return Err(std::io::Error::other("an earlier write failed"));
        }
        let result = self.write_both(record, path);
        self.broken = result.is_err();
        result
    }

    /// Writes the `progress.csv` lines of one run (none when `progress` is empty), before its
    /// record: [`repair`] drops the lines of a run that has no `runs.csv` row.
    pub fn write_progress(
        &mut self,
        record: &RunRecord,
        progress: &[(f64, f64)],
    ) -> std::io::Result<()> {
        if progress.is_empty() {
            return Ok(());
        }
        if self.broken {
            return Err(std::io::Error::other("an earlier write failed"));
        }
        let result = self.write_progress_lines(record, progress);
        self.broken = result.is_err();
        result
    }

    fn write_progress_lines(
        &mut self,
        record: &RunRecord,
        progress: &[(f64, f64)],
    ) -> std::io::Result<()> {
        if self.progress.is_none() {
            let path = self.dir.join("progress.csv");
            let fresh = std::fs::metadata(&path).map_or(true, |m| m.len() == 0);
            let mut f = OpenOptions::new().create(true).append(true).open(path)?;
            if fresh {
                f.write_all(format!("{PROGRESS_HEADER}\n").as_bytes())?;
            }
            self.progress = Some(f);
        }
        let mut w = csv::WriterBuilder::new()
            .has_headers(false)
            .from_writer(Vec::new());
        let seed = record.seed_run.map(|s| s.to_string()).unwrap_or_default();
        for (t, cost) in progress {
            let (q, t, c) = (record.query.to_string(), t.to_string(), cost.to_string());
            w.write_record([&record.scenario, &q, &record.planner, &seed, &t, &c])?;
        }
        let bytes = w
            .into_inner()
            .map_err(|e| std::io::Error::other(e.to_string()))?;
        let f = self
            .progress
            .as_mut()
            .ok_or_else(|| std::io::Error::other("no progress file"))?;
        f.write_all(&bytes)?;
        f.flush()
    }

    fn write_both(&mut self, record: &RunRecord, path: Option<&[Point]>) -> std::io::Result<()> {
        self.paths
            .write_all(path_line(record, path).to_line().as_bytes())?;
        self.paths.flush()?;
        self.runs.write_all(&record_line(record)?)?;
        self.runs.flush()
    }
}

/// The `runs.csv` row of a record, newline included.
fn record_line(record: &RunRecord) -> std::io::Result<Vec<u8>> {
    let mut w = csv::WriterBuilder::new()
        .has_headers(false)
        .from_writer(Vec::new());
    w.serialize(record)?;
    w.into_inner()
        .map_err(|e| std::io::Error::other(e.to_string()))
}

/// The `paths.jsonl` line of the run `record`, with the waypoints `path` returned (none when
/// no path was).
pub fn path_line(record: &RunRecord, path: Option<&[Point]>) -> PathLine {
    PathLine {
        scenario: record.scenario.clone(),
        query: record.query,
        planner: record.planner.clone(),
        status: record.status,
        length: record.length,
        path: path.unwrap_or(&[]).to_vec(),
        seed_run: record.seed_run,
    }
}

/// Of the `paths.jsonl` texts `lines`, those that parse as a [`PathLine`] whose key is in
/// `keys`, the first of each key only, in order, with their keys.
pub fn committed_lines(lines: Vec<String>, keys: &DoneSet) -> Vec<(PathLine, String)> {
    let mut seen = DoneSet::new();
    lines
        .into_iter()
        .filter_map(|l| Some((PathLine::parse(&l).ok()?, l)))
        .filter(|(p, _)| {
            let k = p.key();
            keys.contains(&k) && seen.insert(k)
        })
        .collect()
}

/// Makes `dir`'s two record files agree after an interruption: cuts a trailing partial line
/// off each, then drops the path lines whose run has no `runs.csv` row, and repeated ones.
pub fn repair(dir: &Path) -> std::io::Result<()> {
    let (runs, paths) = (dir.join("runs.csv"), dir.join("paths.jsonl"));
    truncate_partial_line(&runs)?;
    truncate_partial_line(&paths)?;
    repair_progress(dir)?;
    if !paths.exists() {
        return Ok(());
    }
    let keys = done_keys(dir).map_err(|e| std::io::Error::other(e.to_string()))?;
    let lines = read_path_lines(&paths)?;
    let count = lines.len();
    let kept = committed_lines(lines, &keys);
    if kept.len() == count {
        return Ok(());
    }
    let text: String = kept.into_iter().map(|(_, l)| l + "\n").collect();
    write_atomic(&paths, text.as_bytes())
}

/// Cuts `progress.csv`'s partial line and drops the lines of runs without a `runs.csv` row
/// (written before an interruption cut the run short).
fn repair_progress(dir: &Path) -> std::io::Result<()> {
    let path = dir.join("progress.csv");
    if !path.exists() {
        return Ok(());
    }
    truncate_partial_line(&path)?;
    let runs = dir.join("runs.csv");
    let records = if std::fs::metadata(&runs).map_or(true, |m| m.len() == 0) {
        Vec::new()
    } else {
        reports::read_runs(&runs).map_err(|e| std::io::Error::other(e.to_string()))?
    };
    let keys: HashSet<[String; 4]> = records.iter().map(progress_key).collect();
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(true)
        .from_path(&path)
        .map_err(std::io::Error::other)?;
    let mut all = 0;
    let mut kept = Vec::new();
    for row in reader.records() {
        all += 1;
        let Ok(row) = row else { continue };
        let key = [0, 1, 2, 3].map(|k| row.get(k).unwrap_or_default().to_string());
        if row.len() == 6 && keys.contains(&key) {
            kept.push(row);
        }
    }
    if kept.len() == all {
        return Ok(());
    }
    let mut w = csv::WriterBuilder::new()
        .has_headers(false)
        .from_writer(format!("{PROGRESS_HEADER}\n").into_bytes());
    for row in &kept {
        w.write_record(row)?;
    }
    let bytes = w
        .into_inner()
        .map_err(|e| std::io::Error::other(e.to_string()))?;
    write_atomic(&path, &bytes)
}

/// `scenario, query, planner, seed_run` of a record, as its `progress.csv` lines start.
fn progress_key(r: &RunRecord) -> [String; 4] {
    let seed = r.seed_run.map(|s| s.to_string()).unwrap_or_default();
    [
        r.scenario.clone(),
        r.query.to_string(),
        r.planner.clone(),
        seed,
    ]
}

/// Cuts a file back to its last complete line (a run killed mid-write leaves at most one).
fn truncate_partial_line(path: &Path) -> std::io::Result<()> {
    let Ok(mut f) = OpenOptions::new().read(true).write(true).open(path) else {
        return Ok(());
    };
    let mut bytes = Vec::new();
    f.read_to_end(&mut bytes)?;
    if bytes.is_empty() || bytes.ends_with(b"\n") {
        return Ok(());
    }
    let keep = bytes.iter().rposition(|&b| b == b'\n').map_or(0, |k| k + 1);
    f.set_len(keep as u64)?;
    f.seek(SeekFrom::End(0))?;
    Ok(())
}

/// The keys of the runs already in `dir/runs.csv` (empty when there is none, or it is empty).
pub fn done_keys(dir: &Path) -> Result<DoneSet, Error> {
    let path = dir.join("runs.csv");
    truncate_partial_line(&path).map_err(|e| Error::io(&path, "cannot cut its partial line", e))?;
    if std::fs::metadata(&path).map_or(true, |m| m.len() == 0) {
        return Ok(DoneSet::new());
    }
    let records = reports::read_runs(&path)?;
    Ok(records.iter().map(RunRecord::key).collect())
}

/// The lines of a `paths.jsonl` file, in file order.
pub fn read_path_lines(path: &Path) -> std::io::Result<Vec<String>> {
    let f = File::open(path)?;
    BufReader::new(f).lines().collect()
}

/// `dir/scenarios/<id stem>.json` ([`reports::run_folder::scenario_file`]); an error naming
/// the id when that would not be a single plain file name inside `dir/scenarios`.
pub fn scenario_path(dir: &Path, id: &str) -> Result<PathBuf, Error> {
    reports::run_folder::scenario_file(dir, id).ok_or_else(|| {
        Error::config(
            "id",
            format!(
                "{id:?} would name a file outside {}",
                dir.join("scenarios").display()
            ),
        )
    })
}

/// Checks `ids` hold no repeat: two scenarios of one id would share files and record keys.
pub fn check_unique_ids<'a>(ids: impl Iterator<Item = &'a str>) -> Result<(), Error> {
    let mut seen = HashSet::new();
    for id in ids {
        if !seen.insert(id) {
            return Err(Error::usage(format!(
                "scenario id `{id}` occurs twice in this run (two MovingAI maps of one name?)"
            )));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn partial_line_is_cut() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("f.csv");
        std::fs::write(&p, "a,b\n1,2\n3,").unwrap();
        truncate_partial_line(&p).unwrap();
        assert_eq!(std::fs::read_to_string(&p).unwrap(), "a,b\n1,2\n");
    }

    #[test]
    fn existing_runs_need_resume() {
        let dir = tempfile::tempdir().unwrap();
        prepare_dir(dir.path(), false, true).unwrap();
        std::fs::write(dir.path().join("manifest.json"), manifest_text()).unwrap();
        std::fs::write(dir.path().join("runs.csv"), "x\n").unwrap();
        let err = prepare_dir(dir.path(), false, true)
            .unwrap_err()
            .to_string();
        assert!(err.contains("pass --resume"), "{err}");
        let err = prepare_dir(dir.path(), false, false)
            .unwrap_err()
            .to_string();
        assert!(!err.contains("--resume"), "{err}");
        prepare_dir(dir.path(), true, true).unwrap();
    }

    /// A pathbench manifest, as a folder's `manifest.json`.
    fn manifest_text() -> String {
        let cfg = crate::config::SweepConfig::preset("smoke").unwrap();
        let m = crate::manifest::start(&cfg, 1, None, "test", Vec::new());
        serde_json::to_string(&m).unwrap()
    }

    #[test]
    fn foreign_or_corrupt_folders_are_refused() {
        for (name, text) in [("index.html", "<html>"), ("summary.csv", "a,b\n")] {
            let dir = tempfile::tempdir().unwrap();
            std::fs::write(dir.path().join(name), text).unwrap();
            let err = prepare_dir(dir.path(), false, true)
                .unwrap_err()
                .to_string();
            assert!(
                err.contains(&format!("holds {name} but no manifest.json")),
                "{err}"
            );
            assert_eq!(
                std::fs::read_to_string(dir.path().join(name)).unwrap(),
                text
            );
        }
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("manifest.json"), "{\n  \"version\": 3,\n").unwrap();
        let err = prepare_dir(dir.path(), true, true).unwrap_err();
        assert!(
            matches!(&err, Error::Input { line: Some(2), .. }),
            "{err:?}"
        );
        assert!(err.to_string().contains("manifest.json:2: "), "{err}");
    }

    /// An `ok` run of `planner` on scenario `s`, query 0, seed run 1, without a path.
    fn seeded_record(planner: &str) -> RunRecord {
        serde_json::from_value(serde_json::json!({
            "scenario": "s", "family": "f", "obstacles": 1, "cell_size": 1.0, "seed": 1,
            "query": 0, "planner": planner, "status": "ok", "reason": "",
            "length": null, "optimal": null, "ratio": null, "waypoints": 0, "turning": null,
            "clearance": null, "model_ns": 0, "query_ns": 0, "model_mean_ns": 0,
            "query_mean_ns": 0, "repeats": 0, "expansions": 0, "segment_checks": 0,
            "obstacles_handled": 0, "corner_points": 0, "cells_walked": 0, "peak_bytes": null,
            "scen_optimal": null, "calibration_ns": 0, "seed_run": 1
        }))
        .unwrap()
    }

    #[test]
    fn progress_lines_without_a_row_are_dropped_on_repair() {
        let dir = tempfile::tempdir().unwrap();
        let mut sink = RecordSink::open(dir.path()).unwrap();
        let mut rec = seeded_record("p:time=0.1,seed=1");
        sink.write_progress(&rec, &[(0.1, 3.0), (0.2, 2.0)])
            .unwrap();
        sink.write(&rec, None).unwrap();
        rec.seed_run = Some(2);
        sink.write_progress(&rec, &[(0.1, 4.0)]).unwrap();
        drop(sink);
        let path = dir.path().join("progress.csv");
        let mut text = std::fs::read_to_string(&path).unwrap();
        assert_eq!(text.lines().count(), 4, "{text}");
        text.push_str("s,0,p,3,0.");
        std::fs::write(&path, &text).unwrap();
        repair(dir.path()).unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines[0], PROGRESS_HEADER);
        assert_eq!(lines.len(), 3, "{text}");
        assert!(
            lines[1..]
                .iter()
                .all(|l| l.contains("\"p:time=0.1,seed=1\",1,")),
            "{text}"
        );
    }

    #[test]
    fn repair_keeps_the_path_line_of_every_seeded_run() {
        let dir = tempfile::tempdir().unwrap();
        let mut sink = RecordSink::open(dir.path()).unwrap();
        let mut rec = seeded_record("p");
        (rec.length, rec.waypoints) = (Some(1.0), 2);
        let path = [Point::new(0.0, 0.0), Point::new(1.0, 0.0)];
        sink.write(&rec, Some(&path)).unwrap();
        rec.seed_run = Some(2);
        sink.write(&rec, Some(&path)).unwrap();
        drop(sink);
        let file = dir.path().join("paths.jsonl");
        let mut text = std::fs::read_to_string(&file).unwrap();
        text.push_str("{\"scenario\":\"s\",\"qu");
        std::fs::write(&file, &text).unwrap();
        repair(dir.path()).unwrap();
        let seeds: Vec<Option<u64>> = read_path_lines(&file)
            .unwrap()
            .iter()
            .map(|l| PathLine::parse(l).unwrap().seed_run)
            .collect();
        assert_eq!(seeds, [Some(1), Some(2)]);
    }

    #[test]
    fn escaping_ids_stay_inside_the_folder() {
        let dir = Path::new("out");
        for id in ["/some/dir/package", "../../x", "..", "."] {
            let p = scenario_path(dir, id).unwrap();
            assert_eq!(p.parent(), Some(dir.join("scenarios").as_path()), "{id}");
        }
    }
}
