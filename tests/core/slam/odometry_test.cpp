#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/slam/lidar_odometry.hpp"
#include "synthetic_scene.hpp"

namespace sitewalk::core::slam {
namespace {

using test::ScanPattern;
using test::SyntheticScene;

struct WalkResult {
    double worst = 0;
    TrackingState state = TrackingState::Initializing;
};

WalkResult walkRoom(int sweeps, const OdometryConfig& cfg) {
    const SyntheticScene scene = SyntheticScene::room();
    std::mt19937 rng(1);
    LidarOdometry odom(cfg);
    WalkResult run;
    double t0 = -1;
    for (int k = 0; k < sweeps; ++k) {
        const auto r = odom.registerSweep(test::simulateSweep(scene, test::roomTrajectory, 0.1 * k, ScanPattern{}, rng));
        EXPECT_TRUE(r.accepted) << k << " " << r.note;
        if (t0 < 0) t0 = r.stamp.seconds();
        const Pose3 truth = test::roomTrajectory(t0).inverse() * test::roomTrajectory(r.stamp.seconds());
        run.worst = std::max(run.worst, (r.pose.translation() - truth.translation()).norm());
    }
    run.state = odom.state();
    return run;
}

TEST(LidarOdometry, tracks_a_walk_through_a_room_within_six_centimetres) {
    const WalkResult run = walkRoom(60, {});
    EXPECT_LT(run.worst, 0.06);
    EXPECT_EQ(run.state, TrackingState::Ok);
}

// The robot's own odometry and IMU, here taken from the true trajectory: the motion since the
// previous sweep, the motion across the sweep (deskew) and "up" in the sensor frame.
MotionHints trueHints(double t, double period, bool first) {
    const double mid = t + 0.5 * period, last = t + period * (899.0 / 900.0);
    MotionHints h;
    if (!first) h.motion = test::roomTrajectory(mid - 0.1).inverse() * test::roomTrajectory(mid);
    h.sweep_motion = test::roomTrajectory(t).inverse() * test::roomTrajectory(last);
    h.up = test::roomTrajectory(mid).linear().transpose() * Eigen::Vector3d::UnitZ();
    return h;
}

TEST(LidarOdometry, the_robots_odometry_and_imu_tighten_tracking_to_three_centimetres) {
    const SyntheticScene scene = SyntheticScene::room();
    std::mt19937 rng(1);
    LidarOdometry odom;
    double t0 = -1, worst = 0, worst_tilt = 0;
    for (int k = 0; k < 60; ++k) {
        const double t = 0.1 * k;
        const auto r = odom.registerSweep(test::simulateSweep(scene, test::roomTrajectory, t, ScanPattern{}, rng),
                                          trueHints(t, 0.1, k == 0));
        ASSERT_TRUE(r.accepted) << k << " " << r.note;
        if (t0 < 0) t0 = r.stamp.seconds();
        const Pose3 truth = test::roomTrajectory(t0).inverse() * test::roomTrajectory(r.stamp.seconds());
        worst = std::max(worst, (r.pose.translation() - truth.translation()).norm());
        // Tilt error: the angle between the estimated and the true "up"
        const Eigen::Vector3d up_est = r.pose.linear().transpose() * test::roomTrajectory(t0).linear().transpose() *
                                       Eigen::Vector3d::UnitZ();
        const Eigen::Vector3d up_true = truth.linear().transpose() * test::roomTrajectory(t0).linear().transpose() *
                                        Eigen::Vector3d::UnitZ();
        worst_tilt = std::max(worst_tilt, std::acos(std::clamp(up_est.dot(up_true), -1.0, 1.0)));
    }
    EXPECT_LT(worst, 0.03);
    EXPECT_LT(worst_tilt, 0.2 * 3.14159 / 180);
    EXPECT_EQ(odom.state(), TrackingState::Ok);
}

// LiDAR alone, a young map is one standing view whose scan lines hold roll and pitch where that
// view had them; while the sensor is near where the map began and the floor is seen all round,
// the floor holds the tilt (OdometryConfig::young_floor_share). Not in a corridor, whose strip
// of floor tells roll worse than its walls, not with the IMU's "up", and not once the map has
// grown past young_map_distance.
TEST(LidarOdometry, a_young_maps_floor_holds_the_tilt_in_a_room_not_in_a_corridor_nor_with_the_imu) {
    auto held = [](const SyntheticScene& scene, const test::Trajectory& trajectory, int sweeps, bool imu,
                   double* beyond_young = nullptr) {
        std::mt19937 rng(2);
        LidarOdometry odom;
        int count = 0;
        for (int k = 0; k < sweeps; ++k) {
            const double t = 0.1 * k;
            const PointCloud sweep = test::simulateSweep(scene, trajectory, t, ScanPattern{}, rng);
            const auto r = imu ? odom.registerSweep(sweep, trueHints(t, 0.1, k == 0)) : odom.registerSweep(sweep);
            EXPECT_TRUE(r.accepted) << k << " " << r.note;
            count += r.floor_held_tilt;
            const double from_start = (trajectory(t).translation() - trajectory(0).translation()).norm();
            if (beyond_young && from_start > odom.config().young_map_distance + 0.3 && r.floor_held_tilt)
                *beyond_young = from_start;
        }
        return count;
    };
    const SyntheticScene room = SyntheticScene::room();
    double held_at = 0;
    const int walked = 140;  // 14 s at 0.5 m/s, 7 m: well past the 3 m of a young map
    const int in_room = held(room, test::roomTrajectory, walked, false, &held_at);
    EXPECT_GT(in_room, 30);
    EXPECT_LT(in_room, walked - 20);
    EXPECT_EQ(held_at, 0) << "the floor still held the tilt " << held_at << " m from the start";
    EXPECT_EQ(held(room, test::roomTrajectory, 30, true), 0);
    EXPECT_EQ(held(SyntheticScene::corridorLoop(), test::corridorTrajectory, 30, false), 0);
}

class OdometryBadInput : public ::testing::Test {
protected:
    PointCloud sweepAt(double t) { return test::simulateSweep(scene, still, t, ScanPattern{}, rng); }
    static Pose3 still(double) {
        Pose3 T = Pose3::Identity();
        T.translation() = Eigen::Vector3d(0.5, 0.2, 0.45);
        return T;
    }
    SyntheticScene scene = SyntheticScene::room();
    std::mt19937 rng{7};
    LidarOdometry odom;
};

TEST_F(OdometryBadInput, empty_and_non_finite_sweeps_are_skipped_as_degraded) {
    ASSERT_TRUE(odom.registerSweep(sweepAt(0.0)).accepted);
    PointCloud empty;
    empty.stamp = Timestamp::fromSeconds(0.1);
    const auto r1 = odom.registerSweep(empty);
    EXPECT_FALSE(r1.accepted);
    EXPECT_EQ(r1.state, TrackingState::Degraded);
    PointCloud bad = sweepAt(0.2);
    for (std::size_t i = 0; i < bad.size(); ++i)
        bad.points[i] = Eigen::Vector3f::Constant(i % 2 ? std::numeric_limits<float>::quiet_NaN()
                                                        : std::numeric_limits<float>::infinity());
    EXPECT_FALSE(odom.registerSweep(bad).accepted);
    // Half the points broken: the rest still tracks
    PointCloud half = sweepAt(0.3);
    for (std::size_t i = 0; i < half.size(); i += 2) half.points[i].x() = std::numeric_limits<float>::quiet_NaN();
    const auto r3 = odom.registerSweep(half);
    EXPECT_TRUE(r3.accepted);
    EXPECT_TRUE(r3.pose.translation().allFinite());
    EXPECT_LT(r3.pose.translation().norm(), 0.05);
}

TEST_F(OdometryBadInput, an_older_sweep_is_ignored_and_changes_nothing) {
    ASSERT_TRUE(odom.registerSweep(sweepAt(1.0)).accepted);
    ASSERT_TRUE(odom.registerSweep(sweepAt(1.1)).accepted);
    const Pose3 before = odom.pose();
    const auto r = odom.registerSweep(sweepAt(0.5));
    EXPECT_FALSE(r.accepted);
    EXPECT_FALSE(r.note.empty());
    EXPECT_TRUE(odom.pose().isApprox(before));
    EXPECT_TRUE(odom.registerSweep(sweepAt(1.2)).accepted);
}

TEST_F(OdometryBadInput, a_frozen_sensor_repeating_its_sweep_is_reported) {
    PointCloud s = sweepAt(0.0);
    ASSERT_TRUE(odom.registerSweep(s).accepted);
    s.stamp = Timestamp::fromSeconds(0.1);
    const auto r = odom.registerSweep(s);
    EXPECT_FALSE(r.accepted);
    EXPECT_EQ(r.state, TrackingState::Degraded);
}

TEST_F(OdometryBadInput, a_sweep_from_elsewhere_is_reported_as_not_ok_without_crashing) {
    for (int k = 0; k < 3; ++k) ASSERT_TRUE(odom.registerSweep(sweepAt(0.1 * k)).accepted);
    // A different world entirely: nothing matches
    const SyntheticScene corridor = SyntheticScene::corridorLoop();
    TrackingState last = TrackingState::Ok;
    for (int k = 3; k < 8; ++k) {
        const auto r = odom.registerSweep(
            test::simulateSweep(corridor, test::corridorTrajectory, 0.1 * k + 30, ScanPattern{}, rng));
        EXPECT_TRUE(r.pose.matrix().allFinite());
        last = r.state;
    }
    EXPECT_NE(last, TrackingState::Ok);
}

TEST_F(OdometryBadInput, broken_time_stamps_inside_a_sweep_do_not_break_tracking) {
    ASSERT_TRUE(odom.registerSweep(sweepAt(0.0)).accepted);
    PointCloud s = sweepAt(0.1);
    for (std::size_t i = 0; i < s.size(); i += 3)
        s.time_offset[i] = i % 2 ? std::numeric_limits<float>::quiet_NaN() : -1e9f;
    const auto r = odom.registerSweep(s);
    EXPECT_TRUE(r.accepted);
    EXPECT_LT(r.pose.translation().norm(), 0.05);
}

TEST_F(OdometryBadInput, a_sudden_jump_is_not_reported_as_ok_and_tracking_resumes) {
    for (int k = 0; k < 3; ++k) ASSERT_TRUE(odom.registerSweep(sweepAt(0.1 * k)).accepted);
    // The robot is carried 1.5 m and turned 40 degrees between two sweeps
    auto moved = [](double) {
        Pose3 T = still(0);
        T.translation() += Eigen::Vector3d(1.5, -0.8, 0);
        T.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        return T;
    };
    std::vector<TrackingState> states;
    for (int k = 3; k < 10; ++k) {
        const auto r = odom.registerSweep(test::simulateSweep(scene, moved, 0.1 * k, ScanPattern{}, rng));
        EXPECT_TRUE(r.pose.matrix().allFinite());
        states.push_back(r.state);
    }
    // Either the wide retry found the new pose, or the jump is flagged; never silently wrong
    const Pose3 truth = still(0).inverse() * moved(0);
    const double err = (odom.pose().translation() - truth.translation()).norm();
    if (err > 0.1) EXPECT_NE(states.back(), TrackingState::Ok) << err;
    else EXPECT_EQ(states.back(), TrackingState::Ok);
}

TEST(LidarOdometry, a_bare_floor_is_flagged_not_trusted) {
    // Only a floor in view: x, y and yaw are unobservable
    SyntheticScene floor;
    floor.boxes.push_back({{-50, -50, 0}, {50, 50, 10}, true});
    floor.boxes[0].hi.z() = 1000;  // no ceiling within range
    auto walk = [](double t) {
        Pose3 T = Pose3::Identity();
        T.translation() = Eigen::Vector3d(0.5 * t, 0, 0.45);
        return T;
    };
    ScanPattern low;
    low.max_elevation_deg = -5;  // every ray hits the floor
    std::mt19937 rng(2);
    LidarOdometry odom;
    OdometryResult r;
    for (int k = 0; k < 5; ++k) r = odom.registerSweep(test::simulateSweep(floor, walk, 0.1 * k, low, rng));
    EXPECT_TRUE(r.pose.matrix().allFinite());
    EXPECT_NEAR(r.pose.translation().z(), 0.0, 0.05);  // height is still observed
    EXPECT_EQ(r.state, TrackingState::Degraded);
    EXPECT_EQ(r.note, "little but the floor in view");
}

}  // namespace
}  // namespace sitewalk::core::slam
