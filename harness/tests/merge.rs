//! `pathbench merge` through the binary: it joins only a set of shards it can vouch for
//! (every shard of one sweep, once, complete, same config and build), and `--allow-partial`
//! merges the rest while the manifest says what is missing. A refused merge writes nothing.

use std::path::Path;
use std::process::{Command, Output};

/// A sweep of three scenarios, one query each, A* only.
const SWEEP: [&str; 16] = [
    "sweep",
    "--preset",
    "smoke",
    "--families",
    "mixed",
    "--obstacles",
    "5,10,15",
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

fn run_in(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_pathbench"))
        .current_dir(dir)
        .args(args)
        .output()
        .unwrap()
}

fn ok_in(dir: &Path, args: &[&str]) -> Output {
    let out = run_in(dir, args);
    assert!(
        out.status.success(),
        "pathbench {args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// The one-line error of a merge that must exit 2; nothing may be written to `out`.
fn refused(dir: &Path, args: &[&str], out: &str) -> String {
    let o = run_in(dir, args);
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert_eq!(o.status.code(), Some(2), "pathbench {args:?}: {err}");
    assert_eq!(err.trim().lines().count(), 1, "one line: {err}");
    assert!(
        !dir.join(out).join("runs.csv").exists(),
        "{args:?} wrote runs.csv"
    );
    err
}

/// Runs shard `k`/3 of [`SWEEP`] (with `extra` flags) into `dir/name`.
fn shard(dir: &Path, k: usize, name: &str, extra: &[&str]) {
    let spec = format!("{k}/3");
    let mut args = SWEEP.to_vec();
    args.extend(["--shard", &spec, "--out", name]);
    args.extend(extra);
    ok_in(dir, &args);
}

fn manifest(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("manifest.json")).unwrap()).unwrap()
}

/// Rewrites field `key` of `dir/manifest.json` to `value`.
fn set_field(dir: &Path, key: &str, value: serde_json::Value) {
    let mut m = manifest(dir);
    m[key] = value;
    std::fs::write(dir.join("manifest.json"), m.to_string()).unwrap();
}

#[test]
fn merge_refuses_missing_duplicate_and_foreign_shards() {
    let tmp = tempfile::tempdir().unwrap();
    let t = tmp.path();
    for k in 1..=3 {
        shard(t, k, &format!("s{k}"), &[]);
    }
    let err = refused(t, &["merge", "s1", "s2", "--out", "m"], "m");
    assert!(err.contains("missing shards 3/3"), "{err}");
    assert!(err.contains("--allow-partial"), "{err}");
    let err = refused(t, &["merge", "s1", "s2", "s2", "s3", "--out", "m"], "m");
    assert!(err.contains("shard 2/3 is given twice: s2 and s2"), "{err}");

    shard(t, 3, "seed2", &["--seed", "2"]);
    let err = refused(t, &["merge", "s1", "s2", "seed2", "--out", "m"], "m");
    assert!(err.contains("seed2: its config differs from s1's"), "{err}");

    ok_in(t, &[&SWEEP[..], &["--out", "whole"]].concat());
    let err = refused(t, &["merge", "s1", "whole", "--out", "m"], "m");
    assert!(err.contains("whole: not a shard"), "{err}");

    let mut args = SWEEP.to_vec();
    args.extend(["--shard", "1/2", "--out", "half"]);
    ok_in(t, &args);
    let err = refused(t, &["merge", "s1", "half", "--out", "m"], "m");
    assert!(
        err.contains("half: shard 1/2 is of 2 shards but s1 is of 3"),
        "{err}"
    );

    ok_in(t, &["merge", "s1", "s2", "s3", "--out", "m"]);
    assert_eq!(manifest(&t.join("m"))["complete"], true);
    assert!(manifest(&t.join("m")).get("missing_shards").is_none());
}

#[test]
fn merge_refuses_another_build_incomplete_shards_and_overlaps() {
    let tmp = tempfile::tempdir().unwrap();
    let t = tmp.path();
    for k in 1..=3 {
        shard(t, k, &format!("s{k}"), &[]);
    }
    let copy = |from: &str, to: &str| {
        let dst = t.join(to);
        std::fs::create_dir_all(dst.join("scenarios")).unwrap();
        for f in ["manifest.json", "runs.csv", "paths.jsonl"] {
            std::fs::copy(t.join(from).join(f), dst.join(f)).unwrap();
        }
    };
    copy("s3", "other-build");
    set_field(&t.join("other-build"), "git_revision", "0123abc".into());
    let err = refused(t, &["merge", "s1", "s2", "other-build", "--out", "m"], "m");
    assert!(err.contains("git revision 0123abc differs"), "{err}");

    copy("s3", "unfinished");
    set_field(&t.join("unfinished"), "complete", false.into());
    let err = refused(t, &["merge", "s1", "s2", "unfinished", "--out", "m"], "m");
    assert!(err.contains("did not complete"), "{err}");
    assert!(err.contains("3/3"), "{err}");

    copy("s3", "overlap");
    let mut ids = manifest(&t.join("s3"))["scenarios"].clone();
    ids.as_array_mut()
        .unwrap()
        .push(manifest(&t.join("s1"))["scenarios"][0].clone());
    set_field(&t.join("overlap"), "scenarios", ids);
    let err = refused(t, &["merge", "s1", "s2", "overlap", "--out", "m"], "m");
    assert!(err.contains("is in both s1 and overlap"), "{err}");

    copy("s3", "stray");
    set_field(&t.join("stray"), "scenarios", serde_json::json!([]));
    let err = refused(t, &["merge", "s1", "s2", "stray", "--out", "m"], "m");
    assert!(err.contains("its manifest.json does not list"), "{err}");

    copy("s3", "no-scenario-file");
    let err = refused(
        t,
        &["merge", "s1", "s2", "no-scenario-file", "--out", "m"],
        "m",
    );
    assert!(err.contains("its file is missing"), "{err}");
    assert!(!t.join("m").exists(), "nothing written: {err}");

    let whole_copy = |to: &str| {
        copy("s3", to);
        for e in std::fs::read_dir(t.join("s3/scenarios")).unwrap() {
            let e = e.unwrap();
            std::fs::copy(e.path(), t.join(to).join("scenarios").join(e.file_name())).unwrap();
        }
    };
    whole_copy("no-rows");
    let runs = std::fs::read_to_string(t.join("no-rows/runs.csv")).unwrap();
    let header = runs.lines().next().unwrap();
    std::fs::write(t.join("no-rows/runs.csv"), format!("{header}\n")).unwrap();
    let err = refused(t, &["merge", "s1", "s2", "no-rows", "--out", "m"], "m");
    assert!(err.contains("has no row of ("), "{err}");
    assert!(err.contains("says the run completed"), "{err}");

    whole_copy("bad-path-line");
    let paths = t.join("bad-path-line/paths.jsonl");
    let lines = std::fs::read_to_string(&paths).unwrap();
    std::fs::write(&paths, format!("{lines}{{\"garbage\": 1}}\n")).unwrap();
    let err = refused(
        t,
        &["merge", "s1", "s2", "bad-path-line", "--out", "m"],
        "m",
    );
    let at = format!("paths.jsonl:{}: not a path line", lines.lines().count() + 1);
    assert!(err.contains(&at), "{err}");
    assert!(!t.join("m").exists(), "nothing written: {err}");

    whole_copy("no-paths");
    std::fs::remove_file(t.join("no-paths/paths.jsonl")).unwrap();
    let err = refused(t, &["merge", "s1", "s2", "no-paths", "--out", "m"], "m");
    assert!(
        err.contains("has a row in runs.csv but no path line"),
        "{err}"
    );
}

#[test]
fn allow_partial_marks_the_manifest_incomplete() {
    let tmp = tempfile::tempdir().unwrap();
    let t = tmp.path();
    for k in 1..=3 {
        shard(t, k, &format!("s{k}"), &[]);
    }
    let out = ok_in(t, &["merge", "s1", "s2", "--allow-partial", "--out", "m"]);
    let warning = String::from_utf8_lossy(&out.stderr);
    assert!(
        warning.contains("partial merge: missing shards 3/3"),
        "{warning}"
    );
    let m = manifest(&t.join("m"));
    assert_eq!(m["complete"], false);
    assert_eq!(m["missing_shards"], serde_json::json!(["3/3"]));
    let rows = reports::read_runs(&t.join("m/runs.csv")).unwrap();
    let given = ["s1", "s2"].map(|s| {
        reports::read_runs(&t.join(s).join("runs.csv"))
            .unwrap()
            .len()
    });
    assert_eq!(rows.len(), given.iter().sum::<usize>());
    set_field(&t.join("s3"), "complete", false.into());
    // Killed while writing a path line: the merge drops the partial line.
    let paths = t.join("s3/paths.jsonl");
    let lines = std::fs::read_to_string(&paths).unwrap();
    std::fs::write(&paths, format!("{lines}{{\"scenario\": \"mix")).unwrap();
    ok_in(
        t,
        &["merge", "s1", "s2", "s3", "--allow-partial", "--out", "m2"],
    );
    let m = manifest(&t.join("m2"));
    assert_eq!(m["complete"], false);
    assert_eq!(m["incomplete_shards"], serde_json::json!(["3/3"]));
}

#[test]
fn merge_into_a_run_folder_names_only_its_own_flags() {
    let tmp = tempfile::tempdir().unwrap();
    let t = tmp.path();
    for k in 1..=3 {
        shard(t, k, &format!("s{k}"), &[]);
    }
    ok_in(t, &["merge", "s1", "s2", "s3", "--out", "m"]);
    let before = std::fs::read(t.join("m/runs.csv")).unwrap();
    let o = run_in(t, &["merge", "s1", "s2", "s3", "--out", "m"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("m already holds runs.csv: choose another --out"),
        "{err}"
    );
    assert!(!err.contains("--resume"), "{err}");
    assert_eq!(std::fs::read(t.join("m/runs.csv")).unwrap(), before);
}
