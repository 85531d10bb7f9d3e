//! Draws every chart, the gallery and the page from a synthetic but realistic sweep (three
//! families, obstacle counts 5 to 100, four planners with ok / failed / unsolvable runs), and
//! checks every file is a valid SVG or PNG of non-trivial size and the page is self-contained.

use std::path::{Path, PathBuf};

use reports::gallery::{GalleryItem, draw_gallery};
use reports::{RunRecord, Status};
use scenarios::{Obstacle, Point, Query, Scenario, World};

/// A deterministic generator for the synthetic data (xorshift).
struct Noise(u64);

impl Noise {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn record(scenario: &str, family: &str, n: usize, seed: u64, planner: &str) -> RunRecord {
    RunRecord {
        scenario: scenario.into(),
        family: family.into(),
        obstacles: n,
        cell_size: 1.0,
        seed,
        query: 0,
        planner: planner.into(),
        status: Status::Ok,
        reason: String::new(),
        length: None,
        optimal: None,
        ratio: None,
        waypoints: 0,
        turning: None,
        clearance: None,
        model_ns: 0,
        query_ns: 0,
        model_mean_ns: 0,
        query_mean_ns: 0,
        repeats: 5,
        expansions: 0,
        segment_checks: 0,
        obstacles_handled: 0,
        corner_points: 0,
        cells_walked: 0,
        peak_bytes: None,
        scen_optimal: None,
        calibration_ns: 100,
        own_model_ns: None,
        own_query_ns: None,
        optimal_status: None,
        max_penetration: None,
        planner_config: String::new(),
        clearance_min: None,
        clearance_mean: None,
        turn_total_rad: None,
        turn_max_rad: None,
        fallbacks: 0,
        robot_radius: 0.0,
        scen_bucket: None,
        seed_run: None,
        time_first_s: None,
    }
}

/// Prepare and query time (ns) of `planner` on a map of `n` obstacles, with noise.
fn times(planner: &str, n: f64, noise: &mut Noise) -> (u64, u64) {
    let jitter = 0.8 + 0.4 * noise.next();
    let (prep_ms, query_ms) = match planner {
        "heightmap" => (2.0, 0.05 + 0.001 * n),
        "visgraph" => (0.02 * n * n, 0.01 * n),
        "astar" => (2.0, 0.5 + 0.01 * n),
        _ => (3.0, 1.5),
    };
    (
        (prep_ms * jitter * 1e6) as u64,
        (query_ms * jitter * 1e6) as u64,
    )
}

fn synthetic_records() -> Vec<RunRecord> {
    let mut noise = Noise(0x9e37_79b9_7f4a_7c15);
    let mut out = Vec::new();
    for family in ["rectangles", "traps", "irregular"] {
        for n in [5usize, 10, 20, 50, 100] {
            for seed in 0..4u64 {
                let id = format!("{family}-n{n}-s{seed}");
                let solvable = noise.next() > 0.08;
                let optimal = 80.0 + 40.0 * noise.next();
                for planner in ["heightmap", "visgraph", "astar", "potential"] {
                    let mut r = record(&id, family, n, seed, planner);
                    (r.model_ns, r.query_ns) = times(planner, n as f64, &mut noise);
                    (r.model_mean_ns, r.query_mean_ns) = (r.model_ns + 1000, r.query_ns + 1000);
                    let fails = match planner {
                        "potential" => noise.next() < 0.3 + 0.004 * n as f64,
                        "heightmap" => noise.next() < 0.1,
                        _ => false,
                    };
                    if !solvable {
                        r.status = Status::Unsolvable;
                    } else if fails {
                        r.status = Status::Failed;
                        r.reason = "local_minimum".into();
                    } else {
                        let ratio = match planner {
                            "visgraph" => 1.0,
                            "astar" => 1.03 + 0.04 * noise.next(),
                            _ => 1.0 + 0.2 * noise.next(),
                        };
                        r.length = Some(optimal * ratio);
                        r.optimal = Some(optimal);
                        r.ratio = Some(ratio);
                        r.waypoints = 4;
                    }
                    if planner.starts_with("heightmap") {
                        r.obstacles_handled = 1 + (noise.next() * 4.0) as u64;
                    }
                    out.push(r);
                }
            }
        }
    }
    out
}

fn gallery_item() -> GalleryItem {
    let obstacles = vec![
        Obstacle::rectangle(20.0, 20.0, 40.0, 70.0).unwrap(),
        Obstacle::rectangle(60.0, 0.0, 75.0, 45.0).unwrap(),
    ];
    let world = World::new(100.0, 100.0, 1.0, obstacles).unwrap();
    let query = Query {
        start: Point::new(5.0, 50.0),
        goal: Point::new(95.0, 30.0),
    };
    let scenario = Scenario::new("typical-two.rects", "typical", 7, world, vec![query]).unwrap();
    let mut heights = vec![0u32; 100 * 100];
    for j in 20..70 {
        for i in 20..40 {
            heights[j * 100 + i] = ((i - 20).min(39 - i) + (j - 20).min(69 - j) + 2) as u32;
        }
    }
    for j in 0..45 {
        for i in 60..75 {
            heights[j * 100 + i] = ((i - 60).min(74 - i) + 1 + 45 - j) as u32;
        }
    }
    let p = |x: f64, y: f64| Point::new(x, y);
    GalleryItem {
        scenario,
        query: 0,
        heights: Some((100, 100, heights)),
        paths: vec![
            (
                "heightmap".into(),
                Status::Ok,
                Some(104.2),
                vec![p(5.0, 50.0), p(40.0, 70.0), p(60.0, 45.0), p(95.0, 30.0)],
            ),
            (
                "visgraph".into(),
                Status::Ok,
                Some(98.7),
                vec![p(5.0, 50.0), p(20.0, 70.0), p(75.0, 45.0), p(95.0, 30.0)],
            ),
            (
                "astar".into(),
                Status::Ok,
                Some(101.3),
                vec![
                    p(5.0, 50.0),
                    p(20.0, 71.0),
                    p(41.0, 71.0),
                    p(76.0, 46.0),
                    p(95.0, 30.0),
                ],
            ),
            ("potential".into(), Status::Failed, None, vec![]),
        ],
        planners: Vec::new(),
    }
}

fn check_svg(path: &Path) {
    let text = std::fs::read_to_string(path).unwrap();
    assert!(
        text.len() > 1024,
        "{} is only {} bytes",
        path.display(),
        text.len()
    );
    let t = text.trim();
    assert!(
        t.starts_with("<svg") || t.starts_with("<?xml"),
        "{}",
        path.display()
    );
    assert!(t.ends_with("</svg>"), "{}", path.display());
    assert!(t.contains("<text"), "{} has no text", path.display());
}

fn check_png(path: &Path) -> (u32, u32) {
    let bytes = std::fs::read(path).unwrap();
    assert!(
        bytes.len() > 2048,
        "{} is only {} bytes",
        path.display(),
        bytes.len()
    );
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "{}", path.display());
    assert_eq!(&bytes[12..16], b"IHDR", "{}", path.display());
    let w = u32::from_be_bytes(bytes[16..20].try_into().unwrap());
    let h = u32::from_be_bytes(bytes[20..24].try_into().unwrap());
    assert!(w >= 400 && h >= 300, "{}: {w} x {h}", path.display());
    assert_eq!(
        &bytes[bytes.len() - 8..bytes.len() - 4],
        b"IEND",
        "{}",
        path.display()
    );
    (w, h)
}

fn check_all(files: &[PathBuf]) {
    for f in files {
        match f.extension().and_then(|e| e.to_str()) {
            Some("svg") => check_svg(f),
            Some("png") => {
                check_png(f);
            }
            other => panic!("unexpected plot file {} ({other:?})", f.display()),
        }
    }
}

fn fresh_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("pathbench-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn every_plot_and_the_page_from_a_synthetic_sweep() {
    let dir = fresh_dir("plots");
    let records = synthetic_records();
    let mut files = reports::plots::draw_all(&records, &dir).unwrap();
    for chart in [
        "fig14_runtime",
        "optimality",
        "success",
        "handled",
        "profile",
        "quality",
        "query_box",
    ] {
        for ext in ["svg", "png"] {
            let f = dir.join("plots").join(format!("{chart}.{ext}"));
            assert!(files.contains(&f), "{} not drawn", f.display());
        }
    }
    files.extend(draw_gallery(&[gallery_item()], &dir).unwrap());
    let gallery_png = dir.join("plots/gallery/typical-two%2Erects-q0.png");
    assert!(files.contains(&gallery_png));
    assert_eq!(files.len(), 16);
    check_all(&files);
    // Three families: a row of two panels (total; prepare and query) per family.
    assert_eq!(
        check_png(&dir.join("plots/fig14_runtime.png")),
        (1500, 3 * 480)
    );

    let rows = reports::summary::summarise(&records);
    reports::summary::write_summary(&rows, &dir.join("summary.csv")).unwrap();
    reports::html::write_index(&dir, None, &rows, &Default::default(), "", "", &files).unwrap();
    let page = std::fs::read_to_string(dir.join("index.html")).unwrap();
    for f in &files {
        let rel = f
            .strip_prefix(&dir)
            .unwrap()
            .to_string_lossy()
            .replace('\\', "/")
            .replace('%', "%25");
        assert!(
            page.contains(&format!("href=\"{rel}\"")),
            "{rel} not on the page"
        );
    }
    assert_eq!(page.matches("<svg").count(), 8, "each chart embedded once");
    assert!(!page.contains("http"), "the page names a URL");
    assert!(!page.contains("<script src"));
    assert!(page.contains("The paper's claims"));
    assert!(page.contains("href=\"summary.csv\""));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn report_dir_recreates_everything_from_the_folder() {
    let dir = fresh_dir("report-dir");
    let records = synthetic_records();
    let mut w = csv::Writer::from_path(dir.join("runs.csv")).unwrap();
    for r in &records {
        w.serialize(r).unwrap();
    }
    w.flush().unwrap();
    let item = gallery_item();
    std::fs::create_dir_all(dir.join("scenarios")).unwrap();
    let scen = dir.join("scenarios").join(format!(
        "{}.json",
        scenarios::files::file_stem(&item.scenario.id)
    ));
    scenarios::json::write_scenario(&item.scenario, &scen).unwrap();
    let mut jsonl = String::new();
    for (planner, status, length, path) in &item.paths {
        let pts: Vec<[f64; 2]> = path.iter().map(|p| [p.x, p.y]).collect();
        let line = serde_json::json!({"scenario": item.scenario.id, "query": 0,
            "planner": planner, "status": status, "length": length, "path": pts});
        jsonl += &format!("{line}\n");
    }
    std::fs::write(dir.join("paths.jsonl"), jsonl).unwrap();
    reports::report_dir(&dir).unwrap();
    for f in [
        "summary.csv",
        "index.html",
        "plots/success.png",
        "plots/gallery/typical-two%2Erects-q0.svg",
    ] {
        assert!(dir.join(f).exists(), "{f} missing");
    }
    check_png(&dir.join("plots/gallery/typical-two%2Erects-q0.png"));
    let page = std::fs::read_to_string(dir.join("index.html")).unwrap();
    assert!(
        page.contains("href=\"plots/gallery/typical-two%252Erects-q0.svg\""),
        "the gallery link spells the stem's % as %25"
    );
    assert!(page.contains("No manifest was recorded"));
    assert!(page.contains("no height map available"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn report_dir_names_the_bad_file() {
    let dir = fresh_dir("report-bad");
    std::fs::write(dir.join("runs.csv"), "not,a,header\n").unwrap();
    let err = reports::report_dir(&dir).unwrap_err().to_string();
    assert!(err.contains("runs.csv:1: header"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn an_empty_sweep_still_draws_every_chart() {
    let dir = fresh_dir("empty");
    let files = reports::plots::draw_all(&[], &dir).unwrap();
    assert_eq!(files.len(), 12);
    for f in files
        .iter()
        .filter(|f| f.extension().is_some_and(|e| e == "png"))
    {
        check_png(f);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The SVG of chart `name` drawn from `records` into `dir`.
fn chart_svg(records: &[RunRecord], dir: &Path, name: &str) -> String {
    reports::plots::draw_all(records, dir).unwrap();
    std::fs::read_to_string(dir.join("plots").join(format!("{name}.svg"))).unwrap()
}

/// The numeric labels of `svg` whose `text-anchor` is `anchor` (`middle`: x ticks, `end`: y
/// ticks), as written.
fn tick_labels(svg: &str, anchor: &str) -> Vec<String> {
    let mut out = Vec::new();
    for element in svg.split("<text").skip(1) {
        let Some((head, rest)) = element.split_once('>') else {
            continue;
        };
        let body = rest.split("</text>").next().unwrap_or_default().trim();
        let anchored = head.contains(&format!("text-anchor=\"{anchor}\""));
        if anchored && body.parse::<f64>().is_ok() {
            out.push(body.to_string());
        }
    }
    out
}

/// The records of one scenario of the synthetic sweep: every point rests on one run.
fn one_scenario() -> Vec<RunRecord> {
    let records = synthetic_records();
    let id = "rectangles-n20-s1";
    records.into_iter().filter(|r| r.scenario == id).collect()
}

#[test]
fn every_point_carries_its_n_as_an_svg_title() {
    let dir = fresh_dir("titles");
    let records = synthetic_records();
    let rows = reports::summary::by_family(&records);
    let row = |planner: &str, n: usize| {
        let found = rows
            .iter()
            .find(|r| r.family == "traps" && r.planner == planner && r.obstacles == n);
        found.unwrap().clone()
    };
    let success = chart_svg(&records, &dir, "success");
    let points = success.matches("<g class=\"point\"><title>").count();
    assert_eq!(points, 3 * 4 * 5, "3 family panels x 4 planners x 5 counts");
    let r = row("heightmap", 50);
    let want = "<title>heightmap, traps, 50 obstacles: success rate ";
    let at = success
        .find(want)
        .expect("the heightmap point at 50 has a title");
    let title = &success[at..at + success[at..].find("</title>").unwrap()];
    assert!(title.ends_with(&format!(", n = {}", r.solvable)), "{title}");
    let runtime = std::fs::read_to_string(dir.join("plots/fig14_runtime.svg")).unwrap();
    let want = format!(
        "visgraph, traps, 100 obstacles: median total time {:.0} ms, n = {}",
        row("visgraph", 100).total.median.unwrap(),
        row("visgraph", 100).runs
    );
    assert!(runtime.contains(&want), "no `{want}`");
    let ratios = std::fs::read_to_string(dir.join("plots/optimality.svg")).unwrap();
    let r = row("potential", 100);
    assert!(ratios.contains("potential median, traps, 100 obstacles: median length ratio "));
    assert!(ratios.contains(&format!(", n = {}</title>", r.ratio_count)));
    let boxes = std::fs::read_to_string(dir.join("plots/query_box.svg")).unwrap();
    assert!(
        boxes.contains("<title>astar: median query time "),
        "{boxes}"
    );
    for f in std::fs::read_dir(dir.join("plots")).unwrap().flatten() {
        if f.path().extension().is_some_and(|e| e == "svg") {
            let text = std::fs::read_to_string(f.path()).unwrap();
            assert!(!text.contains("@@pathbench"), "{}", f.path().display());
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn points_on_fewer_than_ten_runs_are_hollow_and_the_legend_says_so() {
    let dir = fresh_dir("hollow");
    let svg = chart_svg(&one_scenario(), &dir, "success");
    assert!(svg.contains("hollow marker: n &lt; 10 runs"), "{svg}");
    assert!(svg.contains("fill=\"#FFFFFF\" points="), "no hollow marker");
    // One family of twelve maps a count.
    let many: Vec<RunRecord> = synthetic_records()
        .into_iter()
        .filter(|r| r.planner == "visgraph")
        .map(|mut r| {
            r.family = "rectangles".into();
            r
        })
        .collect();
    let svg = chart_svg(&many, &dir, "fig14_runtime");
    assert!(!svg.contains("hollow marker"), "12 runs a point are enough");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_one_scenario_run_has_integer_obstacle_ticks() {
    let dir = fresh_dir("integer-ticks");
    let records = one_scenario();
    for chart in ["success", "fig14_runtime", "optimality", "handled"] {
        let svg = chart_svg(&records, &dir, chart);
        let labels = tick_labels(&svg, "middle");
        assert!(labels.contains(&"20".to_string()), "{chart}: {labels:?}");
        for l in &labels {
            assert!(
                !l.contains('.'),
                "{chart}: fractional tick {l} in {labels:?}"
            );
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn log_axes_label_below_the_smallest_time_in_one_notation() {
    let dir = fresh_dir("log-ticks");
    let mut records = synthetic_records();
    for r in records.iter_mut().filter(|r| r.planner == "heightmap") {
        r.query_ns = 30_000 + r.query_ns % 1000;
    }
    let fastest = records.iter().map(|r| r.query_ns).min().unwrap() as f64 / 1e6;
    reports::plots::draw_all(&records, &dir).unwrap();
    for chart in ["fig14_runtime", "query_box"] {
        let svg = std::fs::read_to_string(dir.join(format!("plots/{chart}.svg"))).unwrap();
        let labels = tick_labels(&svg, "end");
        let values: Vec<f64> = labels.iter().map(|l| l.parse().unwrap()).collect();
        let lowest = values.iter().copied().fold(f64::INFINITY, f64::min);
        assert!(
            lowest <= fastest,
            "{chart}: lowest label {lowest} above {fastest}"
        );
        assert!(values.len() >= 4, "{chart}: {labels:?}");
        let scientific = labels.iter().filter(|l| l.contains('e')).count();
        let panels = if chart == "fig14_runtime" { 2 } else { 1 };
        assert!(
            scientific == 0 || scientific == labels.len() || panels == 2,
            "{chart} mixes notations: {labels:?}"
        );
    }
    let one = chart_svg(&records, &dir, "query_box");
    let labels = tick_labels(&one, "end");
    let scientific = labels.iter().filter(|l| l.contains('e')).count();
    assert!(scientific == 0 || scientific == labels.len(), "{labels:?}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn identical_success_lines_are_drawn_apart() {
    let dir = fresh_dir("dodge");
    let records: Vec<RunRecord> = synthetic_records()
        .into_iter()
        .filter(|r| r.planner == "visgraph" || r.planner == "astar")
        .filter(|r| r.family == "rectangles")
        .collect();
    let svg = chart_svg(&records, &dir, "success");
    let lines: Vec<&str> = svg
        .split("<polyline")
        .skip(1)
        .filter_map(|l| l.split("points=\"").nth(1)?.split('"').next())
        .filter(|l| {
            // A data line: one vertex per obstacle count, not a closed marker outline.
            let v: Vec<&str> = l.split_whitespace().collect();
            v.len() == 5 && v[0] != v[4]
        })
        .collect();
    assert_eq!(lines.len(), 2, "{lines:?}");
    assert_ne!(lines[0], lines[1], "the two lines of 100% coincide");
    assert!(svg.contains("equal values drawn 4 px apart"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn every_planner_has_its_own_colour() {
    let mut names: Vec<String> = planners::catalogue::entries()
        .map(|e| e.name.to_string())
        .collect();
    names.extend(["potential:k_rep=2", "heightmap:s=3", "external"].map(String::from));
    names.sort();
    let colours: Vec<_> = names
        .iter()
        .enumerate()
        .map(|(k, p)| reports::plots::planner_colour(p, k))
        .collect();
    for (a, ca) in names.iter().zip(&colours) {
        for (b, cb) in names.iter().zip(&colours) {
            assert!(a == b || ca != cb, "{a} and {b} share {ca:?}");
        }
    }
}

/// The panel titles of `svg` that start with `prefix`.
fn titles_starting(svg: &str, prefix: &str) -> usize {
    svg.split("<text")
        .skip(1)
        .filter_map(|e| e.split_once('>'))
        .filter(|(_, rest)| rest.trim_start().starts_with(prefix))
        .count()
}

#[test]
fn a_multi_family_sweep_gets_one_panel_per_family() {
    let dir = fresh_dir("panels");
    let records = synthetic_records();
    reports::plots::draw_all(&records, &dir).unwrap();
    for (chart, per_family) in [
        ("fig14_runtime", 2),
        ("optimality", 1),
        ("success", 1),
        ("handled", 1),
        ("quality", 2),
    ] {
        let svg = std::fs::read_to_string(dir.join(format!("plots/{chart}.svg"))).unwrap();
        for family in ["rectangles", "traps", "irregular"] {
            let n = titles_starting(&svg, &format!("{family}: "));
            assert_eq!(n, per_family, "{chart}: {family} panels");
        }
    }
    // A family's points are its own: traps' 20 obstacles rest on the 4 traps maps, not 12.
    let svg = std::fs::read_to_string(dir.join("plots/fig14_runtime.svg")).unwrap();
    assert!(svg.contains("astar, traps, 20 obstacles: median total time "));
    assert!(!svg.contains(", n = 12</title>"), "a pooled point");
    // One family: one panel, untitled by family, as before.
    let one: Vec<RunRecord> = records
        .into_iter()
        .filter(|r| r.family == "traps")
        .collect();
    let svg = chart_svg(&one, &dir, "success");
    assert_eq!(titles_starting(&svg, "traps: "), 0);
    assert_eq!(check_png(&dir.join("plots/success.png")), (960, 620));
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The records of a MovingAI map: 4 buckets x 3 queries x 2 planners, astar 5% longer in the
/// higher buckets, and one generated-family map beside it.
fn movingai_records() -> Vec<RunRecord> {
    let mut out = Vec::new();
    for q in 0..12usize {
        let bucket = (q / 3) as u32;
        for planner in ["visgraph", "astar"] {
            let mut r = record("movingai-arena", "movingai", 6, 0, planner);
            r.query = q;
            r.scen_bucket = Some(bucket);
            let ratio = if planner == "astar" {
                1.0 + 0.05 * f64::from(bucket)
            } else {
                1.0
            };
            r.optimal = Some(10.0 + q as f64);
            r.length = Some(r.optimal.unwrap() * ratio);
            r.ratio = Some(ratio);
            r.scen_optimal = Some(10.5 + q as f64);
            (r.model_ns, r.query_ns) = (1_000_000, 100_000 * (1 + q as u64));
            out.push(r);
        }
    }
    out
}

#[test]
fn a_movingai_folder_is_grouped_by_map_and_bucket() {
    let dir = fresh_dir("movingai-buckets");
    let mut w = csv::Writer::from_path(dir.join("runs.csv")).unwrap();
    for r in movingai_records() {
        w.serialize(r).unwrap();
    }
    w.flush().unwrap();
    reports::report_dir(&dir).unwrap();
    let page = std::fs::read_to_string(dir.join("index.html")).unwrap();
    assert!(
        page.contains("Maps by name and .scen bucket"),
        "no map section"
    );
    let table = &page[page
        .find("<h3>movingai-arena</h3>")
        .expect("a table for the map")..];
    let table = &table[..table.find("</table>").unwrap()];
    assert_eq!(
        table.matches("<tr><td>").count(),
        4 * 2,
        "bucket x planner rows"
    );
    assert!(table.contains("<tr><td>3</td><td class=\"l\">astar</td><td>3</td>"));
    assert!(
        table.contains("<td>1.15</td>"),
        "astar's bucket-3 ratio: {table}"
    );
    let chart = std::fs::read_to_string(dir.join("plots/maps/movingai-arena.svg")).unwrap();
    assert!(chart.contains(".scen bucket"));
    assert!(chart.contains("<title>astar median, bucket 3: median length ratio 1.15, n = 3"));
    assert!(!dir.join("plots/fig14_runtime.svg").exists());
    for f in std::fs::read_dir(dir.join("plots")).unwrap().flatten() {
        if f.path().extension().is_some_and(|e| e == "svg") {
            let text = std::fs::read_to_string(f.path()).unwrap();
            assert!(
                !text.contains("obstacles"),
                "{} has an obstacle-count axis",
                f.path().display()
            );
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_map_beside_generated_families_stays_off_the_obstacle_axis() {
    let dir = fresh_dir("movingai-beside");
    let mut records = movingai_records();
    records.extend(one_scenario());
    let svg = chart_svg(&records, &dir, "success");
    let labels = tick_labels(&svg, "middle");
    assert!(!labels.contains(&"6".to_string()), "{labels:?}");
    assert!(!svg.contains("6 obstacles"));
    assert!(dir.join("plots/maps/movingai-arena.svg").exists());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn profile_points_carry_their_n_and_few_are_hollow() {
    let dir = fresh_dir("profile-n");
    let svg = chart_svg(&one_scenario(), &dir, "profile");
    assert!(
        svg.contains("<title>astar (n = 1), tau 1: share within tau "),
        "no hover n"
    );
    assert!(svg.contains("hollow marker: n &lt; 10 runs"));
    let titles = svg.matches("<g class=\"point\"><title>astar ").count();
    assert_eq!(titles, 11, "a marker every 20 of 201 points");
    let svg = chart_svg(&synthetic_records(), &dir, "profile");
    assert!(!svg.contains("hollow marker"), "60 queries a curve");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn gallery_axes_are_in_world_units_and_equal_paths_stay_apart() {
    let dir = fresh_dir("gallery-axes");
    let mut item = gallery_item();
    let same = item.paths[1].3.clone();
    item.paths[2].3 = same;
    item.paths[3].0 = "potential:k_rep=2".into();
    item.planners = ["astar", "heightmap", "potential:k_rep=2", "visgraph"]
        .map(String::from)
        .to_vec();
    let files = draw_gallery(&[item], &dir).unwrap();
    let svg = std::fs::read_to_string(&files[0]).unwrap();
    assert!(svg.contains("x (world units)") && svg.contains("y (world units)"));
    for labels in [tick_labels(&svg, "middle"), tick_labels(&svg, "end")] {
        for want in ["0", "20", "100"] {
            assert!(labels.contains(&want.to_string()), "{labels:?}");
        }
    }
    // visgraph and astar share every vertex: drawn side by side, the first the wider.
    let lines: Vec<(&str, &str)> = svg
        .split("<polyline")
        .skip(1)
        .filter_map(|l| {
            let width = l.split("stroke-width=\"").nth(1)?.split('"').next()?;
            let points = l.split("points=\"").nth(1)?.split('"').next()?;
            Some((width, points))
        })
        .filter(|(_, p)| p.split_whitespace().count() == 4)
        .collect();
    assert!(lines.len() >= 2, "{lines:?}");
    let (visgraph, astar) = (lines[lines.len() - 2], lines[lines.len() - 1]);
    assert_ne!(
        visgraph.1, astar.1,
        "equal paths drawn on top of each other"
    );
    assert!(visgraph.0.parse::<u32>().unwrap() > astar.0.parse::<u32>().unwrap());
    // The configured planner has its chart colour: its place among the sweep's planners.
    let chart = reports::plots::planner_colour("potential:k_rep=2", 2);
    let other = reports::plots::planner_colour("potential:k_rep=2", 3);
    let hex = |c: plotters::style::RGBColor| format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2);
    assert!(svg.contains(&hex(chart)), "not the chart colour");
    assert!(!svg.contains(&hex(other)));
    std::fs::remove_dir_all(&dir).unwrap();
}
