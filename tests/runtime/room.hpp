#pragma once
// A synthetic LiDAR sweep of an irregular 12 x 8 m room with a pillar and a floor, seen from
// a sensor pose: enough structure for SLAM to lock onto, no simulator needed.
#include "core/types/point_cloud.hpp"
#include "core/types/pose.hpp"

namespace sitewalk::runtime::test {

// `timed`: per-point times, the sweep fired over 90 ms.
inline core::PointCloud roomSweep(const core::Pose3& sensor_in_world, core::Timestamp stamp, bool timed = true) {
    core::PointCloud c;
    c.stamp = stamp;
    const core::Pose3 inv = sensor_in_world.inverse();
    auto wall = [&](Eigen::Vector2d a, Eigen::Vector2d b) {
        for (int i = 0; i <= 300; ++i)
            for (int k = 0; k < 12; ++k) {
                const Eigen::Vector2d p = a + (b - a) * (i / 300.0);
                c.points.push_back((inv * Eigen::Vector3d(p.x(), p.y(), -0.3 + 0.2 * k)).cast<float>());
            }
    };
    wall({-6, -4}, {6, -4});
    wall({6, -4}, {6, 4});
    wall({6, 4}, {-2, 4});
    wall({-2, 4}, {-6, 1});
    wall({-6, 1}, {-6, -4});
    wall({1, -1}, {1.5, -1});
    wall({1.5, -1}, {1.5, 0.5});
    for (int i = 0; i < 2000; ++i) {
        const double x = -5.5 + 11 * ((i * 37) % 100) / 100.0, y = -3.5 + 7 * ((i * 53) % 100) / 100.0;
        c.points.push_back((inv * Eigen::Vector3d(x, y, -0.32)).cast<float>());
    }
    for (std::size_t k = 0; timed && k < c.points.size(); ++k)
        c.time_offset.push_back(0.09f * static_cast<float>(k) / static_cast<float>(c.points.size()));
    return c;
}

}  // namespace sitewalk::runtime::test
