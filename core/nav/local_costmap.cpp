#include "core/nav/local_costmap.hpp"

#include <cmath>

namespace sitewalk::core::nav {

LocalCostmap::LocalCostmap(LocalCostmapConfig config) : config_(config), inflator_(config.inflation) {
    const int n = static_cast<int>(std::lround(config_.size / config_.resolution));
    map_ = Costmap2D(n, n, config_.resolution, Eigen::Vector2d(-0.5 * config_.size, -0.5 * config_.size));
}

void LocalCostmap::update(const PointCloud& sweep, const Pose3& map_from_sensor, const Pose2& robot,
                          double floor_z) {
    // Keep the window aligned to whole cells so costs don't shimmer as the robot moves.
    const double res = config_.resolution, half = 0.5 * map_.width() * res;
    const Eigen::Vector2d origin(std::floor((robot.x - half) / res) * res, std::floor((robot.y - half) / res) * res);
    map_ = Costmap2D(map_.width(), map_.height(), res, origin, kFreeCost);
    obstacle_cells_ = 0;

    const Eigen::Matrix3f R = map_from_sensor.linear().cast<float>();
    const Eigen::Vector3f t = map_from_sensor.translation().cast<float>();
    const float zmin = static_cast<float>(floor_z + config_.min_height);
    const float zmax = static_cast<float>(floor_z + config_.max_height);
    const float r2 = static_cast<float>(config_.max_range * config_.max_range);
    const double c = std::cos(robot.yaw), s = std::sin(robot.yaw);
    const double hl = 0.5 * config_.footprint.length + config_.self_padding;
    const double hw = 0.5 * config_.footprint.width + config_.self_padding;
    for (const Eigen::Vector3f& ps : sweep.points) {
        if (!ps.allFinite() || ps.squaredNorm() > r2) continue;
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

void LocalCostmap::clear() {
    map_.fill(kFreeCost);
    obstacle_cells_ = 0;
}

}  // namespace sitewalk::core::nav
