// The SLAM back end's bounds: loop checks spread over sweeps, loop edges weighted by what the
// match pins down, keyframe memory capped, the display map swapped in whole after a rebuild.
#include <gtest/gtest.h>

#include "core/slam/loop_closure.hpp"
#include "core/slam/point_map.hpp"
#include "core/slam/slam_system.hpp"
#include "synthetic_scene.hpp"

namespace sitewalk::core::slam {
namespace {

using test::ScanPattern;
using test::SyntheticScene;

TEST(LoopInformation, a_corridor_match_leaves_the_corridor_axis_weak_and_the_cross_directions_strong) {
    // Walls facing +-y and floor/ceiling facing +-z: nothing pins down x
    Eigen::Matrix3d structure = Eigen::Matrix3d::Zero();
    structure(1, 1) = 0.5;
    structure(2, 2) = 0.5;
    const Matrix6d I = loopInformation(structure, 0.05, 0.01, 0.05);
    EXPECT_NEAR(I(0, 0), 0.05 / (0.05 * 0.05), 1e-6);
    EXPECT_NEAR(I(1, 1), 1 / (0.05 * 0.05), 1e-6);
    EXPECT_NEAR(I(3, 3), 1 / (0.01 * 0.01), 1e-6);
    // Surfaces facing every way: full information in every direction
    const Matrix6d full = loopInformation(Eigen::Matrix3d::Identity() / 3.0, 0.05, 0.01, 0.05);
    EXPECT_NEAR(full(0, 0), 1 / (0.05 * 0.05), 1e-6);
}

TEST(SlamBackEnd, loop_checks_are_spread_so_no_sweep_runs_more_than_one) {
    std::mt19937 rng(5);
    const SyntheticScene scene = SyntheticScene::corridorLoop();
    SlamSystem slam;
    int most = 0;
    for (int k = 0; k < 300; ++k) {  // 30 m: candidates from 12 m on
        const int before = slam.stats().loop_candidates;
        slam.processSweep(test::simulateSweep(scene, test::corridorTrajectory, 0.1 * k, ScanPattern{}, rng));
        most = std::max(most, slam.stats().loop_candidates - before);
    }
    EXPECT_GT(slam.stats().loop_candidates, 0);
    EXPECT_EQ(most, 1);
    EXPECT_EQ(slam.state(), TrackingState::Ok);
}

TEST(SlamBackEnd, keyframe_clouds_stay_within_the_point_budget_and_keep_their_poses) {
    std::mt19937 rng(8);
    const SyntheticScene scene = SyntheticScene::room();
    SlamConfig cfg;
    cfg.keyframe_points_budget = 20000;
    SlamSystem slam(cfg);
    for (int k = 0; k < 80; ++k) slam.processSweep(test::simulateSweep(scene, test::roomTrajectory, 0.1 * k, ScanPattern{}, rng));
    const SlamMapSizes s = slam.mapSizes();
    EXPECT_LE(s.keyframe_points, cfg.keyframe_points_budget + 12000u);  // the newest few always stay
    EXPECT_LT(s.keyframe_clouds, s.keyframes);
    EXPECT_EQ(s.descriptors, s.keyframe_clouds);
    EXPECT_EQ(slam.keyframePoses().size(), s.keyframes);
    EXPECT_EQ(slam.state(), TrackingState::Ok);
}

TEST(PointMap, a_rebuilt_map_swapped_in_reaches_viewers_as_one_reset) {
    PointMap shown(0.1), rebuilt(0.1);
    shown.add({{0, 0, 0}, {1, 0, 0}});
    const std::uint64_t viewer = shown.version();
    rebuilt.add({{0, 0.05, 0}, {1, 0.05, 0}, {2, 0, 0}});
    shown.replaceWith(std::move(rebuilt));
    const PointMapDelta d = shown.deltaSince(viewer);
    EXPECT_TRUE(d.reset);
    EXPECT_EQ(d.points.size(), 3u);
    EXPECT_GT(d.to_version, viewer);
    shown.add({{5, 0, 0}});
    const PointMapDelta next = shown.deltaSince(d.to_version);
    EXPECT_FALSE(next.reset);
    EXPECT_EQ(next.points.size(), 1u);
}

TEST(SlamBackEnd, the_octomap_grows_with_keyframes_between_calls) {
    std::mt19937 rng(9);
    const SyntheticScene scene = SyntheticScene::room();
    SlamSystem slam;
    for (int k = 0; k < 20; ++k) slam.processSweep(test::simulateSweep(scene, test::roomTrajectory, 0.1 * k, ScanPattern{}, rng));
    const auto early = slam.octoMap();
    for (int k = 20; k < 50; ++k) slam.processSweep(test::simulateSweep(scene, test::roomTrajectory, 0.1 * k, ScanPattern{}, rng));
    const auto later = slam.octoMap();
    EXPECT_GT(later->getNumLeafNodes(), early->getNumLeafNodes());
    // Asking again without new keyframes gives the same map
    const auto again = slam.octoMap();
    EXPECT_EQ(again->getNumLeafNodes(), later->getNumLeafNodes());
}

}  // namespace
}  // namespace sitewalk::core::slam
