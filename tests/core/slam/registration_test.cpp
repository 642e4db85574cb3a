#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "core/slam/preprocessing.hpp"
#include "core/slam/sweep_registration.hpp"
#include "core/slam/voxel_hash_map.hpp"
#include "synthetic_scene.hpp"

namespace sitewalk::core::slam {
namespace {

using test::ScanPattern;
using test::SyntheticScene;

Points wall(double x, int n, std::mt19937& rng) {
    std::uniform_real_distribution<double> u(0.0, 2.0);
    std::normal_distribution<double> noise(0.0, 0.005);
    Points out;
    for (int i = 0; i < n; ++i) out.emplace_back(x + noise(rng), u(rng), u(rng));
    return out;
}

TEST(VoxelHashMap, a_planar_voxel_answers_with_its_plane_distance) {
    std::mt19937 rng(3);
    VoxelHashMap map({0.5, 20, 30.0});
    map.addPoints(wall(0.1, 4000, rng));
    VoxelHashMap::Neighbor nn;
    ASSERT_TRUE(map.match({0.13, 0.7, 0.9}, nn));
    EXPECT_TRUE(nn.planar);
    EXPECT_NEAR(std::abs(nn.normal.x()), 1.0, 0.02);
    EXPECT_NEAR(std::sqrt(nn.dist2), 0.03, 0.005);  // noise averaged out of the plane
    // Stored points stay bounded per voxel
    EXPECT_LE(map.pointCount(), map.voxelCount() * 20);
    EXPECT_FALSE(map.match({5, 5, 5}, nn));
}

TEST(VoxelHashMap, one_scan_line_across_a_wall_is_no_floor_plane) {
    // A ring crossing a wall 5 m ahead: a horizontal line, widened along the beam by the 1 cm
    // range noise, many sweeps of it. Thin in z, so it used to pass as a horizontal plane and
    // pin roll/pitch to the ring's height; a second ring 10 cm higher makes it a real (wall) plane.
    std::mt19937 rng(5);
    std::normal_distribution<double> noise(0.0, 0.01);
    std::uniform_real_distribution<double> along(0.0, 0.2);
    auto ring = [&](double z, int n) {
        Points out;
        for (int i = 0; i < n; ++i) out.emplace_back(5.1 + noise(rng), along(rng), z + 0.002 * noise(rng));
        return out;
    };
    VoxelMapConfig cfg{0.2, 20, 30.0};
    cfg.min_plane_spread = 0.03;  // as LidarOdometry uses it
    VoxelHashMap map(cfg);
    for (int sweep = 0; sweep < 20; ++sweep) map.addPoints(ring(0.05, 4));
    VoxelHashMap::Neighbor nn;
    ASSERT_TRUE(map.match({5.1, 0.1, 0.05}, nn));
    EXPECT_FALSE(nn.planar) << "normal " << nn.normal.transpose();
    for (int sweep = 0; sweep < 20; ++sweep) map.addPoints(ring(0.15, 4));
    ASSERT_TRUE(map.match({5.1, 0.1, 0.1}, nn));
    ASSERT_TRUE(nn.planar);
    EXPECT_GT(std::abs(nn.normal.x()), 0.95) << "normal " << nn.normal.transpose();
}

TEST(VoxelHashMap, far_voxels_are_dropped) {
    std::mt19937 rng(4);
    VoxelHashMap map({0.5, 20, 10.0});
    map.addPoints(wall(0.0, 500, rng));
    map.addPoints(wall(20.0, 500, rng));
    const std::size_t both = map.voxelCount();
    map.removeFarFrom(Eigen::Vector3d::Zero());
    EXPECT_LT(map.voxelCount(), both);
    VoxelHashMap::Neighbor nn;
    EXPECT_FALSE(map.match({20.0, 1, 1}, nn));
    EXPECT_TRUE(map.match({0.0, 1, 1}, nn));
}

TEST(VoxelHashMap, over_its_point_budget_the_map_keeps_the_voxels_nearest_the_sensor) {
    std::mt19937 rng(5);
    VoxelMapConfig cfg;
    cfg.voxel_size = 0.5;
    cfg.max_distance = 100.0;
    cfg.max_points = 3000;
    VoxelHashMap map(cfg);
    // Walls every 5 m along x, as a long walk leaves them behind
    for (int k = 0; k < 10; ++k) map.addPoints(wall(5.0 * k, 2000, rng));
    const std::size_t before = map.pointCount();
    ASSERT_GT(before, cfg.max_points);
    map.removeFarFrom(Eigen::Vector3d(45.0, 1.0, 1.0));  // the sensor at the last wall
    EXPECT_LE(map.pointCount(), cfg.max_points);
    EXPECT_GT(map.pointCount(), cfg.max_points / 2);
    EXPECT_EQ(map.pointCount(), map.points().size());  // the running count is the stored one
    VoxelHashMap::Neighbor nn;
    EXPECT_TRUE(map.match({45.0, 1, 1}, nn));   // near the sensor: kept
    EXPECT_FALSE(map.match({0.0, 1, 1}, nn));   // the first wall, 45 m back: dropped
    // Within budget again: nothing more goes
    const std::size_t kept = map.pointCount();
    map.removeFarFrom(Eigen::Vector3d(45.0, 1.0, 1.0));
    EXPECT_EQ(map.pointCount(), kept);
}

// A sweep taken while the sensor turns and pitches: alignSweep recovers both the pose
// offset and the twist across the sweep that a constant-velocity deskew would miss.
TEST(SweepRegistration, recovers_pose_and_in_sweep_twist) {
    const SyntheticScene scene = SyntheticScene::room();
    const Eigen::Vector3d w(0.1, 0.4, 0.5), v(0.3, 0.1, 0.05);  // rad/s, m/s (body)
    Vector6d twist;
    twist << v, w;
    Pose3 base = Pose3::Identity();
    base.translation() = Eigen::Vector3d(0.5, 0.3, 1.0);
    auto traj = [&](double t) { return base * exp((t - 0.05) * twist); };
    std::mt19937 rng(5);
    // Map from a still sensor at the reference pose
    VoxelHashMap map({0.3, 20, 30.0});
    ScanPattern pattern;
    for (int k = 0; k < 3; ++k) {
        const PointCloud still = test::simulateSweep(scene, [&](double) { return base; }, 0.0, pattern, rng);
        Points pts;
        for (const auto& p : still.points) pts.push_back(base * p.cast<double>());
        map.addPoints(pts);
    }
    const PointCloud sweep = test::simulateSweep(scene, traj, 0.0, pattern, rng);
    FilteredSweep f = voxelDownsample(filterSweep(sweep, {}), 0.3);
    for (double& t : f.times) t -= 0.05;
    Pose3 guess = base;
    guess.translation() += Eigen::Vector3d(0.08, -0.05, 0.02);
    guess.linear() = guess.linear() * expSO3({0.0, 0.0, 0.03});
    SweepIcpConfig cfg;
    cfg.solve_twist = true;
    cfg.max_iterations = 30;
    const SweepIcpResult r = alignSweep(f.points, f.times, map, guess, Vector6d::Zero(), 0.5, 0.1, cfg);
    EXPECT_LT((r.pose.translation() - base.translation()).norm(), 0.01);
    EXPECT_LT(logSO3(r.pose.linear().transpose() * base.linear()).norm(), 0.006);
    EXPECT_LT((r.twist.tail<3>() - w).norm(), 0.15) << r.twist.transpose();
    EXPECT_GT(r.fitness, 0.9);
    EXPECT_GT(r.structure_fitness, 0.9);
}

// How evenly the floor tells roll and pitch (SweepIcpResult::floor_isotropy, which decides
// whether a young map's floor may hold the tilt): a room's floor is seen all round, the 2 m
// corridor's is a strip along it.
TEST(SweepRegistration, reports_how_evenly_the_floor_tells_roll_and_pitch) {
    auto isotropyAt = [](const SyntheticScene& scene, const Pose3& at) {
        std::mt19937 rng(3);
        VoxelHashMap map({0.3, 20, 30.0});
        const ScanPattern pattern;
        auto still = [&](double) { return at; };
        for (int k = 0; k < 3; ++k) {
            const PointCloud sweep = test::simulateSweep(scene, still, 0.0, pattern, rng);
            Points pts;
            for (const auto& p : sweep.points) pts.push_back(at * p.cast<double>());
            map.addPoints(pts);
        }
        const PointCloud sweep = test::simulateSweep(scene, still, 0.0, pattern, rng);
        const FilteredSweep f = voxelDownsample(filterSweep(sweep, {}), 0.3);
        SweepIcpConfig cfg;
        cfg.solve_twist = false;
        return alignSweep(f.points, f.times, map, at, Vector6d::Zero(), 0.5, 0.1, cfg).floor_isotropy;
    };
    const auto room = isotropyAt(SyntheticScene::room(), test::roomTrajectory(0.0));
    const auto corridor = isotropyAt(SyntheticScene::corridorLoop(), test::corridorTrajectory(0.0));
    ASSERT_TRUE(room && corridor);
    std::printf("floor isotropy: room %.2f, corridor %.2f\n", *room, *corridor);
    EXPECT_GT(*room, 0.3);
    EXPECT_LT(*corridor, 0.25);
    EXPECT_LE(*room, 1.0);
    // No floor under the sensor (too few floor matches): no figure
    VoxelHashMap wall_map({0.3, 20, 30.0});
    std::mt19937 rng(4);
    const Points w = wall(3.0, 400, rng);
    wall_map.addPoints(w);
    std::vector<double> times(w.size(), 0.0);
    EXPECT_FALSE(alignSweep(w, times, wall_map, Pose3::Identity(), Vector6d::Zero(), 0.5, 0.1, {}).floor_isotropy);
}

TEST(SweepRegistration, empty_input_returns_the_guess) {
    VoxelHashMap map;
    Pose3 guess = Pose3::Identity();
    guess.translation().x() = 1;
    const SweepIcpResult r = alignSweep({}, {}, map, guess, Vector6d::Zero(), 1.0, 0.3, {});
    EXPECT_TRUE(r.pose.isApprox(guess));
    EXPECT_EQ(r.fitness, 0);
}

}  // namespace
}  // namespace sitewalk::core::slam
