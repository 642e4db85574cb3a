#include "core/slam/occupancy_grid_builder.hpp"

#include <cmath>

namespace sitewalk::core::slam {

OccupancyGrid buildOccupancyGrid(const std::vector<const Points*>& clouds, const std::vector<Pose3>& sensor_poses,
                                 const GridConfig& config) {
    if (clouds.empty() || clouds.size() != sensor_poses.size()) return {};
    // Extent: every sensor position plus the range cap
    Eigen::Vector2d lo = sensor_poses.front().translation().head<2>(), hi = lo;
    for (const auto& T : sensor_poses) {
        lo = lo.cwiseMin(T.translation().head<2>());
        hi = hi.cwiseMax(T.translation().head<2>());
    }
    const Eigen::Vector2d margin = Eigen::Vector2d::Constant(config.max_range);
    OccupancyGrid grid = OccupancyGrid::covering(lo - margin, hi + margin, config.resolution);
    std::vector<int> hits(grid.cells.size(), 0);
    std::vector<bool> seen_free(grid.cells.size(), false);
    const double r2 = config.max_range * config.max_range;
    // The floor is taken under each keyframe (the robot stands on it), not at one height for
    // the whole map: SLAM's height drifts a few centimetres, and the band is only 8 cm above it.
    const double z0 = sensor_poses.front().translation().z();
    auto floorOf = [&](std::size_t k) { return config.floor_z + (sensor_poses[k].translation().z() - z0); };
    auto bandLow = [&](std::size_t k, const Eigen::Vector3d& ps) {
        return floorOf(k) + config.min_height + config.floor_slope * ps.head<2>().norm();
    };

    // Obstacles first, so rays stop at them
    for (std::size_t k = 0; k < clouds.size(); ++k)
        for (const auto& ps : *clouds[k]) {
            if (ps.squaredNorm() > r2) continue;
            const Eigen::Vector3d p = sensor_poses[k] * ps;
            if (p.z() < bandLow(k, ps) || p.z() > floorOf(k) + config.max_height) continue;
            if (auto c = grid.worldToCell(p.x(), p.y())) ++hits[grid.index(c->x(), c->y())];
        }
    auto occupied = [&](int cx, int cy) { return hits[grid.index(cx, cy)] >= config.min_hits; };

    // Free space: walk from the sensor to each point's column (Bresenham)
    for (std::size_t k = 0; k < clouds.size(); ++k) {
        const Eigen::Vector3d o = sensor_poses[k].translation();
        const auto oc = grid.worldToCell(o.x(), o.y());
        if (!oc) continue;
        for (std::size_t i = 0; i < clouds[k]->size(); i += 2) {
            const Eigen::Vector3d& ps = (*clouds[k])[i];
            if (ps.squaredNorm() > r2) continue;
            const Eigen::Vector3d p = sensor_poses[k] * ps;
            if (p.z() > floorOf(k) + config.max_height) continue;  // ceiling returns say nothing about the floor below
            const auto pc = grid.worldToCell(p.x(), p.y());
            if (!pc) continue;
            int x = oc->x(), y = oc->y();
            const int dx = std::abs(pc->x() - x), dy = -std::abs(pc->y() - y);
            const int sx = x < pc->x() ? 1 : -1, sy = y < pc->y() ? 1 : -1;
            int err = dx + dy;
            while (!(x == pc->x() && y == pc->y())) {
                if (occupied(x, y)) break;
                seen_free[grid.index(x, y)] = true;
                const int e2 = 2 * err;
                if (e2 >= dy) err += dy, x += sx;
                if (e2 <= dx) err += dx, y += sy;
            }
            // A floor return's own cell is free too
            if (p.z() < bandLow(k, ps) && !occupied(x, y)) seen_free[grid.index(x, y)] = true;
        }
    }
    for (std::size_t i = 0; i < grid.cells.size(); ++i) {
        if (hits[i] >= config.min_hits)
            grid.cells[i] = OccupancyGrid::kOccupied;
        else if (seen_free[i])
            grid.cells[i] = OccupancyGrid::kFree;
    }
    return grid;
}

}  // namespace sitewalk::core::slam
