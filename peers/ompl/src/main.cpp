// pathbench-ompl: OMPL's geometric planners behind pathbench's external-planner protocol,
// version 1 (docs/external-planners.md). Usage:
//
//     pathbench-ompl PLANNER [time=SECONDS] [range=R] [seed=N] [simplify=true|false]
//
// PLANNER is rrtconnect, rrtstar, informedrrtstar, bitstar, prmstar or lazyprmstar. One process
// serves one world: it reads JSON lines on stdin (hello, prepare, query, bye) and answers each
// on stdout. A path answer carries, beside the protocol's keys, `time_first_ns` (time to the
// first solution) and, for the optimising planners, `progress`: [seconds, best cost] at each
// improvement. OMPL's random seed is set once, before any planning, from `seed=`.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "json.hpp"
#include "plan.hpp"
#include "world.hpp"

namespace {

[[noreturn]] void usage(const std::string &why) {
    std::cerr << "pathbench-ompl: " << why
              << "\nusage: pathbench-ompl PLANNER [time=SECONDS] [range=R] [seed=N] [simplify=true|false]\n";
    std::exit(2);
}

double positive(const std::string &key, const std::string &value, bool zero_ok) {
    try {
        size_t used = 0;
        double v = std::stod(value, &used);
        if (used == value.size() && std::isfinite(v) && (v > 0 || (zero_ok && v == 0))) return v;
    } catch (...) {
    }
    usage(key + ": `" + value + "` is not a " + (zero_ok ? "non-negative" : "positive") + " number");
}

plan::Settings settings_of(int argc, char **argv) {
    if (argc < 2) usage("no planner given");
    plan::Settings s;
    s.planner = argv[1];
    if (!plan::known_planner(s.planner)) usage("unknown planner `" + s.planner + "`");
    for (int k = 2; k < argc; ++k) {
        std::string arg = argv[k];
        auto eq = arg.find('=');
        if (eq == std::string::npos) usage("expected key=value, got `" + arg + "`");
        std::string key = arg.substr(0, eq), value = arg.substr(eq + 1);
        if (key == "time") {
            s.time = positive(key, value, false);
        } else if (key == "range") {
            s.range = positive(key, value, true);
        } else if (key == "seed") {
            try {
                s.seed = static_cast<std::uint32_t>(std::stoul(value));
            } catch (...) {
                usage("seed: `" + value + "` is not a non-negative integer");
            }
        } else if (key == "simplify") {
            if (value != "true" && value != "false") usage("simplify: `" + value + "` is not true or false");
            s.simplify = value == "true";
        } else {
            usage("unknown key `" + key + "` (known keys: time, range, seed, simplify)");
        }
    }
    return s;
}

void reply(const std::string &line) {
    std::fwrite(line.data(), 1, line.size(), stdout);
    std::fputc('\n', stdout);
    std::fflush(stdout);
}

world::Point point(const json::Value &v, const char *field) {
    if (!v.is_array() || v.items.size() != 2 || !v.items[0].is_number() || !v.items[1].is_number())
        throw std::runtime_error(std::string(field) + " must be [x, y]");
    return {v.items[0].number, v.items[1].number};
}

std::string answer(const plan::Result &r) {
    std::ostringstream out;
    out << "{\"type\":" << json::quote(r.type);
    if (r.type == "failed") out << ",\"reason\":" << json::quote(r.reason);
    if (r.type == "path") {
        out << ",\"waypoints\":[";
        for (size_t k = 0; k < r.waypoints.size(); ++k)
            out << (k ? "," : "") << '[' << json::number(r.waypoints[k].x) << ',' << json::number(r.waypoints[k].y) << ']';
        out << "],\"time_first_ns\":" << r.first_ns;
        out << ",\"progress\":[";
        for (size_t k = 0; k < r.progress.size(); ++k)
            out << (k ? "," : "") << '[' << json::number(r.progress[k].first) << ',' << json::number(r.progress[k].second)
                << ']';
        out << ']';
    }
    out << ",\"query_ns\":" << r.solve_ns << ",\"counters\":{\"expansions\":" << r.vertices
        << ",\"segment_checks\":" << r.segment_checks << "}}";
    return out.str();
}

}  // namespace

int main(int argc, char **argv) {
    plan::Settings settings = settings_of(argc, argv);
    ompl::RNG::setSeed(settings.seed == 0 ? 1 : settings.seed);
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    std::unique_ptr<world::World> w;
    std::string line;
    while (std::getline(std::cin, line)) {
        if (line.empty()) continue;
        json::Value msg;
        try {
            msg = json::parse(line);
        } catch (const std::exception &e) {
            reply("{\"type\":\"failed\",\"reason\":\"bad_message\"}");
            std::cerr << "pathbench-ompl: " << e.what() << '\n';
            continue;
        }
        const std::string &type = msg["type"].text;
        if (type == "hello") {
            reply("{\"type\":\"hello\",\"protocol\":1,\"name\":" + json::quote("ompl-" + settings.planner) +
                  ",\"precision\":\"f64\"}");
        } else if (type == "prepare") {
            auto t0 = std::chrono::steady_clock::now();
            try {
                w = std::make_unique<world::World>(msg["world"]);
            } catch (const std::exception &e) {
                std::cerr << "pathbench-ompl: " << e.what() << '\n';
                reply("{\"type\":\"failed\",\"reason\":\"bad_world\"}");
                continue;
            }
            auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0).count();
            reply("{\"type\":\"prepared\",\"prepare_ns\":" + std::to_string(ns) + "}");
        } else if (type == "query") {
            if (!w) {
                reply("{\"type\":\"failed\",\"reason\":\"not_prepared\"}");
                continue;
            }
            try {
                auto start = point(msg["start"], "start"), goal = point(msg["goal"], "goal");
                reply(answer(plan::solve(*w, settings, start, goal)));
            } catch (const std::exception &e) {
                std::cerr << "pathbench-ompl: " << e.what() << '\n';
                reply("{\"type\":\"failed\",\"reason\":\"bad_query\"}");
            }
        } else if (type == "bye") {
            return 0;
        }
    }
    return 0;
}
