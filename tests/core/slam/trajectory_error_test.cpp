// The bench's accuracy figures on trajectories whose errors are known by construction.
#include <gtest/gtest.h>

#include <cmath>

#include "core/slam/trajectory_error.hpp"

namespace sitewalk::core::slam {
namespace {

constexpr double kDeg = M_PI / 180.0;

// An L-shaped walk: 20 m east, then 10 m north, a pose every 0.1 m, heading along the path
std::vector<Pose3> walk() {
    std::vector<Pose3> poses;
    for (int i = 0; i <= 300; ++i) {
        Pose3 p = Pose3::Identity();
        if (i <= 200) {
            p.translation() = Eigen::Vector3d(0.1 * i, 0, 0);
        } else {
            p.translation() = Eigen::Vector3d(20, 0.1 * (i - 200), 0);
            p.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        }
        poses.push_back(p);
    }
    return poses;
}

TEST(TrajectoryError, an_exact_estimate_has_no_error) {
    const auto truth = walk();
    const TrajectoryError e = trajectoryError(truth, truth);
    EXPECT_EQ(e.poses, truth.size());
    EXPECT_NEAR(e.ate_m, 0, 1e-12);
    EXPECT_NEAR(e.ate_aligned_m, 0, 1e-9);
    EXPECT_NEAR(e.rte_percent, 0, 1e-9);
    EXPECT_NEAR(e.tilt_rms_deg, 0, 1e-9);
    EXPECT_NEAR(e.path_m, 30.0, 1e-9);
    EXPECT_DOUBLE_EQ(e.rte_segment_m, 10.0);
    EXPECT_GT(e.rte_segments, 150u);
}

TEST(TrajectoryError, a_tilt_kept_from_the_start_counts_when_anchored_and_drops_out_when_aligned) {
    // The whole estimate rolled 0.3 deg about the start: the map frame tilted, as LiDAR alone
    // can leave it. Anchored, height error grows with the distance from the start.
    const auto truth = walk();
    const Pose3 tilt(Eigen::AngleAxisd(0.3 * kDeg, Eigen::Vector3d::UnitX()));
    const Pose3 pitch(Eigen::AngleAxisd(0.3 * kDeg, Eigen::Vector3d::UnitY()));
    std::vector<Pose3> est;
    for (const Pose3& p : truth) est.push_back(tilt * pitch * p);
    const TrajectoryError e = trajectoryError(est, truth);
    // Only the northward leg (y = 0..10 m) leaves the roll axis: z error 0.3 deg * y there,
    // and the pitch moves the points x m out by 0.3 deg * x. RMS over the walk ~ 0.07 m.
    EXPECT_GT(e.ate_m, 0.05);
    EXPECT_LT(e.ate_aligned_m, 1e-9);
    EXPECT_NEAR(e.end_drift_m, (est.back().translation() - truth.back().translation()).norm(), 1e-12);
    // The end (20, 10): the roll lifts it 10 m * 0.3 deg, the pitch lowers it 20 m * 0.3 deg
    EXPECT_NEAR(e.end_drift_m, 10 * std::sin(0.3 * kDeg), 1e-3);
    EXPECT_NEAR(e.tilt_rms_deg, 0.3, 0.01);
    // Motion relative to the base is untouched by tilting the whole map: RTE does not see it
    EXPECT_NEAR(e.rte_percent, 0, 1e-9);
}

TEST(TrajectoryError, drift_along_the_route_stays_after_alignment) {
    // Scale drift of 1 %: no rigid fit removes it
    const auto truth = walk();
    std::vector<Pose3> est = truth;
    for (Pose3& p : est) p.translation() *= 1.01;
    const TrajectoryError e = trajectoryError(est, truth);
    EXPECT_GT(e.ate_m, 0.1);
    EXPECT_GT(e.ate_aligned_m, 0.02);
    EXPECT_LT(e.ate_aligned_m, e.ate_m);
    // 1 % of each segment's chord: the whole segment on a straight leg, less across the corner
    EXPECT_GT(e.rte_percent, 0.8);
    EXPECT_LE(e.rte_percent, 1.0 + 1e-9);
    EXPECT_NEAR(e.end_drift_m, 0.01 * std::hypot(20.0, 10.0), 1e-9);
}

TEST(TrajectoryError, a_short_path_uses_half_its_length_for_rte_and_too_few_poses_give_zeros) {
    auto truth = walk();
    truth.resize(41);  // 4 m
    const TrajectoryError e = trajectoryError(truth, truth);
    EXPECT_NEAR(e.rte_segment_m, 2.0, 1e-9);
    EXPECT_GT(e.rte_segments, 0u);
    const TrajectoryError none = trajectoryError({Pose3::Identity()}, {Pose3::Identity()});
    EXPECT_EQ(none.poses, 0u);
    EXPECT_EQ(none.ate_m, 0);
    // Lengths that differ: the shorter one sets how many pairs count
    const auto full = walk();
    EXPECT_EQ(trajectoryError(truth, full).poses, truth.size());
}

}  // namespace
}  // namespace sitewalk::core::slam
