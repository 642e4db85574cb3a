#include "runtime/nav_motion_driver.hpp"

#include <algorithm>
#include <cmath>

#include "core/nav/footprint.hpp"
#include "core/nav/global_costmap.hpp"
#include "robot/sim/scene_occupancy.hpp"
#include "robot/sim/sim_world.hpp"
#include "runtime/cpu_clock.hpp"
#include "runtime/scene_route.hpp"

namespace sitewalk::runtime {

using namespace core::nav;

namespace {

double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    return v[v.size() / 2];
}

NavigationConfig navigationConfig(const NavDriverOptions& o) {
    NavigationConfig c;
    c.executor = o.executor;
    if (o.slam_map) c.executor.planner.allow_unknown = true;  // the map grows as it walks
    c.local = o.local;
    c.use_sweeps = o.use_sweeps;
    return c;
}

}  // namespace

NavMotionDriver::NavMotionDriver(const robot::sim::Scene& scene, ExecutorConfig config)
    : NavMotionDriver(scene, [&] {
          NavDriverOptions o;
          o.executor = config;
          o.use_sweeps = false;  // the map alone
          o.start_pose = core::toPose3(scene.start);
          return o;
      }()) {}

NavMotionDriver::NavMotionDriver(const robot::sim::Scene& scene, NavDriverOptions options)
    : options_(std::move(options)), nav_(navigationConfig(options_)) {
    floor_z_ = scene.floor_z.value_or(0.0);
    if (!options_.slam_map)
        nav_.setGlobalCostmap(std::make_shared<const Costmap2D>(
            GlobalCostmapBuilder{}.build(robot::sim::sceneOccupancy(scene, 0.05))));
    if (options_.localization == NavLocalization::Slam) {
        LocalizationConfig cfg;
        cfg.lidar_extrinsic = options_.lidar_extrinsic;
        cfg.lidar = options_.lidar;
        // The floor in the SLAM map frame (the base where mapping started).
        cfg.floor_z = (options_.start_pose.inverse() * Eigen::Vector3d(0, 0, floor_z_)).z();
        slam_ = std::make_unique<Localization>(cfg);
    }
    if (options_.watch_collisions) truth_ = costmapFromOccupancy(robot::sim::sceneOccupancy(scene, 0.025));
    const Mission route = options_.mission ? *options_.mission : sceneRoute(scene);
    reached_at_.assign(route.waypoints.size(), -1.0);
    nav_.start(route);
}

NavMotionDriver::~NavMotionDriver() = default;

bool NavMotionDriver::loadMap(const std::filesystem::path& dir, std::string* error) {
    if (!slam_) {
        if (error) *error = "the navigation does not localize with SLAM";
        return false;
    }
    return slam_->loadMap(dir, error);
}

void NavMotionDriver::onSweep(const robot::sim::LidarSweep& sweep) {
    ++stats_.sweeps;
    const core::Pose3& ext = options_.lidar_extrinsic;
    if (!slam_) {
        nav_.onPlacedSweep(sweep.cloud, sweep.gt_base_start * ext, sweep.gt_base_end * ext, floor_z_);
        return;
    }
    const SweepOdometry motion{sweep.odom_start, sweep.odom_middle, sweep.odom_end};
    const LocalizationUpdate u = slam_->onSweep(sweep.cloud, motion);
    slam_ms_.push_back(u.cpu_ms);
    if (u.slam.state == core::slam::TrackingState::Lost) ++stats_.slam_lost_sweeps;
    if (!u.tracking) {
        nav_.setCorrection(std::nullopt);
        return;
    }
    const core::Pose3 scene_from_odom = options_.start_pose * u.map_from_odom;
    nav_.setCorrection(scene_from_odom);

    // How far SLAM is from the truth (scene frame), for the report.
    const double f = sweepFraction(sweep.cloud, u.slam.stamp);
    const core::Pose3 est = options_.start_pose * u.slam.pose;
    const core::Pose3 gt = core::interpolate(sweep.gt_base_start, sweep.gt_base_end, f);
    const double err = (est.translation() - gt.translation()).head<2>().norm();
    pose_err_.push_back(err);
    stats_.pose_error_max = std::max(stats_.pose_error_max, err);
    stats_.pose_error_final = err;
    stats_.yaw_error_max =
        std::max(stats_.yaw_error_max, std::abs(core::wrapAngle(core::toPose2(est).yaw - core::toPose2(gt).yaw)));

    nav_.onSweep(sweep.cloud, motion, sweep.odom_end, ext);
    if (options_.slam_map) {
        const double t0 = threadCpuMs();
        if (auto costmap = slam_->costmapIfDue(u.slam.stamp, core::toPose2(options_.start_pose))) {
            nav_.setGlobalCostmap(std::move(costmap));
            rebuild_ms_.push_back(threadCpuMs() - t0);
            ++stats_.map_rebuilds;
        }
    }
}

robot::VelocityCommand NavMotionDriver::update(const Input& in) {
    if (truth_ && footprintCollides(*truth_, Footprint{}, in.pose)) {
        if (!stats_.first_collision) stats_.first_collision = in.pose;
        ++stats_.collision_cycles;
    }
    ExecutorOutput out;
    if (!slam_) out = nav_.tick(in.stamp, std::optional<core::Pose2>(in.pose));
    else if (in.state) out = nav_.tick(in.stamp, in.state->odom_pose);
    else out = nav_.tick(in.stamp, std::optional<core::Pose2>());
    for (const MissionEvent& e : out.events) {
        using T = MissionEvent::Type;
        if (e.type == T::WaypointReached && e.waypoint >= 0 && e.waypoint < static_cast<int>(reached_at_.size()) &&
            reached_at_[static_cast<std::size_t>(e.waypoint)] < 0)
            reached_at_[static_cast<std::size_t>(e.waypoint)] = in.stamp.seconds();
        if (e.type == T::Replanned) ++stats_.replans;
        if (e.type == T::RecoveryStarted) ++stats_.recoveries;
        if (e.type == T::LocalizationLost) ++stats_.localization_lost;
        last_event_ = e.message;
    }
    return {out.cmd.vx, out.cmd.vy, out.cmd.yaw_rate};
}

bool NavMotionDriver::finished() const {
    const MissionState s = nav_.executor().state();
    return s != MissionState::Running && s != MissionState::Paused;
}

double NavMotionDriver::progress() const {
    const std::size_t n = reached_at_.size();
    const auto reached = std::count_if(reached_at_.begin(), reached_at_.end(), [](double t) { return t >= 0; });
    return n ? std::min(1.0, double(reached) / double(n)) : 1.0;
}

std::string NavMotionDriver::status() const {
    const MissionExecutor& exec = nav_.executor();
    if (exec.state() == MissionState::Failed) return "navigation failed: " + exec.lastError();
    if (finished()) return std::string("navigation ") + toString(exec.state());
    if (!nav_.hasMap()) return "waiting for the first map";
    return "to waypoint " + std::to_string(exec.currentWaypoint() + 1) + " of " +
           std::to_string(exec.mission().waypoints.size()) + " (" + toString(exec.phase()) + ")" +
           (last_event_.empty() ? "" : ", " + last_event_);
}

robot::sim::DriveOutcome NavMotionDriver::outcome() const {
    const MissionExecutor& exec = nav_.executor();
    robot::sim::DriveOutcome o;
    o.finished = finished();
    o.succeeded = exec.state() == MissionState::Succeeded;
    if (exec.state() == MissionState::Failed) o.failure = exec.lastError();
    else if (exec.state() == MissionState::Aborted) o.failure = "aborted by the operator";
    const auto& wps = exec.mission().waypoints;
    for (std::size_t i = 0; i < reached_at_.size(); ++i) {
        robot::sim::WaypointOutcome w;
        w.index = static_cast<int>(i) + 1;
        w.name = i < wps.size() ? wps[i].name : std::string();
        w.reached = reached_at_[i] >= 0;
        w.reached_at_s = reached_at_[i];
        o.waypoints.push_back(std::move(w));
    }
    return o;
}

NavDriverStats NavMotionDriver::stats() const {
    NavDriverStats s = stats_;
    s.slam_cpu_ms_median = median(slam_ms_);
    s.map_rebuild_cpu_ms_median = median(rebuild_ms_);
    s.pose_samples = static_cast<int>(pose_err_.size());
    double se = 0;
    for (double e : pose_err_) se += e * e;
    s.pose_error_rms = pose_err_.empty() ? 0 : std::sqrt(se / double(pose_err_.size()));
    return s;
}

}  // namespace sitewalk::runtime
