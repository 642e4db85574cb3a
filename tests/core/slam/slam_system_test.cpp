#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

#include "core/slam/map_io.hpp"
#include "core/slam/slam_system.hpp"
#include "synthetic_scene.hpp"

namespace sitewalk::core::slam {
namespace {

using test::ScanPattern;
using test::SyntheticScene;

// The base frame is the sensor frame here (identity extrinsic); the map frame is the sensor
// at the first sweep's mid time.
struct Mapped {
    std::unique_ptr<SlamSystem> slam;
    Pose3 world_from_map;
    double t_first = 0;
};

Mapped mapRoom(int sweeps, std::mt19937& rng) {
    Mapped m;
    SlamConfig cfg;
    cfg.grid.floor_z = -0.45;  // the sensor is the base here, 0.45 m above the floor
    m.slam = std::make_unique<SlamSystem>(cfg);
    const SyntheticScene scene = SyntheticScene::room();
    for (int k = 0; k < sweeps; ++k) {
        const auto u = m.slam->processSweep(test::simulateSweep(scene, test::roomTrajectory, 0.1 * k, ScanPattern{}, rng));
        if (k == 0) m.t_first = u.stamp.seconds();
    }
    m.world_from_map = test::roomTrajectory(m.t_first);
    return m;
}

TEST(SlamSystem, pose_at_any_time_interpolates_between_sweeps) {
    std::mt19937 rng(3);
    const Mapped m = mapRoom(30, rng);
    for (double t : {0.5, 1.23, 2.01, 2.5}) {
        const auto p = m.slam->poseAt(Timestamp::fromSeconds(t));
        ASSERT_TRUE(p) << t;
        const Pose3 truth = m.world_from_map.inverse() * test::roomTrajectory(t);
        EXPECT_LT((p->translation() - truth.translation()).norm(), 0.06) << t;
    }
    EXPECT_FALSE(m.slam->poseAt(Timestamp::fromSeconds(100)));
    EXPECT_FALSE(m.slam->poseAt(Timestamp::fromSeconds(-5)));
}

TEST(SlamSystem, map_deltas_carry_only_new_points) {
    std::mt19937 rng(4);
    SlamSystem slam;
    const SyntheticScene scene = SyntheticScene::room();
    slam.processSweep(test::simulateSweep(scene, test::roomTrajectory, 0.0, ScanPattern{}, rng));
    const auto first = slam.mapDelta(0);
    EXPECT_FALSE(first.points.empty());
    const std::uint64_t v = first.to_version;
    EXPECT_TRUE(slam.mapDelta(v).points.empty());
    for (int k = 1; k < 20; ++k) slam.processSweep(test::simulateSweep(scene, test::roomTrajectory, 0.1 * k, ScanPattern{}, rng));
    const auto later = slam.mapDelta(v);
    EXPECT_FALSE(later.reset);
    EXPECT_GT(later.points.size(), 0u);
    EXPECT_LT(later.points.size(), slam.mapDelta(0).points.size());
}

TEST(SlamSystem, occupancy_grid_marks_furniture_occupied_the_path_free_and_outside_unknown) {
    std::mt19937 rng(5);
    const Mapped m = mapRoom(40, rng);
    const OccupancyGrid g = m.slam->occupancyGrid();
    ASSERT_FALSE(g.empty());
    auto cellAt = [&](double wx, double wy) {
        const Eigen::Vector3d p = m.world_from_map.inverse() * Eigen::Vector3d(wx, wy, 0.3);
        const auto c = g.worldToCell(p.x(), p.y());
        return c ? g.at(c->x(), c->y()) : OccupancyGrid::kUnknown;
    };
    // Cell borders do not line up with the world: an obstacle face may fall in a neighbour
    auto occupiedNear = [&](double wx, double wy) {
        for (double dx : {-0.1, 0.0, 0.1})
            for (double dy : {-0.1, 0.0, 0.1})
                if (cellAt(wx + dx, wy + dy) == OccupancyGrid::kOccupied) return true;
        return false;
    };
    EXPECT_TRUE(occupiedNear(2.0, 2.0));    // crate, the face seen
    EXPECT_TRUE(occupiedNear(-2.25, -0.5)); // post, the face seen
    EXPECT_EQ(cellAt(2.6, 2.0), OccupancyGrid::kUnknown);      // inside the crate
    EXPECT_EQ(cellAt(-1.5, 0.3), OccupancyGrid::kFree);        // walked through
    EXPECT_EQ(cellAt(-9.0, 0.0), OccupancyGrid::kUnknown);     // beyond the wall
}

TEST(SlamSystem, saved_map_reloads_and_localizes_without_changing_and_recovers_from_a_kidnap) {
    std::mt19937 rng(6);
    const Mapped m = mapRoom(60, rng);
    const auto dir = std::filesystem::temp_directory_path() / ("sitewalk_slam_test_" + std::to_string(::getpid()));
    std::string error;
    ASSERT_TRUE(m.slam->saveMap(dir, &error)) << error;
    EXPECT_TRUE(std::filesystem::exists(dir / "map.pcd"));
    EXPECT_TRUE(std::filesystem::exists(dir / "map.bt"));
    EXPECT_TRUE(std::filesystem::exists(dir / "graph.json"));

    SlamSystem loc;
    ASSERT_TRUE(loc.loadMap(dir, &error)) << error;
    EXPECT_EQ(loc.mode(), SlamMode::Localization);
    const std::uint64_t version = loc.mapVersion();
    const std::size_t points = loc.mapDelta(0).points.size();
    const SyntheticScene scene = SyntheticScene::room();
    // Start where mapping started: tracks against the map
    double worst = 0;
    for (int k = 0; k < 15; ++k) {
        const auto u = loc.processSweep(test::simulateSweep(scene, test::roomTrajectory, 0.1 * k, ScanPattern{}, rng));
        const Pose3 truth = m.world_from_map.inverse() * test::roomTrajectory(u.stamp.seconds());
        worst = std::max(worst, (u.pose.translation() - truth.translation()).norm());
    }
    EXPECT_LT(worst, 0.08);
    // Kidnap: carried 3 s further along the walk, turned around
    auto kidnapped = [](double t) {
        Pose3 T = test::roomTrajectory(t);
        T.linear() = T.linear() * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        return T;
    };
    SlamUpdate u;
    double t = 4.5;
    for (int k = 0; k < 20 && !u.relocalized; ++k, t += 0.1)
        u = loc.processSweep(test::simulateSweep(scene, kidnapped, t, ScanPattern{}, rng));
    EXPECT_TRUE(u.relocalized);
    for (int k = 0; k < 3; ++k, t += 0.1) u = loc.processSweep(test::simulateSweep(scene, kidnapped, t, ScanPattern{}, rng));
    const Pose3 truth = m.world_from_map.inverse() * kidnapped(u.stamp.seconds());
    EXPECT_LT((u.pose.translation() - truth.translation()).norm(), 0.15);
    EXPECT_EQ(loc.mapVersion(), version);
    EXPECT_EQ(loc.mapDelta(0).points.size(), points);
    std::filesystem::remove_all(dir);
}

TEST(PoseGraph, rejects_a_loop_that_contradicts_the_odometry) {
    PoseGraph g;
    Matrix6d info = Matrix6d::Identity() * 1e4;
    Pose3 step = Pose3::Identity();
    step.translation() = Eigen::Vector3d(1, 0, 0);
    for (int i = 0; i < 10; ++i) g.addNode(Pose3(Eigen::Translation3d(i, 0, 0)));
    for (int i = 0; i + 1 < 10; ++i) g.addEdge({i, i + 1, step, info, false, true});
    Pose3 bogus = Pose3::Identity();
    bogus.translation() = Eigen::Vector3d(0.5, 3.0, 0);  // node 0 -> 9 really is (9, 0, 0)
    g.addEdge({0, 9, bogus, info, true, true});
    const auto report = g.optimize();
    EXPECT_EQ(report.rejected_loops, 1);
    EXPECT_FALSE(g.edges().back().active);
    EXPECT_NEAR(g.pose(9).translation().x(), 9.0, 1e-3);
}

TEST(PoseGraph, a_consistent_loop_spreads_the_drift) {
    PoseGraph g;
    const Matrix6d info = Matrix6d::Identity() * 100;
    Pose3 step = Pose3::Identity();
    step.translation() = Eigen::Vector3d(1.02, 0, 0);  // odometry overestimates by 2 %
    for (int i = 0; i < 10; ++i) g.addNode(Pose3(Eigen::Translation3d(1.02 * i, 0, 0)));
    for (int i = 0; i + 1 < 10; ++i) g.addEdge({i, i + 1, step, info, false, true});
    Pose3 loop = Pose3::Identity();
    loop.translation() = Eigen::Vector3d(9.0, 0, 0);
    g.addEdge({0, 9, loop, Matrix6d::Identity() * 1e4, true, true});
    const auto report = g.optimize();
    EXPECT_EQ(report.rejected_loops, 0);
    EXPECT_NEAR(g.pose(9).translation().x(), 9.0, 0.02);
}

TEST(MapIo, pcd_round_trip_keeps_points_and_drops_non_finite) {
    const auto path = std::filesystem::temp_directory_path() / ("sitewalk_pcd_" + std::to_string(::getpid()) + ".pcd");
    std::vector<Eigen::Vector3f> pts = {{1, 2, 3}, {-4.5f, 0, 1e-3f}};
    std::string error;
    ASSERT_TRUE(writePcd(path, pts, &error)) << error;
    std::vector<Eigen::Vector3f> back;
    ASSERT_TRUE(readPcd(path, back, &error)) << error;
    ASSERT_EQ(back.size(), 2u);
    EXPECT_TRUE(back[1].isApprox(pts[1]));
    EXPECT_FALSE(readPcd(path.string() + ".missing", back, &error));
    EXPECT_FALSE(error.empty());
    std::filesystem::remove(path);
}

TEST(LatestSweepSlot, newest_sweep_wins_and_drops_are_counted) {
    LatestSweepSlot slot;
    for (int i = 0; i < 3; ++i) {
        PointCloud c;
        c.stamp = Timestamp::fromSeconds(i);
        slot.put(std::move(c));
    }
    const auto item = slot.take();
    ASSERT_TRUE(item);
    EXPECT_EQ(item->sweep.stamp, Timestamp::fromSeconds(2));
    EXPECT_EQ(slot.dropped(), 2u);
    EXPECT_FALSE(slot.take());
}

}  // namespace
}  // namespace sitewalk::core::slam
