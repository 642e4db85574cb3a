// sitewalk-bench plan [--json] [--runs N] [--obstacles F]: global planning time on
// 1000x1000 and 2000x2000 grids at 5 cm with random obstacles, corner to corner, for
// Dijkstra and A*. Each run plans on a fresh map (seed = run number), so figures repeat.
// Every plan is timed twice: wall clock and the thread's CPU time (CLOCK_THREAD_CPUTIME_ID).
// The goal is checked on the CPU time: on a shared machine the wall clock also counts the
// time other processes held the core.
#include <QCommandLineParser>
#include <QCoreApplication>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <nlohmann/json.hpp>
#include <random>

#include "app/common/load_average.hpp"
#include "runtime/cpu_clock.hpp"
#include "bench/bench.hpp"
#include "bench/bench_text.hpp"
#include "core/nav/grid_planner.hpp"
#include "core/nav/path_smoother.hpp"

namespace sitewalk::bench {

namespace {

using namespace core::nav;
using app::loadAverage;

double threadCpuSeconds() { return runtime::threadCpuMs() * 1e-3; }

double percentile(std::vector<double> v, double q) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    const double pos = q * double(v.size() - 1);
    const std::size_t lo = static_cast<std::size_t>(pos);
    const std::size_t hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (v[hi] - v[lo]) * (pos - double(lo));
}

Costmap2D randomGrid(int n, double fraction, std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::bernoulli_distribution obstacle(fraction);
    Costmap2D m(n, n, 0.05, {0, 0});
    for (auto& c : m.cells()) c = obstacle(rng) ? kLethalCost : kFreeCost;
    // Keep the two corners' 3x3 blocks open so no map walls its start or goal off.
    for (int dy = 0; dy < 3; ++dy)
        for (int dx = 0; dx < 3; ++dx) {
            m.set(dx, dy, kFreeCost);
            m.set(n - 1 - dx, n - 1 - dy, kFreeCost);
        }
    return m;
}

}  // namespace

int benchPlan(const QStringList& args) {
    QCommandLineParser p;
    p.setApplicationDescription(tr("Global planner time, corner to corner, on random grids at 5 cm."));
    p.addHelpOption();
    p.addOption({"json", tr("Print JSON.")});
    p.addOption({"runs", tr("Maps planned per size and algorithm (default 15)."), "N", "15"});
    p.addOption({"obstacles", tr("Fraction of cells that are obstacles (default 0.15)."), "F", "0.15"});
    if (const auto rc = readOptions(p, "plan", args)) return *rc;
    const int runs = std::max(1, p.value("runs").toInt());
    const double fraction = std::clamp(p.value("obstacles").toDouble(), 0.0, 0.5);

    nlohmann::json results = nlohmann::json::array();
    for (const int n : {1000, 2000}) {
        const int size_runs = n > 1000 ? std::max(1, runs / 2) : runs;
        std::vector<Costmap2D> maps;
        for (int i = 0; i < size_runs; ++i) maps.push_back(randomGrid(n, fraction, static_cast<std::uint32_t>(i + 1)));
        for (const auto algorithm : {PlannerAlgorithm::Dijkstra, PlannerAlgorithm::AStar}) {
            PlannerConfig cfg;
            cfg.algorithm = algorithm;
            GridPlanner planner(cfg);
            planner.planCells(maps[0], {0, 0}, {n - 1, n - 1});  // warm-up: buffers sized once
            std::vector<double> wall_ms, cpu_ms, smooth_ms, expanded, length_m;
            int found = 0;
            for (const Costmap2D& m : maps) {
                const auto t0 = std::chrono::steady_clock::now();
                const double c0 = threadCpuSeconds();
                const PlanResult r = planner.planCells(m, {0, 0}, {n - 1, n - 1});
                const double c1 = threadCpuSeconds();
                const auto t1 = std::chrono::steady_clock::now();
                wall_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
                cpu_ms.push_back((c1 - c0) * 1e3);
                expanded.push_back(double(r.expanded));
                if (!r.ok) continue;
                ++found;
                const auto s0 = std::chrono::steady_clock::now();
                const Path smooth = smoothPath(m, r.cells);
                smooth_ms.push_back(
                    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - s0).count());
                length_m.push_back(smooth.length());
            }
            results.push_back({{"grid", std::to_string(n) + "x" + std::to_string(n)},
                               {"resolution_m", 0.05},
                               {"obstacle_fraction", fraction},
                               {"algorithm", toString(algorithm)},
                               {"runs", size_runs},
                               {"paths_found", found},
                               {"median_ms", percentile(wall_ms, 0.5)},
                               {"p95_ms", percentile(wall_ms, 0.95)},
                               {"cpu_median_ms", percentile(cpu_ms, 0.5)},
                               {"cpu_p95_ms", percentile(cpu_ms, 0.95)},
                               {"goal_met", n != 1000 ? nlohmann::json(nullptr)
                                                      : nlohmann::json(percentile(cpu_ms, 0.5) <= 30.0)},
                               {"smoothing_median_ms", percentile(smooth_ms, 0.5)},
                               {"expanded_median", percentile(expanded, 0.5)},
                               {"path_length_median_m", percentile(length_m, 0.5)}});
        }
    }
    const double goal_ms = 30.0;
    nlohmann::json out{{"benchmark", "plan"},
                       {"goal", "median <= 30 ms on 1000x1000"},
                       {"goal_checked_on", "cpu_median_ms (thread CPU time per plan)"},
                       {"load_average", loadAverage()},
                       {"results", results}};
    if (p.isSet("json")) {
        std::printf("%s\n", out.dump(2).c_str());
    } else {
        std::printf("Global planner, corner to corner, %.0f %% random obstacles, 5 cm cells (load average %.1f)\n",
                    fraction * 100, loadAverage());
        std::printf("  %-10s %-9s %5s %10s %10s %10s %10s %10s %10s %9s\n", "grid", "algorithm", "runs", "wall med",
                    "wall p95", "cpu med", "cpu p95", "expanded", "smooth ms", "path m");
        for (const auto& r : results)
            std::printf("  %-10s %-9s %5d %10.1f %10.1f %10.1f %10.1f %10.0f %10.2f %9.1f%s\n",
                        r["grid"].get<std::string>().c_str(), r["algorithm"].get<std::string>().c_str(),
                        r["runs"].get<int>(), r["median_ms"].get<double>(), r["p95_ms"].get<double>(),
                        r["cpu_median_ms"].get<double>(), r["cpu_p95_ms"].get<double>(),
                        r["expanded_median"].get<double>(), r["smoothing_median_ms"].get<double>(),
                        r["path_length_median_m"].get<double>(),
                        r["grid"] == "1000x1000" && r["cpu_median_ms"].get<double>() > goal_ms ? "  (over the 30 ms goal)"
                                                                                               : "");
        std::printf("  %s\n", qPrintable(tr("Times in ms per plan. The 30 ms goal is checked on the CPU median (thread "
                                           "CPU time); the wall clock also counts other processes on a shared machine.")));
    }
    return 0;
}

}  // namespace sitewalk::bench
