#pragma once
// Runs SlamSystem over a recorded LiDAR sequence and measures it against ground truth: the
// one home of the figures `sitewalk-bench slam` (simulated walks) and `sitewalk-cli slam`
// (datasets on disk) print, so both compute ATE/RTE the same way. The caller owns the
// sweeps and hands them over one at a time (a public sequence need not fit in memory).
// One thread per SlamRun.
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "core/slam/slam_system.hpp"
#include "core/slam/trajectory_error.hpp"
#include "core/types/point_cloud.hpp"
#include "core/types/pose.hpp"

namespace sitewalk::core::dataset {

// A pose at a time (odometry: odom <- base; ground truth: world <- base or world <- lidar).
struct PoseSample {
    Timestamp t;
    Pose3 pose = Pose3::Identity();
};
using PoseSamples = std::vector<PoseSample>;

// The pose at `t`, interpolated between the samples around it (sorted by time, not empty);
// before the first or after the last: that sample.
Pose3 poseAtTime(const PoseSamples& samples, Timestamp t);
// The odometry at a share `u` of the sweep's firing span: 0 its first firing, 0.5 its
// middle (the time its pose refers to), 1 its last. Interpolated between the state samples,
// not between a sweep's ends: across 0.1 s that chord cuts the 2 Hz gait's pitch and bob.
Pose3 odometryInSweep(const PoseSamples& odometry, const PointCloud& sweep, double u);

// What the odometry is given besides the sweep: nothing (LiDAR alone), the robot's leg
// odometry + IMU as the console and the navigation driver pass it, or an IMU's attitude
// alone (the rotation of the odometry samples, their translation dropped: the Unitree L1's
// own IMU on rt/utlidar/imu, no leg odometry).
enum class SlamInputs { LidarOnly, WithOdometry, WithImu };

// The error figures under the names `sitewalk-bench slam --json` and `sitewalk-cli slam --json` print.
nlohmann::json errorJson(const slam::TrajectoryError& e);

class SlamRun {
public:
    // `odometry` (odom <- base, the state rate) must outlive the run; it is read only
    // with SlamInputs::WithOdometry or WithImu and must then not be empty.
    SlamRun(const slam::SlamConfig& config, SlamInputs inputs, const PoseSamples* odometry = nullptr);

    slam::SlamUpdate process(const PointCloud& sweep);
    // The estimate against `truth_at` (world <- base) at every processed sweep's time, both
    // trajectories from their first pose.
    slam::TrajectoryError error(const std::function<Pose3(Timestamp)>& truth_at) const;
    const slam::SlamSystem& system() const { return system_; }
    const std::vector<Timestamp>& stamps() const { return stamps_; }

private:
    slam::SlamSystem system_;
    SlamInputs inputs_;
    const PoseSamples* odometry_;
    std::vector<Timestamp> stamps_;  // of the processed sweeps' poses
};

}  // namespace sitewalk::core::dataset
