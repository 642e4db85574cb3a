// LiDAR alone (no leg odometry, no IMU) through the in-place turns at the start of the
// simulator's scene C (0 -> 46 degrees and back in place, gait vibration, 1 cm range noise):
// the case that keeps LiDAR-alone accuracy short of the goals. Bounds are generous (about
// twice what was measured), so they catch a regression, not noise. And along the simulator's
// corridor (FR-079), where only the floor tells pitch.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/slam/lidar_odometry.hpp"
#include "robot/sim/sim_sequence.hpp"

namespace sitewalk::core::slam {
namespace {

namespace sim = robot::sim;

struct Accuracy {
    double ate = 0, end_drift = 0, max_yaw_error_deg = 0;
    double tilt_rms_deg = 0;  // roll and pitch error, RMS over both
    int not_ok = 0;
};

Accuracy runOn(sim::SimSequence& sequence, const std::vector<PointCloud>& sweeps, const OdometryConfig& cfg);

class LidarOnlyTurn : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        sim::SimSequenceConfig cfg;
        cfg.max_duration_s = 20;  // the turns are at 13-18 s
        sequence_ = new sim::SimSequence(sim::loadSceneShared("C"), cfg);
        while (auto s = sequence_->next()) sweeps_.push_back(std::move(s->sweep.cloud));
    }
    static void TearDownTestSuite() {
        delete sequence_;
        sequence_ = nullptr;
        sweeps_.clear();
    }

    static Accuracy run(const OdometryConfig& cfg) { return runOn(*sequence_, sweeps_, cfg); }

    static sim::SimSequence* sequence_;
    static std::vector<PointCloud> sweeps_;
};

// Base poses relative to the first accepted sweep, against the truth the same way
Accuracy runOn(sim::SimSequence& sequence, const std::vector<PointCloud>& sweeps, const OdometryConfig& cfg) {
    LidarOdometry odom(cfg);
    const Pose3 E = sequence.lidarExtrinsic();
    odom.resetTo(E, true);
    Accuracy a;
    double se = 0, tilt2 = 0;
    int n = 0;
    Pose3 gt0inv = Pose3::Identity();
    for (const auto& sweep : sweeps) {
        const OdometryResult r = odom.registerSweep(sweep);
        if (!r.accepted && n == 0) continue;
        if (r.state != TrackingState::Ok) ++a.not_ok;
        if (n == 0) gt0inv = sequence.gtBasePoseAt(r.stamp).inverse();
        const Pose3 gt = gt0inv * sequence.gtBasePoseAt(r.stamp), est = r.pose * E.inverse();
        const double e = (est.translation() - gt.translation()).norm();
        se += e * e;
        ++n;
        a.end_drift = e;
        const Eigen::Matrix3d R = gt.linear().transpose() * est.linear();
        a.max_yaw_error_deg = std::max(a.max_yaw_error_deg, std::abs(std::atan2(R(1, 0), R(0, 0))) * 57.2958);
        const double roll = std::atan2(R(2, 1), R(2, 2)), pitch = -std::asin(std::clamp(R(2, 0), -1.0, 1.0));
        tilt2 += 0.5 * (roll * roll + pitch * pitch);
    }
    a.ate = n ? std::sqrt(se / n) : 1e9;
    a.tilt_rms_deg = n ? std::sqrt(tilt2 / n) * 57.2958 : 1e9;
    return a;
}

sim::SimSequence* LidarOnlyTurn::sequence_ = nullptr;
std::vector<PointCloud> LidarOnlyTurn::sweeps_;

TEST_F(LidarOnlyTurn, in_place_turns_keep_the_lidar_alone_pose_within_bounds) {
    ASSERT_GT(sweeps_.size(), 150u);
    const Accuracy a = run(OdometryConfig{});
    // Measured (default config): ATE 0.012 m, end drift 0.009 m (0.061 / 0.21 before the plane
    // spread test, floor share and solved in-sweep twist)
    EXPECT_LT(a.ate, 0.12);
    EXPECT_LT(a.end_drift, 0.40);
    EXPECT_LT(a.max_yaw_error_deg, 5.0);
    EXPECT_LT(a.not_ok, 10);
}

TEST_F(LidarOnlyTurn, lidar_alone_follows_the_gaits_roll_and_pitch) {
    // The gait rolls +-2.5 deg and pitches +-1.5 deg (RMS 1.46 deg over both). LiDAR alone the
    // estimate used to keep the map's tilt, so its error was the gait's whole tilt (RMS 1.45 deg):
    // fake floor planes (one scan line widened by range noise) and the walls' many matches held
    // it. Bound: under 0.8 deg and under 0.7 x the old behaviour (no spread test, no floor share).
    const Accuracy a = run(OdometryConfig{});
    EXPECT_LT(a.tilt_rms_deg, 0.8);
    OdometryConfig old;
    old.sweep_icp.floor_share = 0;
    old.min_plane_spread = 0;
    EXPECT_LT(a.tilt_rms_deg, 0.7 * run(old).tilt_rms_deg);
}

TEST_F(LidarOnlyTurn, constant_velocity_deskew_stays_within_bounds_in_the_turns) {
    // The in-sweep twist taken from the last two sweeps instead of solved (as when the robot's
    // odometry gives no sweep motion and solve_twist is off). Measured: ATE 0.0097 m, end drift
    // 0.018 m.
    OdometryConfig cfg;
    cfg.sweep_icp.solve_twist = false;
    const Accuracy a = run(cfg);
    std::printf("constant-velocity deskew: ATE %.4f m, end drift %.4f m\n", a.ate, a.end_drift);
    EXPECT_LT(a.ate, 0.016);
    EXPECT_LT(a.end_drift, 0.03);
}

// Scene A, LiDAR alone, from the standing start into the walk. The map is then one standing
// view: its walls are single scan lines, matched point to point (1600 of ~2000 matches), which
// hold roll and pitch where that view had them. With the floor's extra weight capped at 100 the
// ~90 floor matches stayed under their share, the first walking sweeps kept the gait's roll
// (-0.8 deg at 2.2 s), grew it into the map, and the estimate carried a 0.45 deg tilt from
// then on (over the bench's 240 s: ATE 0.064 m, z -0.09 m 15 m from the start). Uncapped, about
// -0.3 deg stayed; while the map is young the floor now holds 0.95 of the tilt
// (OdometryConfig::young_floor_share).
TEST(LidarOnlyWalkStart, the_first_walking_sweeps_do_not_tilt_the_map) {
    sim::SimSequenceConfig cfg;
    cfg.max_duration_s = 30;
    sim::SimSequence sequence(sim::loadSceneShared("A"), cfg);
    std::vector<PointCloud> sweeps;
    while (auto s = sequence.next()) sweeps.push_back(std::move(s->sweep.cloud));
    ASSERT_GT(sweeps.size(), 280u);
    const Accuracy a = runOn(sequence, sweeps, OdometryConfig{});
    OdometryConfig walls_too;  // the floor's share of the tilt as anywhere else (no young-map boost)
    walls_too.young_floor_share = 0;
    const Accuracy w = runOn(sequence, sweeps, walls_too);
    std::printf("scene A 30 s LiDAR alone: ATE %.4f m tilt %.2f deg (without the young map's floor: %.4f m %.2f deg)\n",
                a.ate, a.tilt_rms_deg, w.ate, w.tilt_rms_deg);
    // Measured: tilt RMS 0.14 deg, ATE 0.008 m; without the young map's floor share 0.23 deg,
    // 0.010 m (and with the floor gain capped at 100: 0.36 deg, 0.013 m)
    EXPECT_LT(a.tilt_rms_deg, 0.2);
    EXPECT_LT(a.tilt_rms_deg, 0.8 * w.tilt_rms_deg);
    EXPECT_LT(a.ate, 0.03);
    EXPECT_LT(a.not_ok, 10);
}

// The simulator's corridor, LiDAR alone: walls on both sides, so only the floor tells pitch.
// The gait pitches at 2 Hz (up to ~19 deg/s); the velocity between the last two sweeps is
// 0.1 s late, and deskewing with it grew a gait-rate pitch wobble of the map (+-1.5 deg).
TEST(LidarOnlyCorridor, solving_the_in_sweep_twist_follows_the_gaits_pitch_along_the_corridor) {
    sim::SimSequenceConfig cfg;
    cfg.max_duration_s = 60;  // the bench's window
    sim::SimSequence sequence(sim::loadSceneShared("corridor"), cfg);
    std::vector<PointCloud> sweeps;
    while (auto s = sequence.next()) sweeps.push_back(std::move(s->sweep.cloud));
    ASSERT_GT(sweeps.size(), 550u);
    const Accuracy solved = runOn(sequence, sweeps, OdometryConfig{});
    OdometryConfig constant_velocity;
    constant_velocity.sweep_icp.solve_twist = false;
    const Accuracy cv = runOn(sequence, sweeps, constant_velocity);
    // Measured: solved twist ATE 0.008 m, tilt RMS 0.13 deg; constant-velocity deskew 0.022 m,
    // 0.91 deg (0.012 / 0.17 and 0.044 / 1.14 at floor share 0.3). Goal (#5): ATE <= 0.03 m
    // LiDAR alone.
    EXPECT_LT(solved.ate, 0.03);
    EXPECT_LT(solved.tilt_rms_deg, 0.4);
    EXPECT_LT(solved.ate, 0.7 * cv.ate);
    EXPECT_LT(solved.tilt_rms_deg, 0.5 * cv.tilt_rms_deg);
    EXPECT_LT(solved.not_ok, 10);
    std::printf("corridor 60 s LiDAR alone: solved twist ATE %.4f m tilt %.2f deg; constant velocity %.4f m %.2f deg\n",
                solved.ate, solved.tilt_rms_deg, cv.ate, cv.tilt_rms_deg);
}

// Two minutes along the same corridor: at floor share 0.3 the estimate lost pitch at 78 s
// (one poorly matched sweep grown into the map; ATE 0.063 m, tilt RMS 1.4 deg over 120 s).
TEST(LidarOnlyCorridor, the_floor_holds_the_pitch_for_two_minutes) {
    sim::SimSequenceConfig cfg;
    cfg.max_duration_s = 120;
    sim::SimSequence sequence(sim::loadSceneShared("corridor"), cfg);
    std::vector<PointCloud> sweeps;
    while (auto s = sequence.next()) sweeps.push_back(std::move(s->sweep.cloud));
    ASSERT_GT(sweeps.size(), 1150u);
    const Accuracy a = runOn(sequence, sweeps, OdometryConfig{});
    // Measured: ATE 0.012 m, tilt RMS 0.12 deg
    EXPECT_LT(a.ate, 0.03);
    EXPECT_LT(a.tilt_rms_deg, 0.4);
    EXPECT_LT(a.not_ok, 10);
    std::printf("corridor 120 s LiDAR alone: ATE %.4f m tilt %.2f deg\n", a.ate, a.tilt_rms_deg);
}

// The whole route (out 30 m, the 180 deg turn, back): stopped at 30 iterations the sweeps kept
// part of the gait's pitch error from ~175 s on, and after the turn sweeps 5 deg / 0.2 m off grew
// into the map (ATE 0.081 m, tilt RMS 3.2 deg; pitch 18-22 deg at 230-240 s).
TEST(LidarOnlyCorridor, the_whole_route_and_its_180_degree_turn_keep_the_pitch) {
    sim::SimSequenceConfig cfg;
    cfg.max_duration_s = 240;  // the bench's default
    sim::SimSequence sequence(sim::loadSceneShared("corridor"), cfg);
    std::vector<PointCloud> sweeps;
    while (auto s = sequence.next()) sweeps.push_back(std::move(s->sweep.cloud));
    ASSERT_GT(sweeps.size(), 2350u);
    const Accuracy a = runOn(sequence, sweeps, OdometryConfig{});
    // Measured: ATE 0.020 m, tilt RMS 0.11 deg (twist_iterations 30: 0.081 m, 3.2 deg)
    EXPECT_LT(a.ate, 0.03);
    EXPECT_LT(a.tilt_rms_deg, 0.4);
    EXPECT_LT(a.not_ok, 10);
    std::printf("corridor 240 s LiDAR alone: ATE %.4f m tilt %.2f deg\n", a.ate, a.tilt_rms_deg);
}

}  // namespace
}  // namespace sitewalk::core::slam
