#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/nav/costmap.hpp"
#include "core/nav/footprint.hpp"
#include "core/nav/global_costmap.hpp"
#include "core/nav/inflation.hpp"
#include "core/nav/local_costmap.hpp"
#include "core/nav/occupancy_transform.hpp"

using namespace sitewalk::core;
using namespace sitewalk::core::nav;

namespace {

// Brute-force distance from (x, y) to the nearest lethal cell, in metres.
double nearestLethal(const Costmap2D& m, int x, int y) {
    double best = 1e9;
    for (int j = 0; j < m.height(); ++j)
        for (int i = 0; i < m.width(); ++i)
            if (m.at(i, j) == kLethalCost) best = std::min(best, std::hypot(i - x, j - y) * m.resolution());
    return best;
}

}  // namespace

TEST(Inflation, follows_nav2_cost_function) {
    Inflator inf({0.35, 1.0, 3.0});
    EXPECT_EQ(inf.costAtDistance(0.0), kLethalCost);
    EXPECT_EQ(inf.costAtDistance(0.2), kInscribedCost);
    EXPECT_EQ(inf.costAtDistance(0.35), kInscribedCost);
    EXPECT_EQ(inf.costAtDistance(0.5), static_cast<std::uint8_t>(252 * std::exp(-3.0 * 0.15)));
    EXPECT_EQ(inf.costAtDistance(1.01), kFreeCost);
}

TEST(Inflation, every_cell_gets_the_cost_of_its_exact_distance_to_the_nearest_obstacle) {
    Costmap2D m(60, 50, 0.05, {0, 0});
    // A few obstacles, some scattered, one wall.
    for (auto [x, y] : {std::pair{10, 10}, {30, 25}, {31, 25}, {50, 40}, {5, 45}}) m.set(x, y, kLethalCost);
    for (int y = 0; y < 20; ++y) m.set(45, y, kLethalCost);
    Costmap2D raw = m;
    Inflator inf({0.35, 0.9, 4.0});
    inf.inflate(m);
    for (int y = 0; y < m.height(); ++y)
        for (int x = 0; x < m.width(); ++x)
            ASSERT_EQ(m.at(x, y), inf.costAtDistance(nearestLethal(raw, x, y))) << x << "," << y;
}

TEST(Inflation, decays_monotonically_away_from_a_wall) {
    Costmap2D m(80, 10, 0.05, {0, 0});
    for (int y = 0; y < 10; ++y) m.set(0, y, kLethalCost);
    Inflator({0.35, 1.5, 3.0}).inflate(m);
    EXPECT_EQ(m.at(0, 5), kLethalCost);
    EXPECT_EQ(m.at(7, 5), kInscribedCost);   // 0.35 m
    EXPECT_LT(m.at(8, 5), kInscribedCost);   // 0.40 m
    for (int x = 8; x < 79; ++x) EXPECT_GE(m.at(x, 5), m.at(x + 1, 5));
    EXPECT_GT(m.at(20, 5), 0);
    EXPECT_EQ(m.at(79, 5), 0);  // beyond 1.5 m
}

TEST(Inflation, keeps_unknown_cells_unknown_unless_the_robot_cannot_be_there) {
    Costmap2D m(40, 40, 0.05, {0, 0}, kUnknownCost);
    for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 20; ++x) m.set(x, y, kFreeCost);
    m.set(19, 20, kLethalCost);
    Inflator({0.35, 1.0, 3.0}).inflate(m);
    EXPECT_EQ(m.at(21, 20), kInscribedCost);  // unknown, 0.10 m from the obstacle
    EXPECT_EQ(m.at(30, 20), kUnknownCost);    // unknown, 0.55 m away: stays unknown
    EXPECT_EQ(m.at(39, 0), kUnknownCost);
    EXPECT_GT(m.at(10, 20), 0);               // free, 0.45 m away: inflated
}

TEST(GlobalCostmap, maps_occupancy_to_costs_and_inflates) {
    slam::OccupancyGrid g;
    g.width = 40;
    g.height = 20;
    g.resolution = 0.05;
    g.origin = {-1.0, 2.0};
    g.cells.assign(800, slam::OccupancyGrid::kFree);
    g.set(15, 10, slam::OccupancyGrid::kOccupied);
    g.set(0, 0, slam::OccupancyGrid::kUnknown);
    g.set(39, 19, 40);  // uncertain, below the threshold: free
    const Costmap2D m = GlobalCostmapBuilder().build(g);
    EXPECT_EQ(m.width(), 40);
    EXPECT_DOUBLE_EQ(m.origin().x(), -1.0);
    EXPECT_EQ(m.at(15, 10), kLethalCost);
    EXPECT_EQ(m.at(16, 10), kInscribedCost);
    EXPECT_EQ(m.at(0, 0), kUnknownCost);
    EXPECT_EQ(m.at(39, 19), kFreeCost);
    EXPECT_EQ(m.costAt(-1.0 + 15 * 0.05 + 0.01, 2.0 + 10 * 0.05 + 0.01), kLethalCost);
}

TEST(Costmap, overlay_takes_the_higher_cost_where_the_windows_overlap) {
    Costmap2D global(100, 100, 0.05, {0, 0}, kFreeCost);
    global.set(3, 3, kUnknownCost);
    Costmap2D local(20, 20, 0.05, {1.0, 1.0}, kFreeCost);
    local.set(0, 0, kLethalCost);
    local.set(5, 5, kUnknownCost);
    global.set(25, 25, 100);
    global.overlayMax(local);
    EXPECT_EQ(global.at(20, 20), kLethalCost);
    EXPECT_EQ(global.at(25, 25), 100);  // unknown in local never overrides
    EXPECT_EQ(global.at(3, 3), kUnknownCost);
}

TEST(LocalCostmap, marks_only_points_in_the_body_height_band_and_not_the_robot_itself) {
    LocalCostmapConfig cfg;
    cfg.size = 4.0;
    LocalCostmap local(cfg);
    PointCloud sweep;
    sweep.points = {{1.5f, 0.0f, 0.3f},    // obstacle ahead, body height
                    {0.0f, 1.5f, 0.02f},   // floor
                    {-1.5f, 0.0f, 1.5f},   // overhang above the robot
                    {0.2f, 0.1f, 0.3f}};   // the robot's own leg
    local.update(sweep, Pose3::Identity(), Pose2{0, 0, 0});
    const Costmap2D& m = local.costmap();
    EXPECT_EQ(local.obstacleCells(), 1);
    EXPECT_EQ(m.costAt(1.52, 0.01), kLethalCost);
    EXPECT_EQ(m.costAt(0.02, 1.52), kFreeCost);
    EXPECT_EQ(m.costAt(-1.48, 0.01), kFreeCost);
    EXPECT_EQ(m.costAt(1.2, 0.0), kInscribedCost);
}

TEST(LocalCostmap, places_points_in_the_map_frame_with_the_sensor_pose) {
    LocalCostmap local;
    PointCloud sweep;
    sweep.points = {{1.0f, 0.0f, -0.1f}};  // sensor 0.4 m up: the point is 0.3 m above the floor
    Pose3 sensor = toPose3({5.0, 3.0, M_PI / 2}, 0.4);
    local.update(sweep, sensor, Pose2{5.0, 3.0, M_PI / 2});
    EXPECT_EQ(local.costmap().costAt(5.0 + 0.01, 4.0 + 0.01), kLethalCost);
    local.clear();
    EXPECT_EQ(local.costmap().costAt(5.01, 4.01), kFreeCost);
}

TEST(Footprint, collides_only_when_an_obstacle_is_under_the_rectangle) {
    Costmap2D m(100, 100, 0.05, {0, 0});
    m.set(60, 50, kLethalCost);  // at (3.025, 2.525)
    const Footprint fp;
    EXPECT_NEAR(fp.inscribedRadius(), 0.35, 1e-12);
    EXPECT_FALSE(footprintCollides(m, fp, {2.5, 2.5, 0}));         // 0.525 m ahead: clear of 0.41
    EXPECT_TRUE(footprintCollides(m, fp, {2.7, 2.5, 0}));          // 0.325 m ahead
    EXPECT_FALSE(footprintCollides(m, fp, {3.0, 2.15, 0}));        // 0.375 m to the side: clear of 0.35
    EXPECT_TRUE(footprintCollides(m, fp, {3.0, 2.15, M_PI / 2}));  // turned: the long side reaches it
}

TEST(LocalCostmap, places_each_point_with_the_sensor_pose_at_its_own_time_when_turning) {
    LocalCostmap local;
    PointCloud sweep;
    sweep.points = {{2.0f, 0.0f, 0.3f}, {2.0f, 0.0f, 0.3f}};
    sweep.time_offset = {0.0f, 0.1f};  // the same beam at the start and at the end of the sweep
    const Pose3 start = toPose3({0, 0, 0.0}), end = toPose3({0, 0, 0.8});
    local.update(sweep, start, end, Pose2{0, 0, 0.4});
    const Costmap2D& m = local.costmap();
    EXPECT_EQ(local.obstacleCells(), 2);
    const double a0 = 0.8 * 0.5 / 16, a = 0.8 * 15.5 / 16;  // the first and last slices' poses
    EXPECT_EQ(m.costAt(2.0 * std::cos(a0), 2.0 * std::sin(a0)), kLethalCost);
    EXPECT_EQ(m.costAt(2.0 * std::cos(a), 2.0 * std::sin(a)), kLethalCost);
    EXPECT_LT(m.costAt(2.0 * std::cos(0.4), 2.0 * std::sin(0.4)), kInscribedCost);  // not smeared to the middle
}

TEST(OccupancyTransform, lays_a_slam_grid_onto_the_site_frame_rotated_and_regridded) {
    using sitewalk::core::slam::OccupancyGrid;
    OccupancyGrid src = OccupancyGrid::covering({-2, -2}, {2, 2}, 0.1);
    std::fill(src.cells.begin(), src.cells.end(), OccupancyGrid::kFree);
    const auto c = src.worldToCell(1.05, 0.55);
    ASSERT_TRUE(c);
    src.set(c->x(), c->y(), OccupancyGrid::kOccupied);
    // The SLAM map's origin sits at (2, 3) in the site, turned by 90 degrees.
    const sitewalk::core::Pose2 site_from_map{2.0, 3.0, M_PI / 2};
    const OccupancyGrid out = transformGrid(src, site_from_map, Eigen::AlignedBox2d(Eigen::Vector2d(-1, -1), Eigen::Vector2d(8, 8)), 0.05);
    EXPECT_DOUBLE_EQ(out.resolution, 0.05);
    // (1.05, 0.55) in the map is (2 - 0.55, 3 + 1.05) in the site.
    const auto hit = out.worldToCell(2 - 0.55, 3 + 1.05);
    ASSERT_TRUE(hit);
    EXPECT_EQ(out.at(hit->x(), hit->y()), OccupancyGrid::kOccupied);
    const auto free_cell = out.worldToCell(2.0, 3.0);
    EXPECT_EQ(out.at(free_cell->x(), free_cell->y()), OccupancyGrid::kFree);
    const auto outside = out.worldToCell(7.5, 7.5);  // beyond the SLAM map: never seen
    EXPECT_EQ(out.at(outside->x(), outside->y()), OccupancyGrid::kUnknown);
    int occupied = 0;
    for (auto v : out.cells) occupied += v == OccupancyGrid::kOccupied;
    EXPECT_EQ(occupied, 4);  // one 10 cm cell is four 5 cm cells
}
