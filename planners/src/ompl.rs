//! The OMPL planners pathbench runs through its OMPL driver (`peers/ompl/`, a process speaking
//! the external-planner protocol): one list, from which the harness registers the `ompl-*`
//! record names, builds the driver's command line and tells randomised from deterministic
//! planners. pathbench itself does not link OMPL.

use crate::params::Key;

/// One OMPL planner.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct OmplEntry {
    /// Its name in records and on the command line (`ompl-rrtstar`).
    pub name: &'static str,
    /// The name the driver takes as its first argument (`rrtstar`).
    pub driver_name: &'static str,
    /// Whether it optimises path length: it runs for its whole budget and reports its best cost
    /// over time (OMPL's planner progress property "best cost").
    pub optimising: bool,
    /// One line on what it is.
    pub description: &'static str,
}

/// Every OMPL planner, in record order.
pub const OMPL_PLANNERS: [OmplEntry; 6] = [
    OmplEntry {
        name: "ompl-rrtconnect",
        driver_name: "rrtconnect",
        optimising: false,
        description: "OMPL's RRT-Connect: two trees, stops at the first solution",
    },
    OmplEntry {
        name: "ompl-rrtstar",
        driver_name: "rrtstar",
        optimising: true,
        description: "OMPL's RRT*: asymptotically optimal, anytime",
    },
    OmplEntry {
        name: "ompl-informedrrtstar",
        driver_name: "informedrrtstar",
        optimising: true,
        description: "OMPL's Informed RRT*: RRT* sampling the ellipse that can improve the path",
    },
    OmplEntry {
        name: "ompl-bitstar",
        driver_name: "bitstar",
        optimising: true,
        description: "OMPL's BIT*: batch informed trees",
    },
    OmplEntry {
        name: "ompl-prmstar",
        driver_name: "prmstar",
        optimising: true,
        description: "OMPL's PRM*: a roadmap with the optimal connection radius",
    },
    OmplEntry {
        name: "ompl-lazyprmstar",
        driver_name: "lazyprmstar",
        optimising: true,
        description: "OMPL's Lazy PRM*: PRM* checking edges only on candidate paths",
    },
];

/// The keys every OMPL planner takes (`ompl-rrtstar:time=0.5,seed=3`), as the driver reads them.
pub const OMPL_KEYS: &[Key] = &[
    Key {
        key: "time",
        default: "1.0",
        meaning: "time budget per query, seconds (> 0)",
    },
    Key {
        key: "range",
        default: "0",
        meaning: "longest motion the planner adds at once (rrtconnect, rrtstar, \
                  informedrrtstar); 0 keeps OMPL's default",
    },
    Key {
        key: "seed",
        default: "1",
        meaning: "seed of the first run; run k of --repeats uses seed + k",
    },
    Key {
        key: "simplify",
        default: "false",
        meaning: "false: the raw solution; true: OMPL's shortcut of it",
    },
];

/// The OMPL planner a record name comes from: `ompl-rrtstar:time=0.5` is an `ompl-rrtstar`.
pub fn find(record_name: &str) -> Option<&'static OmplEntry> {
    let base = record_name.split(':').next().unwrap_or_default();
    OMPL_PLANNERS.iter().find(|e| e.name == base)
}

/// The names of the OMPL planners, in record order.
pub fn names() -> Vec<&'static str> {
    OMPL_PLANNERS.iter().map(|e| e.name).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_and_found_with_keys() {
        let names = names();
        for (k, n) in names.iter().enumerate() {
            assert!(!names[..k].contains(n), "{n}");
            assert_eq!(find(&format!("{n}:time=0.5")).map(|e| e.name), Some(*n));
            assert!(crate::catalogue::find(n).is_none(), "{n} is also built in");
        }
        assert!(find("rrtstar").is_none());
    }
}
