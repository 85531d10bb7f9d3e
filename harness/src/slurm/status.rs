//! `pathbench slurm status DIR`: each shard of a submission as done, running, pending, failed,
//! unfinished or missing, read from its folder's `manifest.json` and, where `squeue` runs,
//! from the queue.

use std::collections::HashMap;
use std::path::Path;
use std::process::Command;

use super::Submission;
use crate::Error;
use crate::manifest::Manifest;

/// What `squeue` says of a submission's jobs: array task id to state, and the merge job's.
#[derive(Debug, Default)]
pub struct Queue {
    /// State (`RUNNING`, `PENDING`, ...) of each queued task of the array, by task id.
    pub tasks: HashMap<usize, String>,
    /// The merge job's state, while queued.
    pub merge: Option<String>,
}

/// Prints the state of every shard of the submission in `dir`.
pub fn show(dir: &Path) -> Result<(), Error> {
    let sub = Submission::read(dir).map_err(Error::usage)?;
    let queue = match &sub.shards_job {
        Some(_) => squeue(&sub),
        None => Err("the jobs were not submitted".to_string()),
    };
    crate::stdout::print(&render(dir, &sub, queue))
}

/// The report of [`show`]: one line per shard, the merge, then the counts; `queue` is the
/// `squeue` answer or why there is none.
pub fn render(dir: &Path, sub: &Submission, queue: Result<Queue, String>) -> String {
    let n = sub.array_size;
    let mut s = format!(
        "{}: {n} shards (job {}), merge job {}\n",
        dir.display(),
        sub.shards_job.as_deref().unwrap_or("not submitted"),
        sub.merge_job.as_deref().unwrap_or("not submitted")
    );
    let mut counts: Vec<(&str, usize)> = Vec::new();
    let mut failed = Vec::new();
    for k in 1..=n {
        let folder = dir.join("shards").join(k.to_string());
        let queued = queue.as_ref().ok().and_then(|q| q.tasks.get(&k));
        let (state, note) = shard_state(&folder, queued, queue.is_ok());
        match counts.iter_mut().find(|(s, _)| *s == state) {
            Some((_, c)) => *c += 1,
            None => counts.push((state, 1)),
        }
        if state == "failed" || state == "unfinished" {
            failed.push(k);
        }
        s += format!("shard {k}/{n}  {state:<10} {note}").trim_end();
        s += "\n";
    }
    s += &merge_line(dir, &queue);
    if let Err(why) = &queue {
        s += &format!("squeue: no answer ({why}); running and failed shards look alike\n");
    }
    let counts: Vec<String> = counts.iter().map(|(s, c)| format!("{c} {s}")).collect();
    s += &format!("summary: {}\n", counts.join(", "));
    if !failed.is_empty() {
        let script = dir.join("slurm").join("shards.sbatch");
        let list: Vec<String> = failed.iter().map(|k| k.to_string()).collect();
        s += &format!(
            "rerun (each task resumes its folder): sbatch --array={} {}\nthen merge: sbatch {}\n",
            list.join(","),
            script.display(),
            dir.join("slurm").join("merge.sbatch").display()
        );
    }
    s
}

/// The state of the shard in `folder` and a note: `done` when its manifest says complete, else
/// the queue's word when `queued`; not queued, an incomplete folder is `failed` when the queue
/// is `known` and `unfinished` (failed or running) when not, and no folder is `missing`.
fn shard_state(folder: &Path, queued: Option<&String>, known: bool) -> (&'static str, String) {
    let manifest = Manifest::read(folder).ok();
    let shown = folder.display().to_string();
    match (manifest, queued) {
        (Some(m), _) if m.complete => ("done", shown),
        (_, Some(q)) if q == "PENDING" => ("pending", format!("(squeue: {q})")),
        (_, Some(q)) => ("running", format!("{shown} (squeue: {q})")),
        (Some(m), None) if m.interrupted => ("failed", format!("{shown} (interrupted)")),
        (Some(_), None) if known => ("failed", format!("{shown} (not complete, not queued)")),
        (Some(_), None) => ("unfinished", format!("{shown} (not complete)")),
        (None, None) => ("missing", String::new()),
    }
}

/// `merged: yes DIR/merged` once the merged folder is complete, else the merge job's state.
fn merge_line(dir: &Path, queue: &Result<Queue, String>) -> String {
    let merged = dir.join("merged");
    match Manifest::read(&merged) {
        Ok(m) if m.complete => format!("merged: yes, report at {}/index.html\n", merged.display()),
        _ => {
            let job = queue.as_ref().ok().and_then(|q| q.merge.as_deref());
            format!("merged: no (merge job: {})\n", job.unwrap_or("not queued"))
        }
    }
}

/// Asks `squeue` for the submission's queued jobs, one line per array task.
fn squeue(sub: &Submission) -> Result<Queue, String> {
    let out = Command::new("squeue")
        .args(["--noheader", "--array", "--format=%F %K %T"])
        .output()
        .map_err(|e| format!("cannot run squeue: {e}"))?;
    if !out.status.success() {
        return Err(format!(
            "squeue failed: {}",
            String::from_utf8_lossy(&out.stderr).trim()
        ));
    }
    Ok(parse_squeue(&String::from_utf8_lossy(&out.stdout), sub))
}

/// Reads `squeue --format="%F %K %T"` lines (array job id, task id, state) of `sub`'s jobs.
pub fn parse_squeue(text: &str, sub: &Submission) -> Queue {
    let mut q = Queue::default();
    for line in text.lines() {
        let words: Vec<&str> = line.split_whitespace().collect();
        let [job, task, state] = words[..] else {
            continue;
        };
        if Some(job) == sub.merge_job.as_deref() {
            q.merge = Some(state.to_string());
        } else if Some(job) == sub.shards_job.as_deref()
            && let Ok(k) = task.parse()
        {
            q.tasks.insert(k, state.to_string());
        }
    }
    q
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn squeue_lines_are_read_per_task() {
        let sub = Submission {
            array_size: 3,
            shards_job: Some("41".into()),
            merge_job: Some("42".into()),
            written: String::new(),
        };
        let q = parse_squeue(
            "41 2 RUNNING\n41 3 PENDING\n42 N/A PENDING\n7 1 RUNNING\nbad\n",
            &sub,
        );
        assert_eq!(q.tasks.len(), 2);
        assert_eq!(q.tasks[&2], "RUNNING");
        assert_eq!(q.merge.as_deref(), Some("PENDING"));
        let text = render(Path::new("d"), &sub, Ok(q));
        assert!(text.contains("shard 1/3  missing"), "{text}");
        assert!(text.contains("shard 2/3  running"), "{text}");
        assert!(text.contains("shard 3/3  pending"), "{text}");
        assert!(text.contains("merged: no (merge job: PENDING)"), "{text}");
        assert!(
            text.contains("summary: 1 missing, 1 running, 1 pending"),
            "{text}"
        );
    }
}
