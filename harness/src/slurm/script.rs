//! The two job scripts of `pathbench slurm submit`: a job array whose task K runs shard K of
//! the sweep into `DIR/shards/K`, and a merge job that joins the shards into `DIR/merged`.

use std::path::{Path, PathBuf};

use crate::cli::SweepArgs;

/// Everything the job scripts need.
#[derive(Debug, Clone)]
pub struct Plan {
    /// The pathbench binary the jobs run (absolute).
    pub bin: PathBuf,
    /// The folder the jobs start in (`#SBATCH --chdir`): the submitting shell's, so relative
    /// paths among the sweep flags mean what they meant there.
    pub cwd: PathBuf,
    /// The submission folder (absolute).
    pub dir: PathBuf,
    /// The job name (`pathbench-<config name>`).
    pub name: String,
    /// Number of shards, at least 1.
    pub array_size: usize,
    /// `--partition`, when given.
    pub partition: Option<String>,
    /// `--time`, when given.
    pub time: Option<String>,
    /// Worker threads per task; above 0 it is also the task's `--cpus-per-task`.
    pub threads: usize,
    /// The sweep flags every task passes, from [`sweep_flags`].
    pub sweep_flags: Vec<String>,
}

impl Plan {
    /// `DIR/slurm`, where the scripts, logs and `submission.json` live.
    pub fn slurm_dir(&self) -> PathBuf {
        self.dir.join("slurm")
    }

    /// The job-array script: task K runs `sweep --shard K/N --resume --out DIR/shards/K`, so
    /// submitting it again for one task (`sbatch --array=K`) completes that shard's folder.
    pub fn shards_script(&self) -> String {
        let n = self.array_size;
        let mut s = self.header(&format!(
            "pathbench sweep as a Slurm job array of {n} shards (pathbench slurm submit).\n\
             # Rerun shard K, completing its folder: sbatch --array=K {}",
            self.slurm_dir().join("shards.sbatch").display()
        ));
        s += &format!("#SBATCH --job-name={}\n", self.name);
        s += &format!("#SBATCH --array=1-{n}\n");
        s += &format!(
            "#SBATCH --output={}\n",
            self.slurm_dir().join("shard-%a.log").display()
        );
        if self.threads > 0 {
            s += &format!("#SBATCH --cpus-per-task={}\n", self.threads);
        }
        s += &self.common_directives();
        s += "set -eu\n";
        let shards = self.dir.join("shards");
        s += &format!(
            "exec {} sweep {} --shard \"$SLURM_ARRAY_TASK_ID/{n}\" --resume --out {}/\"$SLURM_ARRAY_TASK_ID\"\n",
            quote(&self.bin.display().to_string()),
            self.sweep_flags
                .iter()
                .map(|f| quote(f))
                .collect::<Vec<_>>()
                .join(" "),
            quote(&shards.display().to_string())
        );
        s
    }

    /// The merge script: `merge DIR/shards/1 .. DIR/shards/N --out DIR/merged`, which refuses
    /// a missing or incomplete shard.
    pub fn merge_script(&self) -> String {
        let mut s = self.header(&format!(
            "Joins the shards of the job array into {} and draws its report (pathbench slurm \
             submit).\n\
             # Submitted with --dependency=afterok on the array job; after rerunning a failed \
             shard, submit it again: sbatch {}",
            self.merged_dir().display(),
            self.slurm_dir().join("merge.sbatch").display()
        ));
        s += &format!("#SBATCH --job-name={}-merge\n", self.name);
        s += &format!(
            "#SBATCH --output={}\n",
            self.slurm_dir().join("merge.log").display()
        );
        s += &self.common_directives();
        s += "set -eu\n";
        let shards: Vec<String> = (1..=self.array_size)
            .map(|k| quote(&self.shard_dir(k).display().to_string()))
            .collect();
        s += &format!(
            "exec {} merge {} --out {}\n",
            quote(&self.bin.display().to_string()),
            shards.join(" "),
            quote(&self.merged_dir().display().to_string())
        );
        s
    }

    /// `DIR/shards/K`, shard K's run folder.
    pub fn shard_dir(&self, k: usize) -> PathBuf {
        self.dir.join("shards").join(k.to_string())
    }

    /// `DIR/merged`, the merged run folder.
    pub fn merged_dir(&self) -> PathBuf {
        self.dir.join("merged")
    }

    fn header(&self, what: &str) -> String {
        format!("#!/bin/bash\n# {what}\n")
    }

    /// `--chdir`, `--partition` and `--time`, shared by both scripts.
    fn common_directives(&self) -> String {
        let mut s = format!("#SBATCH --chdir={}\n", self.cwd.display());
        if let Some(p) = &self.partition {
            s += &format!("#SBATCH --partition={p}\n");
        }
        if let Some(t) = &self.time {
            s += &format!("#SBATCH --time={t}\n");
        }
        s
    }
}

/// Refuses text an `#SBATCH` line cannot carry (whitespace, quotes, `#` or control
/// characters, or nothing), naming `field`.
pub fn check_directive(field: &str, text: &str) -> Result<(), String> {
    let bad = text.is_empty()
        || text
            .chars()
            .any(|c| c.is_whitespace() || c.is_control() || matches!(c, '"' | '\'' | '#'));
    if bad {
        return Err(format!(
            "{field}: `{text}` cannot go on an #SBATCH line (empty, or holds whitespace, quotes, \
             `#` or control characters)"
        ));
    }
    Ok(())
}

/// The flags of `args` that every shard repeats, as separate words: all but `--out`,
/// `--shard`, `--shard-count` and `--resume`, which the job script sets.
pub fn sweep_flags(args: &SweepArgs) -> Vec<String> {
    let mut f = Vec::new();
    let mut add = |flag: &str, value: Option<String>| {
        if let Some(v) = value {
            f.push(flag.to_string());
            f.push(v);
        }
    };
    let list = |v: &Option<Vec<String>>| v.as_ref().map(|v| v.join(","));
    add("--preset", args.preset.clone());
    add("--config", args.config.as_deref().map(path_text));
    add("--planners", list(&args.planners));
    add("--families", list(&args.families));
    let counts = args.obstacles.as_ref().map(|v| {
        v.iter()
            .map(|n| n.to_string())
            .collect::<Vec<_>>()
            .join(",")
    });
    add("--obstacles", counts);
    add("--maps", args.maps.map(|v| v.to_string()));
    add("--queries", args.queries.map(|v| v.to_string()));
    add("--repeats", args.repeats.map(|v| v.to_string()));
    add("--seed", args.seed.map(|v| v.to_string()));
    add("--threads", Some(args.threads.to_string()));
    add("--timeout", args.timeout.map(|v| v.to_string()));
    add(
        "--reference-timeout",
        args.reference_timeout.map(|v| v.to_string()),
    );
    add("--max-memory", args.max_memory.map(|v| v.to_string()));
    add("--robot-radius", args.robot_radius.map(|v| v.to_string()));
    for e in &args.external {
        add("--external", Some(e.clone()));
    }
    f
}

/// The flags of [`SweepArgs`] that [`sweep_flags`] leaves to the job script.
pub const SET_BY_SCRIPT: [&str; 4] = ["out", "shard", "shard_count", "resume"];

fn path_text(p: &Path) -> String {
    p.display().to_string()
}

/// `word` as one shell word: bare when it holds only safe characters, else single-quoted.
pub fn quote(word: &str) -> String {
    let safe = !word.is_empty()
        && word
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || "/._-=:,+@%".contains(c));
    if safe {
        word.to_string()
    } else {
        format!("'{}'", word.replace('\'', "'\\''"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::{Args, Command};

    /// Every flag of `sweep` is either repeated by the shards or set by the script, so a new
    /// sweep flag cannot be dropped from the job script unnoticed.
    #[test]
    fn every_sweep_flag_is_handled() {
        let handled = [
            "preset",
            "config",
            "planners",
            "families",
            "obstacles",
            "maps",
            "queries",
            "repeats",
            "seed",
            "threads",
            "timeout",
            "reference_timeout",
            "max_memory",
            "robot_radius",
            "external",
        ];
        let cmd = SweepArgs::augment_args(Command::new("sweep"));
        for arg in cmd.get_arguments() {
            let id = arg.get_id().as_str();
            assert!(
                handled.contains(&id) || SET_BY_SCRIPT.contains(&id),
                "sweep flag `{id}` is not passed on by slurm submit's job script"
            );
        }
    }

    #[test]
    fn flags_round_trip_through_the_script() {
        use clap::Parser;
        #[derive(Parser)]
        struct Sweep {
            #[command(flatten)]
            args: SweepArgs,
        }
        let given = [
            "--preset",
            "ci",
            "--planners",
            "astar,potential:k_rep=2,step_limit=5000",
            "--obstacles",
            "5,10",
            "--seed",
            "7",
            "--robot-radius",
            "0.25",
            "--external",
            "mine=python3 my planner.py",
            "--out",
            "x",
            "--resume",
        ];
        let args = Sweep::parse_from(std::iter::once("sweep").chain(given)).args;
        let flags = sweep_flags(&args);
        assert!(!flags.contains(&"--out".to_string()));
        assert!(!flags.contains(&"--resume".to_string()));
        let again = Sweep::parse_from(std::iter::once("sweep".to_string()).chain(flags)).args;
        assert_eq!(
            format!("{:?}", again.planners),
            format!("{:?}", args.planners)
        );
        assert_eq!(again.external, args.external);
        assert_eq!(again.obstacles, Some(vec![5, 10]));
        assert_eq!(again.seed, Some(7));
        assert_eq!(again.robot_radius, Some(0.25));
    }

    #[test]
    fn words_are_quoted_for_the_shell() {
        assert_eq!(quote("--preset"), "--preset");
        assert_eq!(quote("a b"), "'a b'");
        assert_eq!(quote("it's"), "'it'\\''s'");
        assert_eq!(quote(""), "''");
        assert!(check_directive("--time", "2:00:00").is_ok());
        for bad in ["", "a b", "x\ny", "#1"] {
            assert!(check_directive("--partition", bad).is_err(), "{bad:?}");
        }
    }
}
