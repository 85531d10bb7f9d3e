//! The command line: clap definitions of every subcommand and flag, with their defaults.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand};

/// pathbench: benchmark and evaluate 2D global path planners against the exact optimum.
#[derive(Debug, Parser)]
#[command(name = "pathbench", version, about, long_about = None)]
pub struct Cli {
    /// What to do (without one, pathbench prints this help and exits 2).
    #[command(subcommand)]
    pub command: Option<Command>,
    /// The OMPL driver that runs the ompl-* planners (built by `bash peers/ompl/build.sh` as
    /// peers/ompl/build/pathbench-ompl) [default: $PATHBENCH_OMPL].
    #[arg(long, global = true, value_name = "PATH")]
    pub ompl_driver: Option<PathBuf>,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Run a sweep of generated (and MovingAI) scenarios and write records, plots and a report.
    Sweep(SweepArgs),
    /// Run every query of one scenario file and print a table.
    Run(RunArgs),
    /// Generate a scenario file.
    Gen(GenArgs),
    /// Run every scenario line of a MovingAI .map/.scen pair.
    Movingai(MovingAiArgs),
    /// Import a ROS map (.yaml), an image (.png/.pgm) or a polygon file (.geojson/.json/.wkt)
    /// as a scenario file with queries.
    Import(ImportArgs),
    /// Join shard folders into one run folder.
    Merge(MergeArgs),
    /// Re-draw summary, plots and index.html of a run folder from its records.
    Report(ReportArgs),
    /// Compare a run folder with a baseline of the same preset; exit 1 on a regression.
    Compare(CompareArgs),
    /// Run a sweep on a Slurm cluster as a job array of shards and a merge job.
    #[command(subcommand)]
    Slurm(SlurmCommand),
    /// Write a run folder in OMPL's formats: `ompl-log` (OMPL's benchmark log, one experiment
    /// per scenario) or `planner-arena` (the SQLite database Planner Arena reads).
    Export(ExportArgs),
}

/// `pathbench export`.
#[derive(Debug, Args)]
pub struct ExportArgs {
    /// `ompl-log` or `planner-arena`.
    pub format: String,
    /// The run folder (holding manifest.json and runs.csv).
    pub dir: PathBuf,
    /// The file to write (FILE.log or FILE.db); replaced whole.
    #[arg(long)]
    pub out: PathBuf,
}

/// `pathbench slurm`.
#[derive(Debug, Subcommand)]
pub enum SlurmCommand {
    /// Write DIR/slurm/shards.sbatch (a job array, one shard per task) and
    /// DIR/slurm/merge.sbatch (run once every shard succeeded), and submit both with sbatch.
    // --shard, --shard-count and --resume are hidden here: the job script sets them, and they
    // are refused when given.
    #[command(
        after_help = "--out DIR is required: the submission folder (shards in \
                            DIR/shards/K, the merged run in DIR/merged). The job script sets \
                            --shard and --resume.",
        mut_arg("shard", |a| a.hide(true)),
        mut_arg("shard_count", |a| a.hide(true)),
        mut_arg("resume", |a| a.hide(true))
    )]
    Submit(Box<SlurmSubmitArgs>),
    /// Show which shards of a submission are done, running, pending, failed or missing.
    Status(SlurmStatusArgs),
}

/// `pathbench slurm submit`.
#[derive(Debug, Args)]
pub struct SlurmSubmitArgs {
    /// The sweep's flags; --out (the submission folder) is required, --shard and --resume are
    /// set by the job script.
    #[command(flatten)]
    pub sweep: SweepArgs,
    /// Number of shards (array tasks), 1 to 10000.
    #[arg(long, default_value_t = 4)]
    pub array_size: usize,
    /// Slurm partition (sbatch --partition) [default: the cluster's].
    #[arg(long)]
    pub partition: Option<String>,
    /// Time limit of each task and of the merge job, in sbatch's --time format (e.g. 2:00:00)
    /// [default: the partition's].
    #[arg(long)]
    pub time: Option<String>,
    /// Print the two job scripts and the sbatch commands; write and submit nothing.
    #[arg(long)]
    pub dry_run: bool,
}

/// `pathbench slurm status`.
#[derive(Debug, Args)]
pub struct SlurmStatusArgs {
    /// The submission folder (`slurm submit --out`).
    pub dir: PathBuf,
}

/// `pathbench sweep`.
#[derive(Debug, Args, Default)]
pub struct SweepArgs {
    /// Preset (see README) [default: fig14].
    #[arg(long, conflicts_with = "config", help = preset_help())]
    pub preset: Option<String>,
    /// A TOML config file with the fields of a preset (see README).
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Comma-separated planners [default: the preset's].
    #[arg(long, value_delimiter = ',', help = planner_help("the preset's; every preset but peers: "))]
    pub planners: Option<Vec<String>>,
    /// Comma-separated generator families [default: the preset's].
    #[arg(long, value_delimiter = ',', help = family_help("Comma-separated generator families [default: the preset's]"))]
    pub families: Option<Vec<String>>,
    /// Comma-separated obstacle counts, each at most 10000 [default: the preset's].
    #[arg(long, value_delimiter = ',', value_parser = trimmed_count)]
    pub obstacles: Option<Vec<usize>>,
    /// Maps per (family, obstacle count), at most 10000 [default: the preset's].
    #[arg(long)]
    pub maps: Option<usize>,
    /// Queries per map, 1 to 10000 [default: the preset's].
    #[arg(long)]
    pub queries: Option<usize>,
    /// Timed repeats of every prepare and query, after one warm-up, 1 to 1000 [default: the
    /// preset's].
    #[arg(long)]
    pub repeats: Option<u32>,
    /// Base seed [default: 1].
    #[arg(long)]
    pub seed: Option<u64>,
    /// Worker threads, at most 256; use 1 for published timings (nothing else of the sweep runs
    /// beside the planner being timed); 0 means one per core.
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
    /// Per-run time limit in seconds, at most 86400 [default: the preset's, 10 s for most].
    #[arg(long)]
    pub timeout: Option<f64>,
    /// Per-call time limit of the exact reference (visgraph) in seconds; 0 skips the
    /// reference (no row then has an optimum) [default: the run time limit].
    #[arg(long)]
    pub reference_timeout: Option<f64>,
    /// The largest estimated memory one world may need, MiB [default: 2048].
    #[arg(long, value_name = "MB")]
    pub max_memory: Option<u64>,
    /// Plan for a disc robot of radius R: planners get the obstacles grown by R, every `ok`
    /// path keeps a clearance of at least R, and generated maps draw their queries for the
    /// robot [default: 0, a point robot].
    #[arg(long, value_name = "R")]
    pub robot_radius: Option<f64>,
    /// Output folder [default: results/<preset>-<UTC time>].
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Run only shard K of N (1-based), e.g. 2/4, for job arrays; join with `merge`. `auto`
    /// takes K and N from the job array: Slurm's SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_COUNT
    /// and SLURM_ARRAY_TASK_MIN, or a Kubernetes Indexed Job's JOB_COMPLETION_INDEX with
    /// --shard-count.
    #[arg(long)]
    pub shard: Option<String>,
    /// With --shard auto: the number of shards N (a Kubernetes Indexed Job's completions; with
    /// Slurm it must equal SLURM_ARRAY_TASK_COUNT).
    #[arg(long, value_name = "N")]
    pub shard_count: Option<usize>,
    /// Complete an interrupted run in --out: skip recorded runs, append the rest.
    #[arg(long)]
    pub resume: bool,
    /// A planner run as a child process, NAME=COMMAND (repeatable); it speaks the protocol of
    /// docs/external-planners.md. Without --planners it runs beside the default planners.
    #[arg(long = "external", value_name = "NAME=COMMAND")]
    pub external: Vec<String>,
}

/// `pathbench run`.
#[derive(Debug, Args)]
pub struct RunArgs {
    /// The scenario JSON file.
    pub scenario: PathBuf,
    /// Comma-separated planners [default: the presets' planners].
    #[arg(long, value_delimiter = ',', help = planner_help(""))]
    pub planners: Option<Vec<String>>,
    /// Timed repeats after one warm-up, 1 to 1000.
    #[arg(long, default_value_t = 3)]
    pub repeats: u32,
    /// Per-run time limit in seconds, at most 86400.
    #[arg(long, default_value_t = 10.0)]
    pub timeout: f64,
    /// Per-call time limit of the exact reference (visgraph) in seconds; 0 skips the
    /// reference (no row then has an optimum) [default: --timeout].
    #[arg(long)]
    pub reference_timeout: Option<f64>,
    /// The largest estimated memory the world may need, MiB [default: 2048].
    #[arg(long, value_name = "MB")]
    pub max_memory: Option<u64>,
    /// Plan for a disc robot of radius R: planners get the obstacles grown by R, and every `ok`
    /// path keeps a clearance of at least R [default: 0, a point robot].
    #[arg(long, value_name = "R")]
    pub robot_radius: Option<f64>,
    /// Output folder [default: results/run-<scenario id>-<UTC time>].
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// A planner run as a child process, NAME=COMMAND (repeatable); it speaks the protocol of
    /// docs/external-planners.md. Without --planners it runs beside the default planners.
    #[arg(long = "external", value_name = "NAME=COMMAND")]
    pub external: Vec<String>,
    /// Complete an interrupted run in --out (same scenario and flags): skip recorded runs,
    /// append the rest.
    #[arg(long)]
    pub resume: bool,
}

/// `pathbench gen`.
#[derive(Debug, Args)]
pub struct GenArgs {
    /// Generator family.
    #[arg(long, help = family_help("Generator family"))]
    pub family: String,
    /// Number of obstacles (for mazes: the lattice size, see the family's doc).
    #[arg(long, default_value_t = 20)]
    pub obstacles: usize,
    /// Seed.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Number of queries, 1 to 10000.
    #[arg(long, default_value_t = 1)]
    pub queries: usize,
    /// Workspace width.
    #[arg(long, default_value_t = 100.0)]
    pub width: f64,
    /// Workspace height.
    #[arg(long, default_value_t = 100.0)]
    pub height: f64,
    /// Grid cell size.
    #[arg(long, default_value_t = 1.0)]
    pub cell_size: f64,
    /// Draw the queries for a disc robot of radius R: start and goal keep the clearance plus R
    /// from the obstacles, in cells free in the world grown by R (run it with the same
    /// `--robot-radius`) [default: 0, a point robot].
    #[arg(long, value_name = "R")]
    pub robot_radius: Option<f64>,
    /// Output file [default: standard output].
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// The largest estimated memory the world may need, MiB [default: 2048].
    #[arg(long, value_name = "MB")]
    pub max_memory: Option<u64>,
}

/// `pathbench movingai`.
#[derive(Debug, Args)]
pub struct MovingAiArgs {
    /// The .map file.
    #[arg(long)]
    pub map: PathBuf,
    /// The .scen file [default: the map's path with `.scen` appended, MAP.scen].
    #[arg(long)]
    pub scen: Option<PathBuf>,
    /// Where start and goal sit: `centres` of their cells (the .scen length checked against
    /// the octile grid planner), or the cells' integer top-left `corners` (GPPC any-angle; the
    /// length checked against the exact reference, visgraph).
    #[arg(long, value_enum, default_value_t = crate::config::Endpoints::Centres)]
    pub endpoints: crate::config::Endpoints,
    /// Comma-separated planners [default: the presets' planners].
    #[arg(long, value_delimiter = ',', help = planner_help(""))]
    pub planners: Option<Vec<String>>,
    /// Use only the first N scenario lines [default: all].
    #[arg(long)]
    pub limit: Option<usize>,
    /// Timed repeats after one warm-up, 1 to 1000.
    #[arg(long, default_value_t = 1)]
    pub repeats: u32,
    /// Per-run time limit in seconds, at most 86400.
    #[arg(long, default_value_t = 10.0)]
    pub timeout: f64,
    /// Per-call time limit of the exact reference (visgraph) in seconds; 0 skips the
    /// reference (no row then has an optimum) [default: --timeout].
    #[arg(long)]
    pub reference_timeout: Option<f64>,
    /// Worker threads, at most 256 (0 = one per core).
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
    /// The largest estimated memory the map may need, MiB [default: 2048].
    #[arg(long, value_name = "MB")]
    pub max_memory: Option<u64>,
    /// Plan for a disc robot of radius R: planners get the obstacles grown by R, and every `ok`
    /// path keeps a clearance of at least R [default: 0, a point robot].
    #[arg(long, value_name = "R")]
    pub robot_radius: Option<f64>,
    /// Output folder [default: results/movingai-<map>-<UTC time>].
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// A planner run as a child process, NAME=COMMAND (repeatable); it speaks the protocol of
    /// docs/external-planners.md. Without --planners it runs beside the default planners.
    #[arg(long = "external", value_name = "NAME=COMMAND")]
    pub external: Vec<String>,
    /// Complete an interrupted run in --out (same files and flags): skip recorded runs, append
    /// the rest.
    #[arg(long)]
    pub resume: bool,
}

/// `pathbench import`.
#[derive(Debug, Args)]
pub struct ImportArgs {
    /// The map: a ROS map_server YAML (.yaml/.yml), an image (.png/.pgm) or polygons
    /// (.geojson/.json/.wkt); the extension chooses the format.
    pub file: PathBuf,
    /// Random start/goal pairs to draw, 1 to 10000 (ignored with --queries-file).
    #[arg(long, default_value_t = 20)]
    pub queries: usize,
    /// Seed of the random pairs.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// The smallest start-goal distance, world units (metres for ROS maps) [default: a quarter
    /// of the diagonal of the free cells' bounding box].
    #[arg(long)]
    pub min_distance: Option<f64>,
    /// Given pairs instead of random ones: one `sx sy gx gy` a line, in the map's frame.
    #[arg(long, conflicts_with_all = ["min_distance", "robot_radius"])]
    pub queries_file: Option<PathBuf>,
    /// Draw the random pairs where a disc robot of radius R fits: in one free component of the
    /// obstacles grown by R (plan with the same `--robot-radius`) [default: 0, a point robot].
    #[arg(long, value_name = "R")]
    pub robot_radius: Option<f64>,
    /// ROS maps: what unknown cells become.
    #[arg(long, default_value = "occupied", value_parser = ["free", "occupied"])]
    pub unknown: String,
    /// ROS maps: rotate the world by the origin's yaw (without it the yaw is only recorded).
    #[arg(long)]
    pub apply_yaw: bool,
    /// Plain images: pixels darker than this brightness (0 black, 1 white) are occupied.
    #[arg(long, default_value_t = 0.5)]
    pub threshold: f64,
    /// Plain images: the side of a pixel [default: 1]; polygon files: the grid cell size
    /// [default: the longer workspace side / 200].
    #[arg(long)]
    pub resolution: Option<f64>,
    /// Polygon files: the workspace x0,y0,x1,y1 in the file's coordinates [default: the
    /// polygons' bounding box plus --margin].
    #[arg(long, value_name = "X0,Y0,X1,Y1", allow_hyphen_values = true)]
    pub workspace: Option<String>,
    /// Polygon files: the margin around the bounding box [default: 5% of its longer side].
    #[arg(long)]
    pub margin: Option<f64>,
    /// The largest estimated memory the world may need, MiB [default: 2048].
    #[arg(long, value_name = "MB")]
    pub max_memory: Option<u64>,
    /// Output file [default: standard output].
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// `pathbench merge`.
#[derive(Debug, Args)]
pub struct MergeArgs {
    /// The shard folders.
    #[arg(required = true)]
    pub dirs: Vec<PathBuf>,
    /// The merged folder (must not hold runs.csv yet).
    #[arg(long)]
    pub out: PathBuf,
    /// Merge the shards given even when some are missing or did not complete; the manifest
    /// then says "complete": false and lists them (missing_shards, incomplete_shards).
    #[arg(long)]
    pub allow_partial: bool,
}

/// `pathbench report`.
#[derive(Debug, Args)]
pub struct ReportArgs {
    /// The run folder (holding runs.csv).
    pub dir: PathBuf,
}

/// `pathbench compare`.
#[derive(Debug, Args)]
pub struct CompareArgs {
    /// The baseline run folder (e.g. baselines/ci).
    pub baseline: PathBuf,
    /// The run folder to check.
    pub current: PathBuf,
    /// A planner's time (divided by the run's calibration time) may grow by this factor before
    /// it counts as a regression.
    #[arg(long, default_value_t = reports::compare::DEFAULT_TIME_TOLERANCE)]
    pub time_tolerance: f64,
}

/// The `--preset` help: every preset of [`crate::config::PRESETS`].
fn preset_help() -> String {
    format!(
        "Preset, one of: {} (see README) [default: fig14]",
        crate::config::PRESETS.join(", ")
    )
}

/// `what`, then every generator family of [`scenarios::generators::Family::ALL`].
/// The `--planners` help: the default planners after `default`, and every built-in one with
/// its keys, from [`planners::catalogue`], then the added ones.
fn planner_help(default: &str) -> String {
    let known: Vec<String> = crate::config::all_planners()
        .into_iter()
        .map(|name| match planners::catalogue::find(name) {
            Some(e) if !e.keys.is_empty() => {
                let keys: Vec<&str> = e.keys.iter().map(|k| k.key).collect();
                format!("{name} (keys: {})", keys.join(", "))
            }
            _ => name.to_string(),
        })
        .collect();
    format!(
        "Comma-separated planners, or all; NAME:key=value,... sets a planner's keys, e.g. \
         potential:k_rep=2,step_limit=5000 (README \"Planner parameters\") [default: \
         {default}{}]; known: {}",
        crate::config::our_planners().join(","),
        known.join(", ")
    )
}

fn family_help(what: &str) -> String {
    let names: Vec<&str> = scenarios::generators::Family::ALL
        .iter()
        .map(|f| f.name())
        .collect();
    format!("{what}; one of: {}", names.join(", "))
}

/// An obstacle count with the spaces around it trimmed (`--obstacles "10, 20"`).
fn trimmed_count(s: &str) -> Result<usize, String> {
    s.trim()
        .parse()
        .map_err(|e| format!("`{s}` is not an obstacle count: {e}"))
}
