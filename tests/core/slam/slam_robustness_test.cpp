// SlamSystem under bad input and kidnaps, and the map files it writes.
#include <gtest/gtest.h>

#include <filesystem>
#include <limits>
#include <octomap/OcTree.h>
#include <unistd.h>

#include "core/slam/map_io.hpp"
#include "core/slam/slam_system.hpp"
#include "synthetic_scene.hpp"

namespace sitewalk::core::slam {
namespace {

using test::ScanPattern;
using test::SyntheticScene;

class SlamBadInput : public ::testing::Test {
protected:
    SlamBadInput() {
        SlamConfig cfg;
        cfg.grid.floor_z = -0.45;
        slam = std::make_unique<SlamSystem>(cfg);
    }
    PointCloud sweep(double t) { return test::simulateSweep(scene, test::roomTrajectory, t, ScanPattern{}, rng); }
    // Maps the first `n` sweeps; the map frame is the sensor at the first sweep's mid time.
    void map(int n) {
        for (int k = 0; k < n; ++k) {
            const auto u = slam->processSweep(sweep(0.1 * k));
            if (k == 0) world_from_map = test::roomTrajectory(u.stamp.seconds());
        }
    }
    double error(const SlamUpdate& u, const test::Trajectory& truth) const {
        return (u.pose.translation() - (world_from_map.inverse() * truth(u.stamp.seconds())).translation()).norm();
    }
    SyntheticScene scene = SyntheticScene::room();
    std::mt19937 rng{21};
    std::unique_ptr<SlamSystem> slam;
    Pose3 world_from_map = Pose3::Identity();
};

TEST_F(SlamBadInput, empty_and_non_finite_sweeps_end_in_lost_with_a_note_then_tracking_resumes) {
    map(10);
    SlamUpdate u;
    for (int k = 10; k < 22; ++k) {
        PointCloud c = k % 2 ? PointCloud{} : sweep(0.1 * k);
        c.stamp = Timestamp::fromSeconds(0.1 * k);
        for (auto& p : c.points) p = Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
        u = slam->processSweep(c);
        EXPECT_FALSE(u.processed);
        EXPECT_TRUE(u.pose.matrix().allFinite());
    }
    EXPECT_EQ(u.state, TrackingState::Lost);
    EXPECT_NE(u.note.find("check the LiDAR"), std::string::npos) << u.note;
    for (int k = 22; k < 27; ++k) u = slam->processSweep(sweep(0.1 * k));
    EXPECT_EQ(u.state, TrackingState::Ok) << u.note;
    EXPECT_LT(error(u, test::roomTrajectory), 0.1);
}

TEST_F(SlamBadInput, a_sweep_out_of_time_order_is_skipped_and_changes_nothing) {
    map(10);
    const Pose3 before = slam->currentPose();
    const std::size_t keyframes = slam->stats().keyframes;
    const auto u = slam->processSweep(sweep(0.35));
    EXPECT_FALSE(u.processed);
    EXPECT_FALSE(u.note.empty());
    EXPECT_TRUE(slam->currentPose().isApprox(before));
    EXPECT_EQ(slam->stats().keyframes, keyframes);
    EXPECT_TRUE(slam->processSweep(sweep(1.0)).processed);
}

TEST_F(SlamBadInput, a_frozen_sensor_is_reported_lost_and_tracking_resumes_when_it_recovers) {
    map(10);
    PointCloud frozen = sweep(1.0);
    SlamUpdate u;
    for (int k = 0; k < 12; ++k) {
        frozen.stamp = Timestamp::fromSeconds(1.0 + 0.1 * k);
        u = slam->processSweep(frozen);
    }
    EXPECT_EQ(u.state, TrackingState::Lost);
    EXPECT_NE(u.note.find("same sweep"), std::string::npos) << u.note;
    for (int k = 22; k < 28; ++k) u = slam->processSweep(sweep(0.1 * k));
    EXPECT_EQ(u.state, TrackingState::Ok) << u.note;
    EXPECT_LT(error(u, test::roomTrajectory), 0.12);
}

// The odometry must notice the wrong match (poor fitness, wide retry) for this to pass.
TEST_F(SlamBadInput, a_kidnap_while_mapping_is_reported_lost_then_relocalized_on_the_own_map) {
    map(40);
    // Carried back to where it was 3 s ago, turned a quarter turn: a sudden large motion
    const double t_kidnap = 4.0;
    auto kidnapped = [&](double t) {
        Pose3 T = test::roomTrajectory(t - t_kidnap + 1.0);
        T.linear() = T.linear() * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        return T;
    };
    bool lost = false, relocalized = false;
    SlamUpdate u;
    double t = t_kidnap;
    for (int k = 0; k < 30 && !relocalized; ++k, t += 0.1) {
        u = slam->processSweep(test::simulateSweep(scene, kidnapped, t, ScanPattern{}, rng));
        EXPECT_TRUE(u.pose.matrix().allFinite());
        lost = lost || u.state == TrackingState::Lost;
        relocalized = u.relocalized;
    }
    EXPECT_TRUE(lost);
    ASSERT_TRUE(relocalized) << u.note;
    EXPECT_EQ(slam->stats().relocalizations, 1);
    for (int k = 0; k < 5; ++k, t += 0.1) u = slam->processSweep(test::simulateSweep(scene, kidnapped, t, ScanPattern{}, rng));
    EXPECT_EQ(u.state, TrackingState::Ok);
    EXPECT_LT(error(u, kidnapped), 0.15);
    EXPECT_GE(slam->stats().tracking_lost, 1);
}

TEST_F(SlamBadInput, saved_files_hold_the_points_an_octomap_and_the_graph_with_place_descriptors) {
    map(50);
    const auto dir = std::filesystem::temp_directory_path() / ("sitewalk_slam_files_" + std::to_string(::getpid()));
    std::string error;
    ASSERT_TRUE(slam->saveMap(dir, &error)) << error;
    // Points: what the display map holds
    std::vector<Eigen::Vector3f> points;
    ASSERT_TRUE(readPcd(dir / "map.pcd", points, &error)) << error;
    EXPECT_EQ(points.size(), slam->mapDelta(0).points.size());
    // Graph: every keyframe, its stamp, and descriptors for those that keep a cloud
    SavedGraph g;
    ASSERT_TRUE(readGraphJson(dir / "graph.json", g, &error)) << error;
    ASSERT_EQ(g.graph.size(), slam->stats().keyframes);
    ASSERT_EQ(g.descriptors.size(), g.graph.size());
    EXPECT_FALSE(g.descriptors.front().empty());
    EXPECT_EQ(g.descriptors.front().cells.rows(), ScanContextConfig{}.rings);
    EXPECT_EQ(g.graph.edges().size(), g.graph.size() - 1 + static_cast<std::size_t>(slam->stats().loops_accepted));
    // OctoMap: the wall behind the start is occupied, the air in front of it free
    octomap::OcTree tree(0.1);
    ASSERT_TRUE(tree.readBinary((dir / "map.bt").string()));
    auto occupancy = [&](const Eigen::Vector3d& world) -> int {
        const Eigen::Vector3d p = world_from_map.inverse() * world;
        const octomap::OcTreeNode* n = tree.search(p.x(), p.y(), p.z());
        return n ? (tree.isNodeOccupied(n) ? 1 : 0) : -1;
    };
    int wall_hits = 0;
    for (double y : {-1.0, 0.0, 1.0})
        for (double dz : {-0.05, 0.05})
            for (double x : {-5.97, -6.03}) wall_hits += occupancy({x, y, 1.0 + dz}) == 1;
    EXPECT_GT(wall_hits, 0);
    EXPECT_EQ(occupancy({-4.5, 0.0, 1.0}), 0);
    std::filesystem::remove_all(dir);
}

TEST(SlamSystemMaps, a_revisit_keeps_poses_but_no_second_cloud) {
    // Walk a few metres and straight back over the same line: the way back adds keyframes
    // (poses for the graph) but its clouds are dropped where the way out holds one
    std::mt19937 rng(22);
    const SyntheticScene scene = SyntheticScene::room();
    auto there_and_back = [](double t) {
        const double x = t < 6 ? -3.0 + 0.5 * t : -3.0 + 0.5 * (12 - t);
        Pose3 T = Pose3::Identity();
        T.translation() = Eigen::Vector3d(x, 0.0, 0.45);
        return T;
    };
    SlamConfig cfg;
    cfg.keyframe_angle = 10;  // the turn-around adds no keyframes of its own
    SlamSystem slam(cfg);
    for (int k = 0; k < 115; ++k) slam.processSweep(test::simulateSweep(scene, there_and_back, 0.1 * k, ScanPattern{}, rng));
    const SlamMapSizes s = slam.mapSizes();
    EXPECT_GE(s.keyframes, 9u);
    EXPECT_LE(s.keyframe_clouds + 3, s.keyframes);
    EXPECT_EQ(s.descriptors, s.keyframe_clouds);
}

}  // namespace
}  // namespace sitewalk::core::slam
