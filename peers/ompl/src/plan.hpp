// One query planned with an OMPL geometric planner in R² bounded by the workspace, with the
// exact validity and motion checks of world.hpp, and the planner's best cost sampled over time.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "world.hpp"

namespace plan {

/// The planner and its keys (`time=`, `range=`, `seed=`, `simplify=`), as the command line gives
/// them.
struct Settings {
    /// OMPL planner: rrtconnect, rrtstar, informedrrtstar, bitstar, prmstar or lazyprmstar.
    std::string planner;
    /// Time budget per query, seconds (> 0).
    double time = 1.0;
    /// The planner's `range` (longest motion added at once); 0 leaves OMPL's default.
    double range = 0.0;
    /// Seed of OMPL's random numbers, set once per process before any planning.
    std::uint32_t seed = 0;
    /// Whether the returned path is OMPL's shortcut of the raw solution.
    bool simplify = false;
};

/// Whether `name` is one of the planners [`Settings::planner`] accepts.
bool known_planner(const std::string &name);

/// Whether the planner optimises path length (runs for its whole budget, reports a best cost).
bool optimising(const std::string &name);

/// What one query ends with.
struct Result {
    /// "path", "no_path" or "failed".
    std::string type;
    /// The failure's reason (`type == "failed"`).
    std::string reason;
    /// The waypoints, start to goal.
    std::vector<world::Point> waypoints;
    /// Time spent in the solve call, ns (simplification excluded).
    std::uint64_t solve_ns = 0;
    /// Time to the first exact solution, ns; 0 when none was found.
    std::uint64_t first_ns = 0;
    /// (seconds since the solve started, best cost) at each improvement of the best cost.
    std::vector<std::pair<double, double>> progress;
    /// States the planner had checked for validity (samples and the query's endpoints).
    std::uint64_t vertices = 0;
    /// Motion checks made.
    std::uint64_t segment_checks = 0;
};

/// Plans from `start` to `goal` in `w` with `s`.
Result solve(const world::World &w, const Settings &s, world::Point start, world::Point goal);

}  // namespace plan
