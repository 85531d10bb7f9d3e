//! The paper's claims, computed from the summary, each with a verdict set by the rule in
//! [`CLAIMS`]: (1) the height-map planner always finds a path when one exists; (2) its paths are
//! optimal or near-optimal; (3) it plans in tens of milliseconds; (4) its time is insensitive to
//! the number of obstacles. Each figure and verdict is given for every planner, so the
//! height-map planner stands beside the baselines.
//!
//! Decisions: rows of family `all` are used when present (several families), else every row
//! (one family). Time is the median total (prepare + query) per obstacle count; "insensitive" is
//! shown as the least-squares slope over counts (ms per obstacle) and the ratio of the median at
//! the largest count to the median at the smallest. Length ratios are over successful runs: the
//! mean is weighted by each count's `ratio_count` (exact), p95 is the worst count's, max the
//! largest of all. The time claims use the time of successful runs only (prepare + query), so a
//! planner that gives up quickly does not look fast.

use std::collections::BTreeMap;

use crate::stats;
use crate::summary::SummaryRow;

/// A claim's verdict for one planner, by its rule in [`CLAIMS`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    /// The data meet the rule's bar for `holds`.
    Holds,
    /// Between the two bars.
    Partly,
    /// Below the bar for `partly`.
    Refuted,
    /// No sample to judge by.
    Untested,
}

impl Verdict {
    /// The verdict's word in reports.
    pub fn name(self) -> &'static str {
        match self {
            Verdict::Holds => "holds",
            Verdict::Partly => "partly",
            Verdict::Refuted => "refuted",
            Verdict::Untested => "untested",
        }
    }
}

/// One of the paper's claims and the rule its verdict follows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Claim {
    /// The claim, as the paper makes it.
    pub claim: &'static str,
    /// How the verdict is set.
    pub rule: &'static str,
}

/// The paper's claims, in the order of [`PlannerClaims::verdicts`].
pub const CLAIMS: [Claim; 4] = [
    Claim {
        claim: "always finds a path when one exists",
        rule: "holds: every solvable query solved; partly: at least 95%; refuted: below 95%",
    },
    Claim {
        claim: "its paths are optimal or near-optimal",
        rule: "length / exact optimum over its successes: holds: worst per-count p95 <= 1.05 \
               and max <= 1.10; partly: worst p95 <= 1.25; refuted: above",
    },
    Claim {
        claim: "it plans in tens of milliseconds",
        rule: "median time of successful runs (prepare + query) per obstacle count: holds: \
               below 100 ms at every count; partly: at some; refuted: at none",
    },
    Claim {
        claim: "its time is insensitive to the obstacle count",
        rule: "median time of successful runs at the largest count over the smallest: holds: \
               <= 2x; partly: <= 5x; refuted: above 5x (needs two counts)",
    },
];

/// Below this median time (ms) a planner plans "in tens of milliseconds".
pub const TENS_OF_MS: f64 = 100.0;

/// The claim figures of one planner.
#[derive(Debug, Clone, PartialEq)]
pub struct PlannerClaims {
    /// Planner name.
    pub planner: String,
    /// Successes over solvable runs, all counts.
    pub successes: u64,
    /// Solvable runs.
    pub solvable: u64,
    /// Runs excluded as unsolvable.
    pub unsolvable: u64,
    /// `successes / solvable` and its Wilson 95% interval.
    pub success: Option<(f64, (f64, f64))>,
    /// Least-squares slope of the median total time (ms) on the obstacle count.
    pub time_slope_ms: Option<f64>,
    /// Median total time at the largest count over that at the smallest.
    pub time_ratio: Option<f64>,
    /// Smallest and largest obstacle counts.
    pub counts: Option<(usize, usize)>,
    /// Mean length ratio over successes.
    pub ratio_mean: Option<f64>,
    /// Worst per-count 95th percentile length ratio.
    pub ratio_p95_worst: Option<f64>,
    /// Largest length ratio.
    pub ratio_max: Option<f64>,
    /// Successful runs with a length ratio.
    pub ratio_count: u64,
    /// Per obstacle count, the median time of successful runs, ms (prepare + query).
    pub ok_time_by_count: Vec<(usize, f64)>,
    /// Successful runs those times rest on.
    pub ok_runs: u64,
}

impl PlannerClaims {
    /// The verdict of each claim of [`CLAIMS`], in that order.
    pub fn verdicts(&self) -> [Verdict; 4] {
        [
            self.finds_a_path(),
            self.near_optimal(),
            self.tens_of_ms(),
            self.insensitive(),
        ]
    }

    fn finds_a_path(&self) -> Verdict {
        match self.success {
            None => Verdict::Untested,
            Some(_) if self.successes == self.solvable => Verdict::Holds,
            Some((rate, _)) if rate >= 0.95 => Verdict::Partly,
            Some(_) => Verdict::Refuted,
        }
    }

    fn near_optimal(&self) -> Verdict {
        match (self.ratio_p95_worst, self.ratio_max) {
            _ if self.ratio_count == 0 => Verdict::Untested,
            (Some(p95), Some(max)) if p95 <= 1.05 && max <= 1.10 => Verdict::Holds,
            (Some(p95), _) if p95 <= 1.25 => Verdict::Partly,
            (Some(_), _) => Verdict::Refuted,
            _ => Verdict::Untested,
        }
    }

    fn tens_of_ms(&self) -> Verdict {
        let fast = self
            .ok_time_by_count
            .iter()
            .filter(|(_, t)| *t < TENS_OF_MS)
            .count();
        match fast {
            _ if self.ok_time_by_count.is_empty() => Verdict::Untested,
            n if n == self.ok_time_by_count.len() => Verdict::Holds,
            0 => Verdict::Refuted,
            _ => Verdict::Partly,
        }
    }

    /// The median time of successful runs at the largest count over that at the smallest.
    pub fn ok_time_ratio(&self) -> Option<f64> {
        match (self.ok_time_by_count.first(), self.ok_time_by_count.last()) {
            (Some(a), Some(b)) if self.ok_time_by_count.len() >= 2 && a.1 > 0.0 => Some(b.1 / a.1),
            _ => None,
        }
    }

    fn insensitive(&self) -> Verdict {
        match self.ok_time_ratio() {
            None => Verdict::Untested,
            Some(r) if r <= 2.0 => Verdict::Holds,
            Some(r) if r <= 5.0 => Verdict::Partly,
            Some(_) => Verdict::Refuted,
        }
    }
}

/// The rows the claims are computed from: family `all` if any, else all rows.
fn basis(rows: &[SummaryRow]) -> Vec<&SummaryRow> {
    let all: Vec<&SummaryRow> = rows.iter().filter(|r| r.family == "all").collect();
    if all.is_empty() {
        rows.iter().collect()
    } else {
        all
    }
}

/// The claims of every planner in `rows`: the paper's method and our variant of it
/// ([`planners::catalogue::Entry::paper_method`]) first, then the others by name.
pub fn claims(rows: &[SummaryRow]) -> Vec<PlannerClaims> {
    let mut by_planner: BTreeMap<(bool, String), Vec<&SummaryRow>> = BTreeMap::new();
    for r in basis(rows) {
        let paper = planners::catalogue::entry_of(&r.planner).is_some_and(|e| e.paper_method);
        let key = (!paper, r.planner.clone());
        by_planner.entry(key).or_default().push(r);
    }
    by_planner
        .into_iter()
        .map(|((_, planner), rows)| planner_claims(planner, &rows))
        .collect()
}

/// For each planner of `c` that is a variant of the paper's method, its name and what it
/// changes about the paper's claims (from the catalogue), in the order of `c`.
pub fn changes(c: &[PlannerClaims]) -> Vec<(&str, &'static str)> {
    c.iter()
        .filter_map(|p| {
            planners::catalogue::claim_changes(&p.planner).map(|t| (p.planner.as_str(), t))
        })
        .collect()
}

fn planner_claims(planner: String, rows: &[&SummaryRow]) -> PlannerClaims {
    let successes: u64 = rows.iter().map(|r| r.successes).sum();
    let solvable: u64 = rows.iter().map(|r| r.solvable).sum();
    let unsolvable: u64 = rows.iter().map(|r| r.runs - r.solvable).sum();
    let success = (solvable > 0).then(|| {
        (
            successes as f64 / solvable as f64,
            stats::wilson(successes, solvable),
        )
    });
    // One time per count: with one family (no `all` rows) several rows share a count.
    let mut per_count: BTreeMap<usize, Vec<f64>> = BTreeMap::new();
    for r in rows {
        if let Some(t) = r.total.median {
            per_count.entry(r.obstacles).or_default().push(t);
        }
    }
    let times: Vec<(f64, f64)> = per_count
        .iter()
        .filter_map(|(c, ts)| Some((*c as f64, stats::median(ts)?)))
        .collect();
    let time_ratio = match (times.first(), times.last()) {
        (Some(a), Some(b)) if a.1 > 0.0 && times.len() >= 2 => Some(b.1 / a.1),
        _ => None,
    };
    let counts = match (per_count.keys().next(), per_count.keys().next_back()) {
        (Some(a), Some(b)) => Some((*a, *b)),
        _ => None,
    };
    let weighted: Vec<(f64, f64)> = rows
        .iter()
        .filter_map(|r| Some((r.ratio_mean?, r.ratio_count as f64)))
        .collect();
    let weight: f64 = weighted.iter().map(|w| w.1).sum();
    let ratio_mean =
        (weight > 0.0).then(|| weighted.iter().map(|w| w.0 * w.1).sum::<f64>() / weight);
    let mut ok_per_count: BTreeMap<usize, Vec<f64>> = BTreeMap::new();
    for r in rows {
        if let Some(t) = r.time_ok.median {
            ok_per_count.entry(r.obstacles).or_default().push(t);
        }
    }
    let ok_time_by_count: Vec<(usize, f64)> = ok_per_count
        .iter()
        .filter_map(|(c, ts)| Some((*c, stats::median(ts)?)))
        .collect();
    let p95s: Vec<f64> = rows.iter().filter_map(|r| r.ratio_p95).collect();
    let maxes: Vec<f64> = rows.iter().filter_map(|r| r.ratio_max).collect();
    PlannerClaims {
        planner,
        successes,
        solvable,
        unsolvable,
        success,
        time_slope_ms: stats::linear_fit_slope(&times),
        time_ratio,
        counts,
        ratio_mean,
        ratio_p95_worst: stats::max(&p95s),
        ratio_max: stats::max(&maxes),
        ratio_count: rows.iter().map(|r| r.ratio_count).sum(),
        ok_time_by_count,
        ok_runs: successes,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::record::Status;
    use crate::summary::summarise;
    use crate::test_records::record;

    #[test]
    fn the_variant_states_what_it_changes_about_the_claims() {
        let recs = vec![
            record("rectangles", 10, "heightmap", Status::Ok, Some(1.0), 1_000),
            record("rectangles", 10, "heightmap+", Status::Ok, Some(1.0), 1_000),
            record("rectangles", 10, "astar", Status::Ok, Some(1.1), 1_000),
        ];
        let c = claims(&summarise(&recs));
        let notes = changes(&c);
        assert_eq!(notes.len(), 1, "{notes:?}");
        assert_eq!(notes[0].0, "heightmap+");
        assert!(notes[0].1.contains("not the paper's method"));
    }

    #[test]
    fn heightmap_comes_first_and_figures_pool_counts() {
        let mut recs = Vec::new();
        for (n, t) in [(10usize, 1_000_000u64), (20, 2_000_000), (40, 4_000_000)] {
            recs.push(record("rectangles", n, "astar", Status::Ok, Some(1.1), t));
            recs.push(record(
                "rectangles",
                n,
                "heightmap",
                Status::Ok,
                Some(1.0),
                1_000_000,
            ));
            recs.push(record(
                "rectangles",
                n,
                "heightmap",
                Status::Failed,
                None,
                1_000_000,
            ));
        }
        let c = claims(&summarise(&recs));
        assert_eq!(c[0].planner, "heightmap");
        assert_eq!((c[0].successes, c[0].solvable), (3, 6));
        assert_eq!(c[0].time_ratio, Some(1.0));
        assert!(c[0].time_slope_ms.unwrap().abs() < 1e-12);
        assert_eq!(c[1].planner, "astar");
        assert!((c[1].time_ratio.unwrap() - 4.0).abs() < 1e-12);
        assert!((c[1].time_slope_ms.unwrap() - 0.1).abs() < 1e-9);
        assert!((c[1].ratio_mean.unwrap() - 1.1).abs() < 1e-12);
        assert_eq!(c[1].counts, Some((10, 40)));
        // heightmap: half the solvable queries, exact paths, flat and fast.
        use Verdict::*;
        assert_eq!(c[0].verdicts(), [Refuted, Holds, Holds, Holds]);
        // astar: every query, 10% long, 4x slower at 40 than at 10 obstacles.
        assert_eq!(c[1].verdicts(), [Holds, Partly, Holds, Partly]);
    }

    #[test]
    fn a_planner_that_fails_hard_queries_fast_is_not_called_fast() {
        let mut recs = Vec::new();
        for (n, t) in [(10usize, 1_000_000u64), (100, 900_000_000)] {
            recs.push(record("mixed", n, "quitter", Status::Ok, Some(1.0), t));
            for _ in 0..9 {
                recs.push(record("mixed", n, "quitter", Status::Failed, None, 1_000));
            }
        }
        let c = &claims(&summarise(&recs))[0];
        assert_eq!(c.ok_time_by_count, vec![(10, 1.0), (100, 900.0)]);
        assert_eq!(
            c.verdicts(),
            [
                Verdict::Refuted,
                Verdict::Holds,
                Verdict::Partly,
                Verdict::Refuted
            ]
        );
    }
}
