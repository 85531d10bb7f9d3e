//! `sweep --shard auto`, `slurm submit` and `slurm status` through the binary, without Slurm:
//! the job-array variables are set by hand, and `sbatch` and `squeue` are stand-in scripts on
//! PATH. The real cluster is exercised by `.ci/slurm-test`.

use std::os::unix::fs::PermissionsExt;
use std::path::Path;
use std::process::{Command, Output};

/// A sweep of two scenarios, one query each, A* only.
const SWEEP: [&str; 16] = [
    "sweep",
    "--preset",
    "smoke",
    "--families",
    "mixed",
    "--obstacles",
    "5,10",
    "--maps",
    "1",
    "--queries",
    "1",
    "--planners",
    "astar",
    "--threads=1",
    "--reference-timeout",
    "0",
];

const ARRAY_VARS: [&str; 4] = [
    "SLURM_ARRAY_TASK_ID",
    "SLURM_ARRAY_TASK_COUNT",
    "SLURM_ARRAY_TASK_MIN",
    "JOB_COMPLETION_INDEX",
];

/// The binary in `dir` with no job-array variables but `vars`, and `path` first on PATH.
fn pathbench(dir: &Path, vars: &[(&str, &str)], path: Option<&Path>) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_pathbench"));
    c.current_dir(dir);
    for v in ARRAY_VARS {
        c.env_remove(v);
    }
    c.envs(vars.iter().copied());
    if let Some(p) = path {
        let old = std::env::var("PATH").unwrap_or_default();
        c.env("PATH", format!("{}:{old}", p.display()));
    }
    c
}

fn checked(out: Output, code: i32) -> (String, String) {
    let (stdout, stderr) = (
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    );
    assert_eq!(out.status.code(), Some(code), "{stderr}\n{stdout}");
    if code == 2 {
        assert_eq!(stderr.trim().lines().count(), 1, "one line: {stderr}");
    }
    (stdout, stderr)
}

fn shard_of(dir: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(dir.join("manifest.json")).unwrap();
    serde_json::from_str::<serde_json::Value>(&text).unwrap()["shard"].clone()
}

/// Writes an executable shell script `name` into `dir`.
fn script(dir: &Path, name: &str, body: &str) {
    let p = dir.join(name);
    std::fs::write(&p, format!("#!/bin/sh\n{body}\n")).unwrap();
    std::fs::set_permissions(&p, std::fs::Permissions::from_mode(0o755)).unwrap();
}

#[test]
fn shard_auto_reads_slurm_and_indexed_job_variables() {
    let tmp = tempfile::tempdir().unwrap();
    let t = tmp.path();
    let sweep = |out: &str, extra: &[&str]| {
        let mut a = SWEEP.to_vec();
        a.extend(["--shard", "auto", "--out", out]);
        a.extend(extra);
        a.iter().map(|s| s.to_string()).collect::<Vec<_>>()
    };
    let slurm = [
        ("SLURM_ARRAY_TASK_ID", "6"),
        ("SLURM_ARRAY_TASK_COUNT", "2"),
        ("SLURM_ARRAY_TASK_MIN", "5"),
    ];
    checked(
        pathbench(t, &slurm, None)
            .args(sweep("a", &[]))
            .output()
            .unwrap(),
        0,
    );
    assert_eq!(shard_of(&t.join("a")), "2/2");
    let k8s = [("JOB_COMPLETION_INDEX", "0")];
    let args = sweep("b", &["--shard-count", "2"]);
    checked(pathbench(t, &k8s, None).args(args).output().unwrap(), 0);
    assert_eq!(shard_of(&t.join("b")), "1/2");

    let (_, err) = checked(
        pathbench(t, &[], None)
            .args(sweep("c", &[]))
            .output()
            .unwrap(),
        2,
    );
    for name in ARRAY_VARS {
        assert!(err.contains(name), "{err}");
    }
    assert!(!t.join("c").exists());
    let (_, err) = checked(
        pathbench(t, &k8s, None)
            .args(sweep("c", &[]))
            .output()
            .unwrap(),
        2,
    );
    assert!(err.contains("--shard-count is not"), "{err}");
    let mut plain = SWEEP.to_vec();
    plain.extend(["--shard-count", "2", "--out", "c"]);
    let (_, err) = checked(pathbench(t, &[], None).args(plain).output().unwrap(), 2);
    assert!(
        err.contains("--shard-count: only with --shard auto"),
        "{err}"
    );
}

/// `slurm submit` of [`SWEEP`]'s flags (without the leading `sweep`) and `extra`.
fn submit_args(extra: &[&str]) -> Vec<String> {
    ["slurm", "submit"]
        .iter()
        .chain(&SWEEP[1..])
        .chain(extra)
        .map(|s| s.to_string())
        .collect()
}

#[test]
fn slurm_submit_dry_run_prints_both_scripts() {
    let tmp = tempfile::tempdir().unwrap();
    let t = tmp.path();
    let args = submit_args(&[
        "--array-size",
        "3",
        "--partition",
        "short",
        "--time",
        "0:10:00",
        "--out",
        "sub",
        "--dry-run",
    ]);
    let (text, _) = checked(pathbench(t, &[], None).args(args).output().unwrap(), 0);
    let dir = t.canonicalize().unwrap().join("sub");
    let d = dir.display();
    for needle in [
        "#SBATCH --array=1-3\n".to_string(),
        format!("#SBATCH --output={d}/slurm/shard-%a.log\n"),
        "#SBATCH --partition=short\n".into(),
        "#SBATCH --time=0:10:00\n".into(),
        "#SBATCH --cpus-per-task=1\n".into(),
        "#SBATCH --job-name=pathbench-smoke\n".into(),
        " sweep --preset smoke --planners astar --families mixed --obstacles 5,10 --maps 1 \
         --queries 1 --threads 1 --reference-timeout 0 --shard \"$SLURM_ARRAY_TASK_ID/3\" \
         --resume --out "
            .into(),
        format!(" merge {d}/shards/1 {d}/shards/2 {d}/shards/3 --out {d}/merged\n"),
        "--dependency=afterok:".into(),
    ] {
        assert!(text.contains(&needle), "no `{needle}` in:\n{text}");
    }
    assert!(!dir.exists(), "--dry-run wrote {d}");
}

#[test]
fn slurm_submit_refuses_flags_it_sets_and_bad_directives() {
    let tmp = tempfile::tempdir().unwrap();
    let t = tmp.path();
    for (extra, needle) in [
        (
            &["--out", "s", "--shard", "1/2"][..],
            "--shard: slurm submit sets",
        ),
        (
            &["--out", "s", "--resume"][..],
            "--resume: slurm submit sets",
        ),
        (&[][..], "--out: slurm submit needs"),
        (
            &["--out", "s", "--array-size", "0"][..],
            "--array-size: at least 1",
        ),
        (
            &["--out", "s", "--partition", "a b"][..],
            "--partition: `a b` cannot go",
        ),
        (&["--out", "s", "--repeats", "0"][..], "repeats"),
    ] {
        let args = submit_args(extra);
        let (_, err) = checked(pathbench(t, &[], None).args(&args).output().unwrap(), 2);
        assert!(err.contains(needle), "{args:?}: {err}");
        assert!(!t.join("s").exists());
    }
    // The help lists none of the flags it refuses.
    let help = pathbench(t, &[], None)
        .args(["slurm", "submit", "--help"])
        .output()
        .unwrap();
    let (help, _) = checked(help, 0);
    for flag in ["  --shard ", "  --shard-count", "  --resume"] {
        assert!(!help.contains(flag), "{flag} in\n{help}");
    }
    assert!(
        help.contains("--array-size") && help.contains("--preset"),
        "{help}"
    );
}

#[test]
fn slurm_submit_runs_sbatch_with_a_dependent_merge() {
    let tmp = tempfile::tempdir().unwrap();
    let t = tmp.path();
    let bin = t.join("bin");
    std::fs::create_dir(&bin).unwrap();
    let log = t.join("sbatch.log");
    script(
        &bin,
        "sbatch",
        &format!(
            "{VERSION}echo \"$@\" >> {0}\nn=$(wc -l < {0})\necho \"$((100 + n));cluster\"",
            log.display()
        ),
    );
    let args = submit_args(&["--array-size", "2", "--out", "sub"]);
    let (text, _) = checked(
        pathbench(t, &[], Some(&bin)).args(args).output().unwrap(),
        0,
    );
    assert!(
        text.contains("submitted 2 shards as job 101 and the merge as job 102"),
        "{text}"
    );
    let calls = std::fs::read_to_string(&log).unwrap();
    let calls: Vec<&str> = calls.lines().collect();
    let slurm = t.canonicalize().unwrap().join("sub/slurm");
    assert_eq!(
        calls[0],
        format!("--parsable {}/shards.sbatch", slurm.display())
    );
    assert_eq!(
        calls[1],
        format!(
            "--parsable --dependency=afterok:101 --kill-on-invalid-dep=yes {}/merge.sbatch",
            slurm.display()
        )
    );
    let shards = std::fs::read_to_string(slurm.join("shards.sbatch")).unwrap();
    assert!(shards.contains("#SBATCH --array=1-2\n"), "{shards}");
    let sub: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(slurm.join("submission.json")).unwrap())
            .unwrap();
    assert_eq!(sub["shards_job"], "101");
    assert_eq!(sub["merge_job"], "102");
    let args = submit_args(&["--out", "sub"]);
    let (_, err) = checked(
        pathbench(t, &[], Some(&bin)).args(args).output().unwrap(),
        2,
    );
    assert!(err.contains("already holds slurm"), "{err}");

    script(
        &bin,
        "sbatch",
        &format!("{VERSION}echo 'sbatch: error: invalid partition' >&2; exit 1"),
    );
    let args = submit_args(&["--out", "sub2"]);
    let (_, err) = checked(
        pathbench(t, &[], Some(&bin)).args(args).output().unwrap(),
        2,
    );
    assert!(err.contains("sbatch failed"), "{err}");
    assert!(err.contains("invalid partition"), "{err}");

    script(&bin, "sbatch", "echo 'no controller' >&2; exit 1");
    let args = submit_args(&["--out", "sub3"]);
    let (_, err) = checked(
        pathbench(t, &[], Some(&bin)).args(args).output().unwrap(),
        2,
    );
    assert!(err.contains("sbatch --version failed"), "{err}");
    assert!(
        !t.join("sub3").exists(),
        "nothing written before sbatch runs"
    );
}

/// The start of a stand-in `sbatch` that answers `--version` as the real one does.
const VERSION: &str = "if [ \"$1\" = --version ]; then echo 'slurm 23.11.4'; exit 0; fi\n";

#[test]
fn slurm_status_reads_shard_folders_and_the_queue() {
    let tmp = tempfile::tempdir().unwrap();
    let t = tmp.path();
    let sub = t.join("sub");
    std::fs::create_dir_all(sub.join("slurm")).unwrap();
    std::fs::write(
        sub.join("slurm/submission.json"),
        r#"{"array_size": 4, "shards_job": "7", "merge_job": "8", "written": "x"}"#,
    )
    .unwrap();
    for k in 1..=2 {
        let mut a = SWEEP.to_vec();
        let (spec, out) = (format!("{k}/4"), format!("sub/shards/{k}"));
        a.extend(["--shard", &spec, "--out", &out]);
        checked(pathbench(t, &[], None).args(&a).output().unwrap(), 0);
    }
    let m2 = sub.join("shards/2/manifest.json");
    let text = std::fs::read_to_string(&m2).unwrap();
    std::fs::write(
        &m2,
        text.replace("\"complete\": true", "\"complete\": false"),
    )
    .unwrap();
    let bin = t.join("bin");
    std::fs::create_dir(&bin).unwrap();
    script(
        &bin,
        "squeue",
        "printf '7 3 RUNNING\\n8 N/A PENDING\\n9 4 RUNNING\\n'",
    );
    let (text, _) = checked(
        pathbench(t, &[], Some(&bin))
            .args(["slurm", "status", "sub"])
            .output()
            .unwrap(),
        0,
    );
    for needle in [
        "shard 1/4  done       sub/shards/1\n",
        "shard 2/4  failed     sub/shards/2 (not complete, not queued)\n",
        "shard 3/4  running",
        "shard 4/4  missing\n",
        "merged: no (merge job: PENDING)\n",
        "summary: 1 done, 1 failed, 1 running, 1 missing\n",
        "rerun (each task resumes its folder): sbatch --array=2 sub/slurm/shards.sbatch\n",
    ] {
        assert!(text.contains(needle), "no `{needle}` in:\n{text}");
    }
    script(
        &bin,
        "squeue",
        "echo 'squeue: error: cannot connect' >&2; exit 1",
    );
    let (text, _) = checked(
        pathbench(t, &[], Some(&bin))
            .args(["slurm", "status", "sub"])
            .output()
            .unwrap(),
        0,
    );
    assert!(text.contains("shard 2/4  unfinished"), "{text}");
    assert!(
        text.contains("squeue: no answer (squeue failed: squeue: error: cannot connect)"),
        "{text}"
    );
    let (_, err) = checked(
        pathbench(t, &[], None)
            .args(["slurm", "status", "nowhere"])
            .output()
            .unwrap(),
        2,
    );
    assert!(
        err.contains("not a `pathbench slurm submit` folder"),
        "{err}"
    );
}
