#include "robot/sim/odometry_model.hpp"

#include <cmath>

namespace sitewalk::robot::sim {

OdometryModel::OdometryModel(OdometryNoise cfg, std::uint64_t seed, const core::Pose2& start)
    : cfg_(cfg), rng_(seed), odom_(start) {
    scale_x_ = 1.0 + cfg_.scale_sigma * n01_(rng_);
    scale_y_ = 1.0 + cfg_.scale_sigma * n01_(rng_);
    yaw_bias_ = cfg_.yaw_bias_sigma * n01_(rng_);
}

void OdometryModel::step(double dt, const Eigen::Vector2d& v, double yaw_rate, const core::Pose3& T) {
    if (dt <= 0) return;
    const double sq = 1.0 / std::sqrt(dt * 200.0);  // noise levels are quoted for 200 Hz steps
    const bool moving = v.norm() > 1e-4 || std::abs(yaw_rate) > 1e-4;
    const double vx = v.x() * scale_x_ + (moving ? cfg_.velocity_noise * sq * n01_(rng_) * 0.1 : 0);
    const double vy = v.y() * scale_y_ + (moving ? cfg_.velocity_noise * sq * n01_(rng_) * 0.1 : 0);
    const double wz = yaw_rate + (moving ? yaw_bias_ + cfg_.yaw_rate_noise * sq * n01_(rng_) * 0.1 : 0);
    const double yaw_mid = odom_.yaw + 0.5 * wz * dt;
    odom_.x += (std::cos(yaw_mid) * vx - std::sin(yaw_mid) * vy) * dt;
    odom_.y += (std::sin(yaw_mid) * vx + std::cos(yaw_mid) * vy) * dt;
    odom_.yaw = core::wrapAngle(odom_.yaw + wz * dt);

    // IMU from the true motion.
    const double sdt = std::sqrt(dt);
    for (int k = 0; k < 3; ++k) {
        gyro_bias_[k] += cfg_.gyro_bias_walk * sdt * n01_(rng_);
        accel_bias_[k] += cfg_.accel_bias_walk * sdt * n01_(rng_);
    }
    Eigen::Vector3d omega = Eigen::Vector3d::Zero();
    Eigen::Vector3d a_world = Eigen::Vector3d::Zero();
    if (have_last_) {
        omega = core::logSO3(last_true_.linear().transpose() * T.linear()) / dt;
        const Eigen::Vector3d vel_world = (T.translation() - last_true_.translation()) / dt;
        a_world = (vel_world - last_vel_world_) / dt;
        last_vel_world_ = vel_world;
    }
    const Eigen::Vector3d f_body = T.linear().transpose() * (a_world + Eigen::Vector3d(0, 0, 9.81));
    for (int k = 0; k < 3; ++k) {
        gyro_[k] = omega[k] + gyro_bias_[k] + cfg_.gyro_noise * n01_(rng_);
        accel_[k] = f_body[k] + accel_bias_[k] + cfg_.accel_noise * n01_(rng_);
    }
    yaw_drift_ += gyro_bias_.z() * dt;
    last_true_ = T;
    have_last_ = true;
    settle(T);
}

void OdometryModel::settle(const core::Pose3& T) {
    height_ = T.translation().z();
    const Eigen::Vector3d rpy = core::rollPitchYaw(T.linear());
    roll_ = rpy.x();
    pitch_ = rpy.y();
}

core::Pose3 OdometryModel::pose() const {
    core::Pose3 P = core::Pose3::Identity();
    P.linear() = (Eigen::AngleAxisd(odom_.yaw, Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(pitch_, Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(roll_, Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    P.translation() = Eigen::Vector3d(odom_.x, odom_.y, height_);
    return P;
}

Eigen::Vector3d OdometryModel::rpy() const { return {roll_, pitch_, odom_.yaw}; }

}  // namespace sitewalk::robot::sim
