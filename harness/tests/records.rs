//! The record files of a run folder under faults: a write that fails at any byte, then a
//! reopen (as `--resume` does), must leave `runs.csv` and `paths.jsonl` holding the same runs,
//! once each.

use std::fs::{File, OpenOptions};
use std::io::Write;
use std::path::Path;

use harness::output::{RecordSink, done_keys, path_line, read_path_lines};
use reports::{COLUMNS, PathLine, RunRecord};
use scenarios::Point;

/// A run's `(scenario, query, planner, seed_run)`.
type Key = reports::record::RunKey;

/// A writer whose shared byte budget runs out: it writes what the budget allows, then fails,
/// as a process killed (or a disk filled) between two bytes would.
struct Faulty {
    file: File,
    left: std::rc::Rc<std::cell::Cell<usize>>,
}

impl Write for Faulty {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        let n = buf.len().min(self.left.get());
        if n == 0 && !buf.is_empty() {
            return Err(std::io::Error::other("injected fault"));
        }
        let n = self.file.write(&buf[..n])?;
        self.left.set(self.left.get() - n);
        Ok(n)
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.file.flush()
    }
}

fn record(query: usize, planner: &str) -> RunRecord {
    let line = format!(
        "{}\ns,mixed,3,1,7,{query},{planner},ok,,1.5,1.5,1,2,0,0.5,1,2,1,2,1,3,4,5,6,7,8,,9\n",
        COLUMNS[..28].join(",")
    );
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("r.csv"), line).unwrap();
    reports::read_runs(&dir.path().join("r.csv"))
        .unwrap()
        .remove(0)
}

/// Every key of `runs.csv` and of `paths.jsonl`, in file order.
fn keys_of(dir: &Path) -> (Vec<Key>, Vec<Key>) {
    let runs = reports::read_runs(&dir.join("runs.csv"))
        .unwrap()
        .iter()
        .map(RunRecord::key)
        .collect();
    let paths = read_path_lines(&dir.join("paths.jsonl"))
        .unwrap_or_default()
        .iter()
        .map(|l| PathLine::parse(l).expect("a whole path line").key())
        .collect();
    (runs, paths)
}

#[test]
fn a_fault_at_every_byte_leaves_matching_files() {
    let records = [
        record(0, "astar"),
        record(0, "visgraph"),
        record(1, "astar"),
    ];
    let pts = [Point::new(0.5, 0.5), Point::new(2.0, 1.0)];
    let total = {
        let dir = tempfile::tempdir().unwrap();
        let mut sink = RecordSink::open(dir.path()).unwrap();
        for r in &records {
            sink.write(r, Some(&pts)).unwrap();
        }
        let len = |f: &str| std::fs::metadata(dir.path().join(f)).unwrap().len();
        (len("runs.csv") + len("paths.jsonl")) as usize
    };
    for budget in 0..=total {
        let dir = tempfile::tempdir().unwrap();
        let left = std::rc::Rc::new(std::cell::Cell::new(budget));
        let wrap = |file| Faulty {
            file,
            left: left.clone(),
        };
        if let Ok(mut sink) = RecordSink::open_with(dir.path(), wrap) {
            let _ = records.iter().try_for_each(|r| sink.write(r, Some(&pts)));
        }
        // Reopen as a resume does, then finish the runs not recorded.
        let done = done_keys(dir.path()).unwrap();
        let mut sink = RecordSink::open(dir.path()).unwrap();
        let (runs, paths) = keys_of(dir.path());
        assert_eq!(runs, paths, "after a fault at byte {budget}");
        for r in records.iter().filter(|r| !done.contains(&r.key())) {
            sink.write(r, Some(&pts)).unwrap();
        }
        let (runs, paths) = keys_of(dir.path());
        let all: Vec<_> = records.iter().map(RunRecord::key).collect();
        let mut sorted = runs.clone();
        sorted.sort();
        assert_eq!(
            sorted, all,
            "runs.csv after resuming a fault at byte {budget}"
        );
        assert_eq!(runs, paths, "after resuming a fault at byte {budget}");
    }
}

#[test]
fn orphan_and_repeated_path_lines_are_dropped() {
    let dir = tempfile::tempdir().unwrap();
    let r = record(0, "astar");
    let orphan = record(1, "astar");
    let mut sink = RecordSink::open(dir.path()).unwrap();
    sink.write(&r, None).unwrap();
    drop(sink);
    let line = path_line(&r, None).to_line() + &path_line(&orphan, None).to_line();
    let mut f = OpenOptions::new()
        .append(true)
        .open(dir.path().join("paths.jsonl"))
        .unwrap();
    f.write_all(line.as_bytes()).unwrap();
    drop(RecordSink::open(dir.path()).unwrap());
    let (runs, paths) = keys_of(dir.path());
    assert_eq!(runs, vec![r.key()]);
    assert_eq!(paths, vec![r.key()]);
}
