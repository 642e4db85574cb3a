// SLAM's front end on the Go2's built-in Unitree L1 (robot/sim/lidar_model: 2,160 points per
// 0.1 s cloud, non-repetitive, mostly floor), settings from core/slam/lidar_profile: LiDAR
// alone and with the L1's own IMU (its attitude, no leg odometry), on a short stretch of the
// simulator's scene A. Bounds are about twice what was measured: they catch a regression.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <vector>

#include "core/slam/lidar_odometry.hpp"
#include "core/slam/lidar_profile.hpp"
#include "robot/sim/sim_sequence.hpp"

namespace sitewalk::core::slam {
namespace {

namespace sim = robot::sim;

struct L1Walk {
    std::unique_ptr<sim::SimSequence> sequence;
    std::vector<PointCloud> sweeps;
    std::vector<std::pair<Timestamp, Pose3>> attitude;  // the IMU's (odom <- base, translation dropped)
};

L1Walk walk(const char* scene, double seconds) {
    sim::SimSequenceConfig cfg;
    cfg.max_duration_s = seconds;
    cfg.sim.lidar_kind = sim::LidarKind::UnitreeL1;
    L1Walk w;
    w.sequence = std::make_unique<sim::SimSequence>(sim::loadSceneShared(scene), cfg);
    while (auto s = w.sequence->next()) {
        w.sweeps.push_back(std::move(s->sweep.cloud));
        for (const auto& st : s->states) {
            Pose3 p = st.odom_pose;
            p.translation().setZero();
            w.attitude.emplace_back(st.stamp, p);
        }
    }
    return w;
}

Pose3 attitudeAt(const L1Walk& w, Timestamp t) {
    auto it = std::lower_bound(w.attitude.begin(), w.attitude.end(), t,
                               [](const auto& s, Timestamp v) { return s.first < v; });
    if (it == w.attitude.begin()) return it->second;
    if (it == w.attitude.end()) return w.attitude.back().second;
    const auto& a = *(it - 1);
    return interpolate(a.second, it->second, double(t.ns - a.first.ns) / double(std::max<std::int64_t>(1, it->first.ns - a.first.ns)));
}

struct Accuracy {
    double ate = 0;
    int not_ok = 0;
};

// Base poses relative to the first accepted sweep, against the truth the same way
Accuracy run(const L1Walk& w, bool imu, bool sparse_floor = true) {
    const Pose3 E = w.sequence->lidarExtrinsic();
    OdometryConfig cfg = slamConfigFor(LidarProfile::UnitreeL1, E).odometry;
    cfg.sweep_icp.sparse_floor_planes = sparse_floor;
    LidarOdometry odom(cfg);
    odom.resetTo(E, true);
    Accuracy a;
    double se = 0;
    int n = 0;
    Pose3 gt0inv = Pose3::Identity();
    std::optional<Pose3> last_mid;
    for (const auto& sweep : w.sweeps) {
        MotionHints hints;
        if (imu && !sweep.time_offset.empty()) {
            const double span = *std::max_element(sweep.time_offset.begin(), sweep.time_offset.end());
            const Pose3 first = attitudeAt(w, sweep.stamp), last = attitudeAt(w, sweep.stamp + span),
                        mid = attitudeAt(w, sweep.stamp + 0.5 * span);
            hints.attitude_only = true;
            hints.sweep_motion = E.inverse() * (first.inverse() * last) * E;
            if (last_mid) hints.motion = E.inverse() * (last_mid->inverse() * mid) * E;
            hints.up = (mid.linear() * E.linear()).transpose() * Eigen::Vector3d::UnitZ();
            last_mid = mid;
        }
        const OdometryResult r = odom.registerSweep(sweep, hints);
        if (!r.accepted && n == 0) continue;
        if (r.state != TrackingState::Ok) ++a.not_ok;
        if (n == 0) gt0inv = w.sequence->gtBasePoseAt(r.stamp).inverse();
        const Pose3 gt = gt0inv * w.sequence->gtBasePoseAt(r.stamp), est = r.pose * E.inverse();
        se += (est.translation() - gt.translation()).squaredNorm();
        ++n;
    }
    a.ate = n ? std::sqrt(se / n) : 1e9;
    return a;
}

}  // namespace

TEST(LidarL1Odometry, scene_a_from_the_lidar_alone_and_with_its_own_imu) {
    const L1Walk w = walk("A", 40);
    ASSERT_GT(w.sweeps.size(), 380u);
    const Accuracy alone = run(w, false), imu = run(w, true), points = run(w, false, false);
    std::printf("L1, scene A, 40 s: LiDAR alone ATE %.4f m (%d sweeps not ok), with its IMU %.4f m (%d); "
                "floor matched point to point %.3f m\n",
                alone.ate, alone.not_ok, imu.ate, imu.not_ok, points.ate);
    // Measured: LiDAR alone 0.049 m, with the IMU 0.037 m; the floor's sparse voxels matched
    // point to point held the estimate back where the map saw them (2.9 m)
    EXPECT_LT(alone.ate, 0.1);
    EXPECT_LT(imu.ate, 0.06);
    EXPECT_GT(points.ate, 5 * alone.ate);
}

}  // namespace sitewalk::core::slam
