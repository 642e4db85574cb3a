// The 2D grid navigation plans on, built from keyframe clouds. SLAM's height and pitch drift
// by a few centimetres and a degree; that must not turn the far floor into obstacles.
#include <gtest/gtest.h>

#include <cmath>

#include "core/slam/occupancy_grid_builder.hpp"

namespace sitewalk::core::slam {
namespace {

constexpr double kSensorHeight = 0.32 + 0.10;  // lidar above the floor (base 0.32 m, lidar 0.10 m above it)

// A floor ring out to 8 m around the sensor, in the sensor frame, plus an optional box.
Points floorScan(bool with_box) {
    Points pts;
    for (double r = 0.5; r <= 8.0; r += 0.05)
        for (double a = 0; a < 2 * M_PI; a += 0.02) pts.emplace_back(r * std::cos(a), r * std::sin(a), -kSensorHeight);
    if (with_box)  // a 0.3 m tall crate face 3 m ahead, 0.6 m wide
        for (double y = -0.3; y <= 0.3; y += 0.03)
            for (double z = 0.0; z <= 0.3; z += 0.03) pts.emplace_back(3.0, y, -kSensorHeight + z);
    return pts;
}

// Sensor pose in the map frame: first keyframe at the map origin's lidar height; `dz` and
// `pitch` are SLAM's drift for the second keyframe.
Pose3 sensorPose(double x, double dz, double pitch) {
    Pose3 T = Pose3::Identity();
    T.translation() = Eigen::Vector3d(x, 0, 0.10 + dz);
    T.linear() = Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()).toRotationMatrix();
    return T;
}

int occupiedCells(const OccupancyGrid& g) {
    int n = 0;
    for (const auto c : g.cells) n += c == OccupancyGrid::kOccupied;
    return n;
}

TEST(OccupancyGridBuilder, drifted_height_and_pitch_keep_the_floor_free) {
    const Points a = floorScan(false), b = floorScan(false);
    // The second keyframe's pose is 6 cm high and pitched 1 degree nose-down, as SLAM drifts.
    const OccupancyGrid g = buildOccupancyGrid({&a, &b}, {sensorPose(0, 0, 0), sensorPose(1.0, 0.06, 0.0175)}, {});
    EXPECT_EQ(occupiedCells(g), 0) << "floor points must not become obstacles";
    const auto c = g.worldToCell(5.0, 0.0);
    ASSERT_TRUE(c);
    EXPECT_EQ(g.at(c->x(), c->y()), OccupancyGrid::kFree);
}

TEST(OccupancyGridBuilder, a_crate_is_still_an_obstacle_under_drift) {
    const Points a = floorScan(true), b = floorScan(false);
    const OccupancyGrid g = buildOccupancyGrid({&a, &b}, {sensorPose(0, 0, 0), sensorPose(1.0, 0.06, 0.0175)}, {});
    const auto c = g.worldToCell(3.0, 0.0);
    ASSERT_TRUE(c);
    EXPECT_EQ(g.at(c->x(), c->y()), OccupancyGrid::kOccupied);
    EXPECT_LT(occupiedCells(g), 20) << "only the crate's cells";
}

}  // namespace
}  // namespace sitewalk::core::slam
