//! `pathbench slurm`: a sweep as a Slurm job array. `submit` writes `DIR/slurm/shards.sbatch`
//! (task K runs shard K into `DIR/shards/K`) and `DIR/slurm/merge.sbatch` (joins them into
//! `DIR/merged` once every task succeeded) and submits both; `status` reports each shard from
//! its folder and `squeue`.

pub mod script;
pub mod status;

use std::path::{Path, PathBuf};
use std::process::Command;

use serde::{Deserialize, Serialize};

use crate::Error;
use crate::cli::{SlurmCommand, SlurmSubmitArgs};
use crate::output::write_atomic;
use script::{Plan, check_directive, sweep_flags};

/// The most array tasks `--array-size` accepts.
pub const MAX_ARRAY_SIZE: usize = 10_000;

/// `DIR/slurm/submission.json`: what `submit` wrote and the job ids sbatch gave.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct Submission {
    /// Number of shards.
    pub array_size: usize,
    /// The job-array id, once submitted.
    pub shards_job: Option<String>,
    /// The merge job's id, once submitted.
    pub merge_job: Option<String>,
    /// When the scripts were written, UTC.
    pub written: String,
}

impl Submission {
    /// The file of the submission in `dir`.
    pub fn path(dir: &Path) -> PathBuf {
        dir.join("slurm").join("submission.json")
    }

    /// Reads the submission of `dir`; an error names the file.
    pub fn read(dir: &Path) -> Result<Submission, String> {
        let path = Submission::path(dir);
        let text = std::fs::read_to_string(&path).map_err(|e| {
            format!(
                "{}: {e}: {} is not a `pathbench slurm submit` folder",
                path.display(),
                dir.display()
            )
        })?;
        serde_json::from_str(&text).map_err(|e| format!("{}:{}: {e}", path.display(), e.line()))
    }

    fn write(&self, dir: &Path) -> Result<(), Error> {
        let text = serde_json::to_string_pretty(self).map_err(|e| Error::usage(e.to_string()))?;
        let path = Submission::path(dir);
        write_atomic(&path, text.as_bytes())
            .map_err(|e| Error::usage(format!("{}: {e}", path.display())))
    }
}

/// Runs `pathbench slurm submit` or `pathbench slurm status`.
pub fn run(command: &SlurmCommand) -> Result<(), Error> {
    match command {
        SlurmCommand::Submit(a) => submit(a),
        SlurmCommand::Status(a) => status::show(&a.dir),
    }
}

/// `pathbench slurm submit`: checks the sweep flags as `sweep` would, writes the two scripts
/// into `--out` and submits them (or only prints them with `--dry-run`).
fn submit(args: &SlurmSubmitArgs) -> Result<(), Error> {
    let plan = plan(args)?;
    let shards = plan.slurm_dir().join("shards.sbatch");
    let merge = plan.slurm_dir().join("merge.sbatch");
    if args.dry_run {
        let text = format!(
            "# {}\n{}\n# {}\n{}\n# submitted with:\nsbatch --parsable {}\nsbatch --parsable \
             --dependency=afterok:<the array's job id> --kill-on-invalid-dep=yes {}\n",
            shards.display(),
            plan.shards_script(),
            merge.display(),
            plan.merge_script(),
            shards.display(),
            merge.display()
        );
        return crate::stdout::print(&text);
    }
    check_sbatch()?;
    check_fresh(&plan.dir)?;
    let mut submission = Submission {
        array_size: plan.array_size,
        shards_job: None,
        merge_job: None,
        written: crate::manifest::utc_now(),
    };
    for (path, text) in [
        (&shards, plan.shards_script()),
        (&merge, plan.merge_script()),
    ] {
        write_atomic(path, text.as_bytes())
            .map_err(|e| Error::usage(format!("{}: {e}", path.display())))?;
    }
    submission.write(&plan.dir)?;
    let array = sbatch(&[shards.as_os_str()])?;
    submission.shards_job = Some(array.clone());
    submission.write(&plan.dir)?;
    let dependency = format!("--dependency=afterok:{array}");
    let merge_job = sbatch(&[
        dependency.as_ref(),
        "--kill-on-invalid-dep=yes".as_ref(),
        merge.as_os_str(),
    ])
    .map_err(|e| {
        Error::usage(format!(
            "{e}; the shards are submitted as job {array}: cancel them with `scancel {array}`, \
             or submit the merge with `sbatch {dependency} {}`",
            merge.display()
        ))
    })?;
    submission.merge_job = Some(merge_job.clone());
    submission.write(&plan.dir)?;
    crate::stdout::println(&format!(
        "pathbench: submitted {} shards as job {array} and the merge as job {merge_job}; follow \
         them with `pathbench slurm status {}`; the report will be at {}/index.html",
        plan.array_size,
        plan.dir.display(),
        plan.merged_dir().display()
    ))
}

/// The checked flags of `submit` as a [`Plan`].
fn plan(args: &SlurmSubmitArgs) -> Result<Plan, Error> {
    let usage = |m: String| Error::usage(m);
    let sweep = &args.sweep;
    for (given, flag) in [
        (sweep.shard.is_some(), "--shard"),
        (sweep.shard_count.is_some(), "--shard-count"),
        (sweep.resume, "--resume"),
    ] {
        if given {
            return Err(usage(format!(
                "{flag}: slurm submit sets each task's shard and resumes its folder itself; \
                 leave {flag} out"
            )));
        }
    }
    let out = sweep.out.as_ref().ok_or_else(|| {
        usage("--out: slurm submit needs the submission folder (--out DIR)".into())
    })?;
    crate::limits::check_count("--array-size", args.array_size, MAX_ARRAY_SIZE)?;
    let cfg = crate::commands::sweep_config(sweep)?;
    crate::limits::check_threads("--threads", sweep.threads)?;
    for (field, value) in [("--partition", &args.partition), ("--time", &args.time)] {
        if let Some(v) = value {
            check_directive(field, v).map_err(usage)?;
        }
    }
    let cwd =
        std::env::current_dir().map_err(|e| Error::usage(format!("the current folder: {e}")))?;
    let bin = std::env::current_exe()
        .map_err(|e| Error::usage(format!("the pathbench binary's path: {e}")))?;
    let dir = cwd.join(out);
    check_directive("--out", &dir.display().to_string()).map_err(usage)?;
    check_directive("the current folder", &cwd.display().to_string()).map_err(usage)?;
    Ok(Plan {
        bin,
        cwd,
        dir,
        name: format!("pathbench-{}", scenarios::files::file_stem(&cfg.name)),
        array_size: args.array_size,
        partition: args.partition.clone(),
        time: args.time.clone(),
        threads: sweep.threads,
        sweep_flags: sweep_flags(sweep),
    })
}

/// Refuses a submission folder that already holds a submission, shards or a run, and creates
/// `DIR/slurm`.
fn check_fresh(dir: &Path) -> Result<(), Error> {
    for name in ["slurm", "shards", "merged", "runs.csv", "manifest.json"] {
        let p = dir.join(name);
        let used = match std::fs::read_dir(&p) {
            Ok(mut entries) => entries.next().is_some(),
            Err(_) => p.exists(),
        };
        if used {
            return Err(Error::usage(format!(
                "{}: already holds {name}: slurm submit needs a new or empty --out (follow an \
                 earlier submission with `pathbench slurm status {}`)",
                dir.display(),
                dir.display()
            )));
        }
    }
    crate::output::create_dir(&dir.join("slurm"))
}

/// Checks that `sbatch` runs (`sbatch --version`), before anything is written.
fn check_sbatch() -> Result<(), Error> {
    match Command::new("sbatch").arg("--version").output() {
        Ok(out) if out.status.success() => Ok(()),
        Ok(out) => Err(Error::usage(format!(
            "sbatch --version failed ({}): {}",
            out.status,
            String::from_utf8_lossy(&out.stderr).trim()
        ))),
        Err(e) => Err(Error::usage(format!(
            "sbatch: cannot run it ({e}): is this a Slurm login node? --dry-run prints the job \
             scripts without submitting"
        ))),
    }
}

/// Runs `sbatch --parsable ARGS` and returns the job id it prints.
fn sbatch(args: &[&std::ffi::OsStr]) -> Result<String, Error> {
    let out = Command::new("sbatch")
        .arg("--parsable")
        .args(args)
        .output()
        .map_err(|e| {
            Error::usage(format!(
                "sbatch: cannot run it ({e}): is this a Slurm login node? --dry-run prints the \
                 job scripts without submitting"
            ))
        })?;
    let stdout = String::from_utf8_lossy(&out.stdout);
    let id = stdout.trim().split(';').next().unwrap_or("").to_string();
    if !out.status.success() || id.is_empty() || !id.chars().all(|c| c.is_ascii_digit()) {
        return Err(Error::usage(format!(
            "sbatch failed ({}): {}{}",
            out.status,
            String::from_utf8_lossy(&out.stderr).trim(),
            stdout.trim()
        )));
    }
    Ok(id)
}
