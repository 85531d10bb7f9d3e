//! The subcommands: each turns its validated flags into a sweep config or a file and runs it.

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::AtomicBool;

use reports::read_runs;
use scenarios::generators::{Family, GenParams, generate};

use crate::Error;
use crate::cli::{CompareArgs, GenArgs, MovingAiArgs, RunArgs, SweepArgs};
use crate::config::{
    ExternalEntry, MovingAiSpec, SweepConfig, config_base, no_repeats, our_planners, preset_base,
};
use crate::manifest::utc_now;
use crate::runner::SweepItem;
use crate::sweep::{ItemSource, Shard, SweepOptions, build_items, movingai_item, run_sweep};

/// `pathbench sweep`: the preset or config, overridden by flags, validated, then run.
pub fn sweep(args: &SweepArgs, stop: Arc<AtomicBool>, command: String) -> Result<PathBuf, Error> {
    let cfg = sweep_config(args)?;
    crate::limits::check_threads("--threads", args.threads)?;
    let base = args.config.as_deref().map_or_else(preset_base, config_base);
    if args.shard_count.is_some() && args.shard.is_none() {
        return Err(Error::usage("--shard-count: only with --shard auto"));
    }
    let shard = args
        .shard
        .as_deref()
        .map(|spec| Shard::resolve(spec, args.shard_count, |name| std::env::var(name).ok()))
        .transpose()?;
    let out = args.out.clone().unwrap_or_else(|| default_out(&cfg.name));
    let items = build_items(&cfg, &base)?;
    let opts = SweepOptions {
        out: out.clone(),
        resume: args.resume,
        shard,
        threads: args.threads,
        command,
    };
    run_sweep(&cfg, items, &opts, stop)?;
    Ok(out)
}

/// The config a sweep's flags ask for: the preset or config file, overridden by flags, with
/// the external planners added, validated.
pub fn sweep_config(args: &SweepArgs) -> Result<SweepConfig, Error> {
    let mut cfg = match (&args.preset, &args.config) {
        (_, Some(path)) => SweepConfig::from_file(path)?,
        (Some(name), None) => SweepConfig::preset(name.trim()).ok_or_else(|| {
            Error::config(
                "--preset",
                format!(
                    "unknown preset `{name}`{} (known: {})",
                    crate::suggest::hint(name.trim(), crate::config::PRESETS),
                    crate::config::PRESETS.join(", ")
                ),
            )
        })?,
        (None, None) => SweepConfig::preset("fig14")
            .ok_or_else(|| Error::config("--preset", "no fig14 preset"))?,
    };
    apply_overrides(&mut cfg, args);
    add_external(&mut cfg, &args.external, args.planners.is_some())?;
    cfg.normalise();
    cfg.validate().map_err(|e| match &args.config {
        Some(path) => e.in_file(path, |_| None),
        None => e,
    })?;
    Ok(cfg)
}

fn apply_overrides(cfg: &mut SweepConfig, a: &SweepArgs) {
    if let Some(v) = &a.planners {
        cfg.planners = v.clone();
    }
    if let Some(v) = &a.families {
        cfg.families = v.clone();
    }
    if let Some(v) = &a.obstacles {
        cfg.obstacles = v.clone();
    }
    if let Some(v) = a.maps {
        cfg.maps = v;
    }
    if let Some(v) = a.queries {
        cfg.queries = v;
    }
    if let Some(v) = a.repeats {
        cfg.repeats = v;
    }
    if let Some(v) = a.seed {
        cfg.seed = v;
    }
    if let Some(v) = a.timeout {
        cfg.timeout_s = v;
    }
    if let Some(v) = a.reference_timeout {
        cfg.reference_timeout_s = Some(v);
    }
    if let Some(v) = a.max_memory {
        cfg.max_memory_mb = Some(v);
    }
    if let Some(v) = a.robot_radius {
        cfg.robot_radius = Some(v);
    }
}

/// Adds the `--external NAME=COMMAND` planners to `cfg`; unless `--planners` was given, they
/// run beside the config's planners.
fn add_external(
    cfg: &mut SweepConfig,
    external: &[String],
    planners_given: bool,
) -> Result<(), Error> {
    for text in external {
        let entry = ExternalEntry::parse(text).map_err(|e| e.for_field("--external"))?;
        if !planners_given {
            cfg.planners.push(entry.name.clone());
        }
        cfg.external.push(entry);
    }
    Ok(())
}

/// `results/<name stem>-<UTC time>`, a fresh folder for a run without `--out`; the name is
/// mapped by [`scenarios::files::file_stem`], so it is one folder inside `results/`.
pub fn default_out(name: &str) -> PathBuf {
    let stamp: String = utc_now().chars().filter(|c| c.is_ascii_digit()).collect();
    let stem = scenarios::files::file_stem(name);
    PathBuf::from("results").join(format!("{stem}-{}-{}", &stamp[..8], &stamp[8..]))
}

/// The config `run` and `movingai` record: one scenario, described as it really is (family,
/// obstacle count, seed, query count, size and cell size); `planners` default to
/// [`our_planners`], as in every preset.
struct Single<'a> {
    name: &'a str,
    planners: &'a Option<Vec<String>>,
    repeats: u32,
    timeout: f64,
    movingai: Vec<MovingAiSpec>,
    max_memory_mb: Option<u64>,
    robot_radius: Option<f64>,
}

impl Single<'_> {
    fn config(self, item: &SweepItem) -> SweepConfig {
        let s = &item.scenario;
        SweepConfig {
            name: self.name.to_string(),
            families: vec![s.family.clone()],
            obstacles: vec![item.obstacles],
            maps: 1,
            queries: s.queries.len(),
            repeats: self.repeats,
            seed: s.seed,
            width: s.world.width(),
            height: s.world.height(),
            cell_size: s.world.cell_size(),
            planners: self
                .planners
                .clone()
                .unwrap_or_else(|| our_planners().iter().map(|s| s.to_string()).collect()),
            timeout_s: self.timeout,
            reference_timeout_s: None,
            min_clearance: None,
            min_separation: None,
            movingai: self.movingai,
            map_files: Vec::new(),
            external: Vec::new(),
            max_memory_mb: self.max_memory_mb,
            robot_radius: self.robot_radius,
        }
    }
}

/// `pathbench run SCENARIO.json`: every query of one file, records written, a table printed.
pub fn run(args: &RunArgs, stop: Arc<AtomicBool>, command: String) -> Result<PathBuf, Error> {
    let scenario = scenarios::json::read_scenario(&args.scenario)?;
    let obstacles = scenario.world.obstacles().len();
    let item = SweepItem::new(scenario, obstacles);
    let single = Single {
        name: "run",
        planners: &args.planners,
        repeats: args.repeats,
        timeout: args.timeout,
        max_memory_mb: args.max_memory,
        movingai: Vec::new(),
        robot_radius: args.robot_radius,
    };
    let mut cfg = single.config(&item);
    add_external(&mut cfg, &args.external, args.planners.is_some())?;
    cfg.reference_timeout_s = args.reference_timeout;
    check_single(&mut cfg)?;
    check_world_memory(&args.scenario, &item.scenario.world, &cfg)?;
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| default_out(&format!("run-{}", item.scenario.id)));
    let opts = SweepOptions {
        out: out.clone(),
        resume: args.resume,
        shard: None,
        threads: 1,
        command,
    };
    run_sweep(&cfg, vec![ItemSource::ready(item)], &opts, stop)?;
    print_table(&out)?;
    Ok(out)
}

/// The `.scen` file of `movingai`: `--scen`, or the map's path with `.scen` appended.
pub fn scen_path(args: &MovingAiArgs) -> PathBuf {
    args.scen.clone().unwrap_or_else(|| {
        let mut p = args.map.clone().into_os_string();
        p.push(".scen");
        PathBuf::from(p)
    })
}

/// `pathbench movingai --map [--scen]`: every scenario line, its length checked against the
/// file's (A*'s octile length with cell centres, the reference's any-angle length with
/// corners). The manifest records the two paths as given, the endpoints and the planner checked.
pub fn movingai(
    args: &MovingAiArgs,
    stop: Arc<AtomicBool>,
    command: String,
) -> Result<PathBuf, Error> {
    let scen = scen_path(args);
    let item = movingai_item(&args.map, &scen, args.limit, args.endpoints)
        .map_err(|e| e.for_field("--limit"))?;
    let single = Single {
        name: "movingai",
        planners: &args.planners,
        repeats: args.repeats,
        timeout: args.timeout,
        max_memory_mb: args.max_memory,
        movingai: vec![MovingAiSpec {
            map: args.map.display().to_string(),
            scen: scen.display().to_string(),
            limit: args.limit,
            endpoints: args.endpoints,
            scen_checked: None,
        }],
        robot_radius: args.robot_radius,
    };
    let mut cfg = single.config(&item);
    add_external(&mut cfg, &args.external, args.planners.is_some())?;
    cfg.reference_timeout_s = args.reference_timeout;
    check_single(&mut cfg)?;
    crate::limits::check_threads("--threads", args.threads)?;
    check_world_memory(&args.map, &item.scenario.world, &cfg)?;
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| default_out(&item.scenario.id));
    let opts = SweepOptions {
        out: out.clone(),
        resume: args.resume,
        shard: None,
        threads: args.threads,
        command,
    };
    run_sweep(&cfg, vec![ItemSource::ready(item)], &opts, stop)?;
    let failed: Vec<reports::RunRecord> = read_runs(&out.join("runs.csv"))?
        .into_iter()
        .filter(|r| r.status == reports::Status::Invalid)
        .collect();
    if !failed.is_empty() {
        crate::stdout::print(&table(&failed))?;
        report_where(out)?;
        let mismatched = failed
            .iter()
            .filter(|r| r.reason.starts_with("scen_mismatch"))
            .count();
        return Err(Error::Found(format!(
            "{} runs failed a check (`invalid`): {} paths the validator refused, {mismatched} \
             lengths that differ from the .scen optimum (reason scen_mismatch)",
            failed.len(),
            failed.len() - mismatched
        )));
    }
    Ok(out)
}

/// Trims the planner names and checks the flags `run` and `movingai` share.
fn check_single(cfg: &mut SweepConfig) -> Result<(), Error> {
    cfg.normalise();
    cfg.validate_external()
        .map_err(|e| e.for_field("--external"))?;
    cfg.check_planner_names()
        .map_err(|e| e.for_field("--planners"))?;
    no_repeats("--planners", &cfg.planners)?;
    crate::limits::check_count(
        "--repeats",
        cfg.repeats as usize,
        crate::limits::MAX_REPEATS as usize,
    )?;
    crate::limits::check_timeout("--timeout", cfg.timeout_s)?;
    crate::config::check_reference_timeout(cfg.reference_timeout_s)
        .map_err(|e| e.for_field("--reference-timeout"))?;
    crate::config::check_robot_radius(cfg.robot_radius)
        .map_err(|e| e.for_field("--robot-radius"))?;
    Ok(())
}

/// Refuses a world whose estimated memory exceeds the limit, naming the file it came from.
fn check_world_memory(
    file: &Path,
    world: &scenarios::World,
    cfg: &SweepConfig,
) -> Result<(), Error> {
    scenarios::check_memory(world, cfg.max_memory_mb())
        .map_err(|e| Error::input(file, e.to_string()))
}

/// `pathbench gen`: one generated scenario as JSON, to a file or standard output.
pub fn gen_scenario(args: &GenArgs) -> Result<(), Error> {
    let name = args.family.trim();
    let family = Family::from_name(name).ok_or_else(|| {
        let known: Vec<_> = Family::ALL.iter().map(|f| f.name()).collect();
        Error::config(
            "--family",
            format!(
                "unknown family `{name}`{} (known: {})",
                crate::suggest::hint(name, known.iter().copied()),
                known.join(", ")
            ),
        )
    })?;
    crate::limits::check_count("--queries", args.queries, crate::limits::MAX_QUERIES)?;
    let mut params = GenParams::new(family, args.obstacles, args.seed);
    params.queries = args.queries;
    params.width = args.width;
    params.height = args.height;
    params.cell_size = args.cell_size;
    crate::config::check_robot_radius(args.robot_radius)?;
    params.robot_radius = args.robot_radius.unwrap_or(0.0);
    params.validate().map_err(|e| Error::usage(e.to_string()))?;
    let empty = scenarios::World::new(args.width, args.height, args.cell_size, Vec::new())
        .map_err(|e| Error::usage(e.to_string()))?;
    let limit = args.max_memory.unwrap_or(scenarios::DEFAULT_MAX_MEMORY_MB);
    scenarios::check_memory(&empty, limit)
        .map_err(|e| Error::config("--width/--height/--cell-size", e.to_string()))?;
    let scenario = generate(&params).map_err(|e| Error::usage(e.to_string()))?;
    let text = scenarios::json::to_json_string(&scenario);
    match &args.out {
        Some(path) => scenarios::files::write_atomic(path, text.as_bytes())
            .map_err(|e| Error::io(path, "cannot write", e)),
        None => crate::stdout::println(&text),
    }
}

/// Prints the records of a run folder as a table, the planner column as wide as its longest
/// name.
fn print_table(dir: &Path) -> Result<(), Error> {
    let records = read_runs(&dir.join("runs.csv"))?;
    crate::stdout::print(&table(&records))
}

/// Prints the per-planner table of the run folder `dir`, then where its records and report are.
pub fn report_where(dir: PathBuf) -> Result<(), Error> {
    let records = read_runs(&dir.join("runs.csv"))?;
    let mut order = reports::plots::planner_names(&records);
    order.sort_by_key(|p| (planners::catalogue::order(p), p.clone()));
    crate::stdout::print(&reports::console::planner_table(&records, &order))?;
    crate::stdout::println(&format!(
        "pathbench: records in {0}/runs.csv, report at {0}/index.html",
        dir.display()
    ))
}

/// The table [`print_table`] prints, one line per record.
fn table(records: &[reports::RunRecord]) -> String {
    let w = records
        .iter()
        .map(|r| r.planner.chars().count())
        .chain(["planner".len()])
        .max()
        .unwrap_or(0);
    let mut out = format!(
        "{:<w$} {:>5} {:<11} {:>10} {:>10} {:>7} {:>11}  reason\n",
        "planner", "query", "status", "length", "optimal", "ratio", "query_us"
    );
    let num = |x: Option<f64>, p: usize| x.map_or("-".to_string(), |v| format!("{v:.p$}"));
    for r in records {
        out += &format!(
            "{:<w$} {:>5} {:<11} {:>10} {:>10} {:>7} {:>11.1}  {}\n",
            r.planner,
            r.query,
            r.status.name(),
            num(r.length, 3),
            num(r.optimal, 3),
            num(r.ratio, 4),
            r.query_ns as f64 / 1e3,
            r.reason
        );
    }
    out
}

/// `pathbench compare BASELINE CURRENT`: prints what changed; a regression is exit 1, folders
/// that cannot be compared exit 2.
pub fn compare(args: &CompareArgs) -> Result<(), Error> {
    use reports::compare::{compare, read_folder, render};
    if !(args.time_tolerance.is_finite() && args.time_tolerance >= 1.0) {
        return Err(Error::config("--time-tolerance", "must be at least 1"));
    }
    let base = read_folder(&args.baseline)?;
    let cur = read_folder(&args.current)?;
    let cmp = compare(&base, &cur, args.time_tolerance)?;
    crate::stdout::print(&render(&cmp, args.time_tolerance))?;
    if cmp.regressed() {
        let runs = cmp.changes.iter().filter(|c| c.worse).count();
        let slow: Vec<_> = cmp
            .times
            .iter()
            .filter(|t| t.worse)
            .map(|t| t.planner.as_str())
            .collect();
        return Err(Error::Found(format!(
            "regressions: {runs} runs got worse; slower beyond {}x: {}",
            args.time_tolerance,
            if slow.is_empty() {
                "none".to_string()
            } else {
                slow.join(", ")
            }
        )));
    }
    crate::stdout::println("no regressions")
}
