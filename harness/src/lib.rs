//! The pathbench harness behind the `pathbench` binary, and a library: a crate that implements
//! [`planners::Planner`] gets the whole command line with its planner added through
//! [`Pathbench`] (`harness::Pathbench::default().planner(MyPlanner).main()`).
//!
//! - [`pathbench`]: [`Pathbench`], the command line as a library call.
//!
//! - [`cli`]: the command line (clap), every flag with its default.
//! - [`commands`]: the subcommands `sweep`, `run`, `gen`, `movingai`.
//! - [`config`]: presets, TOML configs and their validation.
//! - [`error`]: [`Error`], why a command failed (file, line, field) and its exit code.
//! - [`import`]: `import` (ROS maps, images, polygon files as scenario files) and a config's
//!   `maps` entries.
//! - [`sweep`]: scenarios of a config, shards, the parallel run with progress and the reports.
//! - [`runner`]: per scenario, the exact reference, then each planner, each path validated.
//! - [`execute`]: one planner on one world in its own thread: timing, panics, time limits.
//! - [`external`]: planners as child processes speaking the line-delimited JSON protocol.
//! - [`validate`]: the exact validator (parry2d-f64) that decides `ok` versus `invalid`.
//! - [`metrics`]: length, turning, ratios, medians.
//! - [`output`]: streaming `runs.csv` / `paths.jsonl`, resume, atomic whole-file writes.
//! - [`manifest`]: the run manifest (`manifest.json`, the struct [`reports::Manifest`]).
//! - [`merge`]: joining shard folders.
//! - [`slurm`]: `slurm submit` (job-array and merge scripts for sbatch) and `slurm status`.
//! - [`report`]: summary, plots, gallery and `index.html` of a run folder.
//! - [`registry`]: planner names.
//! - [`limits`]: the largest counts and time limits accepted, and their checks.
//! - [`suggest`]: "did you mean" hints for unknown names.
//! - [`stdout`]: printing that ends quietly when standard output is a closed pipe.
//! - [`calibrate`]: the fixed workload `compare` divides times by.
//! - [`alloc_counter`]: the counting global allocator behind `peak_bytes`; a binary installs it
//!   with [`count_allocations!`] (a library must not choose the global allocator).

pub mod alloc_counter;
pub mod calibrate;
pub mod cli;
pub mod commands;
pub mod config;
pub mod error;
pub mod execute;
pub mod export;
pub mod external;
pub mod import;
pub mod limits;
pub mod manifest;
pub mod merge;
pub mod metrics;
pub mod ompl;
pub mod output;
pub mod pathbench;
pub mod registry;
pub mod report;
pub mod runner;
pub mod slurm;
pub mod stdout;
pub mod suggest;
pub mod sweep;
pub mod validate;

pub use pathbench::Pathbench;

/// Installs [`alloc_counter::CountingAllocator`] as the program's global allocator, so records
/// carry `peak_bytes`; without it that column is empty. One line at the top level of a binary:
/// `harness::count_allocations!();`.
#[macro_export]
macro_rules! count_allocations {
    () => {
        #[global_allocator]
        static PATHBENCH_COUNTING_ALLOCATOR: $crate::alloc_counter::CountingAllocator =
            $crate::alloc_counter::CountingAllocator;
    };
}

#[cfg(test)]
count_allocations!();

pub use error::Error;
