//! A whole sweep: the scenarios a config asks for (generated or read from MovingAI files), the
//! output folder, the runner on the rayon pool with a progress bar, and the reports at the end.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Duration;

use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use reports::OptimalStatus;
use scenarios::generators::{Family, GenParams, generate};
use scenarios::movingai::{MovingAiMap, ScenEntry, cell_centre, corner_point, read_scen};
use scenarios::{Query, Scenario};

use crate::config::{Endpoints, SweepConfig, resolve};
use crate::manifest::check_resume;
use crate::output::{
    RecordSink, check_unique_ids, done_keys, prepare_dir, scenario_path, write_atomic,
};
use crate::runner::{Runner, SweepItem};
use crate::{Error, registry};

/// Which slice of the sweep this process runs: shard `index` (1-based) of `count`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// 1-based shard number.
    pub index: usize,
    /// Number of shards.
    pub count: usize,
}

impl Shard {
    /// Parses `K/N` with `1 <= K <= N`.
    pub fn parse(s: &str) -> Result<Shard, Error> {
        let bad = || {
            Error::config(
                "--shard",
                format!("expected K/N with 1 <= K <= N, got `{s}`"),
            )
        };
        let (k, n) = s.split_once('/').ok_or_else(bad)?;
        let (index, count) = (
            k.trim().parse().map_err(|_| bad())?,
            n.trim().parse().map_err(|_| bad())?,
        );
        if index == 0 || count == 0 || index > count {
            return Err(bad());
        }
        Ok(Shard { index, count })
    }

    /// Resolves the `--shard` text: `K/N`, or `auto` for the job array this process runs in.
    /// `auto` reads Slurm's `SLURM_ARRAY_TASK_ID` and `SLURM_ARRAY_TASK_COUNT`, counting from
    /// `SLURM_ARRAY_TASK_MIN` (0 when unset), or else a Kubernetes Indexed Job's 0-based
    /// `JOB_COMPLETION_INDEX` with `count` (`--shard-count`) shards. `count` is refused
    /// without `auto`, and with Slurm when it differs from the array's task count. `env` looks
    /// a variable up (`std::env::var` outside tests).
    pub fn resolve(
        spec: &str,
        count: Option<usize>,
        env: impl Fn(&str) -> Option<String>,
    ) -> Result<Shard, Error> {
        if spec.trim() != "auto" {
            if count.is_some() {
                return Err(Error::usage("--shard-count: only with --shard auto"));
            }
            return Shard::parse(spec);
        }
        Shard::auto(count, env).map_err(Error::usage)
    }

    /// The shard of the job array the environment describes (see [`Shard::resolve`]).
    fn auto(count: Option<usize>, env: impl Fn(&str) -> Option<String>) -> Result<Shard, String> {
        if let Some(id) = env("SLURM_ARRAY_TASK_ID") {
            return Shard::from_slurm(&id, count, &env);
        }
        if let Some(index) = env("JOB_COMPLETION_INDEX") {
            let index = env_number("JOB_COMPLETION_INDEX", &index)?;
            let count = count.ok_or(
                "--shard auto: JOB_COMPLETION_INDEX is set but --shard-count is not; pass \
                 --shard-count with the Indexed Job's completions",
            )?;
            return Shard::checked(index + 1, count, "JOB_COMPLETION_INDEX");
        }
        Err(
            "--shard auto: no job array found: none of SLURM_ARRAY_TASK_ID (Slurm, with \
             SLURM_ARRAY_TASK_COUNT and SLURM_ARRAY_TASK_MIN) or JOB_COMPLETION_INDEX \
             (Kubernetes Indexed Job, with --shard-count) is set"
                .into(),
        )
    }

    /// Shard `id - SLURM_ARRAY_TASK_MIN + 1` of `SLURM_ARRAY_TASK_COUNT`.
    fn from_slurm(
        id: &str,
        count: Option<usize>,
        env: &impl Fn(&str) -> Option<String>,
    ) -> Result<Shard, String> {
        let id = env_number("SLURM_ARRAY_TASK_ID", id)?;
        let tasks = env("SLURM_ARRAY_TASK_COUNT")
            .ok_or("--shard auto: SLURM_ARRAY_TASK_ID is set but SLURM_ARRAY_TASK_COUNT is not")?;
        let tasks = env_number("SLURM_ARRAY_TASK_COUNT", &tasks)?;
        let min = match env("SLURM_ARRAY_TASK_MIN") {
            Some(v) => env_number("SLURM_ARRAY_TASK_MIN", &v)?,
            None => 0,
        };
        if let Some(n) = count.filter(|n| *n != tasks) {
            return Err(format!(
                "--shard-count: {n} differs from SLURM_ARRAY_TASK_COUNT={tasks}"
            ));
        }
        let index = id.checked_sub(min).ok_or_else(|| {
            format!("--shard auto: SLURM_ARRAY_TASK_ID={id} is below SLURM_ARRAY_TASK_MIN={min}")
        })?;
        Shard::checked(index + 1, tasks, "SLURM_ARRAY_TASK_ID")
    }

    /// Shard `index` of `count`, refused (naming the variable `from`) unless `1 <= index <=
    /// count`.
    fn checked(index: usize, count: usize, from: &str) -> Result<Shard, String> {
        if index == 0 || count == 0 || index > count {
            return Err(format!(
                "--shard auto: {from} gives shard {index} of {count}, outside 1..={count}"
            ));
        }
        Ok(Shard { index, count })
    }

    /// True when scenario number `k` (in sweep order) belongs to this shard.
    pub fn owns(&self, k: usize) -> bool {
        k % self.count == self.index - 1
    }
}

/// The value of environment variable `name` as a count; an error names the variable and value.
fn env_number(name: &str, value: &str) -> Result<usize, String> {
    value
        .trim()
        .parse()
        .map_err(|_| format!("--shard auto: {name}=`{value}` is not a whole number at least 0"))
}

/// The seed of map `map` of `family` at `count` obstacles: the base seed mixed with the three
/// (SplitMix64), so every map of a sweep differs and a map's seed does not depend on which other
/// counts or families are swept.
pub fn map_seed(base: u64, family: &str, count: usize, map: usize) -> u64 {
    let tag = family.bytes().fold(0xcbf2_9ce4_8422_2325_u64, |h, b| {
        (h ^ b as u64).wrapping_mul(0x100_0000_01b3)
    });
    splitmix(base ^ splitmix(tag ^ splitmix((count as u64) << 32 | map as u64)))
}

fn splitmix(x: u64) -> u64 {
    let mut z = x.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// One scenario of a sweep before it is run: a generated map is kept as its parameters and
/// generated again by the worker that runs it (generation is deterministic), so a sweep holds
/// one world per worker, not one per map; a scenario read from files is held whole.
#[derive(Debug, Clone)]
pub struct ItemSource {
    /// The scenario id.
    pub id: String,
    /// How many queries the scenario has.
    pub queries: usize,
    kind: SourceKind,
}

#[derive(Debug, Clone)]
enum SourceKind {
    /// A generated map: its parameters and its index among the maps of its count.
    Generated { params: GenParams, map: usize },
    /// A scenario read from files (MovingAI, an imported map) or given whole.
    Ready(SweepItem),
}

impl ItemSource {
    /// The source of an item already built.
    pub fn ready(item: SweepItem) -> ItemSource {
        ItemSource {
            id: item.scenario.id.clone(),
            queries: item.scenario.queries.len(),
            kind: SourceKind::Ready(item),
        }
    }

    /// The source of the generated map `params` describe (`map`: its index, for messages),
    /// checked by generating it once: an error names the family, count and map.
    fn generated(params: GenParams, map: usize, max_memory_mb: u64) -> Result<ItemSource, Error> {
        let item = generated_item(&params, map)?;
        check_memory(&item, max_memory_mb)?;
        Ok(ItemSource {
            id: item.scenario.id.clone(),
            queries: item.scenario.queries.len(),
            kind: SourceKind::Generated { params, map },
        })
    }

    /// The sweep item: the generated map (generated now) or the one held.
    pub fn build(&self) -> Result<SweepItem, Error> {
        match &self.kind {
            SourceKind::Generated { params, map } => generated_item(params, *map),
            SourceKind::Ready(item) => Ok(item.clone()),
        }
    }
}

/// The item of the generated map `params` describe; an error names the family, count and
/// `map` index.
fn generated_item(params: &GenParams, map: usize) -> Result<SweepItem, Error> {
    let scenario = generate(params).map_err(|e| {
        Error::usage(format!(
            "{} with {} obstacles, map {map}: {e}",
            params.family.name(),
            params.obstacles
        ))
    })?;
    Ok(SweepItem::new(scenario, params.obstacles))
}

/// `Err` naming the scenario when its world's grid would take more than `max_memory_mb`.
fn check_memory(item: &SweepItem, max_memory_mb: u64) -> Result<(), Error> {
    scenarios::check_memory(&item.scenario.world, max_memory_mb)
        .map_err(|e| Error::usage(format!("{}: {e}", item.scenario.id)))
}

/// Every scenario the config asks for, in sweep order; relative MovingAI paths are resolved
/// against `base` (the config file's folder, or [`crate::config::preset_base`] for a preset).
/// Every generated map is generated once here (in parallel) so that a map that cannot be
/// generated is an error before anything is written; only its parameters are kept.
pub fn build_items(cfg: &SweepConfig, base: &Path) -> Result<Vec<ItemSource>, Error> {
    let mut generated = Vec::new();
    for name in &cfg.families {
        let family = Family::from_name(name)
            .ok_or_else(|| Error::config("families", format!("unknown family `{name}`")))?;
        for &count in &cfg.obstacles {
            for map in 0..cfg.maps {
                let mut params =
                    GenParams::new(family, count, map_seed(cfg.seed, name, count, map));
                params.width = cfg.width;
                params.height = cfg.height;
                params.cell_size = cfg.cell_size;
                params.queries = cfg.queries;
                if let Some(c) = cfg.min_clearance {
                    params.min_clearance = c;
                }
                if let Some(s) = cfg.min_separation {
                    params.min_separation = s;
                }
                params.robot_radius = cfg.robot_radius();
                generated.push((params, map));
            }
        }
    }
    let max_memory_mb = cfg.max_memory_mb();
    let mut items = generated
        .into_par_iter()
        .map(|(params, map)| ItemSource::generated(params, map, max_memory_mb))
        .collect::<Vec<_>>()
        .into_iter()
        .collect::<Result<Vec<_>, _>>()?;
    let mut files = Vec::new();
    for spec in &cfg.movingai {
        files.push(movingai_item(
            &resolve(base, &spec.map),
            &resolve(base, &spec.scen),
            spec.limit,
            spec.endpoints,
        )?);
    }
    for spec in &cfg.map_files {
        let path = resolve(base, &spec.file);
        files.push(crate::import::map_item(
            spec,
            &path,
            cfg.seed,
            cfg.robot_radius(),
        )?);
    }
    for it in files {
        check_memory(&it, max_memory_mb)?;
        items.push(ItemSource::ready(it));
    }
    Ok(items)
}

/// A MovingAI map and its `.scen` rows as one sweep item: start and goal at the centres of their
/// cells, or with [`Endpoints::Corners`] at the cells' integer top-left corners (GPPC's
/// any-angle convention, `(x, H - y)`; `x` may then be `W` and `y` be `H`), the file's optimal
/// length kept as `scen_optimal` and its bucket as `scen_bucket`. The scenario id is
/// `movingai-<map file stem>`, kept as it is (files named after it are escaped, so `m.1` and
/// `m_1` stay apart); a stem breaking the id rules is an error naming the map file.
pub fn movingai_item(
    map_path: &Path,
    scen_path: &Path,
    limit: Option<usize>,
    endpoints: Endpoints,
) -> Result<SweepItem, Error> {
    let map = MovingAiMap::read(map_path)?;
    let rows = read_scen(scen_path)?;
    if rows.is_empty() {
        return Err(Error::input(
            scen_path,
            "holds no scenario rows, only its header",
        ));
    }
    if limit == Some(0) {
        return Err(Error::config("limit", "at least 1 scenario row"));
    }
    let at_row = |line: usize, field: &str, message: String| Error::Input {
        file: scen_path.to_path_buf(),
        line: Some(line),
        field: Some(field.to_string()),
        message,
    };
    warn_other_map(&rows, map_path, scen_path);
    let rows = &rows[..limit.unwrap_or(rows.len()).min(rows.len())];
    let mut queries = Vec::with_capacity(rows.len());
    for r in rows {
        if (r.map_width, r.map_height) != (map.width, map.height) {
            return Err(at_row(
                r.line,
                "width/height",
                format!(
                    "the row says {} x {}, the map is {} x {}",
                    r.map_width, r.map_height, map.width, map.height
                ),
            ));
        }
        if endpoints == Endpoints::Centres {
            check_cells(&map, r).map_err(|(what, msg)| at_row(r.line, what, msg))?;
        }
        queries.push(row_query(&map, r, endpoints));
    }
    let world = map.to_world();
    let obstacles = world.obstacles().len();
    let stem = map_path
        .file_stem()
        .map_or("map".into(), |s| s.to_string_lossy());
    let scenario = Scenario::new(format!("movingai-{stem}"), "movingai", 0, world, queries)
        .map_err(|e| match e {
            scenarios::WorldError::Id(_) => Error::input(map_path, e.to_string()),
            _ => Error::input(scen_path, e.to_string()),
        })?;
    let mut item = SweepItem::new(scenario, obstacles);
    item.scen_optimal = rows.iter().map(|r| Some(r.optimal)).collect();
    item.scen_bucket = rows.iter().map(|r| u32::try_from(r.bucket).ok()).collect();
    item.endpoints = endpoints;
    Ok(item)
}

/// `Err((field, message))` unless the row's start and goal are passable cells of `map`.
fn check_cells(map: &MovingAiMap, r: &ScenEntry) -> Result<(), (&'static str, String)> {
    for (what, (x, y)) in [("start", r.start), ("goal", r.goal)] {
        if x >= map.width || y >= map.height {
            let msg = format!(
                "cell ({x}, {y}) is outside the {} x {} map",
                map.width, map.height
            );
            return Err((what, msg));
        }
        if !map.is_passable(x, y) {
            return Err((what, format!("cell ({x}, {y}) is blocked in the map")));
        }
    }
    Ok(())
}

/// The world query of `.scen` row `r` with its endpoints placed as `endpoints` says.
fn row_query(map: &MovingAiMap, r: &ScenEntry, endpoints: Endpoints) -> Query {
    let at = |(x, y): (usize, usize)| match endpoints {
        Endpoints::Centres => cell_centre(map.height, x, y),
        Endpoints::Corners => corner_point(map.height, x as f64, y as f64),
    };
    Query {
        start: at(r.start),
        goal: at(r.goal),
    }
}

/// Grows `item`'s world for a disc robot of radius `r` (nothing for `r = 0`): the planners
/// then plan in [`SweepItem::planning_world`].
pub fn grow_for_robot(item: &mut SweepItem, r: f64) -> Result<(), Error> {
    if r <= 0.0 {
        return Ok(());
    }
    let grown = item.scenario.world.grown(r).map_err(|e| {
        Error::usage(format!(
            "{}: cannot grow the obstacles by {r}: {e}",
            item.scenario.id
        ))
    })?;
    item.planning_world = Some(Arc::new(grown));
    Ok(())
}

/// How much longer than the run's time limit an external planner may stay silent before its
/// child is killed (the harness's own deadline, which records `timeout`, comes first).
const EXTERNAL_REPLY_SLACK: Duration = Duration::from_secs(1);

/// Warns (stderr) when the `.scen` file's map column names another file than `map_path`: the
/// rows are checked against the map given, so a wrong pairing shows as blocked cells or
/// mismatched lengths.
fn warn_other_map(rows: &[scenarios::movingai::ScenEntry], map_path: &Path, scen_path: &Path) {
    let given = map_path.file_name().and_then(|s| s.to_str()).unwrap_or("");
    let named = |r: &&scenarios::movingai::ScenEntry| {
        Path::new(&r.map)
            .file_name()
            .and_then(|s| s.to_str())
            .unwrap_or("")
            .to_string()
    };
    if let Some(r) = rows.iter().find(|r| named(r) != given) {
        eprintln!(
            "pathbench: warning: {}:{}: map: the row names `{}`, but the map given is `{given}`",
            scen_path.display(),
            r.line,
            r.map
        );
    }
}

/// The per-call time limit of `seconds` (validated positive); saturates instead of panicking
/// on a value too large for a [`Duration`].
pub fn time_limit(seconds: f64) -> Duration {
    Duration::try_from_secs_f64(seconds).unwrap_or(Duration::MAX)
}

/// What running a sweep needs besides its config.
pub struct SweepOptions {
    /// The output folder.
    pub out: PathBuf,
    /// Complete an interrupted run in `out`.
    pub resume: bool,
    /// This process's slice.
    pub shard: Option<Shard>,
    /// Worker threads (0: one per core).
    pub threads: usize,
    /// The command line, for the manifest.
    pub command: String,
}

/// Runs a sweep into `opts.out`: each worker builds the items it takes (a generated map is
/// generated there, and dropped when its runs are done), records stream as runs finish, and
/// the reports are drawn at the end.
pub fn run_sweep(
    cfg: &SweepConfig,
    items: Vec<ItemSource>,
    opts: &SweepOptions,
    stop: Arc<AtomicBool>,
) -> Result<(), Error> {
    // Everything that can refuse the sweep without reading `out` (an external planner that
    // fails its handshake, two scenarios with one id) is checked before `out` is created.
    let reply_limit = time_limit(cfg.timeout_s).saturating_add(EXTERNAL_REPLY_SLACK);
    let planners = registry::planners(&cfg.planners, &cfg.external, reply_limit)?;
    check_unique_ids(items.iter().map(|i| i.id.as_str()))?;
    prepare_dir(&opts.out, opts.resume, true)?;
    let items: Vec<ItemSource> = items
        .into_iter()
        .enumerate()
        .filter(|(k, _)| opts.shard.is_none_or(|s| s.owns(*k)))
        .map(|(_, it)| it)
        .collect();
    let ids: Vec<String> = items.iter().map(|i| i.id.clone()).collect();
    let files = ids
        .iter()
        .map(|id| scenario_path(&opts.out, id))
        .collect::<Result<Vec<_>, _>>()?;
    let done = if opts.resume {
        check_resume(&opts.out, cfg, opts.shard, &ids)?;
        done_keys(&opts.out)?
    } else {
        Default::default()
    };
    let threads = if opts.threads == 0 {
        std::thread::available_parallelism().map_or(1, |n| n.get())
    } else {
        opts.threads
    };
    let calibration_start = crate::calibrate::calibrate(5);
    let mut manifest = crate::manifest::start(cfg, threads, opts.shard, &opts.command, ids);
    manifest.planner_configs = planners
        .iter()
        .map(|p| (p.name().to_string(), p.config()))
        .collect();
    manifest.write(&opts.out)?;
    let runner = Runner {
        planners,
        reference: registry::reference(),
        repeats: cfg.repeats,
        limit: time_limit(cfg.timeout_s),
        reference_limit: cfg.reference_limit(),
        reference_notes: Mutex::new(Vec::new()),
        done,
        stop: stop.clone(),
        robot_radius: cfg.robot_radius(),
    };
    let total: usize = items
        .iter()
        .map(|it| runner.pending_of(&it.id, it.queries))
        .sum();
    let sink = Mutex::new(
        RecordSink::open(&opts.out)
            .map_err(|e| Error::io(&opts.out, "cannot open runs.csv and paths.jsonl", e))?,
    );
    let bar = progress_bar(total as u64);
    let failure: Mutex<Option<Error>> = Mutex::new(None);
    let fail = |e: Error| {
        failure
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .get_or_insert(e);
        stop.store(true, Ordering::SeqCst);
    };
    let missing: Mutex<BTreeMap<OptimalStatus, usize>> = Mutex::new(BTreeMap::new());
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| Error::usage(format!("--threads: cannot start {threads} threads: {e}")))?;
    pool.install(|| {
        items.par_iter().zip(&files).for_each(|(source, file)| {
            // A resumed run's finished maps are neither generated nor written again.
            if stop.load(Ordering::SeqCst) || runner.pending_of(&source.id, source.queries) == 0 {
                return;
            }
            let item = match prepare_item(source, file, cfg.robot_radius()) {
                Ok(item) => item,
                Err(e) => return fail(e),
            };
            runner.run_item(&item, &|out| {
                if let Some(s) = out.record.optimal_status.filter(|s| !s.decided()) {
                    let mut m = missing.lock().unwrap_or_else(|p| p.into_inner());
                    *m.entry(s).or_insert(0) += 1;
                }
                let mut guard = sink.lock().unwrap_or_else(|p| p.into_inner());
                let written = guard
                    .write_progress(&out.record, &out.progress)
                    .and_then(|()| guard.write(&out.record, out.path.as_deref()));
                if let Err(e) = written {
                    fail(Error::io(&opts.out, "writing records", e));
                }
                bar.inc(1);
            });
        });
    });
    bar.finish_and_clear();
    report_missing_optima(
        &runner,
        &missing.into_inner().unwrap_or_else(|p| p.into_inner()),
    );
    if let Some(e) = failure.into_inner().unwrap_or_else(|p| p.into_inner()) {
        return Err(e);
    }
    let interrupted = stop.load(Ordering::SeqCst);
    manifest.calibration_ns = (calibration_start + crate::calibrate::calibrate(5)) / 2;
    manifest.finish(crate::manifest::utc_now(), interrupted);
    manifest.write(&opts.out)?;
    if interrupted {
        return Err(Error::Interrupted);
    }
    crate::report::draw_dir(&opts.out)?;
    Ok(())
}

/// The item of `source`, built, its scenario written to `file` (atomically, so a reader never
/// sees half a file) and its world grown for a robot of radius `r`.
fn prepare_item(source: &ItemSource, file: &Path, r: f64) -> Result<SweepItem, Error> {
    let mut item = source.build()?;
    let text = scenarios::json::to_json_string(&item.scenario);
    write_atomic(file, text.as_bytes()).map_err(|e| Error::io(file, "cannot write", e))?;
    grow_for_robot(&mut item, r)?;
    Ok(item)
}

/// Says on stderr how many rows written lack an optimum, by `optimal_status`, with the first
/// few reference failures' reasons.
fn report_missing_optima(runner: &Runner, missing: &BTreeMap<OptimalStatus, usize>) {
    let total: usize = missing.values().sum();
    if total == 0 {
        return;
    }
    let by: Vec<String> = missing
        .iter()
        .map(|(s, n)| format!("{n} {}", s.name()))
        .collect();
    eprintln!(
        "pathbench: {total} rows have no optimum (optimal_status: {}); the reference did not \
         decide their queries:",
        by.join(", ")
    );
    let notes = runner
        .reference_notes
        .lock()
        .unwrap_or_else(|p| p.into_inner());
    const SHOWN: usize = 5;
    for note in notes.iter().take(SHOWN) {
        eprintln!("  {note}");
    }
    if notes.len() > SHOWN {
        eprintln!("  ... and {} more queries", notes.len() - SHOWN);
    }
}

fn progress_bar(total: u64) -> ProgressBar {
    use std::io::IsTerminal;
    if !(std::io::stdout().is_terminal() && std::io::stderr().is_terminal()) {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(total);
    let style = ProgressStyle::with_template("{bar:40} {pos}/{len} runs  {per_sec}  ETA {eta}")
        .unwrap_or_else(|_| ProgressStyle::default_bar());
    bar.set_style(style);
    bar
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_partition_the_sweep() {
        let shards: Vec<Shard> = (1..=3)
            .map(|k| Shard::parse(&format!("{k}/3")).unwrap())
            .collect();
        for k in 0..20 {
            assert_eq!(shards.iter().filter(|s| s.owns(k)).count(), 1);
        }
        for bad in ["0/2", "3/2", "x/2", "2", "1/0"] {
            assert!(Shard::parse(bad).is_err(), "{bad}");
        }
    }

    /// `Shard::resolve` with the variables of `vars` set and no others.
    fn resolve(spec: &str, count: Option<usize>, vars: &[(&str, &str)]) -> Result<Shard, String> {
        Shard::resolve(spec, count, |name| {
            vars.iter()
                .find(|(k, _)| *k == name)
                .map(|(_, v)| v.to_string())
        })
        .map_err(|e| e.to_string())
    }

    #[test]
    fn auto_shards_read_slurm_arrays() {
        let slurm = |id, min| {
            [
                ("SLURM_ARRAY_TASK_ID", id),
                ("SLURM_ARRAY_TASK_COUNT", "4"),
                ("SLURM_ARRAY_TASK_MIN", min),
            ]
        };
        let two_of_four = Shard { index: 2, count: 4 };
        assert_eq!(resolve("auto", None, &slurm("1", "0")), Ok(two_of_four));
        assert_eq!(resolve(" auto", None, &slurm("2", "1")), Ok(two_of_four));
        assert_eq!(
            resolve("auto", Some(4), &slurm("11", "10")),
            Ok(two_of_four)
        );
        let no_min = &slurm("3", "0")[..2];
        assert_eq!(resolve("auto", None, no_min).unwrap().index, 4);
        for (vars, needle) in [
            (&slurm("4", "0")[..], "shard 5 of 4"),
            (&slurm("0", "1")[..], "below SLURM_ARRAY_TASK_MIN=1"),
            (&slurm("x", "0")[..], "SLURM_ARRAY_TASK_ID=`x`"),
            (&slurm("1", "0")[..1], "SLURM_ARRAY_TASK_COUNT is not"),
        ] {
            let err = resolve("auto", None, vars).unwrap_err();
            assert!(err.contains(needle), "{err}");
        }
        let err = resolve("auto", Some(3), &slurm("1", "0")).unwrap_err();
        assert!(err.contains("--shard-count: 3 differs"), "{err}");
    }

    #[test]
    fn auto_shards_read_indexed_jobs() {
        let vars = [("JOB_COMPLETION_INDEX", "2")];
        let three_of_five = Shard { index: 3, count: 5 };
        assert_eq!(resolve("auto", Some(5), &vars), Ok(three_of_five));
        let err = resolve("auto", None, &vars).unwrap_err();
        assert!(err.contains("--shard-count is not"), "{err}");
        let err = resolve("auto", Some(2), &vars).unwrap_err();
        assert!(err.contains("shard 3 of 2"), "{err}");
        let err = resolve("auto", Some(5), &[]).unwrap_err();
        for name in ["SLURM_ARRAY_TASK_ID", "JOB_COMPLETION_INDEX"] {
            assert!(err.contains(name), "{err}");
        }
        let err = resolve("1/2", Some(2), &[]).unwrap_err();
        assert!(err.contains("only with --shard auto"), "{err}");
        assert_eq!(
            resolve("1/2", None, &vars),
            Ok(Shard { index: 1, count: 2 })
        );
    }

    #[test]
    fn generated_maps_are_kept_as_parameters_and_build_alike_each_time() {
        let mut cfg = SweepConfig::preset("smoke").unwrap();
        cfg.families = vec!["mixed".into()];
        cfg.obstacles = vec![4, 8];
        cfg.maps = 2;
        let sources = build_items(&cfg, Path::new(".")).unwrap();
        assert_eq!(sources.len(), 4);
        for source in &sources {
            assert!(matches!(source.kind, SourceKind::Generated { .. }));
            let (a, b) = (source.build().unwrap(), source.build().unwrap());
            assert_eq!(a.scenario, b.scenario);
            assert_eq!(a.scenario.id, source.id);
            assert_eq!(a.scenario.queries.len(), source.queries);
        }
    }

    #[test]
    fn time_limits_saturate() {
        assert_eq!(time_limit(1.5), Duration::from_millis(1500));
        assert_eq!(time_limit(1e300), Duration::MAX);
    }

    #[test]
    fn map_seeds_differ_and_are_stable() {
        let a = map_seed(1, "mixed", 10, 0);
        assert_eq!(a, map_seed(1, "mixed", 10, 0));
        assert_ne!(a, map_seed(1, "mixed", 10, 1));
        assert_ne!(a, map_seed(1, "mixed", 20, 0));
        assert_ne!(a, map_seed(1, "traps", 10, 0));
        assert_ne!(a, map_seed(2, "mixed", 10, 0));
    }
}
