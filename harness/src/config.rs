//! Sweep configuration: the presets, TOML config files, and validation of both before anything
//! runs. Raw flags are merged into a [`SweepConfig`] and checked by [`SweepConfig::validate`].

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::Error;

/// A MovingAI map and scenario file to include in a sweep.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MovingAiSpec {
    /// The `.map` file.
    pub map: String,
    /// The `.scen` file.
    pub scen: String,
    /// Use only the first `limit` scenario rows (all when absent).
    #[serde(default)]
    pub limit: Option<usize>,
    /// Where start and goal sit in their cells (`centres`, the default, or `corners`).
    #[serde(default, skip_serializing_if = "Endpoints::is_centres")]
    pub endpoints: Endpoints,
    /// The planner whose length is checked against the `.scen` file's last column, written by
    /// the harness for corner endpoints (the exact reference; a value given in a config is
    /// replaced). Absent with centres, where the catalogue's octile grid planner is checked, so
    /// manifests of centre runs read as before.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scen_checked: Option<String>,
}

/// Where a MovingAI row's start and goal sit: what `movingai --endpoints` and a config's
/// `endpoints` field ask for.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "lowercase")]
pub enum Endpoints {
    /// The centre of the named cell; the `.scen` length is checked against the grid planner
    /// the catalogue marks (8-connected octile length).
    #[default]
    Centres,
    /// The cell's integer top-left corner, GPPC's any-angle convention; the `.scen` length is
    /// checked against the exact reference (the any-angle optimum).
    Corners,
}

impl Endpoints {
    /// True for [`Endpoints::Centres`] (the default, left out of a written manifest).
    pub fn is_centres(&self) -> bool {
        *self == Endpoints::Centres
    }

    /// The name used on the command line and in configs.
    pub fn name(self) -> &'static str {
        match self {
            Endpoints::Centres => "centres",
            Endpoints::Corners => "corners",
        }
    }
}

/// An imported map to include in a sweep (`maps = [{ file = "...", queries = N }]`): a ROS
/// map, an image or a polygon file, as `pathbench import` reads it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MapSpec {
    /// The map file (relative paths from the config's folder).
    pub file: String,
    /// Random start/goal pairs to draw.
    pub queries: usize,
    /// Their seed (the config's `seed` when absent).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seed: Option<u64>,
    /// The smallest start-goal distance (`import --min-distance`'s default when absent).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub min_distance: Option<f64>,
    /// ROS maps: `free` or `occupied` (the default) for unknown cells.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub unknown: Option<String>,
    /// ROS maps: rotate the world by the origin's yaw.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub apply_yaw: bool,
}

/// The error of a config's `width`, `height` or `cell_size` that the workspace refuses, under
/// the field it names (so the config's line is found), `cell_size` for the grid's size.
fn world_field_error(e: scenarios::WorldError) -> Error {
    use scenarios::WorldError;
    match &e {
        WorldError::Workspace { field, .. } => Error::config(*field, e.to_string()),
        WorldError::OutOfRange {
            field,
            detail,
            value,
            range,
        } => Error::config(
            field.as_str(),
            scenarios::world::out_of_range(detail, *value, range),
        ),
        _ => Error::config("cell_size", e.to_string()),
    }
}

/// A config's `maps`: the count of maps per (family, count), or a list of map files.
#[derive(Debug)]
enum MapsField {
    Count(usize),
    Files(Vec<MapSpec>),
}

impl<'de> Deserialize<'de> for MapsField {
    /// An integer is a count, an array a list of [`MapSpec`] (whose own errors, such as an
    /// unknown field, are passed on); anything else is refused, naming what was given.
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        use serde::de::Error as _;
        match toml::Value::deserialize(d)? {
            toml::Value::Integer(n) => usize::try_from(n)
                .map(MapsField::Count)
                .map_err(|_| D::Error::custom(format!("{n} is not a count of maps"))),
            list @ toml::Value::Array(_) => list
                .try_into()
                .map(MapsField::Files)
                .map_err(|e| D::Error::custom(e.message())),
            other => Err(D::Error::custom(format!(
                "expected a count of maps (an integer) or a list of map tables ([[maps]] with a \
                 `file`), got a {}",
                other.type_str()
            ))),
        }
    }
}

/// A planner run as a child process (`--external NAME=COMMAND`, or `[[external]]` in a config).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExternalEntry {
    /// The name its records carry; not a built-in planner's.
    pub name: String,
    /// The command, split like a shell splits it (`docs/external-planners.md`).
    pub command: String,
}

impl ExternalEntry {
    /// Parses `NAME=COMMAND`, checking the name and the command's quoting.
    pub fn parse(text: &str) -> Result<ExternalEntry, Error> {
        let spec = crate::external::ExternalSpec::parse(text)?;
        let (_, command) = text.split_once('=').unwrap_or_default();
        Ok(ExternalEntry {
            name: spec.name,
            command: command.trim().to_string(),
        })
    }

    /// The entry as a spec the harness can start.
    pub fn spec(&self) -> Result<crate::external::ExternalSpec, Error> {
        crate::external::ExternalSpec::parse(&format!("{}={}", self.name, self.command))
    }
}

/// Everything a sweep needs to know, as written to `manifest.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepConfig {
    /// The preset or config name (recorded; compare refuses to mix names).
    pub name: String,
    /// Generator families.
    pub families: Vec<String>,
    /// Obstacle counts swept.
    pub obstacles: Vec<usize>,
    /// Maps per (family, count).
    pub maps: usize,
    /// Queries per map.
    pub queries: usize,
    /// Timing repeats after one warm-up run.
    pub repeats: u32,
    /// Base seed; each map's seed is derived from it, the family, the count and the map index.
    pub seed: u64,
    /// Workspace width.
    #[serde(default = "default_side")]
    pub width: f64,
    /// Workspace height.
    #[serde(default = "default_side")]
    pub height: f64,
    /// Grid cell size.
    #[serde(default = "default_cell")]
    pub cell_size: f64,
    /// Planner names.
    pub planners: Vec<String>,
    /// Per-run time limit in seconds.
    #[serde(default = "default_timeout")]
    pub timeout_s: f64,
    /// Per-call time limit of the exact reference in seconds (absent: `timeout_s`; 0: the
    /// reference is not run and no record has an optimum).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reference_timeout_s: Option<f64>,
    /// Minimum clearance of start and goal from obstacles (generator default when absent).
    #[serde(default)]
    pub min_clearance: Option<f64>,
    /// Minimum start-goal separation as a fraction of the diagonal (default 0.6).
    #[serde(default)]
    pub min_separation: Option<f64>,
    /// MovingAI benchmarks to run too.
    #[serde(default)]
    pub movingai: Vec<MovingAiSpec>,
    /// Imported maps to run too (a config's `maps = [...]` list).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub map_files: Vec<MapSpec>,
    /// Planners run as child processes; `planners` names the ones to run.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub external: Vec<ExternalEntry>,
    /// The largest estimated memory one world may need, MiB (default
    /// [`scenarios::DEFAULT_MAX_MEMORY_MB`]); a limit, not part of the results.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_memory_mb: Option<u64>,
    /// The radius of the disc robot every planner plans for (absent or 0: a point robot); see
    /// [`scenarios::World::grown`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub robot_radius: Option<f64>,
}

/// A TOML config as written: every field optional, so a config naming a `preset` overrides only
/// the fields it gives. Without a preset the fields [`REQUIRED`] lists must be there.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct ConfigFile {
    preset: Option<String>,
    name: Option<String>,
    families: Option<Vec<String>>,
    obstacles: Option<Vec<usize>>,
    maps: Option<MapsField>,
    queries: Option<usize>,
    repeats: Option<u32>,
    seed: Option<u64>,
    width: Option<f64>,
    height: Option<f64>,
    cell_size: Option<f64>,
    planners: Option<Vec<String>>,
    timeout_s: Option<f64>,
    min_clearance: Option<f64>,
    min_separation: Option<f64>,
    movingai: Option<Vec<MovingAiSpec>>,
    max_memory_mb: Option<u64>,
    reference_timeout_s: Option<f64>,
    external: Option<Vec<ExternalEntry>>,
    robot_radius: Option<f64>,
}

/// The fields a config without `preset` must give.
const REQUIRED: [&str; 8] = [
    "name",
    "families",
    "obstacles",
    "maps",
    "queries",
    "repeats",
    "seed",
    "planners",
];

fn default_side() -> f64 {
    100.0
}
fn default_cell() -> f64 {
    1.0
}
fn default_timeout() -> f64 {
    10.0
}

/// The most obstacles one generated map may have (the generators' limit, one constant).
pub use scenarios::generators::MAX_OBSTACLES;

/// The preset names, in `--help` order.
#[cfg(feature = "peers")]
pub const PRESETS: [&str; 7] = [
    "fig14",
    "typical",
    "optimality",
    "smoke",
    "ci",
    "ompl",
    "peers",
];
/// The preset names, in `--help` order.
#[cfg(not(feature = "peers"))]
pub const PRESETS: [&str; 6] = ["fig14", "typical", "optimality", "smoke", "ci", "ompl"];

/// Our planners, the default of every preset but `peers` (from [`planners::catalogue`]), and
/// the planners a program linking the harness added ([`crate::registry::add`]).
pub fn our_planners() -> Vec<&'static str> {
    crate::registry::names(|e| e.default)
}

/// "unknown planner `name`", with a did-you-mean hint and the built-in names.
pub fn unknown_planner(name: &str) -> String {
    let mut known = all_planners();
    known.extend(planners::ompl::names());
    format!(
        "unknown planner `{name}`{} (known: {})",
        crate::suggest::hint(name, known.clone()),
        known.join(", ")
    )
}

/// The `--planners` word for every built-in and external planner.
pub const ALL: &str = "all";

/// Every built-in planner, in record order (from [`planners::catalogue`]), then every added one.
pub fn all_planners() -> Vec<&'static str> {
    crate::registry::names(|_| true)
}

/// The `peers` preset's planners: ours beside the peers on their reference map, and the added
/// planners.
pub fn peers_preset_planners() -> Vec<&'static str> {
    crate::registry::names(|e| e.peer_comparison)
}

/// The `ompl` preset's planners: the exact reference, the paper's methods and the grid A*
/// beside every OMPL planner ([`planners::ompl`]) at its default budget.
pub fn ompl_preset_planners() -> Vec<&'static str> {
    let mut names = planners::catalogue::names(|e| e.reference || e.paper_method || e.scen_checked);
    names.extend(planners::ompl::names());
    names
}

/// Every generator family, from [`scenarios::generators::FAMILIES`].
fn all_families() -> Vec<String> {
    scenarios::generators::families::names()
        .into_iter()
        .map(String::from)
        .collect()
}

/// Joins the pieces a comma-separated list cut out of a spec's keys: in
/// `potential:k_rep=2,influence=4,astar`, `influence=4` (a `key=value` without a planner name)
/// belongs to `potential:k_rep=2`. Spaces around `:`, `,` and `=` are dropped.
fn join_key_lists(items: Vec<String>) -> Vec<String> {
    let mut joined: Vec<String> = Vec::with_capacity(items.len());
    for item in items {
        let tidy: String = item
            .split(':')
            .map(|part| {
                let pairs: Vec<String> = part
                    .split(',')
                    .map(|pair| {
                        let sides: Vec<&str> = pair.split('=').map(str::trim).collect();
                        sides.join("=")
                    })
                    .collect();
                pairs.join(",")
            })
            .collect::<Vec<_>>()
            .join(":");
        match joined.last_mut() {
            Some(last) if last.contains(':') && tidy.contains('=') && !tidy.contains(':') => {
                last.push(',');
                last.push_str(&tidy);
            }
            _ => joined.push(tidy),
        }
    }
    joined
}

fn strings(v: &[&str]) -> Vec<String> {
    v.iter().map(|s| s.to_string()).collect()
}

impl SweepConfig {
    /// The named preset, or `None` for an unknown name.
    pub fn preset(name: &str) -> Option<SweepConfig> {
        let base = SweepConfig {
            name: name.to_string(),
            families: strings(&["mixed"]),
            obstacles: vec![5, 10, 20, 30, 40, 50, 60, 70, 80, 90, 100],
            maps: 10,
            queries: 1,
            repeats: 10,
            seed: 1,
            width: 100.0,
            height: 100.0,
            cell_size: 1.0,
            planners: strings(&our_planners()),
            timeout_s: 10.0,
            reference_timeout_s: None,
            min_clearance: None,
            min_separation: None,
            movingai: Vec::new(),
            map_files: Vec::new(),
            external: Vec::new(),
            max_memory_mb: None,
            robot_radius: None,
        };
        match name {
            // The paper's Fig. 14: random mixed obstacles, 5 to 100, averaged over 10 runs.
            "fig14" => Some(base),
            // The paper's Fig. 13 and Fig. 15 maps: complex, traps, irregular, one on the way.
            "typical" => Some(SweepConfig {
                families: strings(&["mixed", "traps", "irregular", "one_on_the_way", "types"]),
                obstacles: vec![10, 30],
                maps: 2,
                repeats: 5,
                ..base
            }),
            // Many maps and queries per count, for length studies.
            "optimality" => Some(SweepConfig {
                families: strings(&["rectangles", "convex", "circles", "mixed", "irregular"]),
                obstacles: vec![5, 10, 20, 40, 60, 80, 100],
                maps: 20,
                queries: 5,
                repeats: 1,
                ..base
            }),
            // A few seconds: every family, two counts, one map each.
            "smoke" => Some(SweepConfig {
                families: all_families(),
                obstacles: vec![5, 15],
                maps: 1,
                queries: 2,
                repeats: 1,
                timeout_s: 20.0,
                ..base
            }),
            // Regression tracking: every family and planner plus a MovingAI map, under a minute.
            // The MovingAI paths are relative to the repository root ([`preset_base`]).
            "ci" => Some(SweepConfig {
                families: all_families(),
                obstacles: vec![10, 40],
                maps: 2,
                queries: 2,
                repeats: 3,
                timeout_s: 20.0,
                movingai: vec![MovingAiSpec {
                    map: "fixtures/movingai/arena.map".into(),
                    scen: "fixtures/movingai/arena.map.scen".into(),
                    limit: Some(20),
                    endpoints: Endpoints::Centres,
                    scen_checked: None,
                }],
                ..base
            }),
            // The sampling-based planners of OMPL beside ours: fig14's counts on the optimality
            // families (mixed among them), every OMPL planner at its 1 s budget, 3 seeded runs.
            "ompl" => Some(SweepConfig {
                families: strings(&["rectangles", "convex", "circles", "mixed", "irregular"]),
                maps: 2,
                queries: 1,
                repeats: 3,
                planners: strings(&ompl_preset_planners()),
                timeout_s: 20.0,
                ..base
            }),
            // Ours beside the peers on the reference map, 200 separated rectangles
            // (sides 10 to 50) on 1000 x 1000, cell 1.
            #[cfg(feature = "peers")]
            "peers" => Some(SweepConfig {
                families: strings(&["separated_rectangles"]),
                obstacles: vec![200],
                maps: 5,
                queries: 4,
                repeats: 3,
                width: 1000.0,
                height: 1000.0,
                planners: strings(&peers_preset_planners()),
                timeout_s: 60.0,
                ..base
            }),
            _ => None,
        }
    }

    /// Reads a TOML config file; errors name the file, line and field. A config naming a
    /// `preset` starts from it (and takes its `name` unless it gives one); list items are trimmed
    /// and every field is validated, naming the line it is on.
    pub fn from_file(path: &Path) -> Result<SweepConfig, Error> {
        let text = scenarios::files::read_text_bounded(path)
            .map_err(|e| Error::io(path, "cannot read config", e))?;
        if text.starts_with('\u{feff}') {
            return Err(Error::Input {
                file: path.to_path_buf(),
                line: Some(1),
                field: None,
                message: "the file starts with a byte-order mark (U+FEFF); save it as UTF-8 \
                          without one"
                    .into(),
            });
        }
        let raw: ConfigFile = toml::from_str(&text).map_err(|e| toml_error(path, &text, &e))?;
        let place = |e: Error| {
            e.in_file(path, |field| {
                Some(field_line(&text, field.split('/').next().unwrap_or(field)))
            })
        };
        let mut cfg = raw.into_config().map_err(place)?;
        cfg.normalise();
        cfg.validate().map_err(place)?;
        Ok(cfg)
    }

    /// Trims the spaces around every planner and family name (`"heightmap, astar"` splits into
    /// `heightmap` and ` astar`), and expands the planner `all` into every built-in and external
    /// planner not listed beside it.
    pub fn normalise(&mut self) {
        for list in [&mut self.planners, &mut self.families] {
            for item in list.iter_mut() {
                *item = item.trim().to_string();
            }
        }
        self.planners = join_key_lists(std::mem::take(&mut self.planners));
        // `all` twice is left as it is, for `validate` to name the repeat.
        let alls = self.planners.iter().filter(|p| *p == ALL).count();
        if let Some(k) = self
            .planners
            .iter()
            .position(|p| p == ALL)
            .filter(|_| alls == 1)
        {
            let listed: Vec<String> = self
                .planners
                .iter()
                .filter(|p| *p != ALL)
                .cloned()
                .collect();
            let every = all_planners()
                .into_iter()
                .map(String::from)
                .chain(self.external.iter().map(|e| e.name.clone()));
            let expanded: Vec<String> = every.filter(|n| !listed.contains(n)).collect();
            self.planners.splice(k..=k, expanded);
        }
        for spec in &mut self.movingai {
            spec.scen_checked = (spec.endpoints == Endpoints::Corners)
                .then(|| planners::catalogue::reference().name.to_string());
        }
    }

    /// Checks every field before anything runs; the message names the field at fault.
    pub fn validate(&self) -> Result<(), Error> {
        scenarios::files::check_id(&self.name).map_err(|e| Error::config("name", e))?;
        no_repeats("planners", &self.planners)?;
        no_repeats("families", &self.families)?;
        no_repeats("obstacles", &self.obstacles)?;
        use crate::limits::{self, MAX_MAPS, MAX_QUERIES, MAX_REPEATS};
        let families: Vec<&str> = scenarios::generators::Family::ALL
            .iter()
            .map(|f| f.name())
            .collect();
        for f in &self.families {
            if scenarios::generators::Family::from_name(f).is_none() {
                return Err(Error::config(
                    "families",
                    format!(
                        "unknown family `{f}`{} (known: {})",
                        crate::suggest::hint(f, families.iter().copied()),
                        families.join(", ")
                    ),
                ));
            }
        }
        self.validate_external()?;
        self.check_planner_names()?;
        if self.planners.is_empty() {
            return Err(Error::config("planners", "at least one planner is needed"));
        }
        if self.families.is_empty() && self.movingai.is_empty() && self.map_files.is_empty() {
            return Err(Error::config(
                "families",
                "at least one family (or a movingai or maps entry) is needed",
            ));
        }
        for spec in &self.map_files {
            limits::check_count("maps.queries", spec.queries, MAX_QUERIES)?;
        }
        if !self.families.is_empty() && (self.obstacles.is_empty() || self.maps == 0) {
            return Err(Error::config(
                "obstacles and maps",
                "at least one count and one map are needed",
            ));
        }
        if let Some(&n) = self.obstacles.iter().find(|&&n| n > MAX_OBSTACLES) {
            return Err(Error::config(
                "obstacles",
                format!("{n} obstacles is more than the {MAX_OBSTACLES} a sweep allows"),
            ));
        }
        limits::check_at_most("maps", self.maps, MAX_MAPS)?;
        limits::check_count("queries", self.queries, MAX_QUERIES)?;
        limits::check_count("repeats", self.repeats as usize, MAX_REPEATS as usize)?;
        limits::check_timeout("timeout_s", self.timeout_s)?;
        self.check_size()?;
        let world = scenarios::World::new(self.width, self.height, self.cell_size, Vec::new())
            .map_err(world_field_error)?;
        check_reference_timeout(self.reference_timeout_s)?;
        check_robot_radius(self.robot_radius)?;
        scenarios::check_memory(&world, self.max_memory_mb())
            .map_err(|e| Error::config("width/height/cell_size", e.to_string()))?;
        Ok(())
    }

    /// The robot radius, 0 for a point robot.
    pub fn robot_radius(&self) -> f64 {
        self.robot_radius.unwrap_or(0.0)
    }

    /// The memory limit of one world, MiB.
    pub fn max_memory_mb(&self) -> u64 {
        self.max_memory_mb
            .unwrap_or(scenarios::DEFAULT_MAX_MEMORY_MB)
    }

    /// Bounds the sweep's generated scenarios and its runs (all scenarios are built before the
    /// first run, so an unbounded product would exhaust memory first).
    fn check_size(&self) -> Result<(), Error> {
        use crate::limits::{MAX_RUNS, MAX_SCENARIOS};
        let scenarios = self
            .families
            .len()
            .saturating_mul(self.obstacles.len())
            .saturating_mul(self.maps);
        if scenarios > MAX_SCENARIOS {
            return Err(Error::config(
                "maps",
                format!(
                    "families x obstacle counts x maps makes {scenarios} scenarios, more than \
                     the limit of {MAX_SCENARIOS}"
                ),
            ));
        }
        let runs = scenarios
            .saturating_mul(self.queries)
            .saturating_mul(self.planners.len());
        if runs > MAX_RUNS {
            return Err(Error::config(
                "queries",
                format!(
                    "scenarios x queries x planners makes {runs} runs, more than the limit of \
                     {MAX_RUNS}"
                ),
            ));
        }
        Ok(())
    }
}

impl ConfigFile {
    /// The preset named (or, without one, an all-required config) with the given fields set.
    fn into_config(self) -> Result<SweepConfig, Error> {
        let mut cfg = match &self.preset {
            Some(p) => {
                let p = p.trim();
                SweepConfig::preset(p).ok_or_else(|| {
                    Error::config(
                        "preset",
                        format!(
                            "unknown preset `{p}`{} (known: {})",
                            crate::suggest::hint(p, PRESETS),
                            PRESETS.join(", ")
                        ),
                    )
                })?
            }
            None => {
                let given = [
                    self.name.is_some(),
                    self.families.is_some(),
                    self.obstacles.is_some(),
                    self.maps.is_some(),
                    self.queries.is_some(),
                    self.repeats.is_some(),
                    self.seed.is_some(),
                    self.planners.is_some(),
                ];
                if let Some(k) = given.iter().position(|g| !g) {
                    return Err(Error::config(
                        REQUIRED[k],
                        "missing (every config needs it unless it names a `preset`)",
                    ));
                }
                let mut base = SweepConfig::preset("fig14")
                    .ok_or_else(|| Error::config("preset", "no fig14 preset"))?;
                base.movingai.clear();
                base
            }
        };
        fn set<T>(dst: &mut T, v: Option<T>) {
            if let Some(v) = v {
                *dst = v;
            }
        }
        set(&mut cfg.name, self.name);
        set(&mut cfg.families, self.families);
        set(&mut cfg.obstacles, self.obstacles);
        match self.maps {
            Some(MapsField::Count(n)) => cfg.maps = n,
            Some(MapsField::Files(files)) => cfg.map_files = files,
            None => {}
        }
        set(&mut cfg.queries, self.queries);
        set(&mut cfg.repeats, self.repeats);
        set(&mut cfg.seed, self.seed);
        set(&mut cfg.width, self.width);
        set(&mut cfg.height, self.height);
        set(&mut cfg.cell_size, self.cell_size);
        set(&mut cfg.planners, self.planners);
        set(&mut cfg.timeout_s, self.timeout_s);
        set(&mut cfg.movingai, self.movingai);
        set(&mut cfg.min_clearance, self.min_clearance.map(Some));
        set(&mut cfg.min_separation, self.min_separation.map(Some));
        set(&mut cfg.max_memory_mb, self.max_memory_mb.map(Some));
        set(&mut cfg.robot_radius, self.robot_radius.map(Some));
        set(
            &mut cfg.reference_timeout_s,
            self.reference_timeout_s.map(Some),
        );
        set(&mut cfg.external, self.external);
        Ok(cfg)
    }
}

/// A TOML parse error of the config `file` (whose text is `text`): its line, and the key set on
/// that line as the field when there is one.
fn toml_error(file: &Path, text: &str, e: &toml::de::Error) -> Error {
    let line = e.span().map(|s| line_of(text, s.start));
    let message = e.message().trim_end().to_string();
    let key = line
        .and_then(|l| text.lines().nth(l - 1))
        .and_then(|l| l.split_once('='))
        .map(|(k, _)| k.trim())
        .filter(|k| !k.is_empty() && !k.starts_with(['#', '[']));
    match key {
        Some(field) => Error::Config {
            file: Some(file.to_path_buf()),
            line,
            field: field.to_string(),
            message,
        },
        None => Error::Input {
            file: file.to_path_buf(),
            line,
            field: None,
            message,
        },
    }
}

/// The 1-based line of byte offset `at` in `text`.
fn line_of(text: &str, at: usize) -> usize {
    text[..at.min(text.len())].matches('\n').count() + 1
}

/// The line on which `field = ...` is set in a TOML text (1 when it is not there).
fn field_line(text: &str, field: &str) -> usize {
    text.lines()
        .position(|l| {
            l.trim_start()
                .strip_prefix(field.trim())
                .is_some_and(|rest| rest.trim_start().starts_with('='))
        })
        .map_or(1, |k| k + 1)
}

impl SweepConfig {
    /// `Err` naming the first planner spec that is neither a built-in or added planner (with
    /// keys it takes and values it accepts) nor an `external` entry, or two specs of one
    /// planner that resolve to the same settings.
    pub fn check_planner_names(&self) -> Result<(), Error> {
        let bad = |why: String| Error::config("planners", why);
        let mut resolved: Vec<(&str, String, String)> = Vec::new();
        for spec in &self.planners {
            if self.external.iter().any(|e| &e.name == spec) {
                continue;
            }
            let base = spec.split(':').next().unwrap_or_default().trim();
            if self.external.iter().any(|e| e.name == base) {
                return Err(bad(format!(
                    "planner `{base}` is external and takes no keys"
                )));
            }
            let planner = crate::registry::resolve(spec)
                .ok_or_else(|| bad(unknown_planner(base)))?
                .map_err(bad)?;
            let config = planner.config();
            if let Some((other, _, _)) = resolved.iter().find(|(_, b, c)| b == base && *c == config)
            {
                if other == spec {
                    return Err(bad(format!("`{spec}` is listed twice")));
                }
                return Err(bad(format!(
                    "`{other}` and `{spec}` are the same configuration ({config})"
                )));
            }
            resolved.push((spec, base.to_string(), config));
        }
        Ok(())
    }

    /// External entries: valid specs, names unique and distinct from the built-in planners.
    pub fn validate_external(&self) -> Result<(), Error> {
        for (k, e) in self.external.iter().enumerate() {
            let field = format!("external[{k}]");
            e.spec().map_err(|why| why.for_field(&field))?;
            if crate::registry::is_known(&e.name) {
                return Err(Error::config(
                    field,
                    format!("`{}` is a built-in planner's name; choose another", e.name),
                ));
            }
            if self.external[..k].iter().any(|o| o.name == e.name) {
                return Err(Error::config(
                    field,
                    format!("`{}` is defined twice", e.name),
                ));
            }
        }
        Ok(())
    }
}

/// The longest reference time limit accepted, seconds (a week).
pub const MAX_REFERENCE_TIMEOUT_S: f64 = 604_800.0;

/// `Err` naming the field `robot_radius` unless `r` is absent or a finite number at least 0.
pub fn check_robot_radius(r: Option<f64>) -> Result<(), Error> {
    match r {
        Some(r) if !(r.is_finite() && r >= 0.0) => Err(Error::config(
            "robot_radius",
            format!("must be a finite number at least 0, got {r}"),
        )),
        _ => Ok(()),
    }
}

/// `Err` naming the field `reference_timeout_s` unless `secs` is absent or a number of
/// seconds in `[0, MAX_REFERENCE_TIMEOUT_S]`.
pub fn check_reference_timeout(secs: Option<f64>) -> Result<(), Error> {
    match secs {
        Some(s) if !(0.0..=MAX_REFERENCE_TIMEOUT_S).contains(&s) => Err(Error::config(
            "reference_timeout_s",
            format!("must be 0 (skip the reference) to {MAX_REFERENCE_TIMEOUT_S} seconds, got {s}"),
        )),
        _ => Ok(()),
    }
}

impl SweepConfig {
    /// The reference's per-call limit: `None` when it is skipped (`reference_timeout_s` 0),
    /// else `reference_timeout_s`, or `timeout_s` when that is absent.
    pub fn reference_limit(&self) -> Option<std::time::Duration> {
        match self.reference_timeout_s {
            Some(0.0) => None,
            Some(s) => Some(std::time::Duration::from_secs_f64(s)),
            None => Some(std::time::Duration::from_secs_f64(self.timeout_s)),
        }
    }
}

/// Refuses a list that names one value twice (its runs would be recorded, and counted, twice);
/// `field` names the list (config field or flag) in the error.
pub fn no_repeats<T: PartialEq + std::fmt::Display>(
    field: &str,
    values: &[T],
) -> Result<(), Error> {
    for (k, v) in values.iter().enumerate() {
        if values[..k].contains(v) {
            return Err(Error::config(field, format!("`{v}` is listed twice")));
        }
    }
    Ok(())
}

/// The folder a preset's relative paths (the `ci` preset's MovingAI files) are resolved
/// against: the workspace root this binary was built from, or the current folder when that
/// root is gone (a binary copied elsewhere).
pub fn preset_base() -> PathBuf {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    if root.join("Cargo.toml").is_file() {
        root
    } else {
        PathBuf::from(".")
    }
}

/// The folder a config file's relative paths are resolved against: the file's own folder.
pub fn config_base(config: &Path) -> PathBuf {
    match config.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// `path` resolved against `base` (unchanged when absolute).
pub fn resolve(base: &Path, path: &str) -> PathBuf {
    base.join(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_preset_exists_and_validates() {
        for name in PRESETS {
            let cfg = SweepConfig::preset(name).unwrap();
            assert_eq!(cfg.name, name);
            if name == "ompl" && crate::ompl::driver().is_none() {
                continue;
            }
            cfg.validate().unwrap();
        }
        assert!(SweepConfig::preset("nope").is_none());
    }

    #[test]
    fn fig14_is_the_papers_sweep() {
        let cfg = SweepConfig::preset("fig14").unwrap();
        assert_eq!(cfg.families, vec!["mixed"]);
        assert_eq!(
            cfg.obstacles,
            vec![5, 10, 20, 30, 40, 50, 60, 70, 80, 90, 100]
        );
        assert_eq!(
            (cfg.maps, cfg.repeats, cfg.width, cfg.cell_size),
            (10, 10, 100.0, 1.0)
        );
    }

    #[test]
    fn bad_values_name_the_field() {
        let mut cfg = SweepConfig::preset("smoke").unwrap();
        cfg.planners = vec!["dstar".into()];
        assert!(
            cfg.validate()
                .unwrap_err()
                .to_string()
                .starts_with("error: planners: unknown planner `dstar`")
        );
        let mut cfg = SweepConfig::preset("smoke").unwrap();
        cfg.cell_size = 1e-5;
        assert!(
            cfg.validate()
                .unwrap_err()
                .to_string()
                .contains("limit of 100000000 cells")
        );
        let mut cfg = SweepConfig::preset("smoke").unwrap();
        cfg.families = vec!["volcanoes".into()];
        assert!(
            cfg.validate()
                .unwrap_err()
                .to_string()
                .starts_with("error: families: unknown family")
        );
    }

    #[test]
    fn repeats_and_unsafe_names_are_refused() {
        let mut cfg = SweepConfig::preset("smoke").unwrap();
        cfg.planners = vec!["astar".into(), "astar".into()];
        assert_eq!(
            cfg.validate().unwrap_err().to_string(),
            "error: planners: `astar` is listed twice"
        );
        let mut cfg = SweepConfig::preset("smoke").unwrap();
        cfg.obstacles = vec![5, 5];
        assert_eq!(
            cfg.validate().unwrap_err().to_string(),
            "error: obstacles: `5` is listed twice"
        );
        let mut cfg = SweepConfig::preset("smoke").unwrap();
        cfg.families = vec!["mixed".into(), "mixed".into()];
        assert_eq!(
            cfg.validate().unwrap_err().to_string(),
            "error: families: `mixed` is listed twice"
        );
        let mut cfg = SweepConfig::preset("smoke").unwrap();
        cfg.name = "../../evil".into();
        assert!(
            cfg.validate()
                .unwrap_err()
                .to_string()
                .starts_with("error: name: ")
        );
    }

    #[test]
    fn toml_round_trip_and_errors() {
        let dir = std::env::temp_dir().join(format!("pathbench-cfg-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("c.toml");
        let cfg = SweepConfig::preset("typical").unwrap();
        std::fs::write(&path, toml::to_string(&cfg).unwrap()).unwrap();
        assert_eq!(SweepConfig::from_file(&path).unwrap(), cfg);
        std::fs::write(
            &path,
            "name = \"x\"\nfamilies = [\"mixed\"]\nobstacles = \"many\"\n",
        )
        .unwrap();
        let err = SweepConfig::from_file(&path).unwrap_err();
        assert!(
            matches!(&err, Error::Config { line: Some(3), field, .. } if field == "obstacles"),
            "{err:?}"
        );
        assert!(err.to_string().contains("c.toml:3: obstacles: "), "{err}");
        std::fs::write(&path, "name = \"x\"\n[[oops\n").unwrap();
        let err = SweepConfig::from_file(&path).unwrap_err();
        assert!(matches!(err, Error::Input { line: Some(2), .. }), "{err:?}");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_config_can_start_from_a_preset() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("c.toml");
        std::fs::write(
            &path,
            "preset = \"smoke\"\nmaps = 3\nplanners = [\"astar \", \" visgraph\"]\n",
        )
        .unwrap();
        let cfg = SweepConfig::from_file(&path).unwrap();
        let smoke = SweepConfig::preset("smoke").unwrap();
        assert_eq!(cfg.name, "smoke");
        assert_eq!(cfg.maps, 3);
        assert_eq!(cfg.planners, vec!["astar", "visgraph"]);
        assert_eq!((cfg.families, cfg.queries), (smoke.families, smoke.queries));
        std::fs::write(&path, "preset = \"smoke\"\nname = \"mine\"\n").unwrap();
        assert_eq!(SweepConfig::from_file(&path).unwrap().name, "mine");
        std::fs::write(&path, "\n\npreset = \"smok\"\n").unwrap();
        let err = SweepConfig::from_file(&path).unwrap_err().to_string();
        assert!(
            err.contains("c.toml:3: preset: unknown preset `smok` (did you mean `smoke`?)"),
            "{err}"
        );
        for (maps, want) in [
            (
                "\"x\"",
                "c.toml:2: maps: expected a count of maps (an integer) or a list",
            ),
            ("-1", "c.toml:2: maps: -1 is not a count of maps"),
            (
                "[{ fil = \"m.yaml\" }]",
                "c.toml:2: maps: unknown field `fil`",
            ),
        ] {
            std::fs::write(&path, format!("preset = \"smoke\"\nmaps = {maps}\n")).unwrap();
            let err = SweepConfig::from_file(&path).unwrap_err().to_string();
            assert!(err.contains(want), "{err}");
        }
        for (line, want) in [
            (
                "cell_size = 0.0001",
                "c.toml:2: cell_size: cell_size 0.0001 makes a",
            ),
            (
                "height = -3",
                "c.toml:2: height: workspace height must be a positive",
            ),
            (
                "width = 1e300",
                "c.toml:2: width: 1e300 is outside the supported range",
            ),
        ] {
            std::fs::write(&path, format!("preset = \"smoke\"\n{line}\n")).unwrap();
            let err = SweepConfig::from_file(&path).unwrap_err().to_string();
            assert!(err.contains(want), "{err}");
        }
        std::fs::write(&path, "preset = \"smoke\"\nrepeats = 0\n").unwrap();
        let err = SweepConfig::from_file(&path).unwrap_err().to_string();
        assert!(err.ends_with("c.toml:2: repeats: at least 1"), "{err}");
    }

    #[test]
    fn all_twice_is_named_as_a_repeat() {
        let mut cfg = SweepConfig::preset("smoke").unwrap();
        cfg.planners = vec!["all".into(), "all".into()];
        cfg.normalise();
        let err = cfg.validate().unwrap_err().to_string();
        assert!(err.contains("`all` is listed twice"), "{err}");
    }

    #[test]
    fn all_expands_to_every_planner_not_listed_beside_it() {
        let mut cfg = SweepConfig::preset("smoke").unwrap();
        cfg.external = vec![ExternalEntry::parse("line=python3 line.py").unwrap()];
        cfg.planners = vec!["astar".into(), " all".into()];
        cfg.normalise();
        let mut want = vec!["astar".to_string()];
        want.extend(
            all_planners()
                .into_iter()
                .filter(|p| *p != "astar")
                .map(String::from),
        );
        want.push("line".into());
        assert_eq!(cfg.planners, want);
        cfg.validate().unwrap();
    }
}
