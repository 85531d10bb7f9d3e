// The polygon world of a `prepare` message and its exact free-space tests: a point test and a
// segment test against the obstacle edges, with the world's touching rule (docs/design.md
// "World conventions"): a path may run along an obstacle's edge or touch its corner, but may not
// enter an obstacle's interior, leave the workspace, or pass through a point where two
// obstacles, or an obstacle and the border, touch (a zero-width gap).
#pragma once

#include <atomic>
#include <cstdint>
#include <vector>

#include "json.hpp"

namespace world {

struct Point {
    double x, y;
};

/// One obstacle: its outer ring (counter-clockwise), its holes (clockwise) and the bounding box
/// of its outer ring.
struct Obstacle {
    std::vector<Point> outer;
    std::vector<std::vector<Point>> holes;
    double min_x, min_y, max_x, max_y;
};

/// The workspace `[0, width] x [0, height]` and its obstacles.
class World {
public:
    /// Reads the scenario file's world object; throws std::runtime_error naming a bad field.
    explicit World(const json::Value &world);

    double width() const { return width_; }
    double height() const { return height_; }

    /// True when `p` is in the workspace, in no obstacle's interior, and not a point where two
    /// obstacles (or an obstacle and the border) touch.
    bool point_free(Point p) const;

    /// True when the closed segment `a`-`b` meets no obstacle's interior, stays in the workspace
    /// and passes through no zero-width gap. Exact up to the rounding of the orientation tests;
    /// no sampling along the segment.
    bool segment_free(Point a, Point b) const;

    /// How many segment tests ran (the `segment_checks` counter); thread-safe.
    std::uint64_t segment_checks() const { return checks_.load(); }

private:
    double width_, height_;
    std::vector<Obstacle> obstacles_;
    mutable std::atomic<std::uint64_t> checks_{0};

    bool strictly_inside(const Obstacle &o, Point p) const;
    bool on_boundary(const Obstacle &o, Point p) const;
    bool pinched(Point p) const;
};

}  // namespace world
