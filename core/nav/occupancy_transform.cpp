#include "core/nav/occupancy_transform.hpp"

#include <cmath>

namespace sitewalk::core::nav {

slam::OccupancyGrid transformGrid(const slam::OccupancyGrid& source, const Pose2& target_from_source,
                                  const Eigen::AlignedBox2d& bounds, double resolution) {
    slam::OccupancyGrid out = slam::OccupancyGrid::covering(bounds.min(), bounds.max(), resolution);
    out.stamp = source.stamp;
    out.version = source.version;
    if (source.empty()) return out;
    // source <- target: rotate back by yaw after removing the offset.
    const double c = std::cos(target_from_source.yaw), s = std::sin(target_from_source.yaw);
    const double inv = 1.0 / source.resolution;
    for (int y = 0; y < out.height; ++y) {
        for (int x = 0; x < out.width; ++x) {
            const Eigen::Vector2d p = out.cellCenter(x, y);
            const double dx = p.x() - target_from_source.x, dy = p.y() - target_from_source.y;
            const double sx = c * dx + s * dy, sy = -s * dx + c * dy;
            const int cx = static_cast<int>(std::floor((sx - source.origin.x()) * inv));
            const int cy = static_cast<int>(std::floor((sy - source.origin.y()) * inv));
            out.cells[out.index(x, y)] = source.at(cx, cy);
        }
    }
    return out;
}

}  // namespace sitewalk::core::nav
