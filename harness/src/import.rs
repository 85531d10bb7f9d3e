//! `pathbench import FILE`: a ROS map, image or polygon file as a scenario file, with seeded
//! random queries or the pairs of a queries file; and the same import for a config's
//! `maps = [{ file = "...", queries = N }]` entries.
//!
//! An imported scenario's id is the map's name (the file stem), its family the format (`ros`,
//! `image`, `geojson`, `wkt`), its seed the query seed; the metadata records the map name,
//! source file, offset to the map frame and, for ROS maps, origin and yaw.

use std::path::{Path, PathBuf};

use scenarios::Scenario;
use scenarios::import::queries::{default_min_distance, random_queries, read_queries_file};
use scenarios::import::{ImportOptions, Imported, Unknown, import_map};
use serde_json::json;

use crate::Error;
use crate::cli::ImportArgs;
use crate::config::MapSpec;
use crate::runner::SweepItem;

/// Where an import's queries come from.
#[derive(Debug, Clone, PartialEq)]
pub struct QuerySource {
    /// Random pairs to draw (ignored with `file`).
    pub count: usize,
    /// Their seed.
    pub seed: u64,
    /// The smallest start-goal distance, world units (default
    /// [`default_min_distance`]).
    pub min_distance: Option<f64>,
    /// A file of given pairs in the map frame, instead of random ones.
    pub file: Option<PathBuf>,
    /// Random pairs are drawn where a disc robot of this radius fits (in the free cells of the
    /// obstacles grown by it, start and goal in one component of them); 0 for a point robot.
    /// Given pairs are kept as they are.
    pub robot_radius: f64,
}

/// Imports the map at `path` with `opts` and asks `queries` on it; `field` names the flag or
/// config field the query settings came from. Errors name the file and field at fault.
pub fn import_scenario(
    path: &Path,
    opts: &ImportOptions,
    queries: &QuerySource,
    field: &str,
) -> Result<Scenario, Error> {
    let imported = import_map(path, opts)?;
    note_yaw(path, &imported, opts);
    let qs = match &queries.file {
        Some(file) => read_queries_file(file, imported.offset)?,
        None => {
            crate::limits::check_count(field, queries.count, crate::limits::MAX_QUERIES)?;
            let d = match queries.min_distance {
                Some(d) if d.is_finite() && d >= 0.0 => d,
                Some(d) => {
                    return Err(Error::config(
                        "--min-distance",
                        format!("{d} is not a non-negative number"),
                    ));
                }
                None => default_min_distance(&imported.world),
            };
            let grown;
            let space = if queries.robot_radius > 0.0 {
                grown = imported.world.grown(queries.robot_radius).map_err(|e| {
                    Error::input(
                        path,
                        format!("cannot grow the obstacles by {}: {e}", queries.robot_radius),
                    )
                })?;
                &grown
            } else {
                &imported.world
            };
            random_queries(space, queries.count, queries.seed, d).map_err(|m| {
                match queries.robot_radius {
                    r if r > 0.0 => Error::input(path, format!("{m} (for a robot of radius {r})")),
                    _ => Error::input(path, m),
                }
            })?
        }
    };
    let mut metadata = imported.metadata;
    if queries.file.is_none() {
        metadata.insert("query_seed".into(), json!(queries.seed));
        if queries.robot_radius > 0.0 {
            metadata.insert("query_robot_radius".into(), json!(queries.robot_radius));
        }
    }
    let seed = if queries.file.is_some() {
        0
    } else {
        queries.seed
    };
    let scenario = Scenario::new(&imported.name, imported.format, seed, imported.world, qs)
        .map_err(|e| match (&e, &queries.file) {
            (scenarios::WorldError::Query { .. }, Some(file)) => Error::input(file, e.to_string()),
            _ => Error::input(path, e.to_string()),
        })?;
    Ok(scenario.with_metadata(metadata))
}

/// Tells (stderr) that a ROS map's yaw was kept but not applied.
fn note_yaw(path: &Path, imported: &Imported, opts: &ImportOptions) {
    let yaw = imported.metadata.get("yaw").and_then(|v| v.as_f64());
    if let Some(yaw) = yaw.filter(|&y| y != 0.0) {
        let what = if opts.apply_yaw {
            "the world is rotated by it"
        } else {
            "kept in the scenario's metadata; the world stays in the image's frame \
             (--apply-yaw rotates it)"
        };
        eprintln!(
            "pathbench: note: {}: origin yaw {yaw} rad: {what}",
            path.display()
        );
    }
}

/// The import options of the `import` flags.
fn options(args: &ImportArgs) -> Result<ImportOptions, Error> {
    let workspace = args.workspace.as_deref().map(parse_workspace).transpose()?;
    Ok(ImportOptions {
        unknown: Unknown::from_name(&args.unknown)
            .ok_or_else(|| Error::config("--unknown", "expected free or occupied"))?,
        apply_yaw: args.apply_yaw,
        threshold: args.threshold,
        resolution: args.resolution,
        workspace,
        margin: args.margin,
    })
}

/// Parses `x0,y0,x1,y1`.
fn parse_workspace(text: &str) -> Result<[f64; 4], Error> {
    let v: Vec<f64> = text
        .split(',')
        .map(|s| s.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|e| Error::config("--workspace", format!("`{text}`: {e}")))?;
    <[f64; 4]>::try_from(v).map_err(|v| {
        Error::config(
            "--workspace",
            format!("expected x0,y0,x1,y1, got {} numbers", v.len()),
        )
    })
}

/// `pathbench import FILE`: the scenario JSON, to `--out` or standard output.
pub fn import(args: &ImportArgs) -> Result<(), Error> {
    let opts = options(args)?;
    crate::config::check_robot_radius(args.robot_radius)?;
    let source = QuerySource {
        count: args.queries,
        seed: args.seed,
        min_distance: args.min_distance,
        file: args.queries_file.clone(),
        robot_radius: args.robot_radius.unwrap_or(0.0),
    };
    let scenario = import_scenario(&args.file, &opts, &source, "--queries")?;
    let limit = args.max_memory.unwrap_or(scenarios::DEFAULT_MAX_MEMORY_MB);
    scenarios::check_memory(&scenario.world, limit)
        .map_err(|e| Error::input(&args.file, e.to_string()))?;
    let text = scenarios::json::to_json_string(&scenario);
    match &args.out {
        Some(path) => {
            refuse_overwriting_input(path, [Some(&args.file), args.queries_file.as_ref()])?;
            scenarios::files::write_atomic(path, text.as_bytes())
                .map_err(|e| Error::io(path, "cannot write", e))?;
            eprintln!(
                "pathbench: {}: {} obstacles, {} x {}, {} queries -> {}",
                args.file.display(),
                scenario.world.obstacles().len(),
                // Sizes to 1e-6, so 384 x 0.05 prints as 19.2, not 19.200000000000003.
                (scenario.world.width() * 1e6).round() / 1e6,
                (scenario.world.height() * 1e6).round() / 1e6,
                scenario.queries.len(),
                path.display()
            );
            Ok(())
        }
        None => crate::stdout::print(&text),
    }
}

/// Refuses an `--out` that is one of the command's input files (it would be replaced by the
/// scenario made from it).
fn refuse_overwriting_input<'a>(
    out: &Path,
    inputs: impl IntoIterator<Item = Option<&'a PathBuf>>,
) -> Result<(), Error> {
    let Ok(target) = std::fs::canonicalize(out) else {
        return Ok(());
    };
    for input in inputs.into_iter().flatten() {
        if std::fs::canonicalize(input).is_ok_and(|p| p == target) {
            return Err(Error::usage(format!(
                "--out {} is the input file {}: choose another --out",
                out.display(),
                input.display()
            )));
        }
    }
    Ok(())
}

/// A config's `maps` entry as a sweep item: `path` is its file as resolved by the caller, the
/// seed `default_seed` unless the entry gives one, its random queries drawn where a disc robot
/// of `robot_radius` (0: a point robot) fits.
pub fn map_item(
    spec: &MapSpec,
    path: &Path,
    default_seed: u64,
    robot_radius: f64,
) -> Result<SweepItem, Error> {
    let unknown = match spec.unknown.as_deref() {
        None => Unknown::Occupied,
        Some(name) => Unknown::from_name(name.trim()).ok_or_else(|| {
            Error::config(
                "maps.unknown",
                format!("`{name}`: expected free or occupied"),
            )
        })?,
    };
    let opts = ImportOptions {
        unknown,
        apply_yaw: spec.apply_yaw,
        ..ImportOptions::default()
    };
    let source = QuerySource {
        count: spec.queries,
        seed: spec.seed.unwrap_or(default_seed),
        min_distance: spec.min_distance,
        file: None,
        robot_radius,
    };
    let scenario = import_scenario(path, &opts, &source, "maps.queries")?;
    let obstacles = scenario.world.obstacles().len();
    Ok(SweepItem::new(scenario, obstacles))
}
