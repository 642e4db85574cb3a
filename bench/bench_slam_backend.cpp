#include "bench/bench_slam_backend.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <unistd.h>
#include <vector>

#include "runtime/cpu_clock.hpp"
#include "bench/bench_stats.hpp"
#include "core/slam/slam_system.hpp"
#include "core/slam/trajectory_error.hpp"
#include "robot/sim/route_follower.hpp"
#include "robot/sim/sim_sequence.hpp"

namespace sitewalk::bench {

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
    std::vector<Pose3> est, gt;
    for (const Timestamp& t : run.stamps) {
        const auto pose = loop_corrected ? run.system->poseAt(t) : run.system->odometryPoseAt(t);
        if (!pose) continue;
        est.push_back(*pose);
        gt.push_back(map_in_world.inverse() * seq.gtBasePoseAt(t));
    }
    const slam::TrajectoryError e = slam::trajectoryError(est, gt);
    j["ate_m"] = e.ate_m;
    j["ate_aligned_m"] = e.ate_aligned_m;
    j["end_drift_m"] = e.end_drift_m;
    j["path_m"] = e.path_m;
    if (!loop_corrected) return j;
    j["median_ms"] = percentile(run.ms, 0.5);
    j["p95_ms"] = percentile(run.ms, 0.95);
    j["max_ms"] = run.ms.empty() ? 0.0 : *std::max_element(run.ms.begin(), run.ms.end());
    j["sweeps"] = run.ms.size();
    j["loops"] = loopStats(run.system->stats());
    j["map"] = sizesJson(*run.system);
    return j;
}

// The pose graph against the simulator's truth: each edge's measurement vs the true relative
// pose of its two keyframes' sensors, and the keyframes' final poses vs truth (map frame).
nlohmann::json graphCheck(const slam::SlamSystem& system, const sim::SimSequence& seq, const Pose3& map_in_world,
                          bool print) {
    nlohmann::json j;
    const slam::PoseGraph& g = system.poseGraph();
    const std::vector<Timestamp> stamps = system.keyframeStamps();
    if (stamps.size() != g.size() || stamps.empty()) return j;
    const Pose3 E = seq.lidarExtrinsic();
    std::vector<Pose3> truth;
    for (const Timestamp t : stamps) truth.push_back(map_in_world.inverse() * seq.gtBasePoseAt(t) * E);
    Eigen::Matrix<double, 6, 1> odom_sq = Eigen::Matrix<double, 6, 1>::Zero();
    int odom_n = 0, loops_right = 0, loops_wrong = 0, active_wrong = 0, off_right = 0;
    auto& loops = j["loops"] = nlohmann::json::array();
    for (const auto& e : g.edges()) {
        const Pose3 gt = truth[static_cast<std::size_t>(e.from)].inverse() * truth[static_cast<std::size_t>(e.to)];
        const core::Vector6d err = core::log(gt.inverse() * e.measurement);
        if (!e.loop) {
            odom_sq += err.cwiseAbs2();
            ++odom_n;
            continue;
        }
        const double et = err.head<3>().norm(), er = err.tail<3>().norm();
        const bool wrong = et > 0.15 || er > 0.03;
        (wrong ? loops_wrong : loops_right)++;
        if (wrong && e.active) ++active_wrong;
        if (!wrong && !e.active) ++off_right;
        const double chi2 = g.chi2(e);
        // truth's correction: how far the graph's estimate before the loop was from the loop
        nlohmann::json row = {{"from", e.from}, {"to", e.to}, {"active", e.active},
                              {"err_t_m", et}, {"err_r_deg", er * 180 / M_PI},
                              {"err_xyz_m", {err(0), err(1), err(2)}},
                              {"err_rot_deg", {err(3) * 180 / M_PI, err(4) * 180 / M_PI, err(5) * 180 / M_PI}},
                              {"info_sqrt_t", {std::sqrt(e.information(0, 0)), std::sqrt(e.information(1, 1)), std::sqrt(e.information(2, 2))}},
                              {"chi2_final", chi2}};
        if (print) std::fprintf(stderr, "loop edge: %s\n", row.dump().c_str());
        loops.push_back(std::move(row));
    }
    if (odom_n) {
        const Eigen::Matrix<double, 6, 1> rms = (odom_sq / odom_n).cwiseSqrt();
        j["odometry_edge_rms"] = {{"t_m", {rms(0), rms(1), rms(2)}}, {"r_rad", {rms(3), rms(4), rms(5)}}, {"edges", odom_n}};
    }
    double se = 0;
    for (std::size_t i = 0; i < truth.size(); ++i) se += (g.pose(static_cast<int>(i)).translation() - truth[i].translation()).squaredNorm();
    j["keyframe_ate_m"] = std::sqrt(se / static_cast<double>(truth.size()));
    if (const char* path = std::getenv("SITEWALK_BENCH_KEYFRAMES")) {
        // Per keyframe: truth, odometry-only and graph positions (map frame), for plots
        std::ofstream out(path);
        out << "id,stamp,gt_x,gt_y,gt_z,gt_yaw,odom_x,odom_y,odom_z,odom_yaw,graph_x,graph_y,graph_z,graph_yaw\n";
        auto yaw = [](const Pose3& p) { return std::atan2(p.rotation()(1, 0), p.rotation()(0, 0)); };
        for (std::size_t i = 0; i < truth.size(); ++i) {
            const auto odom = system.odometryPoseAt(stamps[i]);
            const Pose3 o = odom ? *odom * E : Pose3::Identity();
            const Pose3& gp = g.pose(static_cast<int>(i));
            out << i << ',' << stamps[i].seconds();
            for (const Pose3* p : {static_cast<const Pose3*>(&truth[i]), &o, &gp})
                out << ',' << p->translation().x() << ',' << p->translation().y() << ',' << p->translation().z() << ',' << yaw(*p);
            out << '\n';
        }
    }
    j["loops_right"] = loops_right;
    j["loops_wrong"] = loops_wrong;
    j["wrong_left_active"] = active_wrong;
    j["right_switched_off"] = off_right;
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
// The saved map's own error at a true position (map frame): that of the mapping run's keyframe
// whose true position is nearest. Localization on a drifted map is right when it is off by this.
struct MapError {
    std::vector<Eigen::Vector3d> truth, error;
    Eigen::Vector3d at(const Eigen::Vector3d& p) const {
        std::size_t best = 0;
        for (std::size_t i = 1; i < truth.size(); ++i)
            if ((truth[i] - p).squaredNorm() < (truth[best] - p).squaredNorm()) best = i;
        return truth.empty() ? Eigen::Vector3d::Zero() : error[best];
    }
};

MapError mapError(const slam::SlamSystem& system, const sim::SimSequence& seq, const Pose3& map_in_world) {
    MapError m;
    const std::vector<Timestamp> stamps = system.keyframeStamps();
    const std::vector<Pose3> poses = system.keyframePoses();
    for (std::size_t i = 0; i < stamps.size() && i < poses.size(); ++i) {
        m.truth.push_back((map_in_world.inverse() * seq.gtBasePoseAt(stamps[i])).translation());
        m.error.push_back(poses[i].translation() - m.truth.back());
    }
    return m;
}

nlohmann::json kidnapRun(const std::string& scene, const std::filesystem::path& dir, const Pose3& map_in_world,
                         const MapError& map_error) {
    nlohmann::json j;
    slam::SlamSystem loc;
    std::string error;
    const double t0 = runtime::threadCpuMs();
    if (!loc.loadMap(dir, &error)) {
        j["error"] = error;
        return j;
    }
    j["load_ms"] = runtime::threadCpuMs() - t0;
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
    std::vector<double> err_before, err_after, reloc_ms, reloc_err, reloc_err_map, err_after_map;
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
        const double c0 = runtime::threadCpuMs();
        const slam::SlamUpdate u = loc.processSweep(s->sweep.cloud);
        const double cost = runtime::threadCpuMs() - c0;
        const double since = s->sweep.cloud.stamp.seconds() - cut.seconds();
        if (u.relocalized) reloc_ms.push_back(cost);
        // A relocalization within the sweep that noticed the loss reports Ok: it counts as noticed
        if (kidnapped && lost_at < 0 && (u.state == slam::TrackingState::Lost || u.relocalized))
            lost_at = since, lost_note = u.note;
        if (kidnapped && lost_at >= 0 && recovered_at < 0 && u.relocalized) recovered_at = since;
        if (!u.processed) continue;
        const Pose3 gt = map_in_world.inverse() * truth.gtBasePoseAt(u.stamp);
        const double e = (u.pose.translation() - gt.translation()).norm();
        // Against where the saved map has this place (its own drift taken out)
        const double em = (u.pose.translation() - gt.translation() - map_error.at(gt.translation())).norm();
        if (u.relocalized) reloc_err.push_back(e), reloc_err_map.push_back(em);
        if (!kidnapped) err_before.push_back(e);
        if (recovered_at >= 0 && since > recovered_at + 1.0) err_after.push_back(e), err_after_map.push_back(em);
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
    j["relocalization_error_vs_map_m"] = reloc_err_map;
    j["localization_error_after_vs_map_m"] = {{"median", percentile(err_after_map, 0.5)},
                                              {"p95", percentile(err_after_map, 0.95)}};
    j["map_unchanged"] = loc.mapVersion() == version;
    j["relocalizations"] = loc.stats().relocalizations;
    return j;
}

// One pass over the sequence through a SlamSystem with `c` (the LiDAR extrinsic set here),
// timing each sweep and printing progress every `every` sweeps.
Run runRoute(sim::SimSequence& seq, slam::SlamConfig c, const char* label, std::size_t every) {
    c.lidar_extrinsic = seq.lidarExtrinsic();
    Run run;
    run.system = std::make_unique<slam::SlamSystem>(c);
    std::size_t k = 0;
    while (auto s = seq.next()) {
        const double t0 = runtime::threadCpuMs();
        const slam::SlamUpdate u = run.system->processSweep(s->sweep.cloud);
        run.ms.push_back(runtime::threadCpuMs() - t0);
        if (u.processed) run.stamps.push_back(u.stamp);
        if (++k % every == 0)
            std::fprintf(stderr, "%s: %zu sweeps, %.0f%% of the route, %d loops\n", label, k, 100 * s->progress,
                         run.system->stats().loops_accepted);
    }
    return run;
}

// The run's trajectory with and without the loop-closure corrections, and their end drifts' ratio
void loopEffect(const Run& run, const sim::SimSequence& seq, nlohmann::json& j) {
    j["with_loop_closure"] = accuracy(run, seq, true);
    j["without_loop_closure"] = accuracy(run, seq, false);
    const double a = j["with_loop_closure"].value("end_drift_m", 0.0), b = j["without_loop_closure"].value("end_drift_m", 0.0);
    j["end_drift_ratio"] = b > 0 ? a / b : 0.0;
}

// One run; its trajectory with and without the loop-closure corrections.
nlohmann::json loopClosureRun(const std::string& scene, double max_s, bool isotropic_loops, bool print_loops) {
    nlohmann::json j;
    sim::SimSequenceConfig cfg;
    cfg.max_duration_s = max_s;
    sim::SimSequence seq(sim::loadSceneShared(scene), cfg);
    slam::SlamConfig c;
    c.loop.geometric_information = !isotropic_loops;
    // Without loop closure = the same run's odometry without the pose graph's corrections
    const Run with = runRoute(seq, c, "loop closure run", 500);
    j["scene"] = scene;
    loopEffect(with, seq, j);
    if (with.stamps.empty()) return j;
    j["graph_check"] = graphCheck(*with.system, seq, seq.gtBasePoseAt(with.stamps.front()), print_loops);
    // Maps of the loop-closed run: build cost and size, then the files
    double t0 = runtime::threadCpuMs();
    const auto tree = with.system->octoMap();
    j["octomap"] = {{"build_ms", runtime::threadCpuMs() - t0}, {"leaf_nodes", tree->getNumLeafNodes()},
                    {"memory_mb", static_cast<double>(tree->memoryUsage()) / 1048576.0}};
    t0 = runtime::threadCpuMs();
    const slam::OccupancyGrid grid = with.system->occupancyGrid();
    j["occupancy_grid"] = {{"build_ms", runtime::threadCpuMs() - t0}, {"width", grid.width}, {"height", grid.height}};
    const auto dir = std::filesystem::temp_directory_path() / ("sitewalk_bench_map_" + std::to_string(::getpid()));
    std::string error;
    t0 = runtime::threadCpuMs();
    if (with.system->saveMap(dir, &error)) {
        j["saved_map"] = {{"save_ms", runtime::threadCpuMs() - t0}, {"bytes", folderBytes(dir)}};
        j["localization_with_kidnap"] = kidnapRun(scene, dir, seq.gtBasePoseAt(with.stamps.front()),
                                                        mapError(*with.system, seq, seq.gtBasePoseAt(with.stamps.front())));
    } else {
        j["saved_map"] = {{"error", error}};
    }
    std::filesystem::remove_all(dir);
    return j;
}

// The same route with a front end that drifts: our odometry no longer drifts on the simulator
// (end drift a few mm over the corridor's 89 m), so the run above cannot show what the loops
// correct. This one uses the front end as it was before the floor share, the plane spread test
// and the solved in-sweep twist (constant-velocity deskew, every thin voxel a plane): its tilt
// drifts by degrees, and the loops must take that out.
nlohmann::json driftingFrontEndRun(const std::string& scene, double max_s) {
    nlohmann::json j;
    sim::SimSequenceConfig cfg;
    cfg.max_duration_s = max_s;
    sim::SimSequence seq(sim::loadSceneShared(scene), cfg);
    slam::SlamConfig c;
    c.odometry.sweep_icp.solve_twist = false;
    c.odometry.sweep_icp.floor_share = 0;
    c.odometry.min_plane_spread = 0;
    j["front_end"] = "constant-velocity deskew, no floor share, no plane spread test";
    loopEffect(runRoute(seq, c, "drifting front end", 1000), seq, j);
    return j;
}

nlohmann::json longRun(const std::string& scene, double minutes, double every_s, int columns) {
    nlohmann::json j;
    sim::SimSequenceConfig cfg;
    cfg.max_duration_s = minutes * 60 + 2;
    // Fewer LiDAR columns make the simulator's raycasting (most of the wall time) cheaper
    if (columns > 0) cfg.sim.lidar_config.columns = columns;
    sim::SimSequence seq(sim::loadSceneShared(scene), cfg);
    auto driver = std::make_unique<LoopingRoute>(seq.scene().route, cfg.follower);
    const LoopingRoute* laps = driver.get();
    seq.setDriver(std::move(driver));
    slam::SlamConfig c;
    c.lidar_extrinsic = seq.lidarExtrinsic();
    slam::SlamSystem system(c);
    const auto wall0 = std::chrono::steady_clock::now();
    std::vector<double> ms;
    double next_report = every_s, t_first = -1, slam_ms = 0;
    Pose3 map_in_world = Pose3::Identity();
    auto& samples = j["samples"] = nlohmann::json::array();
    while (auto s = seq.next()) {
        const double t0 = runtime::threadCpuMs();
        const slam::SlamUpdate u = system.processSweep(s->sweep.cloud);
        ms.push_back(runtime::threadCpuMs() - t0);
        slam_ms += ms.back();
        if (u.processed && t_first < 0) t_first = u.stamp.seconds(), map_in_world = seq.gtBasePoseAt(u.stamp);
        const double sim_s = s->sweep.cloud.stamp.seconds() - 1.0;
        if (sim_s < next_report) continue;
        next_report += every_s;
        const auto [rss, peak] = rssMb();
        const Pose3 gt = map_in_world.inverse() * seq.gtBasePoseAt(u.stamp);
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
        const auto odom = system.odometryPoseAt(u.stamp);
        nlohmann::json row = {{"sim_s", sim_s},          {"wall_s", wall},
                              {"slam_cpu_s", slam_ms / 1000.0},
                              {"odometry_error_m", odom ? (odom->translation() - gt.translation()).norm() : -1.0},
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
    j["lidar_columns"] = cfg.sim.lidar_config.columns;
    j["slam_cpu_s"] = slam_ms / 1000.0;
    j["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    j["median_ms"] = percentile(ms, 0.5);
    j["p95_ms"] = percentile(ms, 0.95);
    j["rss_mb"] = rss;
    j["peak_rss_mb"] = peak;
    j["loops"] = loopStats(system.stats());
    j["map"] = sizesJson(system);
    const double t0 = runtime::threadCpuMs();
    const auto tree = system.octoMap();
    j["octomap"] = {{"build_ms", runtime::threadCpuMs() - t0}, {"leaf_nodes", tree->getNumLeafNodes()},
                    {"memory_mb", static_cast<double>(tree->memoryUsage()) / 1048576.0}};
    return j;
}

}  // namespace

nlohmann::json benchSlamBackend(const QStringList& args) {
    std::string scene = "corridor";
    double max_s = 900, long_minutes = 0, every = 60;
    int long_columns = 0;
    for (int i = 0; i + 1 < args.size(); ++i) {
        if (args[i] == "--backend-scene") scene = args[i + 1].toStdString();
        if (args[i] == "--backend-seconds") max_s = args[i + 1].toDouble();
        if (args[i] == "--long-minutes") long_minutes = args[i + 1].toDouble();
        if (args[i] == "--long-columns") long_columns = args[i + 1].toInt();
        if (args[i] == "--report-every") every = std::max(1.0, args[i + 1].toDouble());
    }
    nlohmann::json out;
    try {
        if (!args.contains("--no-loop-run")) out["loop_closure"] = loopClosureRun(scene, max_s, args.contains("--isotropic-loops"), args.contains("--print-loops"));
        if (!args.contains("--no-loop-run") && !args.contains("--no-drifting-run"))
            out["drifting_front_end"] = driftingFrontEndRun(scene, max_s);
        if (long_minutes > 0) out["long_run"] = longRun(scene, long_minutes, every, long_columns);
    } catch (const std::exception& e) {
        out["error"] = e.what();
    }
    return out;
}

}  // namespace sitewalk::bench
