//! The built-in planners, each registered once: its name and a one-line description, whether it
//! is ours or a peer, its plot style, what its counters mean, and its role in a sweep. Every list
//! of planners in the harness and the reports (presets, `--planners` help, the unknown-name
//! error, plot colours and ordering) derives from [`entries`], so adding a planner is its own
//! file plus one entry here. Numeric precision is the planner's own ([`Planner::precision`]).

use std::sync::Arc;

use crate::cancel::CANCELLED;
use crate::params::{BadValue, Key, Settings};
use crate::planner::{Planner, Precision};

/// Whose planner it is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Origin {
    /// Written in this project.
    Ours,
    /// Other people's planner, run as users get it (the `peers` feature).
    Peer,
}

/// The marker of a planner's points in plots.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Marker {
    /// A filled circle.
    Circle,
    /// A filled square.
    Square,
    /// A filled triangle.
    Triangle,
    /// A diamond.
    Diamond,
    /// A cross.
    Cross,
}

/// One built-in planner.
#[derive(Debug, Clone, Copy)]
pub struct Entry {
    /// The name used on the command line and in records.
    pub name: &'static str,
    /// One line on what it is.
    pub description: &'static str,
    /// Ours or a peer.
    pub origin: Origin,
    /// Its colour in every chart and gallery image (RGB).
    pub colour: (u8, u8, u8),
    /// Its marker in charts.
    pub marker: Marker,
    /// Drawn dashed in gallery images (the exact optimum, so paths on top of it stay visible).
    pub dashed: bool,
    /// The counters it fills and what each means; the others stay 0.
    pub counters: &'static [(&'static str, &'static str)],
    /// The exact reference: its length is every record's `optimal`.
    pub reference: bool,
    /// Its length is what a MovingAI `.scen` optimum is checked against.
    pub scen_checked: bool,
    /// The paper's method or our variant of it: listed first, and judged by the paper's claims.
    pub paper_method: bool,
    /// In the planner list of every preset but `peers`.
    pub default: bool,
    /// In the `peers` preset's comparison of ours against the peers.
    pub peer_comparison: bool,
    /// The reasons its `Failed` outcomes give, each with what it means (the report's glossary).
    pub reasons: &'static [(&'static str, &'static str)],
    /// The keys it takes (`NAME:key=value`), each with its default and meaning.
    pub keys: &'static [Key],
    /// Makes the planner from resolved settings of [`Entry::keys`]; `Err` names a key whose
    /// value breaks its contract.
    pub build: fn(&Settings) -> Result<Arc<dyn Planner>, BadValue>,
}

impl Entry {
    /// A fresh planner of this entry with every key at its default.
    pub fn planner(&self) -> Arc<dyn Planner> {
        let defaults = Settings::resolve(self.keys, &[]).expect("defaults resolve");
        (self.build)(&defaults).expect("an entry builds with its defaults")
    }

    /// A planner of this entry with the keys of `given` set and the others at their defaults,
    /// and the resolved settings. `Err` names an unknown key (and the known ones) or a bad value.
    pub fn configured(
        &self,
        given: &[(String, String)],
    ) -> Result<(Arc<dyn Planner>, Settings), String> {
        let settings = Settings::resolve(self.keys, given)?;
        let planner = (self.build)(&settings).map_err(|e| e.to_string())?;
        Ok((planner, settings))
    }

    /// The precision it computes in.
    pub fn precision(&self) -> Precision {
        self.planner().precision()
    }
}

/// What a query the harness cancelled at its time limit means (recorded as `timeout`).
const CANCELLED_MEANING: &str = "the harness's time limit passed and the planner stopped";

/// The grid baselines' failures.
const GRID_REASONS: &[(&str, &str)] = &[
    (
        "start_cell_blocked",
        "the start's grid cell is blocked on the conservative raster",
    ),
    (
        "goal_cell_blocked",
        "the goal's grid cell is blocked on the conservative raster",
    ),
    (
        "grid_too_large",
        "the grid has more cells than its indices can hold",
    ),
    (CANCELLED, CANCELLED_MEANING),
];

const HEIGHTMAP_COUNTERS: &[(&str, &str)] = &[
    (
        "segment_checks",
        "Operation 1 walks of a segment over the height map",
    ),
    ("cells_walked", "cells read by those walks"),
    (
        "obstacles_handled",
        "distinct regions dealt with (paper Fig. 15)",
    ),
    (
        "corner_points",
        "corner points tested with Eq. 2 and Operation 3 (Table II)",
    ),
    ("expansions", "corner points inserted by basic planning"),
];

const OURS: [Entry; 5] = [
    Entry {
        name: "heightmap",
        description: "the paper's planner on the three-dimensional-like map, faithful",
        origin: Origin::Ours,
        colour: (214, 39, 40),
        marker: Marker::Circle,
        dashed: false,
        counters: HEIGHTMAP_COUNTERS,
        reference: false,
        scen_checked: false,
        paper_method: true,
        default: true,
        peer_comparison: true,
        reasons: &[
            (
                "no_inferior_corner",
                "no corner point lies strictly on the inferior side of the line (Eq. 2)",
            ),
            (
                "corner_in_region",
                "the chosen corner point is a corner of no free cell (buried between blocked cells and the border)",
            ),
            (
                "repeated_waypoint",
                "the chosen corner point is already on the path being built: the method would loop or double back",
            ),
            ("depth_limit", "Case 3 nested more than 64 times"),
            (
                "leaves_grid",
                "a segment meets only the outside of the grid",
            ),
            (CANCELLED, CANCELLED_MEANING),
        ],
        keys: &[],
        build: |_| Ok(Arc::new(crate::HeightMapPlanner)),
    },
    Entry {
        name: "heightmap+",
        description: "our variant: best-first search over the exact convex corners of the regions met, pulled tight",
        origin: Origin::Ours,
        colour: (148, 103, 189),
        marker: Marker::Diamond,
        dashed: false,
        counters: &[
            (
                "segment_checks",
                "segment checks: the search's, string pulling's and sliding's",
            ),
            ("cells_walked", "cells read by those checks"),
            (
                "obstacles_handled",
                "distinct regions whose corner points were generated",
            ),
            ("corner_points", "corner points generated"),
            (
                "expansions",
                "corner points closed by the search, plus cells closed by the grid fallback",
            ),
            (
                "fallbacks",
                "1 when the corner search found nothing and the grid search gave the path",
            ),
        ],
        reference: false,
        scen_checked: false,
        paper_method: true,
        default: true,
        peer_comparison: true,
        reasons: &[(CANCELLED, CANCELLED_MEANING)],
        keys: &[],
        build: |_| Ok(Arc::new(crate::HeightMapPlusPlanner)),
    },
    Entry {
        name: "visgraph",
        description: "visibility graph + A*: the exact Euclidean optimum in the polygon world",
        origin: Origin::Ours,
        colour: (20, 20, 20),
        marker: Marker::Square,
        dashed: true,
        counters: &[
            ("expansions", "graph nodes closed"),
            (
                "segment_checks",
                "segment predicates evaluated in the query",
            ),
            ("corner_points", "graph nodes"),
        ],
        reference: true,
        scen_checked: false,
        paper_method: false,
        default: true,
        peer_comparison: true,
        reasons: &[
            (
                "endpoint_not_free",
                "the start or goal is not a free point of the polygon world",
            ),
            (CANCELLED, CANCELLED_MEANING),
        ],
        keys: &[],
        build: |_| Ok(Arc::new(crate::VisGraph)),
    },
    Entry {
        name: "astar",
        description: "grid A*, 8-connected, octile costs, no corner cutting, conservative raster",
        origin: Origin::Ours,
        colour: (31, 119, 180),
        marker: Marker::Triangle,
        dashed: false,
        counters: &[(
            "expansions",
            "nodes popped and expanded, the goal's pop included",
        )],
        reference: false,
        scen_checked: true,
        paper_method: false,
        default: true,
        peer_comparison: true,
        reasons: GRID_REASONS,
        keys: &[],
        build: |_| Ok(Arc::new(crate::AStar)),
    },
    Entry {
        name: "potential",
        description: "Khatib artificial potential field, steepest descent over the raster",
        origin: Origin::Ours,
        colour: (44, 160, 44),
        marker: Marker::Cross,
        dashed: false,
        counters: &[("expansions", "descent moves made")],
        reference: false,
        scen_checked: false,
        paper_method: false,
        default: true,
        peer_comparison: false,
        reasons: &[
            (
                "local_minimum",
                "every allowed neighbour is strictly higher: the descent is stuck",
            ),
            (
                "oscillation",
                "the chosen neighbour was visited before: the walk goes back and forth",
            ),
            ("step_limit", "the walk made more moves than its step limit"),
            (
                "start_cell_blocked",
                "the start's grid cell is blocked on the conservative raster",
            ),
            (
                "goal_cell_blocked",
                "the goal's grid cell is blocked on the conservative raster",
            ),
            (
                "grid_too_large",
                "the grid has more cells than its indices can hold",
            ),
            (CANCELLED, CANCELLED_MEANING),
        ],
        keys: crate::grid::potential::KEYS,
        build: crate::grid::potential::from_settings,
    },
];

#[cfg(feature = "peers")]
const PEERS: [Entry; 2] = [
    Entry {
        name: "polyanya",
        description: "peer: the polyanya crate's any-angle search on a navigation mesh (f32)",
        origin: Origin::Peer,
        colour: (255, 127, 14),
        marker: Marker::Square,
        dashed: false,
        counters: &[],
        reference: false,
        scen_checked: false,
        paper_method: false,
        default: false,
        peer_comparison: true,
        reasons: &[
            (
                "non_finite_endpoint",
                "the start or goal has a coordinate that is not finite in f32",
            ),
            (
                "start_off_mesh",
                "the start lies on no polygon of the navigation mesh",
            ),
            (
                "goal_off_mesh",
                "the goal lies on no polygon of the navigation mesh",
            ),
        ],
        keys: &[],
        build: |_| Ok(Arc::new(crate::Polyanya)),
    },
    Entry {
        name: "pathfinding-astar",
        description: "peer: the pathfinding crate's astar on astar's lattice and costs",
        origin: Origin::Peer,
        colour: (140, 86, 75),
        marker: Marker::Triangle,
        dashed: false,
        counters: &[(
            "expansions",
            "successor calls plus the goal's pop (astar's definition)",
        )],
        reference: false,
        scen_checked: false,
        paper_method: false,
        default: false,
        peer_comparison: true,
        reasons: GRID_REASONS,
        keys: &[],
        build: |_| Ok(Arc::new(crate::PathfindingAStar)),
    },
];

#[cfg(not(feature = "peers"))]
const PEERS: [Entry; 0] = [];

/// What a variant of the paper's method changes about the paper's claims, by planner name:
/// the claims table prints it beside the verdicts, so a variant's verdicts are not read as the
/// paper's.
const CLAIM_CHANGES: &[(&str, &str)] = &[(
    "heightmap+",
    "our variant, not the paper's method: the paper's raster and regions index which \
     corners a blocked segment generates; the corner points are the exact obstacle vertices \
     that are convex corners of free space, segments the raster walk cannot clear are decided \
     by the exact predicate, and a best-first search (g + Euclidean h) replaces the greedy \
     inferior-corner choice, with string pulling and a counted grid-search fallback. So \
     \"always finds a path\" holds by construction on every grid-connected query; its paths \
     are near visgraph's optimum, not always equal to it; but it needs orientation \
     predicates and a priority queue, not only distances and comparisons, its prepare scans \
     every obstacle vertex, and its query grows with the obstacles near the line, to \
     hundreds of times the faithful method's on dense fields, so the paper's timing claims \
     are not inherited.",
)];

/// What the variant `record_name` changes about the paper's claims, if it is one.
pub fn claim_changes(record_name: &str) -> Option<&'static str> {
    let base = entry_of(record_name)?.name;
    CLAIM_CHANGES.iter().find(|c| c.0 == base).map(|c| c.1)
}

/// Every built-in planner, ours first, in record order.
pub fn entries() -> impl Iterator<Item = &'static Entry> {
    static ALL: ([Entry; 5], [Entry; PEERS.len()]) = (OURS, PEERS);
    ALL.0.iter().chain(ALL.1.iter())
}

/// The entry named `name`.
pub fn find(name: &str) -> Option<&'static Entry> {
    entries().find(|e| e.name == name)
}

/// The entry a record's planner name comes from: `potential:k_rep=2` is a `potential`.
pub fn entry_of(record_name: &str) -> Option<&'static Entry> {
    find(record_name.split(':').next().unwrap_or_default())
}

/// The names of the entries that `keep` accepts, in catalogue order.
pub fn names(keep: impl Fn(&Entry) -> bool) -> Vec<&'static str> {
    entries().filter(|e| keep(e)).map(|e| e.name).collect()
}

/// The exact reference planner.
pub fn reference() -> &'static Entry {
    entries()
        .find(|e| e.reference)
        .expect("the catalogue has a reference planner")
}

/// Where the record name `name` stands in the catalogue (planners not in it after every
/// built-in).
pub fn order(name: &str) -> usize {
    let base = entry_of(name).map(|e| e.name);
    entries()
        .position(|e| Some(e.name) == base)
        .unwrap_or(usize::MAX)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_entry_builds_the_planner_it_names() {
        for e in entries() {
            assert_eq!(e.planner().name(), e.name);
            assert_eq!(find(e.name).map(|f| f.name), Some(e.name));
        }
        assert_eq!(entries().filter(|e| e.reference).count(), 1);
        assert_eq!(reference().name, "visgraph");
    }

    #[test]
    fn every_key_default_builds_and_unknown_keys_are_named() {
        for e in entries() {
            assert!(e.configured(&[]).is_ok(), "{}", e.name);
            let err = e
                .configured(&[("no_such_key".into(), "1".into())])
                .err()
                .unwrap_or_default();
            assert!(
                err.contains("unknown key `no_such_key`"),
                "{}: {err}",
                e.name
            );
        }
    }

    #[test]
    fn names_and_colours_are_unique() {
        let all: Vec<_> = entries().collect();
        for (k, a) in all.iter().enumerate() {
            for b in &all[..k] {
                assert_ne!(a.name, b.name);
                assert_ne!(a.colour, b.colour, "{} and {}", a.name, b.name);
            }
        }
    }
}
