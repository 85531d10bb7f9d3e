//! Why runs did not succeed: reasons grouped by kind (`reasons.csv`), a glossary that explains
//! each reason (from the planners' catalogue and the harness's own reasons), and the report's
//! failure table, each row with the command that reproduces it.
//!
//! A reason's *kind* is its text with every number replaced by `N` and every coordinate pair
//! by `(x, y)`: `enters obstacle 3 at (1.5, 2) (depth 1.0e-3)` is of kind
//! `enters obstacle N at (x, y) (depth N)`, so counts group what is alike.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

use crate::html::escape;
use crate::record::{RunRecord, Status};

/// The kind of `reason` (see the module doc); `""` stays `""`.
pub fn reason_kind(reason: &str) -> String {
    let mut out = String::with_capacity(reason.len());
    let chars: Vec<char> = reason.chars().collect();
    let mut k = 0;
    while k < chars.len() {
        let c = chars[k];
        let starts_number =
            c.is_ascii_digit() || (c == '-' && chars.get(k + 1).is_some_and(char::is_ascii_digit));
        let in_word = k > 0 && (chars[k - 1].is_ascii_alphabetic() || chars[k - 1] == '_');
        if starts_number && !in_word {
            k += 1;
            while k < chars.len()
                && (chars[k].is_ascii_digit()
                    || chars[k] == '.'
                    || ((chars[k] == 'e' || chars[k] == 'E')
                        && chars
                            .get(k + 1)
                            .is_some_and(|n| n.is_ascii_digit() || *n == '-')))
            {
                if chars[k] == 'e' || chars[k] == 'E' {
                    k += 1;
                }
                k += 1;
            }
            out.push('N');
        } else {
            out.push(c);
            k += 1;
        }
    }
    out.replace("(N, N)", "(x, y)")
}

/// What a reason of the harness itself (not of one planner) means.
const HARNESS_REASONS: &[(&str, &str)] = &[
    (
        "protocol_error",
        "the external planner sent a reply that is not protocol 1",
    ),
    ("crashed", "the external planner's process exited"),
    (
        "no_reply",
        "the external planner closed its output without replying",
    ),
    (
        "enters obstacle N at (x, y) (depth N)",
        "the path enters an obstacle's interior deeper than the tolerance",
    ),
    (
        "waypoint N (x, y) leaves the workspace",
        "a waypoint lies outside the workspace",
    ),
    (
        "waypoint N is not finite",
        "a waypoint has a NaN or infinite coordinate",
    ),
    (
        "ends at (x, y) instead of (x, y)",
        "the path does not end at the query's goal",
    ),
    (
        "starts at (x, y) instead of (x, y)",
        "the path does not start at the query's start",
    ),
    (
        "passes a zero-width gap at (x, y)",
        "the path squeezes between two obstacles that touch",
    ),
    (
        "the path has no waypoints",
        "the planner returned an empty path",
    ),
    (
        "scen_mismatch: octile length N differs from the .scen optimum N",
        "the grid path is free, but its octile length is not the MovingAI file's optimum",
    ),
    (
        "scen_mismatch: any-angle length N differs from the .scen optimum N",
        "the exact path between cell corners is free, but its length is not the file's \
         any-angle optimum",
    ),
    (
        "clearance_below_radius: clearance N is below the robot radius N",
        "the path comes nearer than the robot radius to an obstacle or the border",
    ),
    (
        "endpoint_blocked: start (x, y) lies in the obstacles grown by the robot radius N \
         (clearance N)",
        "the robot cannot stand at the start: the query is unsolvable for a disc that size",
    ),
    (
        "endpoint_blocked: goal (x, y) lies in the obstacles grown by the robot radius N \
         (clearance N)",
        "the robot cannot stand at the goal: the query is unsolvable for a disc that size",
    ),
];

/// What a run of `planner` with `status` and reason kind `kind` means.
pub fn explain(planner: &str, status: Status, kind: &str) -> String {
    let own = planners::catalogue::entry_of(planner)
        .and_then(|e| e.reasons.iter().find(|(r, _)| *r == kind))
        .or_else(|| HARNESS_REASONS.iter().find(|(r, _)| *r == kind));
    if let Some((_, meaning)) = own {
        return (*meaning).to_string();
    }
    match status {
        Status::NoPath => {
            "the planner says no path exists, but the exact reference found one".into()
        }
        Status::Timeout => "over the time limit (or a path over the validation work budget)".into(),
        Status::Panic => "the planner panicked; the reason is its message".into(),
        Status::Invalid => "the exact validator rejected the path".into(),
        _ => "not in the glossary: see the planner's documentation".into(),
    }
}

/// One line of `reasons.csv`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ReasonCount {
    /// The planner.
    pub planner: String,
    /// The family.
    pub family: String,
    /// The status (never `ok` or `unsolvable`).
    pub status: Status,
    /// The reason's kind.
    pub reason: String,
    /// How many runs.
    pub count: u64,
}

fn failed(r: &RunRecord) -> bool {
    !matches!(r.status, Status::Ok | Status::Unsolvable)
}

/// Runs that did not succeed, counted by planner, family, status and reason kind.
pub fn reason_counts(records: &[RunRecord]) -> Vec<ReasonCount> {
    let mut counts: BTreeMap<(String, String, &'static str, String), (Status, u64)> =
        BTreeMap::new();
    for r in records.iter().filter(|r| failed(r)) {
        let key = (
            r.planner.clone(),
            r.family.clone(),
            r.status.name(),
            reason_kind(&r.reason),
        );
        counts.entry(key).or_insert((r.status, 0)).1 += 1;
    }
    counts
        .into_iter()
        .map(
            |((planner, family, _, reason), (status, count))| ReasonCount {
                planner,
                family,
                status,
                reason,
                count,
            },
        )
        .collect()
}

/// Writes `reasons.csv` (`planner, family, status, reason, count`) to `path` atomically.
pub fn write_reasons(rows: &[ReasonCount], path: &Path) -> std::io::Result<()> {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(["planner", "family", "status", "reason", "count"])?;
    for r in rows {
        let count = r.count.to_string();
        w.write_record([&r.planner, &r.family, r.status.name(), &r.reason, &count])?;
    }
    let bytes = w.into_inner().map_err(|e| e.into_error())?;
    scenarios::files::write_atomic(path, &bytes)
}

/// The most failure rows the report lists; `reasons.csv` and `runs.csv` hold them all.
pub const TABLE_ROWS: usize = 100;

/// The report's failure table and glossary: each run that did not succeed (the first
/// [`TABLE_ROWS`], planners in catalogue order, so the paper's come first) with its explanation, its scenario file, its gallery image when one was
/// drawn, and the command that reproduces it; then every reason kind seen, explained.
pub fn failure_section(records: &[RunRecord], dir: &Path) -> String {
    let mut failures: Vec<&RunRecord> = records.iter().filter(|r| failed(r)).collect();
    // The paper's planners first (catalogue order), so a long table starts with them.
    failures.sort_by_key(|r| (planners::catalogue::order(&r.planner), r.planner.clone()));
    if failures.is_empty() {
        return "<h2>Failures</h2><p>Every run succeeded or was proven unsolvable.</p>\n".into();
    }
    let mut s = format!(
        "<h2>Failures</h2><p>{} runs did not succeed{}; counts by reason in \
         <a href=\"reasons.csv\">reasons.csv</a>. Each command, run in this folder, reruns the \
         scenario with that planner.</p><table><tr><th>scenario</th><th>query</th><th>planner</th><th>status</th>\
         <th>reason</th><th>explanation</th><th>reproduce</th></tr>",
        failures.len(),
        if failures.len() > TABLE_ROWS {
            format!(" (the first {TABLE_ROWS} are listed)")
        } else {
            String::new()
        }
    );
    for r in failures.iter().take(TABLE_ROWS) {
        let stem = scenarios::files::file_stem(&r.scenario);
        let scenario = format!("scenarios/{stem}.json");
        let image = format!("plots/gallery/{stem}-q{}.svg", r.query);
        let picture = if dir.join(&image).exists() {
            format!(
                " <a href=\"{}\">map</a>",
                escape(&image.replace('%', "%25"))
            )
        } else {
            String::new()
        };
        let command = format!(
            "pathbench run {scenario} --planners '{}' --out rerun",
            r.planner
        );
        let kind = reason_kind(&r.reason);
        let _ = write!(
            s,
            "<tr><td class=\"l\"><a href=\"{}\">{}</a>{picture}</td><td>{}</td>\
             <td class=\"l\">{}</td><td class=\"l\">{}</td><td class=\"l\">{}</td>\
             <td class=\"l\">{}</td><td class=\"l\"><code>{}</code></td></tr>",
            escape(&scenario.replace('%', "%25")),
            escape(&r.scenario),
            r.query,
            escape(&r.planner),
            r.status.name(),
            escape(&r.reason),
            escape(&explain(&r.planner, r.status, &kind)),
            escape(&command),
        );
    }
    s += "</table>\n";
    s += &glossary(&failures);
    s
}

/// Every (planner, status, reason kind) seen among `failures`, explained.
fn glossary(failures: &[&RunRecord]) -> String {
    let mut seen: BTreeMap<(String, &'static str, String), String> = BTreeMap::new();
    for r in failures {
        let kind = reason_kind(&r.reason);
        let meaning = explain(&r.planner, r.status, &kind);
        seen.insert((r.planner.clone(), r.status.name(), kind), meaning);
    }
    let mut s = String::from(
        "<h3>Glossary</h3><table><tr><th>planner</th><th>status</th><th>reason</th>\
         <th>meaning</th></tr>",
    );
    for ((planner, status, kind), meaning) in seen {
        let _ = write!(
            s,
            "<tr><td class=\"l\">{}</td><td class=\"l\">{status}</td><td class=\"l\">{}</td>\
             <td class=\"l\">{}</td></tr>",
            escape(&planner),
            escape(&kind),
            escape(&meaning)
        );
    }
    s += "</table>\n";
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_records::record;

    #[test]
    fn kinds_drop_numbers_and_coordinates() {
        assert_eq!(
            reason_kind("enters obstacle 3 at (1.5, -2) (depth 1.000e-3)"),
            "enters obstacle N at (x, y) (depth N)"
        );
        assert_eq!(reason_kind("local_minimum"), "local_minimum");
        assert_eq!(reason_kind("step_limit2"), "step_limit2");
        assert_eq!(
            reason_kind("octile length 12.5 differs from the .scen optimum 12.4"),
            "octile length N differs from the .scen optimum N"
        );
    }

    #[test]
    fn robot_radius_and_scen_reasons_are_in_the_glossary() {
        let cases = [
            (
                "scen_mismatch: octile length 12.500000 differs from the .scen optimum 12.400000",
                Status::Invalid,
            ),
            (
                "scen_mismatch: any-angle length 3.000000 differs from the .scen optimum 3.162280",
                Status::Invalid,
            ),
            (
                "clearance_below_radius: clearance 1.500000e-1 is below the robot radius 0.2",
                Status::Invalid,
            ),
            (
                "endpoint_blocked: goal (0.5, 12) lies in the obstacles grown by the robot radius \
                 0.2 (clearance 0.000000)",
                Status::Unsolvable,
            ),
        ];
        for (reason, status) in cases {
            let kind = reason_kind(reason);
            let own = HARNESS_REASONS.iter().find(|(r, _)| *r == kind);
            assert!(own.is_some(), "{kind}");
            assert_eq!(explain("astar", status, &kind), own.unwrap().1);
        }
    }

    #[test]
    fn reasons_count_by_kind_and_explain_themselves() {
        let mut recs = Vec::new();
        for k in 0..3 {
            let mut r = record("mixed", 5, "heightmap", Status::Invalid, Some(1.0), 1);
            r.reason = format!("enters obstacle {k} at ({k}.5, 2) (depth 1e-3)");
            recs.push(r);
        }
        recs.push(record("mixed", 5, "potential", Status::Failed, None, 1));
        recs.push(record("mixed", 5, "astar", Status::Ok, Some(1.0), 1));
        let rows = reason_counts(&recs);
        assert_eq!(rows.len(), 2, "{rows:?}");
        assert_eq!((rows[0].planner.as_str(), rows[0].count), ("heightmap", 3));
        assert_eq!(rows[1].reason, "local_minimum");
        assert!(explain("potential", Status::Failed, "local_minimum").contains("stuck"));
        assert!(explain("x", Status::Invalid, &rows[0].reason).contains("interior"));
        let dir = tempfile::tempdir().unwrap();
        let html = failure_section(&recs, dir.path());
        assert!(html.contains("pathbench run scenarios/mixed-n5.json --planners 'potential'"));
        assert!(html.contains("Glossary"));
        write_reasons(&rows, &dir.path().join("reasons.csv")).unwrap();
        let text = std::fs::read_to_string(dir.path().join("reasons.csv")).unwrap();
        assert!(
            text.starts_with("planner,family,status,reason,count\n"),
            "{text}"
        );
    }
}
