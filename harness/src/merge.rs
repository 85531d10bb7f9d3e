//! `pathbench merge`: joins shard folders (`sweep --shard K/N`) into one run folder with the
//! same records, paths, scenarios and reports a single run gives. Records are written in a
//! canonical order: scenario id, query, then the config's planner order.

use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};

use reports::{COLUMNS, RunRecord, read_runs};

use crate::Error;
use crate::manifest::Manifest;
use crate::output::{committed_lines, prepare_dir, read_path_lines, write_atomic};
use crate::runner::DoneSet;

/// Merges `dirs` into `out` and draws its reports.
pub fn merge(dirs: &[PathBuf], out: &Path) -> Result<PathBuf, Error> {
    let manifests = dirs
        .iter()
        .map(|d| Manifest::read(d))
        .collect::<Result<Vec<_>, _>>()?;
    let first = &manifests[0];
    for (m, d) in manifests.iter().zip(dirs).skip(1) {
        if m.config != first.config {
            return Err(Error::usage(format!(
                "{}: its config differs from {}'s; only shards of one sweep can be merged",
                d.display(),
                dirs[0].display()
            )));
        }
    }
    let order: HashMap<&str, usize> = first
        .config
        .planners
        .iter()
        .enumerate()
        .map(|(k, p)| (p.as_str(), k))
        .collect();
    let mut records: BTreeMap<(String, usize, usize, String), RunRecord> = BTreeMap::new();
    for d in dirs {
        for r in read_runs(&d.join("runs.csv"))? {
            let key = (
                r.scenario.clone(),
                r.query,
                order.get(r.planner.as_str()).copied().unwrap_or(usize::MAX),
                r.planner.clone(),
            );
            if records.insert(key, r.clone()).is_some() {
                return Err(Error::usage(format!(
                    "{}: run ({}, query {}, {}) is recorded twice among the shards",
                    d.display(),
                    r.scenario,
                    r.query,
                    r.planner
                )));
            }
        }
    }
    prepare_dir(out, false, false)?;
    write_runs(out, records.values())
        .map_err(|e| Error::io(out.join("runs.csv"), "cannot write", e))?;
    let keys = records.values().map(RunRecord::key).collect();
    merge_paths(dirs, out, &order, &keys)?;
    copy_scenarios(dirs, out)?;
    let mut manifest = first.clone();
    manifest.shard = None;
    manifest.scenarios = manifests
        .iter()
        .flat_map(|m| m.scenarios.iter().cloned())
        .collect();
    manifest.scenarios.sort();
    manifest.complete = manifests.iter().all(|m| m.complete);
    manifest.interrupted = manifests.iter().any(|m| m.interrupted);
    manifest.command = format!("merge of {} shards", dirs.len());
    manifest.write(out)?;
    crate::report::draw_dir(out)?;
    Ok(out.to_path_buf())
}

/// Writes records as a whole `runs.csv`, atomically.
pub fn write_runs<'a>(
    dir: &Path,
    records: impl Iterator<Item = &'a RunRecord>,
) -> std::io::Result<()> {
    let mut w = csv::WriterBuilder::new()
        .has_headers(false)
        .from_writer(Vec::new());
    w.write_record(COLUMNS)?;
    for r in records {
        w.serialize(r)?;
    }
    let bytes = w
        .into_inner()
        .map_err(|e| std::io::Error::other(e.to_string()))?;
    write_atomic(&dir.join("runs.csv"), &bytes)
}

/// Joins the shards' path lines into `out/paths.jsonl`, keeping only lines whose run has a
/// record (`keys`), once each, sorted like the records.
fn merge_paths(
    dirs: &[PathBuf],
    out: &Path,
    order: &HashMap<&str, usize>,
    keys: &DoneSet,
) -> Result<(), Error> {
    let mut all = Vec::new();
    for d in dirs {
        let path = d.join("paths.jsonl");
        if !path.exists() {
            continue;
        }
        all.extend(read_path_lines(&path).map_err(|e| Error::io(&path, "cannot read", e))?);
    }
    let mut lines: Vec<((String, usize, usize), String)> = committed_lines(all, keys)
        .into_iter()
        .map(|(p, line)| {
            let rank = order.get(p.planner.as_str()).copied().unwrap_or(usize::MAX);
            ((p.scenario, p.query, rank), line)
        })
        .collect();
    lines.sort();
    let text: String = lines.into_iter().map(|(_, l)| l + "\n").collect();
    let path = out.join("paths.jsonl");
    write_atomic(&path, text.as_bytes()).map_err(|e| Error::io(&path, "cannot write", e))
}

/// Copies every shard's scenario files into `out/scenarios`, each written whole
/// ([`write_atomic`]).
fn copy_scenarios(dirs: &[PathBuf], out: &Path) -> Result<(), Error> {
    for d in dirs {
        let Ok(entries) = std::fs::read_dir(d.join("scenarios")) else {
            continue;
        };
        for e in entries.flatten() {
            let source = e.path();
            let bytes =
                std::fs::read(&source).map_err(|err| Error::io(&source, "cannot read", err))?;
            let target = out.join("scenarios").join(e.file_name());
            write_atomic(&target, &bytes).map_err(|err| Error::io(&target, "cannot write", err))?;
        }
    }
    Ok(())
}
