//! Every scenario family, registered once: its name, what it draws, the paper figure it follows,
//! and its generator. [`Family::name`], [`Family::ALL`], the dispatch of
//! [`generate`](super::generate) and the harness's lists of families (presets, `--families`
//! help, unknown-name errors) all derive from [`FAMILIES`]; adding a family is its module, an
//! enum variant and one row here.

use super::{Built, Ctx, Family, GenError};

/// One family.
#[derive(Clone, Copy)]
pub struct FamilyInfo {
    /// The variant.
    pub family: Family,
    /// The name used in ids, configs and CSV files.
    pub name: &'static str,
    /// One line on what it draws.
    pub description: &'static str,
    /// The paper figure it follows, or `""` for a family of ours.
    pub figure: &'static str,
    /// Builds the obstacles and queries.
    pub(crate) build: fn(&mut Ctx<'_>) -> Result<Built, GenError>,
}

impl std::fmt::Debug for FamilyInfo {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FamilyInfo")
            .field("name", &self.name)
            .finish()
    }
}

/// Every family, in the order of [`Family`]'s variants.
pub const FAMILIES: [FamilyInfo; 10] = [
    FamilyInfo {
        family: Family::Rectangles,
        name: "rectangles",
        description: "axis-aligned rectangles at random positions, overlaps allowed",
        figure: "Fig. 14",
        build: super::rectangles::build,
    },
    FamilyInfo {
        family: Family::Convex,
        name: "convex",
        description: "random convex polygons, overlaps allowed",
        figure: "Fig. 14",
        build: super::convex::build,
    },
    FamilyInfo {
        family: Family::Circles,
        name: "circles",
        description: "discs drawn as regular 16- to 32-gons, overlaps allowed",
        figure: "Fig. 14",
        build: super::circles::build,
    },
    FamilyInfo {
        family: Family::Mixed,
        name: "mixed",
        description: "each obstacle a rectangle, convex polygon or circle at random",
        figure: "Fig. 14",
        build: super::mixed::build,
    },
    FamilyInfo {
        family: Family::Types,
        name: "types",
        description: "free-standing, one-side and corner obstacles",
        figure: "Fig. 1",
        build: super::types::build,
    },
    FamilyInfo {
        family: Family::Traps,
        name: "traps",
        description: "U-shaped traps opening towards the start, plus fillers",
        figure: "Fig. 13b",
        build: super::traps::build,
    },
    FamilyInfo {
        family: Family::Irregular,
        name: "irregular",
        description: "random simple non-convex polygons",
        figure: "Fig. 13c",
        build: super::irregular::build,
    },
    FamilyInfo {
        family: Family::OneOnTheWay,
        name: "one_on_the_way",
        description: "many obstacles, exactly one meeting each start-goal segment",
        figure: "Fig. 13d, Fig. 15",
        build: super::one_on_the_way::build,
    },
    FamilyInfo {
        family: Family::Mazes,
        name: "mazes",
        description: "perfect mazes of wall rectangles, solvable by construction",
        figure: "",
        build: super::mazes::build,
    },
    FamilyInfo {
        family: Family::SeparatedRectangles,
        name: "separated_rectangles",
        description: "rectangles that neither overlap nor touch (the peers' reference map)",
        figure: "",
        build: super::separated_rectangles::build,
    },
];

/// The names of every family, in table order.
pub fn names() -> Vec<&'static str> {
    FAMILIES.iter().map(|f| f.name).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_follows_the_variants_and_names_are_unique() {
        for (k, info) in FAMILIES.iter().enumerate() {
            assert_eq!(info.family as usize, k, "{}", info.name);
            assert_eq!(info.family.name(), info.name);
            assert!(FAMILIES[..k].iter().all(|o| o.name != info.name));
        }
        assert_eq!(Family::ALL.len(), FAMILIES.len());
    }
}
