//! `index.html`: one self-contained page (no external scripts, styles, fonts or images) with the
//! run's manifest, the paper's claims, the summary table, every plot and links to the files.
//!
//! Decisions: a chart drawn in both formats is embedded once, as inline SVG (text in the
//! browser's sans-serif), with links to both files; a PNG without an SVG is embedded as a base64
//! data URI. Links are relative to the page. The table shows the main columns; `summary.csv`
//! has them all.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use crate::claims::{CLAIMS, PlannerClaims, changes, claims};
use crate::paired::{Headline, PairedRow};
use crate::run_folder::Manifest;
use crate::summary::SummaryRow;
use crate::summary_csv::{num, reasons};

/// Escapes `s` for HTML text and attribute values.
pub fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Standard base64 (RFC 4648, with padding).
pub fn base64(bytes: &[u8]) -> String {
    const ABC: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [
            chunk[0],
            *chunk.get(1).unwrap_or(&0),
            *chunk.get(2).unwrap_or(&0),
        ];
        let n = (b[0] as u32) << 16 | (b[1] as u32) << 8 | b[2] as u32;
        for k in 0..4 {
            if k <= chunk.len() {
                out.push(ABC[(n >> (18 - 6 * k) & 63) as usize] as char);
            } else {
                out.push('=');
            }
        }
    }
    out
}

/// `path` relative to `dir`, with `/` separators (the file name if it is not under `dir`).
fn relative(path: &Path, dir: &Path) -> String {
    let rel = path.strip_prefix(dir).unwrap_or(path);
    let parts: Vec<String> = rel
        .components()
        .map(|c| c.as_os_str().to_string_lossy().into_owned())
        .collect();
    parts.join("/")
}

const STYLE: &str = "body{font-family:sans-serif;margin:1.5em;max-width:1600px}\
table{border-collapse:collapse;font-size:13px}td,th{border:1px solid #ccc;padding:2px 6px;\
text-align:right}th{background:#eee}td.l{text-align:left}pre{background:#f6f6f6;padding:8px;\
overflow:auto;max-height:24em}figure{margin:1em 0}figure svg{max-width:100%;height:auto}\
figure img{max-width:100%}figcaption{font-size:13px;color:#444}b.holds{color:#1a7f37}\
b.partly{color:#9a6700}b.refuted{color:#cf222e}b.untested{color:#666}\
p.warn{background:#fff4e5;border-left:4px solid #d97706;padding:6px 10px}";

/// Writes `out_dir/index.html` atomically ([`scenarios::files::write_atomic`]): the run's head
/// (from `manifest`, shown in full at the end), a table of contents, the claims, the
/// comparisons, the summary, `maps` (the per-map, per-bucket tables, pre-rendered), `plots`
/// (files under `out_dir`, SVG and/or PNG) and `failures` (pre-rendered).
pub fn write_index(
    out_dir: &Path,
    manifest: Option<&Manifest>,
    summary: &[SummaryRow],
    compared: &Compared,
    maps: &str,
    failures: &str,
    plots: &[PathBuf],
) -> std::io::Result<()> {
    let mut body = String::new();
    body += &run_head(manifest);
    body += "<h2>Files</h2><ul>";
    for f in [
        "runs.csv",
        "summary.csv",
        "paired.csv",
        "reasons.csv",
        "progress.csv",
        "paths.jsonl",
        "manifest.json",
    ] {
        if out_dir.join(f).exists() {
            let _ = write!(body, "<li><a href=\"{f}\">{f}</a></li>");
        }
    }
    body += "</ul>\n";
    body += &missing_optima(summary);
    body += &claims_table(&claims(summary));
    body += &compared_tables(compared);
    body += &summary_table(summary);
    body += maps;
    body += &figures(out_dir, plots)?;
    // Last before the manifest: a long failure table must not push the charts out of sight.
    body += failures;
    body += "<h2>Manifest</h2>";
    match manifest {
        None => body += "<p>No manifest was recorded for this folder.</p>",
        Some(m) => {
            let _ = write!(body, "<pre>{}</pre>", escape(&m.to_json()));
        }
    }
    let mut page = String::new();
    page += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">";
    let _ = write!(
        page,
        "<title>pathbench report</title><style>{STYLE}</style></head><body>"
    );
    page += "<h1>pathbench report</h1>\n";
    page += &with_contents(&body);
    page += "</body></html>\n";
    scenarios::files::write_atomic(&out_dir.join("index.html"), page.as_bytes())
}

/// What run this is: preset, dates, revision, machine, threads and the command that reproduces
/// it, with a warning when timings came from several threads at once.
fn run_head(manifest: Option<&Manifest>) -> String {
    let Some(m) = manifest else {
        return "<h2>Run</h2><p>No manifest: the run's settings are unknown.</p>\n".into();
    };
    let mut s = String::from("<h2>Run</h2><table>");
    let finished = m.finished.clone().unwrap_or_else(|| "not finished".into());
    let state = if m.complete {
        "complete"
    } else if m.interrupted {
        "interrupted (resume with --resume)"
    } else {
        "incomplete"
    };
    for (k, v) in [
        ("preset", m.config.name.clone()),
        ("started", m.started.clone()),
        ("finished", format!("{finished} ({state})")),
        ("git revision", m.git_revision.clone()),
        ("pathbench", m.version.clone()),
        ("rustc", m.rustc.clone()),
        ("machine", format!("{} ({} logical cores)", m.cpu, m.cores)),
        ("worker threads", m.threads.to_string()),
        (
            "shard",
            m.shard
                .clone()
                .unwrap_or_else(|| "none (whole sweep)".into()),
        ),
        ("reproduce", m.command.clone()),
    ] {
        let _ = write!(
            s,
            "<tr><th class=\"l\">{k}</th><td class=\"l\"><code>{}</code></td></tr>",
            escape(&v)
        );
    }
    s += "</table>\n";
    if m.threads > 1 {
        let _ = writeln!(
            s,
            "<p class=\"warn\"><b>Timings came from {} worker threads running at once</b>: \
             planners shared the machine's cores, caches and memory bandwidth. For timings to \
             publish, rerun with <code>--threads 1</code>.</p>",
            m.threads
        );
    }
    if m.git_revision.ends_with("-dirty") {
        s += "<p class=\"warn\">The binary was built from a working tree with uncommitted \
              changes: the revision alone does not reproduce it.</p>\n";
    }
    s
}

/// `body` with an id on every `<h2>` and a table of contents of them before it.
fn with_contents(body: &str) -> String {
    let mut out = String::new();
    let mut contents = String::from("<nav><b>Contents</b><ol>");
    let mut rest = body;
    let mut k = 0;
    while let Some(at) = rest.find("<h2>") {
        let Some(end) = rest[at..].find("</h2>") else {
            break;
        };
        k += 1;
        let title = &rest[at + 4..at + end];
        let _ = write!(contents, "<li><a href=\"#s{k}\">{title}</a></li>");
        out += &rest[..at];
        let _ = write!(out, "<h2 id=\"s{k}\">{title}</h2>");
        rest = &rest[at + end + 5..];
    }
    out += rest;
    contents += "</ol></nav>\n";
    contents + &out
}

/// A warning paragraph when runs lack an exact optimum (counted over the per-family rows,
/// not the pooled `all` rows, unless those are all there is); empty otherwise.
fn missing_optima(summary: &[SummaryRow]) -> String {
    let own: Vec<&SummaryRow> = summary.iter().filter(|r| r.family != "all").collect();
    let rows = if own.is_empty() {
        summary.iter().collect()
    } else {
        own
    };
    let mut by = std::collections::BTreeMap::new();
    for r in &rows {
        for (k, v) in &r.no_optimum_by {
            *by.entry(k.clone()).or_insert(0) += v;
        }
    }
    let missing: u64 = by.values().sum();
    if missing == 0 {
        return String::new();
    }
    let runs: u64 = rows.iter().map(|r| r.runs).sum();
    format!(
        "<p><b>{missing} of {runs} runs have no exact optimum</b> (the reference's \
         optimal_status: {}), so their length ratio is empty; see runs.csv.</p>\n",
        escape(&reasons(&by))
    )
}

fn claims_table(c: &[PlannerClaims]) -> String {
    let mut s = String::from(
        "\n<h2>The paper's claims, tested</h2><p>Each claim gets a verdict per planner by the \
         rule beside it; the figure and the sample it rests on are in the cell. Times are those \
         of successful runs, so giving up fast does not count as fast.</p><table><tr>\
         <th>claim</th><th>rule</th>",
    );
    for p in c {
        let _ = write!(s, "<th>{}</th>", escape(&p.planner));
    }
    s += "</tr>";
    let f3 = |x: Option<f64>| x.map_or("n/a".into(), |v| format!("{v:.3}"));
    for (k, claim) in CLAIMS.iter().enumerate() {
        let _ = write!(
            s,
            "<tr><td class=\"l\">{}</td><td class=\"l\">{}</td>",
            escape(claim.claim),
            escape(claim.rule)
        );
        for p in c {
            let figure = match k {
                0 => {
                    let rate = p.success.map_or("n/a".into(), |(r, (lo, hi))| {
                        format!("{:.1}% [{:.1}, {:.1}]", 100.0 * r, 100.0 * lo, 100.0 * hi)
                    });
                    format!(
                        "{rate}<br>n = {} solvable ({} solved, {} unsolvable excluded)",
                        p.solvable, p.successes, p.unsolvable
                    )
                }
                1 => format!(
                    "mean {} / worst p95 {} / max {}<br>n = {} successes",
                    f3(p.ratio_mean),
                    f3(p.ratio_p95_worst),
                    f3(p.ratio_max),
                    p.ratio_count
                ),
                2 => {
                    let worst = p.ok_time_by_count.iter().map(|x| x.1).fold(0.0, f64::max);
                    format!(
                        "worst per-count median {} ms<br>n = {} successes over {} counts",
                        f3((!p.ok_time_by_count.is_empty()).then_some(worst)),
                        p.ok_runs,
                        p.ok_time_by_count.len()
                    )
                }
                _ => {
                    let span = match (p.ok_time_by_count.first(), p.ok_time_by_count.last()) {
                        (Some(a), Some(b)) => format!("{} vs {} obstacles", b.0, a.0),
                        _ => "n/a".into(),
                    };
                    format!(
                        "{}x ({span}); slope {} ms per obstacle (all runs)<br>n = {} successes",
                        p.ok_time_ratio()
                            .map_or("n/a".into(), |r| format!("{r:.2}")),
                        p.time_slope_ms.map_or("n/a".into(), |v| format!("{v:.4}")),
                        p.ok_runs
                    )
                }
            };
            let verdict = p.verdicts()[k].name();
            let _ = write!(
                s,
                "<td>{figure}<br><b class=\"{verdict}\">{verdict}</b></td>"
            );
        }
        s += "</tr>";
    }
    s += "</table>\n";
    for (planner, text) in changes(c) {
        let _ = writeln!(s, "<p><b>{}</b>: {}</p>", escape(planner), escape(text));
    }
    s
}

/// What the report compares on equal terms: each planner's headline and every planner pair.
#[derive(Debug, Clone, Default)]
pub struct Compared {
    /// One per planner, in report order.
    pub headlines: Vec<Headline>,
    /// One per planner pair.
    pub paired: Vec<PairedRow>,
}

/// The common-success table and the paired table.
fn compared_tables(c: &Compared) -> String {
    let Some(first) = c.headlines.first() else {
        return String::new();
    };
    let mut s = format!(
        "<h2>Compared on the same queries</h2><p>Length ratios and times over the \
         <b>{}</b> queries every planner solved (the common-success set), so no planner gains \
         by giving up on hard ones; beside them the time of each planner's successes and of its \
         failures, kept apart. n is the number of runs each figure rests on.</p><table><tr>\
         <th>planner</th><th>ratio mean / median (common, n = {})</th><th>total ms median \
         (common)</th><th>total ms median of ok runs (n)</th><th>total ms median of failed \
         runs (n)</th></tr>",
        first.common_n, first.common_n
    );
    for h in &c.headlines {
        let _ = write!(
            s,
            "<tr><td class=\"l\">{}</td><td>{} / {}</td><td>{}</td><td>{} ({})</td>\
             <td>{} ({})</td></tr>",
            escape(&h.planner),
            num3(h.common_ratio_mean),
            num3(h.common_ratio_median),
            num3(h.common_time_median),
            num3(h.time_ok_median),
            h.ok_n,
            num3(h.time_fail_median),
            h.fail_n,
        );
    }
    s += "</table>\n<h3>Paired lengths</h3><p>Per planner pair, over the queries both solved: \
          how often each path is shorter (ties within a relative 1e-9), and the median of \
          a_length / b_length with a seeded bootstrap 95% interval \
          (<a href=\"paired.csv\">paired.csv</a>).</p><table><tr><th>a</th><th>b</th><th>n</th>\
          <th>a shorter</th><th>ties</th><th>b shorter</th><th>median a/b [95% CI]</th></tr>";
    for p in &c.paired {
        let ci = p.ratio_ci.map_or("-".to_string(), |(lo, hi)| {
            format!("[{}, {}]", num3(Some(lo)), num3(Some(hi)))
        });
        let _ = write!(
            s,
            "<tr><td class=\"l\">{}</td><td class=\"l\">{}</td><td>{}</td><td>{}</td>\
             <td>{}</td><td>{}</td><td>{} {ci}</td></tr>",
            escape(&p.planner_a),
            escape(&p.planner_b),
            p.n,
            p.a_shorter,
            p.ties,
            p.b_shorter,
            num3(p.median_ratio),
        );
    }
    s += "</table>\n";
    s
}

fn summary_table(rows: &[SummaryRow]) -> String {
    let mut s = String::from(
        "<h2>Summary</h2><p>Times in ms over all runs (median [IQR], and the median's seeded \
         bootstrap 95% interval); length ratios over successful runs only. All columns: <a href=\"summary.csv\">summary.csv</a>.</p><table>\
         <tr><th>family</th><th>obstacles</th><th>planner</th><th>runs</th><th>solvable</th>\
         <th>success [Wilson 95%]</th><th>failed by reason</th><th>invalid</th>\
         <th>total ms</th><th>its median's 95% CI</th><th>prepare ms</th><th>query ms</th><th>ratio mean / median / p95 / \
         max over successes (n)</th><th>handled mean</th></tr>",
    );
    let t = |m: Option<f64>, i: Option<f64>| format!("{} [{}]", num3(m), num3(i));
    for r in rows {
        let success = r.success_rate.map_or("n/a".into(), |v| {
            format!("{:.3} [{:.3}, {:.3}]", v, r.success_ci.0, r.success_ci.1)
        });
        let ratios = [r.ratio_mean, r.ratio_median, r.ratio_p95, r.ratio_max].map(num3);
        let _ = write!(
            s,
            "<tr><td class=\"l\">{}</td><td>{}</td><td class=\"l\">{}</td><td>{}</td><td>{}</td>\
             <td>{success}</td><td class=\"l\">{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>\
             <td>{} ({})</td><td>{}</td></tr>",
            escape(&r.family),
            r.obstacles,
            escape(&r.planner),
            r.runs,
            r.solvable,
            escape(&reasons(&r.failed_reasons)),
            r.count(crate::record::Status::Invalid),
            t(r.total.median, r.total.iqr()),
            r.median_ci.total.map_or("-".into(), |(lo, hi)| format!(
                "[{}, {}]",
                num3(Some(lo)),
                num3(Some(hi))
            )),
            t(r.prepare.median, r.prepare.iqr()),
            t(r.query.median, r.query.iqr()),
            ratios.join(" / "),
            r.ratio_count,
            num3(r.handled_mean),
        );
    }
    s += "</table>\n";
    s
}

fn num3(x: Option<f64>) -> String {
    let s = num(x.map(|v| (v * 1e3).round() / 1e3));
    if s.is_empty() {
        "-".into()
    } else {
        s.trim_end_matches('0').trim_end_matches('.').into()
    }
}

/// The plots grouped by chart (path without extension), gallery last, each embedded once.
fn figures(out_dir: &Path, plots: &[PathBuf]) -> std::io::Result<String> {
    let mut stems: Vec<PathBuf> = Vec::new();
    for p in plots {
        let stem = p.with_extension("");
        if !stems.contains(&stem) {
            stems.push(stem);
        }
    }
    stems.sort_by_key(|s| s.parent().is_some_and(|d| d.ends_with("gallery")));
    let mut s = String::from("<h2>Plots</h2>\n");
    let mut in_gallery = false;
    for stem in stems {
        let mine: Vec<&PathBuf> = plots
            .iter()
            .filter(|p| p.with_extension("") == stem)
            .collect();
        if !in_gallery && stem.parent().is_some_and(|d| d.ends_with("gallery")) {
            s += "<h2>Gallery</h2>\n";
            in_gallery = true;
        }
        let svg = mine
            .iter()
            .find(|p| p.extension().is_some_and(|e| e == "svg"));
        let png = mine
            .iter()
            .find(|p| p.extension().is_some_and(|e| e == "png"));
        s += "<figure>";
        if let Some(svg) = svg {
            let text = std::fs::read_to_string(svg)?;
            let start = text.find("<svg").unwrap_or(0);
            // Inline SVG needs no namespace URL in HTML; dropping it keeps the page URL-free.
            s += &text[start..].replace(" xmlns=\"http://www.w3.org/2000/svg\"", "");
        } else if let Some(png) = png {
            let bytes = std::fs::read(png)?;
            let _ = write!(
                s,
                "<img alt=\"{}\" src=\"data:image/png;base64,{}\">",
                escape(&relative(png, out_dir)),
                base64(&bytes)
            );
        }
        let name = stem
            .file_name()
            .map_or(String::new(), |n| n.to_string_lossy().into_owned());
        let _ = write!(s, "<figcaption>{}:", escape(&name));
        for p in &mine {
            let rel = escape(&relative(p, out_dir));
            // File stems escape bytes as `%XX`; a URL must spell the `%` itself as `%25`.
            let href = rel.replace('%', "%25");
            let _ = write!(s, " <a href=\"{href}\">{rel}</a>");
        }
        s += "</figcaption></figure>\n";
    }
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_head_warns_of_several_threads_and_contents_link_every_section() {
        let text = r#"{"version": "0.1.0", "git_revision": "abc-dirty", "rustc": "r",
            "cpu": "c", "cores": 2, "threads": 2, "seed": 1, "command": "pathbench sweep",
            "started": "s", "complete": true, "interrupted": false, "scenarios": [],
            "config": {"name": "fig14"}}"#;
        let m: Manifest = Manifest::parse(text, Path::new("m.json")).unwrap();
        let head = run_head(Some(&m));
        assert!(
            head.contains("fig14") && head.contains("pathbench sweep"),
            "{head}"
        );
        assert!(head.contains("2 worker threads running at once"), "{head}");
        assert!(head.contains("uncommitted"), "{head}");
        let page = with_contents("<h2>A</h2>x<h2>B</h2>y");
        assert!(page.starts_with("<nav><b>Contents</b><ol><li><a href=\"#s1\">A</a></li>"));
        assert!(page.contains("<h2 id=\"s2\">B</h2>y"), "{page}");
    }

    #[test]
    fn base64_of_known_strings() {
        assert_eq!(base64(b""), "");
        assert_eq!(base64(b"f"), "Zg==");
        assert_eq!(base64(b"fo"), "Zm8=");
        assert_eq!(base64(b"foo"), "Zm9v");
        assert_eq!(base64(b"foobar"), "Zm9vYmFy");
    }

    #[test]
    fn escape_and_relative_links() {
        assert_eq!(escape("<a & \"b\">"), "&lt;a &amp; &quot;b&quot;&gt;");
        let dir = Path::new("/out");
        assert_eq!(
            relative(Path::new("/out/plots/gallery/x.svg"), dir),
            "plots/gallery/x.svg"
        );
    }
}
