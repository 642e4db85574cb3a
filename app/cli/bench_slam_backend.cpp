#include "app/cli/bench_slam_backend.hpp"
#include "app/cli/bench_stats.hpp"
#include "app/cli/thread_clock.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <unistd.h>
#include <vector>

#include "core/slam/slam_system.hpp"
#include "robot/sim/route_follower.hpp"
#include "robot/sim/sim_sequence.hpp"

namespace sitewalk::cli {

using core::Pose3;
using core::Timestamp;
namespace slam = core::slam;
namespace sim = robot::sim;

namespace {


double percentile(const std::vector<double>& v, double p) { return nearestRankPercentile(v, p); }

// Resident and peak resident memory of this process (MB), from /proc.
std::pair<double, double> rssMb() {
    std::ifstream in("/proc/self/status");
    double rss = 0, hwm = 0;
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("VmRSS:", 0) == 0) rss = std::stod(line.substr(6)) / 1024.0;
        if (line.rfind("VmHWM:", 0) == 0) hwm = std::stod(line.substr(6)) / 1024.0;
    }
    return {rss, hwm};
}

// The scene's route, walked again and again (a long inspection shift).
class LoopingRoute : public sim::MotionDriver {
public:
    LoopingRoute(std::vector<sim::RouteWaypoint> route, sim::FollowerConfig cfg)
        : route_(std::move(route)), cfg_(cfg), inner_(std::make_unique<sim::RouteFollower>(route_, cfg_)) {}
    robot::VelocityCommand update(const Input& in) override {
        if (inner_->finished()) {
            inner_ = std::make_unique<sim::RouteFollower>(route_, cfg_);
            ++laps_;
        }
        return inner_->update(in);
    }
    bool finished() const override { return false; }
    double progress() const override { return laps_ + inner_->progress(); }
    int laps() const { return laps_; }

private:
    std::vector<sim::RouteWaypoint> route_;
    sim::FollowerConfig cfg_;
    std::unique_ptr<sim::RouteFollower> inner_;
    int laps_ = 0;
};

nlohmann::json sizesJson(const slam::SlamSystem& s) {
    const slam::SlamMapSizes m = s.mapSizes();
    return {{"keyframes", m.keyframes},          {"keyframe_clouds", m.keyframe_clouds},
            {"keyframe_points", m.keyframe_points}, {"point_map_voxels", m.point_map_voxels},
            {"local_map_voxels", m.local_map_voxels}, {"local_map_points", m.local_map_points},
            {"trajectory_samples", m.trajectory_samples}, {"graph_edges", m.graph_edges},
            {"descriptors", m.descriptors}};
}

nlohmann::json loopStats(const slam::SlamStats& s) {
    return {{"loops_accepted", s.loops_accepted},       {"loops_by_descriptor", s.loops_by_descriptor},
            {"loop_candidates", s.loop_candidates},     {"rejected_poor_match", s.loops_poor_match},
            {"rejected_no_overlap", s.loops_no_overlap}, {"rejected_inconsistent", s.loops_inconsistent},
            {"rejected_by_pose_graph", s.loops_rejected}, {"tracking_lost", s.tracking_lost},
            {"relocalizations", s.relocalizations}};
}

// One system's run: what it processed, and its loop-corrected trajectory against truth.
struct Run {
    std::unique_ptr<slam::SlamSystem> system;
    std::vector<Timestamp> stamps;
    std::vector<double> ms;
};

nlohmann::json accuracy(const Run& run, const sim::SimSequence& seq, bool loop_corrected) {
    nlohmann::json j;
    if (run.stamps.size() < 2) return j;
    const Pose3 map_in_world = seq.gtBasePoseAt(run.stamps.front());
    double se = 0, path = 0;
    std::size_t n = 0;
    Eigen::Vector3d last_gt = Eigen::Vector3d::Zero(), end_err = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < run.stamps.size(); ++i) {
        const auto est = loop_corrected ? run.system->poseAt(run.stamps[i]) : run.system->odometryPoseAt(run.stamps[i]);
        if (!est) continue;
        const Pose3 gt = map_in_world.inverse() * seq.gtBasePoseAt(run.stamps[i]);
        if (n) path += (gt.translation() - last_gt).norm();
        last_gt = gt.translation();
        end_err = est->translation() - gt.translation();
        se += end_err.squaredNorm();
        ++n;
    }
    j["ate_m"] = n ? std::sqrt(se / static_cast<double>(n)) : 0.0;
    j["end_drift_m"] = end_err.norm();
    j["path_m"] = path;
    if (!loop_corrected) return j;
    j["median_ms"] = percentile(run.ms, 0.5);
    j["p95_ms"] = percentile(run.ms, 0.95);
    j["max_ms"] = run.ms.empty() ? 0.0 : *std::max_element(run.ms.begin(), run.ms.end());
    j["sweeps"] = run.ms.size();
    j["loops"] = loopStats(run.system->stats());
    j["map"] = sizesJson(*run.system);
    return j;
}

std::uintmax_t folderBytes(const std::filesystem::path& dir) {
    std::uintmax_t total = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir))
        if (e.is_regular_file()) total += e.file_size();
    return total;
}

// Localization on the saved map, with a kidnap: at `cut_s` the robot is carried `jump_s`
// of route further on (the sweeps switch to a second walk that started earlier).
nlohmann::json kidnapRun(const std::string& scene, const std::filesystem::path& dir, const Pose3& map_in_world) {
    nlohmann::json j;
    slam::SlamSystem loc;
    std::string error;
    const double t0 = threadCpuMs();
    if (!loc.loadMap(dir, &error)) {
        j["error"] = error;
        return j;
    }
    j["load_ms"] = threadCpuMs() - t0;
    const double cut_s = 40, jump_s = 150, end_s = 80;
    sim::SimSequenceConfig before_cfg;
    before_cfg.sim.seed = 11;
    before_cfg.max_duration_s = end_s;
    sim::SimSequenceConfig after_cfg = before_cfg;
    after_cfg.sim.seed = 12;
    after_cfg.sim.start_time = Timestamp::fromSeconds(1.0 + cut_s - jump_s);
    after_cfg.max_duration_s = end_s - cut_s + jump_s;
    sim::SimSequence before(sim::loadSceneShared(scene), before_cfg), after(sim::loadSceneShared(scene), after_cfg);
    const Timestamp cut = Timestamp::fromSeconds(1.0 + cut_s);
    std::vector<double> err_before, err_after, reloc_ms, reloc_err;
    double lost_at = -1, recovered_at = -1;
    std::string lost_note;
    const std::uint64_t version = loc.mapVersion();
    bool kidnapped = false;
    for (;;) {
        std::optional<sim::SequenceSample> s;
        if (!kidnapped) {
            s = before.next();
            if (!s || s->sweep.cloud.stamp >= cut) kidnapped = true, s.reset();
        }
        if (kidnapped && !s) {
            s = after.next();
            while (s && s->sweep.cloud.stamp < cut) s = after.next();
        }
        if (!s) break;
        const sim::SimSequence& truth = kidnapped ? after : before;
        const double c0 = threadCpuMs();
        const slam::SlamUpdate u = loc.processSweep(s->sweep.cloud);
        const double cost = threadCpuMs() - c0;
        const double since = s->sweep.cloud.stamp.seconds() - cut.seconds();
        if (u.relocalized) reloc_ms.push_back(cost);
        // A relocalization within the sweep that noticed the loss reports Ok: it counts as noticed
        if (kidnapped && lost_at < 0 && (u.state == slam::TrackingState::Lost || u.relocalized))
            lost_at = since, lost_note = u.note;
        if (kidnapped && lost_at >= 0 && recovered_at < 0 && u.relocalized) recovered_at = since;
        if (!u.processed) continue;
        const Pose3 gt = map_in_world.inverse() * truth.gtBasePoseAt(u.stamp);
        const double e = (u.pose.translation() - gt.translation()).norm();
        if (u.relocalized) reloc_err.push_back(e);
        if (!kidnapped) err_before.push_back(e);
        if (recovered_at >= 0 && since > recovered_at + 1.0) err_after.push_back(e);
    }
    j["kidnap_after_s"] = cut_s;
    j["carried_along_route_s"] = jump_s;
    j["localization_error_before_m"] = {{"median", percentile(err_before, 0.5)}, {"p95", percentile(err_before, 0.95)}};
    j["lost_reported_after_s"] = lost_at;
    j["lost_note"] = lost_note;
    j["relocalized_after_s"] = recovered_at;
    j["relocalization_ms"] = reloc_ms;
    j["relocalization_error_m"] = reloc_err;  // pose error right after each relocalization
    j["localization_error_after_m"] = {{"median", percentile(err_after, 0.5)}, {"p95", percentile(err_after, 0.95)}};
    j["map_unchanged"] = loc.mapVersion() == version;
    j["relocalizations"] = loc.stats().relocalizations;
    return j;
}

// One run; its trajectory with and without the loop-closure corrections.
nlohmann::json loopClosureRun(const std::string& scene, double max_s, bool isotropic_loops) {
    nlohmann::json j;
    sim::SimSequenceConfig cfg;
    cfg.max_duration_s = max_s;
    sim::SimSequence seq(sim::loadSceneShared(scene), cfg);
    slam::SlamConfig c;
    c.lidar_extrinsic = seq.lidarExtrinsic();
    c.loop.geometric_information = !isotropic_loops;
    // Without loop closure = the same run's odometry without the pose graph's corrections
    Run with;
    with.system = std::make_unique<slam::SlamSystem>(c);
    std::size_t k = 0;
    while (auto s = seq.next()) {
        const double t0 = threadCpuMs();
        const slam::SlamUpdate u = with.system->processSweep(s->sweep.cloud);
        with.ms.push_back(threadCpuMs() - t0);
        if (u.processed) with.stamps.push_back(u.stamp);
        if (++k % 500 == 0)
            std::fprintf(stderr, "loop closure run: %zu sweeps, %.0f%% of the route, %d loops\n", k, 100 * s->progress,
                         with.system->stats().loops_accepted);
    }
    j["scene"] = scene;
    j["with_loop_closure"] = accuracy(with, seq, true);
    j["without_loop_closure"] = accuracy(with, seq, false);
    const double a = j["with_loop_closure"].value("end_drift_m", 0.0), b = j["without_loop_closure"].value("end_drift_m", 0.0);
    j["end_drift_ratio"] = b > 0 ? a / b : 0.0;
    if (with.stamps.empty()) return j;
    // Maps of the loop-closed run: build cost and size, then the files
    double t0 = threadCpuMs();
    const auto tree = with.system->octoMap();
    j["octomap"] = {{"build_ms", threadCpuMs() - t0}, {"leaf_nodes", tree->getNumLeafNodes()},
                    {"memory_mb", static_cast<double>(tree->memoryUsage()) / 1048576.0}};
    t0 = threadCpuMs();
    const slam::OccupancyGrid grid = with.system->occupancyGrid();
    j["occupancy_grid"] = {{"build_ms", threadCpuMs() - t0}, {"width", grid.width}, {"height", grid.height}};
    const auto dir = std::filesystem::temp_directory_path() / ("sitewalk_bench_map_" + std::to_string(::getpid()));
    std::string error;
    t0 = threadCpuMs();
    if (with.system->saveMap(dir, &error)) {
        j["saved_map"] = {{"save_ms", threadCpuMs() - t0}, {"bytes", folderBytes(dir)}};
        j["localization_with_kidnap"] = kidnapRun(scene, dir, seq.gtBasePoseAt(with.stamps.front()));
    } else {
        j["saved_map"] = {{"error", error}};
    }
    std::filesystem::remove_all(dir);
    return j;
}

nlohmann::json longRun(const std::string& scene, double minutes, double every_s) {
    nlohmann::json j;
    sim::SimSequenceConfig cfg;
    cfg.max_duration_s = minutes * 60 + 2;
    sim::SimSequence seq(sim::loadSceneShared(scene), cfg);
    auto driver = std::make_unique<LoopingRoute>(seq.scene().route, cfg.follower);
    const LoopingRoute* laps = driver.get();
    seq.setDriver(std::move(driver));
    slam::SlamConfig c;
    c.lidar_extrinsic = seq.lidarExtrinsic();
    slam::SlamSystem system(c);
    const auto wall0 = std::chrono::steady_clock::now();
    std::vector<double> ms;
    double next_report = every_s, t_first = -1;
    Pose3 map_in_world = Pose3::Identity();
    auto& samples = j["samples"] = nlohmann::json::array();
    while (auto s = seq.next()) {
        const double t0 = threadCpuMs();
        const slam::SlamUpdate u = system.processSweep(s->sweep.cloud);
        ms.push_back(threadCpuMs() - t0);
        if (u.processed && t_first < 0) t_first = u.stamp.seconds(), map_in_world = seq.gtBasePoseAt(u.stamp);
        const double sim_s = s->sweep.cloud.stamp.seconds() - 1.0;
        if (sim_s < next_report) continue;
        next_report += every_s;
        const auto [rss, peak] = rssMb();
        const Pose3 gt = map_in_world.inverse() * seq.gtBasePoseAt(u.stamp);
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
        nlohmann::json row = {{"sim_s", sim_s},          {"wall_s", wall},
                              {"rss_mb", rss},           {"peak_rss_mb", peak},
                              {"laps", laps->laps()},    {"error_m", (u.pose.translation() - gt.translation()).norm()},
                              {"state", slam::toString(u.state)}, {"loops_accepted", system.stats().loops_accepted},
                              {"map", sizesJson(system)}};
        std::fprintf(stderr, "long run: %s\n", row.dump().c_str());
        samples.push_back(std::move(row));
    }
    const auto [rss, peak] = rssMb();
    j["scene"] = scene;
    j["minutes"] = minutes;
    j["laps"] = laps->laps();
    j["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    j["median_ms"] = percentile(ms, 0.5);
    j["p95_ms"] = percentile(ms, 0.95);
    j["rss_mb"] = rss;
    j["peak_rss_mb"] = peak;
    j["loops"] = loopStats(system.stats());
    j["map"] = sizesJson(system);
    const double t0 = threadCpuMs();
    const auto tree = system.octoMap();
    j["octomap"] = {{"build_ms", threadCpuMs() - t0}, {"leaf_nodes", tree->getNumLeafNodes()},
                    {"memory_mb", static_cast<double>(tree->memoryUsage()) / 1048576.0}};
    return j;
}

}  // namespace

nlohmann::json benchSlamBackend(const QStringList& args) {
    std::string scene = "corridor";
    double max_s = 900, long_minutes = 0, every = 60;
    for (int i = 0; i + 1 < args.size(); ++i) {
        if (args[i] == "--backend-scene") scene = args[i + 1].toStdString();
        if (args[i] == "--backend-seconds") max_s = args[i + 1].toDouble();
        if (args[i] == "--long-minutes") long_minutes = args[i + 1].toDouble();
        if (args[i] == "--report-every") every = std::max(1.0, args[i + 1].toDouble());
    }
    nlohmann::json out;
    try {
        if (!args.contains("--no-loop-run")) out["loop_closure"] = loopClosureRun(scene, max_s, args.contains("--isotropic-loops"));
        if (long_minutes > 0) out["long_run"] = longRun(scene, long_minutes, every);
    } catch (const std::exception& e) {
        out["error"] = e.what();
    }
    return out;
}

}  // namespace sitewalk::cli
