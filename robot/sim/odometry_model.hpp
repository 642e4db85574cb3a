#pragma once
// Legged odometry and IMU as the Go2 reports them: odometry integrates the body velocity
// with a per-run scale error, a yaw-rate bias and white noise, so it drifts the way leg
// odometry does (about 1-3 % of distance, a few degrees per minute of turning); the IMU adds
// bias random walks and noise to the true angular rate and specific force. Deterministic
// given the seed. Stepped by SimWorld at the physics rate.
#include <Eigen/Core>
#include <random>

#include "core/types/pose.hpp"

namespace sitewalk::robot::sim {

struct OdometryNoise {
    double scale_sigma = 0.02;          // per-run scale error of vx, vy
    double yaw_bias_sigma = 0.001;      // rad/s, per-run yaw-rate bias (~3 deg/min)
    double velocity_noise = 0.02;       // m/s white noise (per sqrt(Hz) at 200 Hz steps)
    double yaw_rate_noise = 0.02;       // rad/s white noise
    double gyro_noise = 0.004;          // rad/s
    double gyro_bias_walk = 0.0002;     // rad/s/sqrt(s)
    double accel_noise = 0.05;          // m/s^2
    double accel_bias_walk = 0.002;     // m/s^2/sqrt(s)
};

class OdometryModel {
public:
    OdometryModel(OdometryNoise cfg, std::uint64_t seed, const core::Pose2& start);

    // dt, true body velocity (vx, vy), true yaw rate; true body pose for the IMU terms.
    void step(double dt, const Eigen::Vector2d& v_body, double yaw_rate, const core::Pose3& true_base);
    // Before the first step: the true height, roll and pitch of the robot standing still
    // (otherwise pose() starts at height 0 and the first step looks like a 0.3 m jump).
    void settle(const core::Pose3& true_base);

    const core::Pose2& planar() const { return odom_; }
    // The odometry frame pose with the true height, roll and pitch (the IMU knows those).
    core::Pose3 pose() const;
    const Eigen::Vector3d& gyro() const { return gyro_; }
    const Eigen::Vector3d& accel() const { return accel_; }
    Eigen::Vector3d rpy() const;
    double yawDrift() const { return yaw_drift_; }

private:
    OdometryNoise cfg_;
    std::mt19937_64 rng_;
    std::normal_distribution<double> n01_{0.0, 1.0};
    double scale_x_, scale_y_, yaw_bias_;
    core::Pose2 odom_;
    Eigen::Vector3d gyro_bias_ = Eigen::Vector3d::Zero(), accel_bias_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d gyro_ = Eigen::Vector3d::Zero(), accel_ = Eigen::Vector3d(0, 0, 9.81);
    core::Pose3 last_true_ = core::Pose3::Identity();
    Eigen::Vector3d last_vel_world_ = Eigen::Vector3d::Zero();
    bool have_last_ = false;
    double yaw_drift_ = 0;
    double height_ = 0, roll_ = 0, pitch_ = 0;
};

}  // namespace sitewalk::robot::sim
