#include "app/cli/nav_motion_driver.hpp"
#include "app/cli/thread_clock.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>

#include "core/nav/footprint.hpp"
#include "core/nav/occupancy_transform.hpp"
#include "core/slam/occupancy_grid_builder.hpp"
#include "core/slam/slam_system.hpp"
#include "robot/sim/scene_occupancy.hpp"
#include "robot/sim/sim_world.hpp"

namespace sitewalk::cli {

using namespace core::nav;

namespace {


// Where in a sweep (0 first firing, 1 last) the time t falls.
double sweepFraction(const core::PointCloud& cloud, core::Timestamp t) {
    float span = 0;
    for (float o : cloud.time_offset) span = std::max(span, o);
    if (span <= 0) return 0.5;
    return std::clamp((t - cloud.stamp) / double(span), 0.0, 1.0);
}

double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    return v[v.size() / 2];
}

}  // namespace

Mission NavMotionDriver::routeMission(const robot::sim::Scene& scene) {
    Mission m;
    m.name = "scene " + scene.id + " route";
    for (const auto& w : scene.route) {
        Waypoint wp{w.pose, w.face, {}, {}};
        if (w.dwell_s > 0) wp.actions.push_back(WaypointAction::pause(w.dwell_s));
        m.waypoints.push_back(std::move(wp));
    }
    return m;
}

NavMotionDriver::NavMotionDriver(const robot::sim::Scene& scene, ExecutorConfig config)
    : NavMotionDriver(scene, [&] {
          NavDriverOptions o;
          o.executor = config;
          o.use_sweeps = false;  // the old behaviour: the map alone
          o.start_pose = core::toPose3(scene.start);
          return o;
      }()) {}

NavMotionDriver::NavMotionDriver(const robot::sim::Scene& scene, NavDriverOptions options)
    : options_(std::move(options)), local_(options_.local), exec_([&] {
          ExecutorConfig e = options_.executor;
          if (options_.slam_map) e.planner.allow_unknown = true;  // the map grows as it walks
          return e;
      }()) {
    floor_z_ = scene.floor_z.value_or(0.0);
    site_ = Eigen::AlignedBox2d(scene.extent.min() - Eigen::Vector2d::Constant(1.0),
                                scene.extent.max() + Eigen::Vector2d::Constant(1.0));
    if (!options_.slam_map) {
        global_ = global_builder_.build(robot::sim::sceneOccupancy(scene, 0.05));
    } else {
        core::slam::OccupancyGrid unknown = core::slam::OccupancyGrid::covering(site_.min(), site_.max(), 0.05);
        global_ = costmapFromOccupancy(unknown);
    }
    if (options_.localization == NavLocalization::Slam) {
        core::slam::SlamConfig cfg;
        cfg.lidar_extrinsic = options_.lidar_extrinsic;
        // The floor in the SLAM map frame (the base where mapping started).
        cfg.grid.floor_z = (options_.start_pose.inverse() * Eigen::Vector3d(0, 0, floor_z_)).z();
        cfg.grid.floor_slope = options_.slam_grid_floor_slope;
        slam_ = std::make_unique<core::slam::SlamSystem>(cfg);
    }
    if (options_.watch_collisions)
        truth_ = costmapFromOccupancy(robot::sim::sceneOccupancy(scene, 0.025));
    const Mission route = options_.mission ? *options_.mission : routeMission(scene);
    reached_at_.assign(route.waypoints.size(), -1.0);
    exec_.start(route);
}

NavMotionDriver::~NavMotionDriver() = default;

void NavMotionDriver::onSweep(const robot::sim::LidarSweep& sweep) {
    ++stats_.sweeps;
    const core::Pose3& ext = options_.lidar_extrinsic;
    if (!slam_) {
        if (!options_.use_sweeps) return;
        local_.update(sweep.cloud, sweep.gt_base_start * ext, sweep.gt_base_end * ext, core::toPose2(sweep.gt_base_end),
                      floor_z_);
        have_local_ = true;
        return;
    }
    // SLAM on the sweep, with the robot's odometry as the motion prior, its motion across the
    // sweep for deskew, and the IMU's "up" (the odometry frame is level) holding roll and pitch.
    const double t0 = threadCpuMs();
    const core::slam::SlamUpdate u =
        slam_->processSweep(sweep.cloud, sweep.odom_middle, sweep.odom_start, sweep.odom_end);
    slam_ms_.push_back(threadCpuMs() - t0);
    tracking_ = u.state != core::slam::TrackingState::Lost && u.state != core::slam::TrackingState::Initializing;
    if (u.state == core::slam::TrackingState::Initializing) tracking_ = u.processed;
    if (u.state == core::slam::TrackingState::Lost) ++stats_.slam_lost_sweeps;
    if (!tracking_) return;
    const double f = sweepFraction(sweep.cloud, u.stamp);
    map_from_base_ = u.pose;
    odom_at_slam_ = core::interpolate(sweep.odom_start, sweep.odom_end, f);

    // How far SLAM is from the truth (scene frame), for the report.
    const core::Pose3 est = options_.start_pose * map_from_base_;
    const core::Pose3 gt = core::interpolate(sweep.gt_base_start, sweep.gt_base_end, f);
    const double err = (est.translation() - gt.translation()).head<2>().norm();
    pose_err_.push_back(err);
    stats_.pose_error_max = std::max(stats_.pose_error_max, err);
    stats_.pose_error_final = err;
    stats_.yaw_error_max =
        std::max(stats_.yaw_error_max, std::abs(core::wrapAngle(core::toPose2(est).yaw - core::toPose2(gt).yaw)));

    // The local costmap from the same sweep, placed by SLAM (odometry spreads it over the sweep).
    if (options_.use_sweeps) {
        const core::Pose3 scene_from_odom = est * odom_at_slam_.inverse();
        const core::Pose2 first = core::toPose2(scene_from_odom * sweep.odom_start);
        const core::Pose2 last = core::toPose2(scene_from_odom * sweep.odom_end);
        local_.update(sweep.cloud, levelledPose(first, sweep.odom_start) * ext, levelledPose(last, sweep.odom_end) * ext, last,
                      floor_z_);
        have_local_ = true;
    }
    if (options_.slam_map && (u.keyframe_added || u.loop_closed)) rebuildGlobalFromSlam(u.stamp.seconds());
}

void NavMotionDriver::rebuildGlobalFromSlam(double now_s) {
    if (now_s - last_rebuild_s_ < options_.map_rebuild_period) return;
    last_rebuild_s_ = now_s;
    const double t0 = threadCpuMs();
    const core::slam::OccupancyGrid grid = slam_->occupancyGrid();  // SLAM map frame
    if (grid.empty()) return;
    global_ = global_builder_.build(transformGrid(grid, core::toPose2(options_.start_pose), site_, 0.05));
    rebuild_ms_.push_back(threadCpuMs() - t0);
    ++stats_.map_rebuilds;
}

std::optional<core::Pose2> NavMotionDriver::slamPoseNow(const core::Pose3& odom_now) const {
    if (!tracking_) return std::nullopt;
    // The last SLAM pose carried forward by the odometry since that sweep.
    return core::toPose2(options_.start_pose * map_from_base_ * odom_at_slam_.inverse() * odom_now);
}

robot::VelocityCommand NavMotionDriver::update(const Input& in) {
    if (truth_ && footprintCollides(*truth_, Footprint{}, in.pose)) {
        if (!stats_.first_collision) stats_.first_collision = in.pose;
        ++stats_.collision_cycles;
    }
    ExecutorInput input;
    input.now = in.stamp;
    if (slam_) input.pose = in.state ? slamPoseNow(in.state->odom_pose) : std::nullopt;
    else input.pose = in.pose;
    input.global = global_.empty() ? nullptr : &global_;
    input.local = have_local_ ? &local_.costmap() : nullptr;
    const ExecutorOutput out = exec_.tick(input);
    for (const MissionEvent& e : out.events) {
        using T = MissionEvent::Type;
        if (e.type == T::WaypointReached && e.waypoint >= 0 && e.waypoint < static_cast<int>(reached_at_.size()) &&
            reached_at_[static_cast<std::size_t>(e.waypoint)] < 0)
            reached_at_[static_cast<std::size_t>(e.waypoint)] = in.stamp.seconds();
        if (e.type == T::Replanned) ++stats_.replans;
        if (e.type == T::RecoveryStarted) ++stats_.recoveries;
        if (e.type == T::LocalizationLost) ++stats_.localization_lost;
        if (e.type == T::ClearCostmaps) local_.clear();
        last_event_ = e.message;
    }
    return {out.cmd.vx, out.cmd.vy, out.cmd.yaw_rate};
}

bool NavMotionDriver::finished() const {
    return exec_.state() != MissionState::Running && exec_.state() != MissionState::Paused;
}

double NavMotionDriver::progress() const {
    const std::size_t n = reached_at_.size();
    const auto reached = std::count_if(reached_at_.begin(), reached_at_.end(), [](double t) { return t >= 0; });
    return n ? std::min(1.0, double(reached) / double(n)) : 1.0;
}

std::string NavMotionDriver::status() const {
    if (exec_.state() == MissionState::Failed) return "navigation failed: " + exec_.lastError();
    if (finished()) return std::string("navigation ") + toString(exec_.state());
    return "to waypoint " + std::to_string(exec_.currentWaypoint() + 1) + " of " +
           std::to_string(exec_.mission().waypoints.size()) + " (" + toString(exec_.phase()) + ")" +
           (last_event_.empty() ? "" : ", " + last_event_);
}

robot::sim::DriveOutcome NavMotionDriver::outcome() const {
    robot::sim::DriveOutcome o;
    o.finished = finished();
    o.succeeded = exec_.state() == MissionState::Succeeded;
    if (exec_.state() == MissionState::Failed) o.failure = exec_.lastError();
    else if (exec_.state() == MissionState::Aborted) o.failure = "aborted by the operator";
    const auto& wps = exec_.mission().waypoints;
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

}  // namespace sitewalk::cli
