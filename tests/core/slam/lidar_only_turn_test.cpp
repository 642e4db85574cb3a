// LiDAR alone (no leg odometry, no IMU) through the in-place turns at the start of the
// simulator's scene C (0 -> 46 degrees and back in place, gait vibration, 1 cm range noise):
// the case that keeps LiDAR-alone accuracy short of the goals. Bounds are generous (about
// twice what was measured), so they catch a regression, not noise.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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

    // Base poses relative to the first accepted sweep, against the truth the same way
    static Accuracy run(const OdometryConfig& cfg) {
        LidarOdometry odom(cfg);
        const Pose3 E = sequence_->lidarExtrinsic();
        odom.resetTo(E, true);
        Accuracy a;
        double se = 0, tilt2 = 0;
        int n = 0;
        Pose3 gt0inv = Pose3::Identity();
        for (const auto& sweep : sweeps_) {
            const OdometryResult r = odom.registerSweep(sweep);
            if (!r.accepted && n == 0) continue;
            if (r.state != TrackingState::Ok) ++a.not_ok;
            if (n == 0) gt0inv = sequence_->gtBasePoseAt(r.stamp).inverse();
            const Pose3 gt = gt0inv * sequence_->gtBasePoseAt(r.stamp), est = r.pose * E.inverse();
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

    static sim::SimSequence* sequence_;
    static std::vector<PointCloud> sweeps_;
};

sim::SimSequence* LidarOnlyTurn::sequence_ = nullptr;
std::vector<PointCloud> LidarOnlyTurn::sweeps_;

TEST_F(LidarOnlyTurn, in_place_turns_keep_the_lidar_alone_pose_within_bounds) {
    ASSERT_GT(sweeps_.size(), 150u);
    const Accuracy a = run(OdometryConfig{});
    // Measured (default config): ATE 0.061 m, end drift 0.21 m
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

TEST_F(LidarOnlyTurn, neighbour_planes_cut_the_error_the_scan_rings_cause_in_the_turns) {
    OdometryConfig with;
    with.neighbour_planes = true;
    const Accuracy a = run(with), base = run(OdometryConfig{});
    // Measured: ATE 0.038 m, end drift 0.058 m (0.061 / 0.21 without)
    EXPECT_LT(a.ate, 0.08);
    EXPECT_LT(a.end_drift, 0.15);
    EXPECT_LT(a.ate, base.ate);
    EXPECT_LT(a.end_drift, base.end_drift);
}

}  // namespace
}  // namespace sitewalk::core::slam
