#include "core/nav/local_costmap.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace sitewalk::core::nav {

LocalCostmap::LocalCostmap(LocalCostmapConfig config) : config_(config), inflator_(config.inflation) {
    const int n = static_cast<int>(std::lround(config_.size / config_.resolution));
    map_ = Costmap2D(n, n, config_.resolution, Eigen::Vector2d(-0.5 * config_.size, -0.5 * config_.size));
}

template <class PoseOf>
void LocalCostmap::rebuild(const PointCloud& sweep, PoseOf&& pose_of, const Pose2& robot, double floor_z) {
    // Keep the window aligned to whole cells so costs don't shimmer as the robot moves.
    const double res = config_.resolution, half = 0.5 * map_.width() * res;
    const Eigen::Vector2d origin(std::floor((robot.x - half) / res) * res, std::floor((robot.y - half) / res) * res);
    map_ = Costmap2D(map_.width(), map_.height(), res, origin, kFreeCost);
    obstacle_cells_ = 0;

    const float zmin = static_cast<float>(floor_z + config_.min_height);
    const float zmax = static_cast<float>(floor_z + config_.max_height);
    const float r2 = static_cast<float>(config_.max_range * config_.max_range);
    const double c = std::cos(robot.yaw), s = std::sin(robot.yaw);
    const double hl = 0.5 * config_.footprint.length + config_.self_padding;
    const double hw = 0.5 * config_.footprint.width + config_.self_padding;
    for (std::size_t i = 0; i < sweep.points.size(); ++i) {
        const Eigen::Vector3f& ps = sweep.points[i];
        if (!ps.allFinite() || ps.squaredNorm() > r2) continue;
        const auto& [R, t] = pose_of(i);
        const Eigen::Vector3f p = R * ps + t;
        if (p.z() < zmin || p.z() > zmax) continue;
        const double dx = p.x() - robot.x, dy = p.y() - robot.y;
        if (std::abs(c * dx + s * dy) <= hl && std::abs(-s * dx + c * dy) <= hw) continue;  // our own body
        const CellIndex cell = map_.worldToCellUnchecked(p.x(), p.y());
        if (!map_.contains(cell.x, cell.y)) continue;
        std::uint8_t& v = map_.cells()[map_.index(cell.x, cell.y)];
        if (v != kLethalCost) {
            v = kLethalCost;
            ++obstacle_cells_;
        }
    }
    inflator_.inflate(map_);
}

namespace {

struct RigidF {
    Eigen::Matrix3f R;
    Eigen::Vector3f t;
};

RigidF toFloat(const Pose3& T) { return {T.linear().cast<float>(), T.translation().cast<float>()}; }

}  // namespace

void LocalCostmap::update(const PointCloud& sweep, const Pose3& map_from_sensor, const Pose2& robot,
                          double floor_z) {
    const RigidF T = toFloat(map_from_sensor);
    rebuild(sweep, [&](std::size_t) -> const RigidF& { return T; }, robot, floor_z);
}

void LocalCostmap::update(const PointCloud& sweep, const Pose3& start, const Pose3& end, const Pose2& robot,
                          double floor_z) {
    if (!sweep.hasTimes()) {
        update(sweep, interpolate(start, end, 0.5), robot, floor_z);
        return;
    }
    // A few interpolated poses are plenty: 1/16 of a 0.1 s sweep is ~6 ms of motion.
    constexpr int kSlices = 16;
    float t_max = 1e-6f;
    for (float t : sweep.time_offset) t_max = std::max(t_max, t);
    std::array<RigidF, kSlices> slices;
    for (int k = 0; k < kSlices; ++k) slices[k] = toFloat(interpolate(start, end, (k + 0.5) / kSlices));
    rebuild(
        sweep,
        [&](std::size_t i) -> const RigidF& {
            const int k = std::clamp(static_cast<int>(sweep.time_offset[i] / t_max * kSlices), 0, kSlices - 1);
            return slices[k];
        },
        robot, floor_z);
}

void LocalCostmap::clear() {
    map_.fill(kFreeCost);
    obstacle_cells_ = 0;
}

Pose3 levelledPose(const Pose2& planar, const Pose3& odom) {
    const Eigen::Matrix3d R = odom.rotation();
    const double odom_yaw = std::atan2(R(1, 0), R(0, 0));
    Pose3 T = Pose3::Identity();
    T.linear() = Eigen::AngleAxisd(planar.yaw - odom_yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * R;
    T.translation() = Eigen::Vector3d(planar.x, planar.y, odom.translation().z());
    return T;
}

}  // namespace sitewalk::core::nav
