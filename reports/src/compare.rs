//! Baseline comparison (`pathbench compare BASELINE CURRENT`): what changed between two run
//! folders of the same preset, and whether any change is a regression.
//!
//! - Deterministic results are compared run by run, exactly (within 1e-9): status, length and
//!   the work counters (expansions, segment checks, regions handled, corner points, cells
//!   walked). Every change is listed; a change for the worse is a regression: a run that was
//!   `ok` and is not, a run that became `invalid`, `panic` or `timeout`, a longer path, more work,
//!   or a run that disappeared.
//! - Times are compared only as ratios that survive a noisy shared machine: each planner's
//!   median over its runs of total time (prepare + query) divided by the calibration time
//!   measured on the same worker just before that scenario (`calibration_ns`, a fixed workload;
//!   the manifest's whole-run figure when a record has none), so load that comes and goes
//!   during a run divides out.
//!   A planner whose normalised time grew by more than the tolerance (default 2x) regressed;
//!   faster is reported, never a failure.

use std::collections::BTreeMap;
use std::path::Path;

use crate::error::ReportError;
use crate::record::{RunRecord, Status, read_runs};
use crate::run_folder::{Manifest, manifest_file};
use crate::stats;

/// The default slowdown factor a normalised time may grow by before it counts as a regression.
pub const DEFAULT_TIME_TOLERANCE: f64 = 2.0;

/// Deterministic values count as changed when they differ by more than this.
pub const EXACT: f64 = 1e-9;

/// One change between baseline and current.
#[derive(Debug, Clone, PartialEq)]
pub struct Change {
    /// Planner.
    pub planner: String,
    /// Family.
    pub family: String,
    /// What changed, in words.
    pub what: String,
    /// True when the change is for the worse.
    pub worse: bool,
}

/// Per planner and family, the aggregate numbers on both sides.
#[derive(Debug, Clone, PartialEq)]
pub struct GroupRow {
    /// Planner.
    pub planner: String,
    /// Family.
    pub family: String,
    /// Runs (baseline, current).
    pub runs: (usize, usize),
    /// `ok` runs.
    pub ok: (usize, usize),
    /// Sum of expansions.
    pub expansions: (u64, u64),
    /// Sum of lengths over runs `ok` on both sides.
    pub length: (f64, f64),
}

/// Per planner, the normalised times.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeRow {
    /// Planner.
    pub planner: String,
    /// Median total time / calibration time (baseline, current).
    pub normalised: (f64, f64),
    /// current / baseline.
    pub factor: f64,
    /// True when `factor` exceeds the tolerance.
    pub worse: bool,
}

/// The result of a comparison.
#[derive(Debug, Clone, PartialEq)]
pub struct Comparison {
    /// Aggregates per planner and family.
    pub groups: Vec<GroupRow>,
    /// Normalised times per planner.
    pub times: Vec<TimeRow>,
    /// Every run-level change.
    pub changes: Vec<Change>,
}

impl Comparison {
    /// True when anything got worse.
    pub fn regressed(&self) -> bool {
        self.changes.iter().any(|c| c.worse) || self.times.iter().any(|t| t.worse)
    }
}

/// A run folder's records and what compare needs of its manifest.
pub struct RunFolder {
    /// The records.
    pub records: Vec<RunRecord>,
    /// The preset or config name.
    pub name: String,
    /// The calibration time, ns.
    pub calibration_ns: f64,
    /// The manifest's config fields of [`SCENARIO_FIELDS`], as JSON text (`null` when absent).
    pub settings: BTreeMap<String, String>,
}

/// The config fields that decide what a scenario holds without changing its id or a run's key:
/// folders that differ in one of them cannot be compared run by run.
pub const SCENARIO_FIELDS: [&str; 8] = [
    "seed",
    "width",
    "height",
    "cell_size",
    "min_clearance",
    "min_separation",
    "movingai",
    "robot_radius",
];

/// Reads a run folder for comparison; the error names the file and what is missing.
pub fn read_folder(dir: &Path) -> Result<RunFolder, ReportError> {
    let records = read_runs(&dir.join("runs.csv"))?;
    let m = <Manifest>::read(dir)?;
    if m.calibration_ns == 0 {
        return Err(ReportError::Parse {
            file: manifest_file(dir).display().to_string(),
            line: 0,
            message: "calibration_ns: missing or not positive".into(),
        });
    }
    let settings = SCENARIO_FIELDS
        .iter()
        .map(|f| (f.to_string(), m.config.field(f).to_string()))
        .collect();
    Ok(RunFolder {
        records,
        name: m.config.name,
        calibration_ns: m.calibration_ns as f64,
        settings,
    })
}

/// Compares two run folders of the same preset; `Err` when they cannot be compared.
pub fn compare(
    base: &RunFolder,
    cur: &RunFolder,
    time_tolerance: f64,
) -> Result<Comparison, ReportError> {
    if base.name != cur.name {
        return Err(ReportError::Incomparable(format!(
            "the folders hold different presets (`{}` and `{}`)",
            base.name, cur.name
        )));
    }
    for (field, b) in &base.settings {
        let c = cur.settings.get(field).map_or("null", String::as_str);
        if b != c {
            return Err(ReportError::Incomparable(format!(
                "the folders were run with different `{field}` ({b} and {c}): their runs \
                 cannot be compared"
            )));
        }
    }
    let index = |rs: &[RunRecord]| {
        rs.iter()
            .map(|r| (r.key(), r.clone()))
            .collect::<BTreeMap<_, _>>()
    };
    let (b, c) = (index(&base.records), index(&cur.records));
    let mut changes = Vec::new();
    for (key, rb) in &b {
        match c.get(key) {
            Some(rc) => run_changes(rb, rc, &mut changes),
            None => changes.push(change(
                rb,
                format!("{}: missing from the current run", run_label(rb)),
                true,
            )),
        }
    }
    for (key, rc) in &c {
        if !b.contains_key(key) {
            changes.push(change(
                rc,
                format!("{}: new run ({})", run_label(rc), rc.status.name()),
                false,
            ));
        }
    }
    Ok(Comparison {
        groups: groups(&b, &c),
        times: times(base, cur, time_tolerance),
        changes,
    })
}

/// `scenario query q`, and `seed s` for a randomised planner's run (each seed is a run).
fn run_label(r: &RunRecord) -> String {
    match r.seed_run {
        Some(seed) => format!("{} query {} seed {seed}", r.scenario, r.query),
        None => format!("{} query {}", r.scenario, r.query),
    }
}

fn change(r: &RunRecord, what: String, worse: bool) -> Change {
    Change {
        planner: r.planner.clone(),
        family: r.family.clone(),
        what,
        worse,
    }
}

fn run_changes(b: &RunRecord, c: &RunRecord, out: &mut Vec<Change>) {
    let at = run_label(b);
    if b.status != c.status {
        let broke = matches!(c.status, Status::Invalid | Status::Panic | Status::Timeout);
        let worse = (b.status == Status::Ok) || broke;
        let why = if c.reason.is_empty() {
            String::new()
        } else {
            format!(" ({})", c.reason)
        };
        out.push(change(
            b,
            format!(
                "{at}: status {} -> {}{why}",
                b.status.name(),
                c.status.name()
            ),
            worse,
        ));
    }
    if let Some((what, worse)) = length_change(b.length, c.length) {
        out.push(change(b, format!("{at}: length {what}"), worse));
    }
    let counters = [
        ("expansions", b.expansions, c.expansions),
        ("segment_checks", b.segment_checks, c.segment_checks),
        (
            "obstacles_handled",
            b.obstacles_handled,
            c.obstacles_handled,
        ),
        ("corner_points", b.corner_points, c.corner_points),
        ("cells_walked", b.cells_walked, c.cells_walked),
        ("fallbacks", b.fallbacks, c.fallbacks),
    ];
    for (name, vb, vc) in counters {
        if vb != vc {
            out.push(change(b, format!("{at}: {name} {vb} -> {vc}"), vc > vb));
        }
    }
}

/// How a run's length changed, and whether for the worse: longer, lost, or not a number (NaN
/// compares false with everything, so it is looked for first).
fn length_change(b: Option<f64>, c: Option<f64>) -> Option<(String, bool)> {
    let show = |x: Option<f64>| x.map_or("none".to_string(), |v| format!("{v:.9}"));
    let changed = match (b, c) {
        (Some(lb), Some(lc)) if lb.is_nan() || lc.is_nan() => lb.is_nan() != lc.is_nan(),
        (Some(lb), Some(lc)) => (lc - lb).abs() > EXACT * lb.abs().max(1.0),
        (None, None) => false,
        _ => true,
    };
    if !changed {
        return None;
    }
    let worse = match (b, c) {
        (Some(lb), Some(lc)) => lc.is_nan() || lc > lb,
        (Some(_), None) => true,
        (None, Some(lc)) => lc.is_nan(),
        (None, None) => false,
    };
    Some((format!("{} -> {}", show(b), show(c)), worse))
}

type Index = BTreeMap<crate::record::RunKey, RunRecord>;

fn groups(b: &Index, c: &Index) -> Vec<GroupRow> {
    let mut rows: BTreeMap<(String, String), GroupRow> = BTreeMap::new();
    let mut add = |r: &RunRecord, side: usize, other: Option<&RunRecord>| {
        let row = rows
            .entry((r.planner.clone(), r.family.clone()))
            .or_insert_with(|| GroupRow {
                planner: r.planner.clone(),
                family: r.family.clone(),
                runs: (0, 0),
                ok: (0, 0),
                expansions: (0, 0),
                length: (0.0, 0.0),
            });
        let both_ok = r.status == Status::Ok && other.is_some_and(|o| o.status == Status::Ok);
        let len = if both_ok {
            r.length.unwrap_or(0.0)
        } else {
            0.0
        };
        let ok = usize::from(r.status == Status::Ok);
        if side == 0 {
            row.runs.0 += 1;
            row.ok.0 += ok;
            row.expansions.0 += r.expansions;
            row.length.0 += len;
        } else {
            row.runs.1 += 1;
            row.ok.1 += ok;
            row.expansions.1 += r.expansions;
            row.length.1 += len;
        }
    };
    for (k, r) in b {
        add(r, 0, c.get(k));
    }
    for (k, r) in c {
        add(r, 1, b.get(k));
    }
    rows.into_values().collect()
}

fn normalised_by_planner(f: &RunFolder) -> BTreeMap<String, f64> {
    let mut per: BTreeMap<String, Vec<f64>> = BTreeMap::new();
    for r in &f.records {
        let cal = if r.calibration_ns > 0 {
            r.calibration_ns as f64
        } else {
            f.calibration_ns
        };
        per.entry(r.planner.clone())
            .or_default()
            .push((r.model_ns + r.query_ns) as f64 / cal);
    }
    per.into_iter()
        .filter_map(|(p, v)| stats::median(&v).map(|m| (p, m)))
        .collect()
}

fn times(base: &RunFolder, cur: &RunFolder, tolerance: f64) -> Vec<TimeRow> {
    let (nb, nc) = (normalised_by_planner(base), normalised_by_planner(cur));
    nb.iter()
        .filter_map(|(p, &tb)| {
            let tc = *nc.get(p)?;
            let factor = if tb > 0.0 { tc / tb } else { 1.0 };
            Some(TimeRow {
                planner: p.clone(),
                normalised: (tb, tc),
                factor,
                worse: factor > tolerance,
            })
        })
        .collect()
}

/// The comparison as text: the group table, the time table, then every change (worse first).
pub fn render(cmp: &Comparison, tolerance: f64) -> String {
    let mut s = String::new();
    s += &format!(
        "{:<12} {:<15} {:>11} {:>11} {:>23} {:>27}\n",
        "planner", "family", "runs", "ok", "expansions", "length (both ok)"
    );
    for g in &cmp.groups {
        s += &format!(
            "{:<12} {:<15} {:>5}->{:<5} {:>5}->{:<5} {:>11}->{:<11} {:>13.3}->{:<13.3}\n",
            g.planner,
            g.family,
            g.runs.0,
            g.runs.1,
            g.ok.0,
            g.ok.1,
            g.expansions.0,
            g.expansions.1,
            g.length.0,
            g.length.1
        );
    }
    s += &format!(
        "\n{:<12} {:>14} {:>14} {:>8}  (time / calibration, tolerance {tolerance}x)\n",
        "planner", "baseline", "current", "factor"
    );
    for t in &cmp.times {
        let flag = if t.worse { "  SLOWER" } else { "" };
        s += &format!(
            "{:<12} {:>14.4} {:>14.4} {:>7.2}x{flag}\n",
            t.planner, t.normalised.0, t.normalised.1, t.factor
        );
    }
    let mut changes: Vec<&Change> = cmp.changes.iter().collect();
    changes.sort_by_key(|c| !c.worse);
    if !changes.is_empty() {
        s += &format!(
            "\n{} changes ({} for the worse):\n",
            changes.len(),
            changes.iter().filter(|c| c.worse).count()
        );
    }
    for c in changes {
        let tag = if c.worse { "WORSE" } else { "     " };
        s += &format!("{tag} {} [{}] {}\n", c.planner, c.family, c.what);
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_records::record;

    fn folder(records: Vec<RunRecord>, cal: f64) -> RunFolder {
        RunFolder {
            records,
            name: "ci".into(),
            calibration_ns: cal,
            settings: BTreeMap::new(),
        }
    }

    #[test]
    fn identical_folders_have_no_changes() {
        let rs = vec![record("mixed", 10, "astar", Status::Ok, Some(1.2), 1_000)];
        let cmp = compare(&folder(rs.clone(), 100.0), &folder(rs, 100.0), 2.0).unwrap();
        assert!(cmp.changes.is_empty());
        assert!(!cmp.regressed());
    }

    #[test]
    fn slower_machine_is_not_a_regression_but_a_slower_planner_is() {
        let b = vec![record("mixed", 10, "astar", Status::Ok, Some(1.2), 1_000)];
        let mut slow = b.clone();
        slow[0].query_ns *= 3;
        slow[0].model_ns *= 3;
        // Everything 3x slower, the calibration measured beside it too: no regression.
        let mut slow_machine = slow.clone();
        slow_machine[0].calibration_ns *= 3;
        let cmp = compare(&folder(b.clone(), 100.0), &folder(slow_machine, 100.0), 2.0).unwrap();
        assert!(!cmp.regressed());
        // The planner 3x slower on the same machine: a regression.
        let cmp = compare(&folder(b, 100.0), &folder(slow, 100.0), 2.0).unwrap();
        assert!(cmp.regressed());
        assert!(render(&cmp, 2.0).contains("SLOWER"));
    }

    #[test]
    fn fewer_expansions_is_a_change_not_a_regression() {
        let mut b = vec![record("mixed", 10, "astar", Status::Ok, Some(1.2), 1_000)];
        b[0].expansions = 50;
        let mut c = b.clone();
        c[0].expansions = 40;
        let cmp = compare(&folder(b.clone(), 1.0), &folder(c.clone(), 1.0), 2.0).unwrap();
        assert_eq!(cmp.changes.len(), 1);
        assert!(!cmp.regressed());
        let cmp = compare(&folder(c, 1.0), &folder(b, 1.0), 2.0).unwrap();
        assert!(cmp.regressed());
        let cmp = compare(&folder(vec![], 1.0), &folder(vec![], 1.0), 2.0).unwrap();
        assert!(cmp.changes.is_empty());
    }

    #[test]
    fn each_seeded_run_is_compared_with_its_own_seed() {
        let seeded = |seed: u64, length: f64| {
            let mut r = record("mixed", 10, "ompl-rrtstar", Status::Ok, Some(length), 1_000);
            r.seed_run = Some(seed);
            r
        };
        let b = vec![seeded(1, 1.2), seeded(2, 1.5)];
        // Seed 1 got longer; seed 2 is unchanged: one change, and it names its seed.
        let c = vec![seeded(1, 1.4), seeded(2, 1.5)];
        let cmp = compare(&folder(b.clone(), 1.0), &folder(c, 1.0), 2.0).unwrap();
        assert_eq!(cmp.changes.len(), 1, "{:?}", cmp.changes);
        assert!(
            cmp.changes[0].what.contains("seed 1: length"),
            "{:?}",
            cmp.changes
        );
        assert_eq!(cmp.groups[0].runs, (2, 2));
        // A seed run missing from the current folder is reported as missing.
        let cmp = compare(&folder(b, 1.0), &folder(vec![seeded(2, 1.5)], 1.0), 2.0).unwrap();
        assert_eq!(cmp.changes.len(), 1);
        assert!(
            cmp.changes[0].what.contains("seed 1: missing"),
            "{:?}",
            cmp.changes
        );
    }

    #[test]
    fn different_presets_cannot_be_compared() {
        let mut other = folder(vec![], 1.0);
        other.name = "smoke".into();
        assert!(
            compare(&folder(vec![], 1.0), &other, 2.0)
                .unwrap_err()
                .to_string()
                .contains("different presets")
        );
    }

    #[test]
    fn a_nan_length_is_a_regression() {
        let b = vec![record("mixed", 10, "astar", Status::Ok, Some(1.2), 1_000)];
        let mut c = b.clone();
        c[0].length = Some(f64::NAN);
        let cmp = compare(&folder(b.clone(), 1.0), &folder(c.clone(), 1.0), 2.0).unwrap();
        assert!(cmp.regressed(), "{cmp:?}");
        assert!(
            render(&cmp, 2.0).contains(" -> NaN"),
            "{}",
            render(&cmp, 2.0)
        );
        let cmp = compare(&folder(c.clone(), 1.0), &folder(c, 1.0), 2.0).unwrap();
        assert!(cmp.changes.is_empty());
        let mut lost = b.clone();
        lost[0].length = None;
        assert!(
            compare(&folder(b, 1.0), &folder(lost, 1.0), 2.0)
                .unwrap()
                .regressed()
        );
    }

    #[test]
    fn different_seeds_cannot_be_compared() {
        let mut one = folder(vec![], 1.0);
        one.settings.insert("seed".into(), "1".into());
        let mut two = folder(vec![], 1.0);
        two.settings.insert("seed".into(), "2".into());
        let err = compare(&one, &two, 2.0).unwrap_err().to_string();
        assert!(err.contains("different `seed` (1 and 2)"), "{err}");
    }
}
