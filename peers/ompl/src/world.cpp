// The exact tests declared in world.hpp. A segment is split at every parameter where it meets
// an obstacle's boundary; between two consecutive contacts it lies wholly inside or outside
// each obstacle, so its midpoint decides. A proper crossing of an edge enters the obstacle at
// once. Each contact point is then checked for a zero-width gap.
#include "world.hpp"

#include <algorithm>
#include <stdexcept>

namespace world {
namespace {

double orient(Point a, Point b, Point c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); }

int sign(double v) { return (v > 0) - (v < 0); }

/// Whether `p`, collinear with `a`-`b`, lies within its bounding box.
bool within(Point a, Point b, Point p) {
    return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
           p.y <= std::max(a.y, b.y);
}

bool on_ring(const std::vector<Point> &ring, Point p) {
    for (size_t k = 0; k < ring.size(); ++k) {
        Point a = ring[k], b = ring[(k + 1) % ring.size()];
        if (orient(a, b, p) == 0.0 && within(a, b, p)) return true;
    }
    return false;
}

/// Even-odd ray casting; the caller has ruled out `p` on the ring.
bool inside_ring(const std::vector<Point> &ring, Point p) {
    bool in = false;
    for (size_t k = 0, j = ring.size() - 1; k < ring.size(); j = k++) {
        Point a = ring[k], b = ring[j];
        if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
    }
    return in;
}

std::vector<Point> read_ring(const json::Value &ring, const char *field) {
    if (!ring.is_array() || ring.items.size() < 3) throw std::runtime_error(std::string(field) + ": a ring needs 3 points");
    std::vector<Point> out;
    for (const auto &p : ring.items) {
        if (!p.is_array() || p.items.size() != 2 || !p.items[0].is_number() || !p.items[1].is_number())
            throw std::runtime_error(std::string(field) + ": a point must be [x, y]");
        out.push_back({p.items[0].number, p.items[1].number});
    }
    return out;
}

/// A point where a segment meets an obstacle's boundary, with its parameter along the segment.
struct Contact {
    double t;
    Point at;
};

/// The contacts of `a`-`b` with the ring's edges; false for a proper crossing.
bool contacts(const std::vector<Point> &ring, Point a, Point b, std::vector<Contact> &ts) {
    double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
    auto param = [&](Point p) { return len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0; };
    for (size_t k = 0; k < ring.size(); ++k) {
        Point p = ring[k], q = ring[(k + 1) % ring.size()];
        int o1 = sign(orient(a, b, p)), o2 = sign(orient(a, b, q));
        int o3 = sign(orient(p, q, a)), o4 = sign(orient(p, q, b));
        if (o1 * o2 < 0 && o3 * o4 < 0) return false;
        if (o1 == 0 && within(a, b, p)) ts.push_back({param(p), p});
        if (o2 == 0 && within(a, b, q)) ts.push_back({param(q), q});
        if (o3 == 0 && within(p, q, a)) ts.push_back({0.0, a});
        if (o4 == 0 && within(p, q, b)) ts.push_back({1.0, b});
    }
    return true;
}

}  // namespace

World::World(const json::Value &w) {
    if (!w["width"].is_number() || !w["height"].is_number()) throw std::runtime_error("world: width and height must be numbers");
    width_ = w["width"].number;
    height_ = w["height"].number;
    for (const auto &o : w["obstacles"].items) {
        Obstacle ob;
        ob.outer = read_ring(o["vertices"], "vertices");
        for (const auto &h : o["holes"].items) ob.holes.push_back(read_ring(h, "holes"));
        ob.min_x = ob.max_x = ob.outer[0].x;
        ob.min_y = ob.max_y = ob.outer[0].y;
        for (Point p : ob.outer) {
            ob.min_x = std::min(ob.min_x, p.x);
            ob.max_x = std::max(ob.max_x, p.x);
            ob.min_y = std::min(ob.min_y, p.y);
            ob.max_y = std::max(ob.max_y, p.y);
        }
        obstacles_.push_back(std::move(ob));
    }
}

bool World::on_boundary(const Obstacle &o, Point p) const {
    if (p.x < o.min_x || p.x > o.max_x || p.y < o.min_y || p.y > o.max_y) return false;
    if (on_ring(o.outer, p)) return true;
    for (const auto &h : o.holes)
        if (on_ring(h, p)) return true;
    return false;
}

bool World::strictly_inside(const Obstacle &o, Point p) const {
    if (p.x <= o.min_x || p.x >= o.max_x || p.y <= o.min_y || p.y >= o.max_y) return false;
    if (on_boundary(o, p) || !inside_ring(o.outer, p)) return false;
    for (const auto &h : o.holes)
        if (inside_ring(h, p)) return false;
    return true;
}

bool World::pinched(Point p) const {
    int touching = (p.x == 0.0 || p.y == 0.0 || p.x == width_ || p.y == height_) ? 1 : 0;
    for (const auto &o : obstacles_) {
        if (on_boundary(o, p)) ++touching;
        if (touching >= 2) return true;
    }
    return false;
}

bool World::point_free(Point p) const {
    if (!(p.x >= 0.0 && p.x <= width_ && p.y >= 0.0 && p.y <= height_)) return false;
    for (const auto &o : obstacles_)
        if (strictly_inside(o, p)) return false;
    return !pinched(p);
}

bool World::segment_free(Point a, Point b) const {
    checks_.fetch_add(1, std::memory_order_relaxed);
    if (!point_free(a) || !point_free(b)) return false;
    std::vector<Contact> ts{{0.0, a}, {1.0, b}};
    double lo_x = std::min(a.x, b.x), hi_x = std::max(a.x, b.x);
    double lo_y = std::min(a.y, b.y), hi_y = std::max(a.y, b.y);
    std::vector<const Obstacle *> near;
    for (const auto &o : obstacles_) {
        if (hi_x < o.min_x || lo_x > o.max_x || hi_y < o.min_y || lo_y > o.max_y) continue;
        near.push_back(&o);
        if (!contacts(o.outer, a, b, ts)) return false;
        for (const auto &h : o.holes)
            if (!contacts(h, a, b, ts)) return false;
    }
    std::sort(ts.begin(), ts.end(), [](const Contact &l, const Contact &r) { return l.t < r.t; });
    for (size_t k = 0; k + 1 < ts.size(); ++k) {
        double t0 = std::clamp(ts[k].t, 0.0, 1.0), t1 = std::clamp(ts[k + 1].t, 0.0, 1.0);
        if (t1 <= t0) continue;
        double t = 0.5 * (t0 + t1);
        Point mid{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
        for (const Obstacle *o : near)
            if (strictly_inside(*o, mid)) return false;
    }
    for (const Contact &c : ts)
        if (pinched(c.at)) return false;
    return true;
}

}  // namespace world
