#include "runtime/navigation.hpp"

#include <algorithm>
#include <cmath>

namespace sitewalk::runtime {

using namespace core::nav;

ExecutorConfig growingMapExecutorConfig() {
    ExecutorConfig c;
    c.planner.allow_unknown = true;
    c.planner.goal_tolerance = 0.5;
    return c;
}

std::shared_ptr<const Costmap2D> coverWaypoints(std::shared_ptr<const Costmap2D> map, const Mission& mission,
                                                double margin) {
    if (!map || map->empty() || mission.empty()) return map;
    const double res = map->resolution();
    Eigen::Vector2d lo = map->origin();
    Eigen::Vector2d hi = lo + res * Eigen::Vector2d(map->width(), map->height());
    const Eigen::Vector2d lo0 = lo, hi0 = hi;
    for (const Waypoint& w : mission.waypoints) {
        lo = lo.cwiseMin(Eigen::Vector2d(w.pose.x - margin, w.pose.y - margin));
        hi = hi.cwiseMax(Eigen::Vector2d(w.pose.x + margin, w.pose.y + margin));
    }
    if (lo == lo0 && hi == hi0) return map;
    // Whole cells, so the old cells line up with the new grid.
    const Eigen::Vector2d shift = ((lo0 - lo) / res).array().ceil().matrix() * res;
    const Eigen::Vector2d origin = lo0 - shift;
    const int dx = static_cast<int>(std::lround(shift.x() / res)), dy = static_cast<int>(std::lround(shift.y() / res));
    const int w = static_cast<int>(std::ceil((hi.x() - origin.x()) / res));
    const int h = static_cast<int>(std::ceil((hi.y() - origin.y()) / res));
    auto out = std::make_shared<Costmap2D>(w, h, res, origin, kUnknownCost);
    for (int y = 0; y < map->height(); ++y)
        std::copy_n(map->data() + map->index(0, y), map->width(), out->data() + out->index(dx, y + dy));
    return out;
}

Navigation::Navigation(NavigationConfig config)
    : config_(std::move(config)), exec_(config_.executor), local_(config_.local) {}

void Navigation::setGlobalCostmap(std::shared_ptr<const Costmap2D> global) {
    global_ = std::move(global);
    coverMission();
}

void Navigation::coverMission() { planning_map_ = coverWaypoints(global_, exec_.mission(), config_.cover_margin); }

void Navigation::onSweep(const core::PointCloud& sweep, const SweepOdometry& motion, const core::Pose3& odom_at_arrival,
                         const core::Pose3& lidar_extrinsic) {
    if (!config_.use_sweeps || !nav_from_odom_) return;
    // The correction's x, y and heading with the robot's own height, roll and pitch (IMU and
    // legs): SLAM's pitch drift would otherwise lift the far floor into the obstacle band.
    const core::Pose3& first = motion.complete() ? *motion.first : odom_at_arrival;
    const core::Pose3& last = motion.complete() ? *motion.last : odom_at_arrival;
    const core::Pose2 robot = core::toPose2(*nav_from_odom_ * last);
    const core::Pose3 start = levelledPose(core::toPose2(*nav_from_odom_ * first), first) * lidar_extrinsic;
    const core::Pose3 end = levelledPose(robot, last) * lidar_extrinsic;
    local_.update(sweep, start, end, robot, last.translation().z() - config_.base_height);
    have_local_ = true;
}

void Navigation::onPlacedSweep(const core::PointCloud& sweep, const core::Pose3& nav_from_sensor_start,
                               const core::Pose3& nav_from_sensor_end, double floor_z) {
    if (!config_.use_sweeps) return;
    local_.update(sweep, nav_from_sensor_start, nav_from_sensor_end, core::toPose2(nav_from_sensor_end), floor_z);
    have_local_ = true;
}

ExecutorOutput Navigation::tick(core::Timestamp now, const core::Pose3& odom_base) {
    std::optional<core::Pose2> pose;
    if (nav_from_odom_) pose = core::toPose2(*nav_from_odom_ * odom_base);
    return tick(now, pose);
}

ExecutorOutput Navigation::tick(core::Timestamp now, const std::optional<core::Pose2>& pose) {
    if (!planning_map_) return {};  // the first map comes with the first sweeps
    ExecutorInput in;
    in.now = now;
    in.pose = pose;
    in.global = planning_map_.get();
    in.local = have_local_ ? &local_.costmap() : nullptr;
    ExecutorOutput out = exec_.tick(in);
    for (const MissionEvent& e : out.events)
        if (e.type == MissionEvent::Type::ClearCostmaps) local_.clear();
    return out;
}

bool Navigation::start(const Mission& mission) {
    if (!exec_.start(mission)) return false;
    coverMission();
    return true;
}

bool Navigation::goTo(const core::Pose2& goal, bool use_yaw) {
    if (!exec_.goTo(goal, use_yaw)) return false;
    coverMission();
    return true;
}

void Navigation::reset() {
    if (active()) exec_.abort();
    global_.reset();
    planning_map_.reset();
    nav_from_odom_.reset();
    local_.clear();
    have_local_ = false;
}

bool Navigation::active() const {
    return exec_.state() == MissionState::Running || exec_.state() == MissionState::Paused;
}

std::vector<Eigen::Vector3d> Navigation::path() const {
    std::vector<Eigen::Vector3d> path;
    if (active())
        for (const auto& p : exec_.currentPath().points) path.emplace_back(p.x(), p.y(), 0.0);
    return path;
}

}  // namespace sitewalk::runtime
