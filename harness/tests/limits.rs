//! Hostile inputs to the `pathbench` binary: values beyond the documented limits, closed pipes,
//! worlds too large for memory, MovingAI files that disagree, folders compare cannot use, and
//! sloppy flags. Each must end with a clear one-line error and its exit code, never a panic.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::sync::Mutex;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_pathbench"))
}

/// Held while a child is spawned, so no other test's child inherits a pipe end in the moment
/// before `closed_pipe` closes it (which would keep the pipe open).
static SPAWN: Mutex<()> = Mutex::new(());

fn spawn(cmd: &mut Command) -> Child {
    let _guard = SPAWN.lock().unwrap_or_else(|p| p.into_inner());
    cmd.spawn().unwrap()
}

fn output<S: AsRef<str>>(args: &[S]) -> (i32, String, String) {
    let child = spawn(
        bin()
            .args(args.iter().map(AsRef::as_ref))
            .stdout(Stdio::piped())
            .stderr(Stdio::piped()),
    );
    let out: Output = child.wait_with_output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// Runs `args`, expecting exit code `code` and an error line containing every one of `want`.
fn expect_error<S: AsRef<str> + std::fmt::Debug>(args: &[S], code: i32, want: &[&str]) -> String {
    let (got, _, err) = output(args);
    assert_eq!(got, code, "pathbench {args:?}: {err}");
    assert!(!err.contains("panicked"), "pathbench {args:?}: {err}");
    for w in want {
        assert!(err.contains(w), "pathbench {args:?}: want `{w}` in: {err}");
    }
    err
}

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn fixture(name: &str) -> String {
    repo()
        .join("fixtures/movingai")
        .join(name)
        .to_string_lossy()
        .into_owned()
}

/// A scenario file of a `width x height` world, cell 1, with the given obstacle rings.
fn scenario_file(dir: &Path, name: &str, width: f64, height: f64, obstacles: &str) -> String {
    let path = dir.join(name);
    let text = format!(
        "{{\"id\": \"t\", \"family\": \"file\", \"seed\": 0, \"width\": {width}, \"height\": \
         {height}, \"cell_size\": 1.0, \"obstacles\": [{obstacles}], \"queries\": [{{\"start\": \
         [0.5, 0.5], \"goal\": [2.5, 0.5]}}]}}"
    );
    std::fs::write(&path, text).unwrap();
    path.to_string_lossy().into_owned()
}

#[test]
fn huge_timeouts_are_usage_errors() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out");
    let out = out.to_str().unwrap();
    let err = expect_error(
        &[
            "sweep",
            "--preset",
            "smoke",
            "--timeout",
            "1e300",
            "--out",
            out,
        ],
        2,
        &["timeout_s: 1e300 s is more than the limit of 86400 s"],
    );
    assert!(!err.contains("0000000000"), "{err}");
    let s = scenario_file(tmp.path(), "s.json", 10.0, 10.0, "");
    expect_error(
        &["run", &s, "--timeout", "1e19", "--out", out],
        2,
        &["--timeout: 1e19 s is more than the limit"],
    );
    let cfg = tmp.path().join("c.toml");
    std::fs::write(&cfg, "preset = \"smoke\"\ntimeout_s = 1e300\n").unwrap();
    expect_error(
        &["sweep", "--config", cfg.to_str().unwrap(), "--out", out],
        2,
        &["c.toml:2: timeout_s: 1e300 s"],
    );
    assert!(!Path::new(out).join("runs.csv").exists());
}

#[test]
fn counts_beyond_their_limits_name_the_flag() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out");
    let out = out.to_str().unwrap();
    let sweep = |extra: &[&'static str]| -> Vec<String> {
        ["sweep", "--preset", "smoke", "--out", out]
            .iter()
            .chain(extra)
            .map(|s| s.to_string())
            .collect()
    };
    expect_error(
        &sweep(&["--repeats", "4294967295"]),
        2,
        &["repeats: 4294967295 is more than the limit of 1000"],
    );
    expect_error(
        &sweep(&["--maps", "100000000"]),
        2,
        &["maps: 100000000 is more than the limit of 10000"],
    );
    expect_error(
        &sweep(&["--queries", "100000000"]),
        2,
        &["queries: 100000000 is more than the limit of 10000"],
    );
    expect_error(
        &sweep(&["--threads", "100000"]),
        2,
        &["--threads: 100000 is more than the limit of 256"],
    );
    expect_error(
        &sweep(&["--maps", "10000", "--queries", "10000"]),
        2,
        &["more than the limit of 100000"],
    );
    expect_error(
        &[
            "movingai",
            "--map",
            &fixture("arena.map"),
            "--scen",
            &fixture("arena.map.scen"),
            "--threads",
            "100000",
            "--out",
            out,
        ],
        2,
        &["--threads: 100000 is more than the limit of 256"],
    );
    expect_error(
        &["gen", "--family", "mixed", "--queries", "100000000"],
        2,
        &["--queries: 100000000 is more than the limit of 10000"],
    );
    expect_error(
        &["gen", "--family", "rectangles", "--obstacles", "20000"],
        2,
        &["obstacles", "20000 is more than the limit 10000"],
    );
    assert!(!Path::new(out).exists());
}

/// Starts `args` with standard output a pipe whose reader is already gone.
fn closed_pipe(args: &[&str]) -> (i32, String) {
    // The reader is gone before the child starts, so its first write always meets a closed pipe
    // (closing it after the spawn races with a child that writes fast).
    let (reader, writer) = std::io::pipe().unwrap();
    drop(reader);
    let guard = SPAWN.lock().unwrap_or_else(|p| p.into_inner());
    let child = bin()
        .args(args)
        .stdout(writer)
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(guard);
    let out = child.wait_with_output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn a_closed_pipe_ends_quietly() {
    let (code, err) = closed_pipe(&["gen", "--family", "mixed"]);
    assert_eq!((code, err.as_str()), (141, ""));
    let ci = repo().join("baselines/ci");
    let ci = ci.to_str().unwrap();
    let (code, err) = closed_pipe(&["compare", ci, ci]);
    assert_eq!((code, err.as_str()), (141, ""));
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("m");
    let (code, err) = closed_pipe(&[
        "movingai",
        "--map",
        &fixture("arena.map"),
        "--scen",
        &fixture("arena.map.scen"),
        "--limit",
        "2",
        "--planners",
        "astar",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!((code, err.as_str()), (141, ""));
    assert!(out.join("runs.csv").exists());
}

#[test]
fn worlds_beyond_the_memory_limit_are_refused_with_the_way_to_raise_it() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out");
    let out = out.to_str().unwrap();
    let strip = scenario_file(tmp.path(), "strip.json", 1e8, 1.0, "");
    expect_error(
        &["run", &strip, "--out", out],
        2,
        &[
            "strip.json: the world needs about",
            "a 100000000 x 1 grid",
            "limit of 2048 MiB; raise it with --max-memory",
        ],
    );
    let square = scenario_file(tmp.path(), "square.json", 1e4, 1e4, "");
    expect_error(&["run", &square, "--out", out], 2, &["--max-memory"]);
    let medium = scenario_file(tmp.path(), "medium.json", 3000.0, 3000.0, "");
    expect_error(
        &["run", &medium, "--max-memory", "100", "--out", out],
        2,
        &["limit of 100 MiB"],
    );
    expect_error(
        &[
            "gen", "--family", "mixed", "--width", "1e8", "--height", "1",
        ],
        2,
        &["--width/--height/--cell-size", "--max-memory"],
    );
    let cfg = tmp.path().join("c.toml");
    std::fs::write(
        &cfg,
        "preset = \"smoke\"\nwidth = 3000\nheight = 3000\nmax_memory_mb = 100\n",
    )
    .unwrap();
    expect_error(
        &["sweep", "--config", cfg.to_str().unwrap(), "--out", out],
        2,
        &["c.toml:2: width/height/cell_size:", "limit of 100 MiB"],
    );
    assert!(!Path::new(out).exists());
}

#[test]
fn movingai_exit_codes_follow_the_scen_file() {
    let tmp = tempfile::tempdir().unwrap();
    let scen = std::fs::read_to_string(fixture("arena.map.scen")).unwrap();
    let mut lines: Vec<String> = scen.lines().take(3).map(str::to_string).collect();
    lines[2] = lines[2].replace("2.41421356", "7.5");
    let wrong = tmp.path().join("wrong.scen");
    std::fs::write(&wrong, lines.join("\n") + "\n").unwrap();
    let run = |scen: &Path, map: &str, out: &str| {
        output(&[
            "movingai",
            "--map",
            map,
            "--scen",
            scen.to_str().unwrap(),
            "--planners",
            "astar",
            "--threads",
            "1",
            "--out",
            tmp.path().join(out).to_str().unwrap(),
        ])
    };
    let (code, stdout, err) = run(&wrong, &fixture("arena.map"), "wrong");
    assert_eq!(code, 1, "{err}");
    assert!(
        stdout.contains("differs from the .scen optimum"),
        "{stdout}"
    );
    assert!(err.contains("1 runs failed a check"), "{err}");

    let header = tmp.path().join("header.scen");
    std::fs::write(&header, "version 1\n").unwrap();
    let (code, _, err) = run(&header, &fixture("arena.map"), "header");
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("header.scen: holds no scenario rows"), "{err}");

    let renamed = tmp.path().join("renamed.map");
    std::fs::copy(fixture("arena.map"), &renamed).unwrap();
    let right = tmp.path().join("right.scen");
    std::fs::write(&right, scen.lines().take(3).collect::<Vec<_>>().join("\n")).unwrap();
    let (code, _, err) = run(&right, renamed.to_str().unwrap(), "renamed");
    assert_eq!(code, 0, "{err}");
    assert!(
        err.contains("warning:")
            && err.contains("names `arena.map`, but the map given is `renamed.map`"),
        "{err}"
    );
}

fn copy_folder(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for f in ["runs.csv", "manifest.json"] {
        std::fs::copy(from.join(f), to.join(f)).unwrap();
    }
}

#[test]
fn compare_catches_nan_lengths_other_seeds_and_short_rows() {
    let tmp = tempfile::tempdir().unwrap();
    let base = repo().join("baselines/ci");
    let b = base.to_str().unwrap();

    let nan = tmp.path().join("nan");
    copy_folder(&base, &nan);
    let mut records = reports::read_runs(&nan.join("runs.csv")).unwrap();
    let k = records.iter().position(|r| r.length.is_some()).unwrap();
    records[k].length = Some(f64::NAN);
    harness::merge::write_runs(&nan, records.iter()).unwrap();
    let (code, stdout, err) = output(&["compare", b, nan.to_str().unwrap()]);
    assert_eq!(code, 1, "{stdout}{err}");
    assert!(stdout.contains("-> NaN"), "{stdout}");

    let seed = tmp.path().join("seed");
    copy_folder(&base, &seed);
    let m = std::fs::read_to_string(seed.join("manifest.json")).unwrap();
    let m = m.replace("\"seed\": 1,", "\"seed\": 2,");
    std::fs::write(seed.join("manifest.json"), m).unwrap();
    expect_error(
        &["compare", b, seed.to_str().unwrap()],
        2,
        &["different `seed` (1 and 2)"],
    );

    let short = tmp.path().join("short");
    copy_folder(&base, &short);
    let text = std::fs::read_to_string(short.join("runs.csv")).unwrap();
    let mut lines: Vec<&str> = text.lines().collect();
    lines[2] = "a,b,c";
    std::fs::write(short.join("runs.csv"), lines.join("\n") + "\n").unwrap();
    let err = expect_error(
        &["compare", b, short.to_str().unwrap()],
        2,
        &["runs.csv:3: row: has 3 fields, but the header has"],
    );
    assert!(!err.contains("UnequalLengths"), "{err}");
}

#[test]
fn list_flags_are_trimmed_and_typos_get_a_suggestion() {
    let tmp = tempfile::tempdir().unwrap();
    let s = scenario_file(tmp.path(), "s.json", 10.0, 10.0, "");
    let out = tmp.path().join("out");
    let (code, stdout, err) = output(&[
        "run",
        &s,
        "--planners",
        "heightmap, astar",
        "--repeats",
        "1",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(
        stdout.contains("heightmap ") && stdout.contains("astar "),
        "{stdout}"
    );
    let nothing = tmp.path().join("nothing");
    let nothing = nothing.to_str().unwrap();
    expect_error(
        &["run", &s, "--planners", "visgrph", "--out", nothing],
        2,
        &["unknown planner `visgrph` (did you mean `visgraph`?)"],
    );
    expect_error(
        &["sweep", "--preset", "smok", "--out", nothing],
        2,
        &["unknown preset `smok` (did you mean `smoke`?)"],
    );
    expect_error(
        &[
            "sweep",
            "--preset",
            "smoke",
            "--families",
            "mixed, trap",
            "--out",
            nothing,
        ],
        2,
        &["unknown family `trap` (did you mean `traps`?)"],
    );
    expect_error(
        &["gen", "--family", "mazs"],
        2,
        &["(did you mean `mazes`?)"],
    );
    let cfg = tmp.path().join("c.toml");
    std::fs::write(
        &cfg,
        "preset = \"smoke\"\nplanners = [\"astar\", \" heightmap\"]\nfamilies = [\"mixed \", \
         \"circls\"]\n",
    )
    .unwrap();
    expect_error(
        &["sweep", "--config", cfg.to_str().unwrap(), "--out", nothing],
        2,
        &["c.toml:3: families: unknown family `circls` (did you mean `circles`?)"],
    );
    let cfg2 = tmp.path().join("d.toml");
    std::fs::write(&cfg2, "name = \"x\"\nfamilies = [\"mixed\"]\n").unwrap();
    expect_error(
        &[
            "sweep",
            "--config",
            cfg2.to_str().unwrap(),
            "--out",
            nothing,
        ],
        2,
        &["d.toml:1: obstacles: missing", "`preset`"],
    );
    assert!(!Path::new(nothing).exists());
}

#[test]
fn sweep_help_lists_every_preset_and_family() {
    let (code, stdout, _) = output(&["sweep", "--help"]);
    assert_eq!(code, 0);
    for p in harness::config::PRESETS {
        assert!(stdout.contains(p), "{p}: {stdout}");
    }
    for f in scenarios::generators::Family::ALL {
        assert!(stdout.contains(f.name()), "{}: {stdout}", f.name());
    }
    assert!(stdout.contains("separated_rectangles"), "{stdout}");
    use harness::limits::{MAX_MAPS, MAX_OBSTACLES, MAX_QUERIES, MAX_REPEATS, MAX_THREADS};
    for limit in [
        format!("at most {MAX_OBSTACLES}"),
        format!("at most {MAX_MAPS}"),
        format!("1 to {MAX_QUERIES}"),
        format!("1 to {MAX_REPEATS}"),
        format!("at most {MAX_THREADS}"),
        format!("at most {}", harness::limits::MAX_TIMEOUT_S),
        format!("[default: {}]", scenarios::DEFAULT_MAX_MEMORY_MB),
    ] {
        assert!(stdout.contains(&limit), "{limit}: {stdout}");
    }
}

#[test]
fn bad_files_name_their_problem() {
    let tmp = tempfile::tempdir().unwrap();
    let nothing = tmp.path().join("nothing");
    let nothing = nothing.to_str().unwrap();
    let s = scenario_file(tmp.path(), "s.json", 10.0, 10.0, "");
    let bom = tmp.path().join("bom.json");
    let text = std::fs::read_to_string(&s).unwrap();
    std::fs::write(&bom, format!("\u{feff}{text}")).unwrap();
    expect_error(
        &["run", bom.to_str().unwrap(), "--out", nothing],
        2,
        &["bom.json:1: file: the file starts with a byte-order mark"],
    );
    let cfg = tmp.path().join("c.toml");
    std::fs::write(&cfg, "\u{feff}preset = \"smoke\"\n").unwrap();
    expect_error(
        &["sweep", "--config", cfg.to_str().unwrap(), "--out", nothing],
        2,
        &["c.toml:1: the file starts with a byte-order mark"],
    );
    let tiny = scenario_file(
        tmp.path(),
        "tiny.json",
        10.0,
        10.0,
        "{\"vertices\": [[5, 5], [5.000000001, 5], [5.000000001, 5.000000001], [5, \
         5.000000001]]}",
    );
    expect_error(
        &["run", &tiny, "--out", nothing],
        2,
        &["tiny.json: obstacles[0]: is ", "validation tolerance 1e-8"],
    );
    assert!(!Path::new(nothing).exists());
}

/// Coordinates whose products overflow (a 1e300 workspace, a vertex past 1e12) are refused
/// with the field named, before any planner runs; `export` refuses a folder for its `--out`,
/// whose per-scenario logs would land beside it.
#[test]
fn coordinates_beyond_the_supported_range_and_export_into_a_folder_are_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out");
    let out = out.to_str().unwrap();
    let huge = scenario_file(tmp.path(), "huge.json", 1e300, 1e300, "");
    expect_error(
        &["run", &huge, "--planners", "astar", "--out", out],
        2,
        &[
            "huge.json",
            "width: 1e300 is outside the supported range 1e-6 to 1e12",
        ],
    );
    let ring = "{\"vertices\": [[1, 1], [3e12, 1], [3e12, 3e12], [1, 3e12]]}";
    let far = scenario_file(tmp.path(), "far.json", 10.0, 10.0, ring);
    expect_error(
        &["run", &far, "--planners", "astar", "--out", out],
        2,
        &["far.json", "obstacles[0]", "vertex 1 coordinate"],
    );
    assert!(
        !Path::new(out).exists(),
        "nothing written for a refused world"
    );
    let folder = tmp.path().join("logs");
    std::fs::create_dir(&folder).unwrap();
    let folder = folder.to_str().unwrap();
    expect_error(
        &["export", "ompl-log", out, "--out", folder],
        2,
        &["--out names a folder"],
    );
}

/// An `--out` whose `..` follows a folder that does not exist would leave that folder behind,
/// and an `import --out` naming its own input would replace it: both are refused, with
/// nothing written.
#[test]
fn an_out_through_a_missing_folder_and_an_import_over_its_input_are_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let stray = tmp.path().join("a");
    let out = stray.join("../b/run");
    let out = out.to_str().unwrap();
    expect_error(
        &["sweep", "--preset", "smoke", "--out", out],
        2,
        &["does not exist, so the `..` after it cannot be followed"],
    );
    assert!(!stray.exists() && !tmp.path().join("b").exists());
    let map = tmp.path().join("rooms.geojson");
    std::fs::copy(repo().join("fixtures/polygons/rooms.geojson"), &map).unwrap();
    let before = std::fs::read(&map).unwrap();
    let map = map.to_str().unwrap();
    expect_error(
        &["import", map, "--out", map],
        2,
        &["is the input file", "choose another --out"],
    );
    assert_eq!(
        std::fs::read(map).unwrap(),
        before,
        "the input is untouched"
    );
}
