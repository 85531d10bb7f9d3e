//! `pathbench merge`: joins shard folders (`sweep --shard K/N`) into one run folder with the
//! same records, paths, scenarios and reports a single run gives. Records are written in a
//! canonical order: scenario id, query, then the config's planner order.

use std::collections::{BTreeMap, HashMap, HashSet};
use std::path::{Path, PathBuf};

use reports::{COLUMNS, RunRecord, read_runs};

use crate::Error;
use crate::manifest::Manifest;
use crate::output::{committed_lines, prepare_dir, read_path_lines, write_atomic};
use crate::runner::DoneSet;
use crate::sweep::Shard;

/// Merges `dirs` into `out` and draws its reports. The folders must be every shard of one
/// sweep (same config and git revision, each shard once, each complete), or one folder alone;
/// `allow_partial` merges an incomplete set anyway and records in the manifest what is missing.
pub fn merge(dirs: &[PathBuf], out: &Path, allow_partial: bool) -> Result<PathBuf, Error> {
    let manifests = dirs
        .iter()
        .map(|d| Manifest::read(d))
        .collect::<Result<Vec<_>, _>>()?;
    check_same_sweep(dirs, &manifests)?;
    let gaps = check_shard_set(dirs, &manifests)?;
    if !gaps.is_empty() {
        if !allow_partial {
            return Err(Error::usage(gaps.refusal()));
        }
        eprintln!("pathbench: warning: partial merge: {}", gaps.describe());
    }
    check_disjoint_scenarios(dirs, &manifests)?;
    check_scenario_files(dirs, &manifests)?;
    let first = &manifests[0];
    let order: HashMap<&str, usize> = first
        .config
        .planners
        .iter()
        .enumerate()
        .map(|(k, p)| (p.as_str(), k))
        .collect();
    // The seed of a randomised planner's run is part of its key: its repeats are rows.
    type Key = (String, usize, usize, String, Option<u64>);
    let mut records: BTreeMap<Key, RunRecord> = BTreeMap::new();
    for (d, m) in dirs.iter().zip(&manifests) {
        for r in read_runs(&d.join("runs.csv")).map_err(|e| Error::usage(e.to_string()))? {
            if !m.scenarios.contains(&r.scenario) {
                return Err(Error::usage(format!(
                    "{}: run ({}, query {}, {}) is of a scenario its manifest.json does not list",
                    d.join("runs.csv").display(),
                    r.scenario,
                    r.query,
                    r.planner
                )));
            }
            let key = (
                r.scenario.clone(),
                r.query,
                order.get(r.planner.as_str()).copied().unwrap_or(usize::MAX),
                r.planner.clone(),
                r.seed_run,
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
    let recorded: HashSet<(&str, usize, &str)> = records
        .values()
        .map(|r| (r.scenario.as_str(), r.query, r.planner.as_str()))
        .collect();
    for (d, m) in dirs.iter().zip(&manifests) {
        if m.complete {
            check_every_run_recorded(d, m, &recorded)?;
        }
    }
    let path_lines = check_path_lines(dirs, &manifests, records.values())?;
    prepare_dir(out, false, false)?;
    write_runs(out, records.values())
        .map_err(|e| Error::io(out.join("runs.csv"), "cannot write", e))?;
    let keys = records.values().map(RunRecord::key).collect();
    merge_paths(path_lines, out, &order, &keys)?;
    merge_progress(dirs, out)?;
    copy_scenarios(dirs, out)?;
    let mut manifest = first.clone();
    manifest.shard = None;
    manifest.scenarios = manifests
        .iter()
        .flat_map(|m| m.scenarios.iter().cloned())
        .collect();
    manifest.scenarios.sort();
    manifest.complete = gaps.is_empty() && manifests.iter().all(|m| m.complete);
    manifest.missing_shards = gaps.missing;
    manifest.incomplete_shards = gaps.incomplete;
    manifest.interrupted = manifests.iter().any(|m| m.interrupted);
    manifest.command = format!("merge of {} shards", dirs.len());
    manifest.write(out)?;
    crate::report::draw_dir(out)?;
    Ok(out.to_path_buf())
}

/// Refuses folders whose config or git revision differs from the first folder's.
fn check_same_sweep(dirs: &[PathBuf], manifests: &[Manifest]) -> Result<(), Error> {
    let first = &manifests[0];
    for (m, d) in manifests.iter().zip(dirs).skip(1) {
        if m.config != first.config {
            return Err(Error::usage(format!(
                "{}: its config differs from {}'s; only shards of one sweep can be merged",
                d.display(),
                dirs[0].display()
            )));
        }
        if m.git_revision != first.git_revision {
            return Err(Error::usage(format!(
                "{}: git revision {} differs from {}'s {}; only shards run by one build can be \
                 merged",
                d.display(),
                m.git_revision,
                dirs[0].display(),
                first.git_revision
            )));
        }
    }
    Ok(())
}

/// What a set of shard folders lacks: shards not given, and shards given whose run did not
/// complete (both as `K/N`).
#[derive(Debug, Default)]
struct Gaps {
    missing: Vec<String>,
    incomplete: Vec<String>,
}

impl Gaps {
    fn is_empty(&self) -> bool {
        self.missing.is_empty() && self.incomplete.is_empty()
    }

    /// `missing shards 3/3; shards that did not complete: 2/3`.
    fn describe(&self) -> String {
        let mut parts = Vec::new();
        if !self.missing.is_empty() {
            parts.push(format!("missing shards {}", self.missing.join(", ")));
        }
        if !self.incomplete.is_empty() {
            parts.push(format!(
                "shards that did not complete (interrupted, failed or still running): {}",
                self.incomplete.join(", ")
            ));
        }
        parts.join("; ")
    }

    /// The error of a merge without `--allow-partial`.
    fn refusal(&self) -> String {
        format!(
            "{}; give every shard folder of the sweep, each complete (rerun a shard with `sweep \
             ... --shard K/N --resume --out ITS_FOLDER`), or pass --allow-partial to merge these \
             anyway (the manifest then says \"complete\": false)",
            self.describe()
        )
    }
}

/// Checks that `manifests` are distinct shards `K/N` of one count, or a single unsharded run,
/// and returns the shards missing or incomplete.
fn check_shard_set(dirs: &[PathBuf], manifests: &[Manifest]) -> Result<Gaps, Error> {
    let mut gaps = Gaps::default();
    let mut seen: BTreeMap<usize, &Path> = BTreeMap::new();
    let mut count = None;
    for (m, d) in manifests.iter().zip(dirs) {
        let Some(text) = &m.shard else {
            if dirs.len() > 1 {
                return Err(Error::usage(format!(
                    "{}: not a shard (its manifest.json has no shard); only the shard folders \
                     of one sweep (--shard K/N) can be merged",
                    d.display()
                )));
            }
            if !m.complete {
                gaps.incomplete.push(d.display().to_string());
            }
            return Ok(gaps);
        };
        let shard = Shard::parse(text).map_err(|_| {
            Error::usage(format!(
                "{}: shard: `{text}` is not K/N",
                d.join("manifest.json").display()
            ))
        })?;
        let (n, from) = *count.get_or_insert((shard.count, d));
        if shard.count != n {
            return Err(Error::usage(format!(
                "{}: shard {text} is of {} shards but {} is of {n}; only the shards of one \
                 sweep can be merged",
                d.display(),
                shard.count,
                from.display()
            )));
        }
        if let Some(other) = seen.insert(shard.index, d) {
            return Err(Error::usage(format!(
                "shard {text} is given twice: {} and {}",
                other.display(),
                d.display()
            )));
        }
        if !m.complete {
            gaps.incomplete.push(text.clone());
        }
    }
    let n = count.map_or(0, |(n, _)| n);
    gaps.missing = (1..=n)
        .filter(|k| !seen.contains_key(k))
        .map(|k| format!("{k}/{n}"))
        .collect();
    Ok(gaps)
}

/// Refuses a scenario listed by two folders' manifests.
fn check_disjoint_scenarios(dirs: &[PathBuf], manifests: &[Manifest]) -> Result<(), Error> {
    let mut owner: HashMap<&str, &Path> = HashMap::new();
    for (m, d) in manifests.iter().zip(dirs) {
        for id in &m.scenarios {
            if let Some(other) = owner.insert(id, d) {
                return Err(Error::usage(format!(
                    "scenario {id} is in both {} and {}: the shards overlap",
                    other.display(),
                    d.display()
                )));
            }
        }
    }
    Ok(())
}

/// Refuses a folder whose manifest lists a scenario without its file in `scenarios/`, before
/// anything is written: the merged folder's reports read them.
fn check_scenario_files(dirs: &[PathBuf], manifests: &[Manifest]) -> Result<(), Error> {
    for (m, d) in manifests.iter().zip(dirs) {
        for id in &m.scenarios {
            let path = crate::output::scenario_path(d, id)?;
            if !path.is_file() {
                return Err(Error::usage(format!(
                    "{}: scenario {id} is listed in {}'s manifest.json but its file is missing",
                    path.display(),
                    d.display()
                )));
            }
        }
    }
    Ok(())
}

/// Refuses a folder whose manifest says it completed while a run of it has no row: every query
/// of every scenario it lists (counted in its scenario file) must have a row of every planner of
/// the config. `recorded` holds the (scenario, query, planner) of every folder's rows.
fn check_every_run_recorded(
    dir: &Path,
    manifest: &Manifest,
    recorded: &HashSet<(&str, usize, &str)>,
) -> Result<(), Error> {
    #[derive(serde::Deserialize)]
    struct Queries {
        queries: Vec<serde::de::IgnoredAny>,
    }
    for id in &manifest.scenarios {
        let path = crate::output::scenario_path(dir, id)?;
        let text = scenarios::files::read_text_bounded(&path)
            .map_err(|e| Error::io(&path, "cannot read", e))?;
        let count = serde_json::from_str::<Queries>(&text)
            .map_err(|e| Error::input(&path, format!("its queries do not parse: {e}")))?
            .queries
            .len();
        for query in 0..count {
            for planner in &manifest.config.planners {
                if !recorded.contains(&(id.as_str(), query, planner.as_str())) {
                    return Err(Error::usage(format!(
                        "{}: has no row of ({id}, query {query}, {planner}) though its \
                         manifest.json says the run completed",
                        dir.join("runs.csv").display()
                    )));
                }
            }
        }
    }
    Ok(())
}

/// Refuses a `paths.jsonl` line that does not parse, naming the file and line, and a run with a
/// row but no path line (every run writes its path line before its row): a shard's files are
/// whole (a partial last line is cut when a run is resumed), so either is damage the merge
/// would otherwise pass on as a run without its path. The last line of a run that did not
/// complete (merged with `--allow-partial`) may be partial: it is dropped. Returns every
/// folder's lines, read once, for [`merge_paths`].
fn check_path_lines<'a>(
    dirs: &[PathBuf],
    manifests: &[Manifest],
    records: impl Iterator<Item = &'a RunRecord>,
) -> Result<Vec<String>, Error> {
    let mut all = Vec::new();
    let mut keys = Vec::with_capacity(dirs.len());
    for (d, manifest) in dirs.iter().zip(manifests) {
        let path = d.join("paths.jsonl");
        let lines = if path.exists() {
            read_path_lines(&path).map_err(|e| Error::io(&path, "cannot read", e))?
        } else {
            Vec::new()
        };
        let mut found = HashSet::new();
        for (k, line) in lines.iter().enumerate() {
            match reports::PathLine::parse(line) {
                Ok(parsed) => {
                    found.insert(parsed.key());
                }
                // A run that did not complete may have been cut in the middle of its last line.
                Err(_) if k + 1 == lines.len() && !manifest.complete => {}
                Err(e) => {
                    return Err(Error::Input {
                        file: path.clone(),
                        line: Some(k + 1),
                        field: None,
                        message: format!("not a path line: {e}"),
                    });
                }
            }
        }
        keys.push(found);
        all.extend(lines);
    }
    let owner: HashMap<&str, usize> = manifests
        .iter()
        .enumerate()
        .flat_map(|(k, m)| m.scenarios.iter().map(move |id| (id.as_str(), k)))
        .collect();
    for r in records {
        let Some(&k) = owner.get(r.scenario.as_str()) else {
            continue;
        };
        if !keys[k].contains(&r.key()) {
            return Err(Error::usage(format!(
                "{}: run ({}, query {}, {}) has a row in runs.csv but no path line",
                dirs[k].join("paths.jsonl").display(),
                r.scenario,
                r.query,
                r.planner
            )));
        }
    }
    Ok(all)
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

/// Joins the shards' path lines `all` into `out/paths.jsonl`, keeping only lines whose run has a
/// record (`keys`), once each, sorted like the records.
fn merge_paths(
    all: Vec<String>,
    out: &Path,
    order: &HashMap<&str, usize>,
    keys: &DoneSet,
) -> Result<(), Error> {
    type Order = (String, usize, usize, Option<u64>);
    let mut lines: Vec<(Order, String)> = committed_lines(all, keys)
        .into_iter()
        .map(|(p, line)| {
            let rank = order.get(p.planner.as_str()).copied().unwrap_or(usize::MAX);
            ((p.scenario, p.query, rank, p.seed_run), line)
        })
        .collect();
    lines.sort();
    let text: String = lines.into_iter().map(|(_, l)| l + "\n").collect();
    let path = out.join("paths.jsonl");
    write_atomic(&path, text.as_bytes()).map_err(|e| Error::io(&path, "cannot write", e))
}

/// Joins the shards' `progress.csv` lines (shards hold distinct scenarios) into
/// `out/progress.csv`, written whole; nothing when no shard has one.
fn merge_progress(dirs: &[PathBuf], out: &Path) -> Result<(), Error> {
    let mut text = String::new();
    for d in dirs {
        let path = d.join("progress.csv");
        let Ok(body) = std::fs::read_to_string(&path) else {
            continue;
        };
        let mut lines = body.lines();
        let header = lines.next().unwrap_or(crate::output::PROGRESS_HEADER);
        if text.is_empty() {
            text = format!("{header}\n");
        }
        for l in lines {
            text.push_str(l);
            text.push('\n');
        }
    }
    if text.is_empty() {
        return Ok(());
    }
    let path = out.join("progress.csv");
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
