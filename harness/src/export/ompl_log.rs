//! OMPL's benchmark log format (the text `ompl::tools::Benchmark::saveResultsToStream` writes
//! and `ompl_benchmark_statistics` reads): one experiment block per scenario, concatenated.

use std::fmt::Write;
use std::path::{Path, PathBuf};

use super::model::{Benchmark, Experiment, PROGRESS_PROPERTIES, PlannerRuns, RUN_PROPERTIES};
use super::{STATUS_ENUM, Value};

/// The log files of `bench` for `--out out`, each with its text: `out` itself when `bench` has
/// one experiment, else `<out without .log>-<scenario id stem>.log` per experiment (the
/// experiments are in id-stem order, so a shell glob passes them to the converter in the
/// order of the database pathbench writes directly).
pub fn files(bench: &Benchmark, out: &Path) -> Vec<(PathBuf, String)> {
    let render = |e: &Experiment| {
        let mut text = String::new();
        experiment(&mut text, bench, e);
        text
    };
    if let [only] = bench.experiments.as_slice() {
        return vec![(out.to_path_buf(), render(only))];
    }
    let stem = out
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    bench
        .experiments
        .iter()
        .map(|e| {
            let name = format!("{stem}-{}.log", scenarios::files::file_stem(&e.name));
            (out.with_file_name(name), render(e))
        })
        .collect()
}

/// A value as the log writes it: the shortest text that reads back to the same number.
pub fn value_text(v: &Option<Value>) -> String {
    match v {
        None => String::new(),
        Some(Value::Real(x)) => format!("{x:?}"),
        Some(Value::Int(i)) => i.to_string(),
        Some(Value::Text(t)) => t.replace(';', ","),
    }
}

fn experiment(out: &mut String, bench: &Benchmark, e: &Experiment) {
    let _ = writeln!(out, "{}", bench.version.replacen(' ', " version ", 1));
    let _ = writeln!(out, "Experiment {}", e.name);
    let _ = writeln!(out, "2 experiment properties");
    let _ = writeln!(out, "family VARCHAR(128) = {}", e.family);
    let _ = writeln!(out, "obstacles INTEGER = {}", e.obstacles);
    let _ = writeln!(out, "Running on {}", bench.hostname);
    let _ = writeln!(out, "Starting at {}", bench.date);
    let _ = writeln!(out, "<<<|\n{}\n|>>>", setup(e));
    let _ = writeln!(out, "<<<|\n{}\n|>>>", bench.cpuinfo);
    let _ = writeln!(out, "{} is the random seed", bench.seed);
    let _ = writeln!(out, "{:?} seconds per run", bench.time_limit);
    let _ = writeln!(out, "0 MB per run");
    if let Some(n) = bench.runs_per_planner() {
        let _ = writeln!(out, "{n} runs per planner");
    }
    let _ = writeln!(out, "{:?} seconds spent to collect the data", e.total_time);
    let _ = writeln!(out, "1 enum type");
    let _ = writeln!(out, "status|{}", STATUS_ENUM.join("|"));
    let _ = writeln!(out, "{} planners", e.planners.len());
    for p in &e.planners {
        planner(out, p);
    }
}

/// The experiment's setup text: what the scenario is.
pub fn setup(e: &Experiment) -> String {
    format!(
        "pathbench scenario {} (family {}, {} obstacles)",
        e.name, e.family, e.obstacles
    )
}

fn planner(out: &mut String, p: &PlannerRuns) {
    let _ = writeln!(out, "{}", p.name);
    let _ = writeln!(out, "{} common properties", p.settings.len());
    for s in &p.settings {
        let _ = writeln!(out, "{s}");
    }
    let _ = writeln!(out, "{} properties for each run", RUN_PROPERTIES.len());
    for (name, kind) in RUN_PROPERTIES {
        let _ = writeln!(out, "{name} {kind}");
    }
    let _ = writeln!(out, "{} runs", p.runs.len());
    for run in &p.runs {
        for v in run {
            let _ = write!(out, "{}; ", value_text(v));
        }
        out.push('\n');
    }
    if let Some(progress) = &p.progress {
        let _ = writeln!(out, "{} progress properties", PROGRESS_PROPERTIES.len());
        for (name, kind) in PROGRESS_PROPERTIES {
            let _ = writeln!(out, "{name} {kind}");
        }
        let _ = writeln!(out, "{} runs", progress.len());
        for samples in progress {
            for (t, c) in samples {
                let _ = write!(out, "{t:?},{c:?},;");
            }
            out.push('\n');
        }
    }
    let _ = writeln!(out, ".");
}
