// The OMPL side of the driver: the state space, the exact checkers, the planners by name, and a
// thread that samples the planner progress property "best cost" while the planner runs.
#include "plan.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace plan {
namespace {

using Clock = std::chrono::steady_clock;

/// How often the best cost is sampled while a planner runs.
constexpr auto SAMPLE_EVERY = std::chrono::microseconds(500);

world::Point point_of(const ob::State *s) {
    const auto *v = s->as<ob::RealVectorStateSpace::StateType>();
    return {v->values[0], v->values[1]};
}

class Validity : public ob::StateValidityChecker {
public:
    Validity(const ob::SpaceInformationPtr &si, const world::World &w) : ob::StateValidityChecker(si), w_(w) {}
    bool isValid(const ob::State *s) const override {
        checked_.fetch_add(1, std::memory_order_relaxed);
        return w_.point_free(point_of(s));
    }
    /// States tested so far.
    std::uint64_t checked() const { return checked_.load(); }

private:
    const world::World &w_;
    mutable std::atomic<std::uint64_t> checked_{0};
};

/// The exact segment test in place of OMPL's resolution-based discrete checks.
class Motion : public ob::MotionValidator {
public:
    Motion(const ob::SpaceInformationPtr &si, const world::World &w) : ob::MotionValidator(si), w_(w) {}
    bool checkMotion(const ob::State *a, const ob::State *b) const override {
        bool ok = w_.segment_free(point_of(a), point_of(b));
        ok ? ++valid_ : ++invalid_;
        return ok;
    }
    /// Without a last valid state: OMPL's callers then treat the motion as invalid from its
    /// start (t = 0), which the planners used here accept.
    bool checkMotion(const ob::State *a, const ob::State *b, std::pair<ob::State *, double> &last) const override {
        bool ok = checkMotion(a, b);
        if (!ok) {
            if (last.first) si_->copyState(last.first, a);
            last.second = 0.0;
        }
        return ok;
    }

private:
    const world::World &w_;
};

ob::PlannerPtr make_planner(const std::string &name, const ob::SpaceInformationPtr &si) {
    if (name == "rrtconnect") return std::make_shared<og::RRTConnect>(si);
    if (name == "rrtstar") return std::make_shared<og::RRTstar>(si);
    if (name == "informedrrtstar") return std::make_shared<og::InformedRRTstar>(si);
    if (name == "bitstar") return std::make_shared<og::BITstar>(si);
    if (name == "prmstar") return std::make_shared<og::PRMstar>(si);
    if (name == "lazyprmstar") return std::make_shared<og::LazyPRMstar>(si);
    return nullptr;
}

/// The planner's "best cost" progress property, or none.
std::function<std::string()> best_cost_of(const ob::PlannerPtr &planner) {
    for (const auto &entry : planner->getPlannerProgressProperties())
        if (entry.first.rfind("best cost", 0) == 0) return entry.second;
    return nullptr;
}

double parse_cost(const std::string &text) {
    try {
        return std::stod(text);
    } catch (...) {
        return std::numeric_limits<double>::infinity();
    }
}

double length_of(const std::vector<world::Point> &p) {
    double sum = 0.0;
    for (size_t k = 1; k < p.size(); ++k) sum += std::hypot(p[k].x - p[k - 1].x, p[k].y - p[k - 1].y);
    return sum;
}

}  // namespace

bool known_planner(const std::string &name) {
    return name == "rrtconnect" || optimising(name);
}

bool optimising(const std::string &name) {
    return name == "rrtstar" || name == "informedrrtstar" || name == "bitstar" || name == "prmstar" ||
           name == "lazyprmstar";
}

Result solve(const world::World &w, const Settings &s, world::Point start, world::Point goal) {
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0, 0.0);
    bounds.setHigh(0, w.width());
    bounds.setLow(1, 0.0);
    bounds.setHigh(1, w.height());
    space->setBounds(bounds);
    og::SimpleSetup ss(space);
    auto si = ss.getSpaceInformation();
    auto validity = std::make_shared<Validity>(si, w);
    ss.setStateValidityChecker(validity);
    si->setMotionValidator(std::make_shared<Motion>(si, w));
    ss.setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
    ob::ScopedState<> from(space), to(space);
    from[0] = start.x;
    from[1] = start.y;
    to[0] = goal.x;
    to[1] = goal.y;
    ss.setStartAndGoalStates(from, to);
    auto planner = make_planner(s.planner, si);
    if (s.range > 0.0) planner->params().setParam("range", std::to_string(s.range));
    ss.setPlanner(planner);
    ss.setup();

    Result r;
    std::uint64_t checks_before = w.segment_checks();
    auto best_cost = optimising(s.planner) ? best_cost_of(planner) : nullptr;
    std::atomic<bool> running{true};
    auto t0 = Clock::now();
    auto seconds_since = [&](Clock::time_point t) { return std::chrono::duration<double>(t - t0).count(); };
    std::thread sampler;
    if (best_cost) {
        sampler = std::thread([&] {
            double best = std::numeric_limits<double>::infinity();
            while (running.load()) {
                double c = parse_cost(best_cost());
                auto now = Clock::now();
                if (std::isfinite(c) && c < best) {
                    best = c;
                    r.progress.emplace_back(seconds_since(now), c);
                }
                std::this_thread::sleep_for(SAMPLE_EVERY);
            }
        });
    }
    ob::PlannerStatus status = ss.solve(s.time);
    auto t1 = Clock::now();
    running = false;
    if (sampler.joinable()) sampler.join();
    r.solve_ns = std::uint64_t(std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count());

    r.vertices = validity->checked();
    if (status == ob::PlannerStatus::EXACT_SOLUTION && ss.haveExactSolutionPath()) {
        og::PathGeometric raw = ss.getSolutionPath();
        std::vector<world::Point> pts;
        for (std::size_t k = 0; k < raw.getStateCount(); ++k) pts.push_back(point_of(raw.getState(k)));
        double raw_length = length_of(pts);
        // The sampler may miss the last improvement; the raw solution is the final best cost.
        if (best_cost && (r.progress.empty() || raw_length < r.progress.back().second))
            r.progress.emplace_back(seconds_since(t1), raw_length);
        r.first_ns = best_cost ? std::uint64_t(r.progress.front().first * 1e9) : r.solve_ns;
        if (s.simplify) {
            og::PathSimplifier simplifier(si);
            simplifier.shortcutPath(raw);
            pts.clear();
            for (std::size_t k = 0; k < raw.getStateCount(); ++k) pts.push_back(point_of(raw.getState(k)));
        }
        r.type = "path";
        r.waypoints = std::move(pts);
    } else {
        r.type = "failed";
        r.reason = status == ob::PlannerStatus::APPROXIMATE_SOLUTION ? "approximate_only" : "not_solved";
        r.progress.clear();
    }
    r.segment_checks = w.segment_checks() - checks_before;
    return r;
}

}  // namespace plan
