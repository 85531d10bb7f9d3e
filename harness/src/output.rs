//! The output folder of a run: streaming, loss-free `runs.csv` and `paths.jsonl` (every row
//! written and flushed as its run finishes), `--resume` support, and whole-file outputs written
//! to a temporary name and renamed so a reader never sees half a file.

use std::fs::{File, OpenOptions};
use std::io::{BufRead, BufReader, Read, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};

use reports::{COLUMNS, RunRecord};
use scenarios::Point;

use crate::runner::DoneSet;

/// Writes `bytes` to `path` through a temporary file in the same folder and a rename.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let tmp = path.with_extension(format!(
        "{}.tmp",
        path.extension().and_then(|e| e.to_str()).unwrap_or("out")
    ));
    {
        let mut f = File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
    }
    std::fs::rename(&tmp, path)
}

/// Prepares an output folder: creates it (and `scenarios/`), checks it is writable, and refuses
/// to reuse one that already holds records unless `resume` is set.
pub fn prepare_dir(dir: &Path, resume: bool) -> Result<(), String> {
    let shown = dir.display();
    std::fs::create_dir_all(dir.join("scenarios"))
        .map_err(|e| format!("{shown}: cannot create the output folder: {e}"))?;
    let probe = dir.join(".pathbench-write-test");
    File::create(&probe)
        .and_then(|_| std::fs::remove_file(&probe))
        .map_err(|e| format!("{shown}: the output folder is not writable: {e}"))?;
    if !resume && dir.join("runs.csv").exists() {
        return Err(format!(
            "{shown} already holds runs.csv: pass --resume to complete that run, or choose another --out"
        ));
    }
    Ok(())
}

/// The streaming writers of `runs.csv` and `paths.jsonl`.
pub struct RecordSink {
    runs: csv::Writer<File>,
    paths: File,
}

impl RecordSink {
    /// Opens (appending) the two files in `dir`. A trailing partial line left by an interrupted
    /// run is cut off first, and the header is written when `runs.csv` is new.
    pub fn open(dir: &Path) -> std::io::Result<RecordSink> {
        let runs_path = dir.join("runs.csv");
        let paths_path = dir.join("paths.jsonl");
        truncate_partial_line(&runs_path)?;
        truncate_partial_line(&paths_path)?;
        let fresh = std::fs::metadata(&runs_path).map_or(true, |m| m.len() == 0);
        let file = OpenOptions::new()
            .create(true)
            .append(true)
            .open(&runs_path)?;
        let mut runs = csv::WriterBuilder::new()
            .has_headers(false)
            .from_writer(file);
        if fresh {
            runs.write_record(COLUMNS)?;
            runs.flush()?;
        }
        let paths = OpenOptions::new()
            .create(true)
            .append(true)
            .open(&paths_path)?;
        Ok(RecordSink { runs, paths })
    }

    /// Writes one run's record and path line, and flushes both.
    pub fn write(&mut self, record: &RunRecord, path: Option<&[Point]>) -> std::io::Result<()> {
        let line = path_line(record, path);
        self.paths.write_all(line.as_bytes())?;
        self.paths.flush()?;
        self.runs.serialize(record)?;
        self.runs.flush()
    }
}

/// The `paths.jsonl` line of a run.
pub fn path_line(record: &RunRecord, path: Option<&[Point]>) -> String {
    let pts: Vec<[f64; 2]> = path.unwrap_or(&[]).iter().map(|p| [p.x, p.y]).collect();
    let value = serde_json::json!({
        "scenario": record.scenario,
        "query": record.query,
        "planner": record.planner,
        "status": record.status.name(),
        "length": record.length,
        "path": pts,
    });
    format!("{value}\n")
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

/// The keys of the runs already in `dir/runs.csv` (empty when there is none).
pub fn done_keys(dir: &Path) -> Result<DoneSet, String> {
    let path = dir.join("runs.csv");
    if !path.exists() {
        return Ok(DoneSet::new());
    }
    truncate_partial_line(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let records = reports::read_runs(&path).map_err(|e| e.to_string())?;
    Ok(records.iter().map(RunRecord::key).collect())
}

/// Lines of `paths.jsonl` whose key is in `keep` (used by merge), in file order.
pub fn read_path_lines(path: &Path) -> std::io::Result<Vec<String>> {
    let f = File::open(path)?;
    BufReader::new(f).lines().collect()
}

/// `dir/scenarios/<id>.json`.
pub fn scenario_path(dir: &Path, id: &str) -> PathBuf {
    dir.join("scenarios").join(format!("{id}.json"))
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
        prepare_dir(dir.path(), false).unwrap();
        std::fs::write(dir.path().join("runs.csv"), "x\n").unwrap();
        let err = prepare_dir(dir.path(), false).unwrap_err();
        assert!(err.contains("pass --resume"), "{err}");
        prepare_dir(dir.path(), true).unwrap();
    }

    #[test]
    fn atomic_write_leaves_no_temp() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("m.json");
        write_atomic(&p, b"{}").unwrap();
        assert_eq!(std::fs::read(&p).unwrap(), b"{}");
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
    }
}
