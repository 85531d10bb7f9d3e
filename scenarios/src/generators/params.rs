//! The generator families and the parameters every generator takes.

use std::fmt;

use super::MAX_OBSTACLES;
use super::error::GenError;
use crate::world::{World, WorldError};

/// A scenario family (see each module of [`crate::generators`] for its shapes).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Family {
    /// Axis-aligned rectangles (Fig. 14).
    Rectangles,
    /// Random convex polygons (Fig. 14).
    Convex,
    /// Regular 16- to 32-gons (Fig. 14).
    Circles,
    /// Each obstacle a rectangle, convex polygon or circle at random (Fig. 14).
    Mixed,
    /// Free-standing, one-side and corner obstacles (Fig. 1).
    Types,
    /// U-shaped traps opening towards the start, plus fillers (Fig. 13b).
    Traps,
    /// Random non-convex polygons (Fig. 13c).
    Irregular,
    /// Many obstacles, exactly one meeting each start-goal segment (Fig. 13d, Fig. 15).
    OneOnTheWay,
    /// Perfect mazes of wall rectangles.
    Mazes,
    /// Whole-unit axis-aligned rectangles that neither overlap nor touch (the peers' reference map).
    SeparatedRectangles,
}

impl Family {
    /// Every family, in the order of [`FAMILIES`](super::families::FAMILIES).
    pub const ALL: [Family; super::families::FAMILIES.len()] = {
        let table = &super::families::FAMILIES;
        let mut all = [Family::Rectangles; super::families::FAMILIES.len()];
        let mut k = 0;
        while k < all.len() {
            all[k] = table[k].family;
            k += 1;
        }
        all
    };

    /// The family's row of [`FAMILIES`](super::families::FAMILIES).
    pub fn info(self) -> &'static super::families::FamilyInfo {
        &super::families::FAMILIES[self as usize]
    }

    /// The family's name as used in ids, configs and CSV files (`one_on_the_way`, ...).
    pub fn name(self) -> &'static str {
        self.info().name
    }

    /// The family called `name` exactly (as [`Family::name`] spells it), if any.
    pub fn from_name(name: &str) -> Option<Family> {
        Family::ALL.into_iter().find(|f| f.name() == name)
    }
}

impl fmt::Display for Family {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// What to generate. Lengths are in world units.
#[derive(Debug, Clone, PartialEq)]
pub struct GenParams {
    /// The family.
    pub family: Family,
    /// Workspace width W (positive, finite).
    pub width: f64,
    /// Workspace height H (positive, finite).
    pub height: f64,
    /// Grid cell size c (positive, finite, at most `MAX_GRID_CELLS` cells).
    pub cell_size: f64,
    /// How many obstacles (at most [`MAX_OBSTACLES`]; `mazes` reads it as a lattice size).
    pub obstacles: usize,
    /// How many start/goal queries.
    pub queries: usize,
    /// Least distance of every start and goal from every obstacle edge and from the border
    /// (finite, `>= 0`).
    pub min_clearance: f64,
    /// Least start-goal distance as a fraction of the workspace diagonal (in `[0, 1]`).
    pub min_separation: f64,
    /// The radius of the disc robot the queries are drawn for (finite, `>= 0`; 0 for a point
    /// robot): every start and goal keeps `min_clearance` plus this from every obstacle edge
    /// and the border, and its grid cell is free in the raster of the world grown by it
    /// ([`crate::World::grown`]), so planners given the grown world can start there.
    pub robot_radius: f64,
    /// The seed of the random stream.
    pub seed: u64,
}

impl GenParams {
    /// The defaults: a 100 x 100 workspace, cell 1, one query, clearance 1.5 cells and a
    /// start-goal separation of 0.6 of the diagonal.
    pub fn new(family: Family, obstacles: usize, seed: u64) -> Self {
        GenParams {
            family,
            width: 100.0,
            height: 100.0,
            cell_size: 1.0,
            obstacles,
            queries: 1,
            min_clearance: 1.5,
            min_separation: 0.6,
            robot_radius: 0.0,
            seed,
        }
    }

    /// Checks every field's contract.
    pub fn validate(&self) -> Result<(), GenError> {
        let bad = |field: &'static str, problem: String| GenError::InvalidParams {
            family: self.family,
            field,
            problem,
        };
        World::new(self.width, self.height, self.cell_size, Vec::new()).map_err(|e| match e {
            WorldError::Workspace { field, .. } => bad(field, e.to_string()),
            WorldError::OutOfRange { ref field, .. } if field == "height" => {
                bad("height", e.to_string())
            }
            WorldError::OutOfRange { .. } => bad("width", e.to_string()),
            _ => bad("cell_size", e.to_string()),
        })?;
        if self.obstacles > MAX_OBSTACLES {
            let problem = format!("{} is more than the limit {MAX_OBSTACLES}", self.obstacles);
            return Err(bad("obstacles", problem));
        }
        if !(self.min_clearance.is_finite() && self.min_clearance >= 0.0) {
            let problem = format!("must be finite and >= 0, got {}", self.min_clearance);
            return Err(bad("min_clearance", problem));
        }
        if !(self.robot_radius.is_finite() && self.robot_radius >= 0.0) {
            let problem = format!("must be finite and >= 0, got {}", self.robot_radius);
            return Err(bad("robot_radius", problem));
        }
        if !(0.0..=1.0).contains(&self.min_separation) {
            let problem = format!("must lie in [0, 1], got {}", self.min_separation);
            return Err(bad("min_separation", problem));
        }
        Ok(())
    }

    /// The least distance of every start and goal from every obstacle edge and the border:
    /// `min_clearance` plus the robot's radius.
    pub fn query_clearance(&self) -> f64 {
        self.min_clearance + self.robot_radius
    }

    /// How far round an endpoint's grid cell obstacles must keep away for the cell to be free
    /// in the raster of the world grown for the robot ([`crate::grow::grown_reach`]; 0 for a
    /// point robot).
    pub fn cell_reach(&self) -> f64 {
        crate::grow::grown_reach(self.robot_radius, self.width, self.height)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for f in Family::ALL {
            assert_eq!(Family::from_name(f.name()), Some(f));
            assert_eq!(f.to_string(), f.name());
        }
        assert_eq!(Family::from_name("Mazes"), None);
    }

    #[test]
    fn obstacle_counts_stop_at_the_one_limit() {
        assert_eq!(MAX_OBSTACLES, 10_000);
        assert!(
            GenParams::new(Family::Rectangles, 10_000, 0)
                .validate()
                .is_ok()
        );
        let err = GenParams::new(Family::Rectangles, 10_001, 0)
            .validate()
            .unwrap_err()
            .to_string();
        assert!(err.contains("10001 is more than the limit 10000"), "{err}");
    }

    #[test]
    fn bad_params_are_named() {
        let mut p = GenParams::new(Family::Mazes, 4, 0);
        p.cell_size = 0.0;
        let err = p.validate().unwrap_err().to_string();
        assert!(
            err.starts_with("mazes: invalid parameter cell_size"),
            "{err}"
        );
        p.cell_size = 1e-4;
        assert!(p.validate().unwrap_err().to_string().contains("limit"));
        p = GenParams::new(Family::Types, 4, 0);
        p.height = f64::NAN;
        assert!(
            p.validate()
                .unwrap_err()
                .to_string()
                .contains("parameter height")
        );
        p = GenParams::new(Family::Types, 4, 0);
        p.min_separation = 1.5;
        assert!(
            p.validate()
                .unwrap_err()
                .to_string()
                .contains("min_separation")
        );
        p.min_separation = f64::NAN;
        assert!(p.validate().is_err());
    }
}
