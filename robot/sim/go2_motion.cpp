#include "robot/sim/go2_motion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sitewalk::robot::sim {

namespace {
double approach(double v, double goal, double max_step) {
    return v + std::clamp(goal - v, -max_step, max_step);
}
}  // namespace

Go2Motion::Go2Motion(Go2MotionConfig cfg, core::Pose2 start, core::Timestamp t0)
    : cfg_(cfg), now_(t0), planar_(start), last_move_(t0), height_(cfg.stand_height),
      height_goal_(cfg.stand_height), battery_(cfg.battery_start_percent) {}

CommandResult Go2Motion::move(const VelocityCommand& cmd, core::Timestamp sent_at) {
    if (mode_ == RobotMode::Damping)
        return CommandResult::failure("the robot is damped (emergency stop): call recovery stand first");
    if (mode_ == RobotMode::LieDown || mode_ == RobotMode::Idle)
        return CommandResult::failure("the robot is lying down: stand it up first");
    if (locked_) return CommandResult::failure("the joints are locked after stand up: call balance stand first");
    if (transition_left_ > 0) return CommandResult::failure("the robot is still changing posture");
    pending_.push_back({sent_at + cfg_.command_latency_s, Op::Move, cmd});
    return CommandResult::success();
}

CommandResult Go2Motion::stopMove(core::Timestamp t) {
    pending_.push_back({t + cfg_.command_latency_s, Op::Stop, {}});
    return CommandResult::success();
}
CommandResult Go2Motion::standUp(core::Timestamp t) {
    pending_.push_back({t + cfg_.command_latency_s, Op::StandUp, {}});
    return CommandResult::success();
}
CommandResult Go2Motion::standDown(core::Timestamp t) {
    pending_.push_back({t + cfg_.command_latency_s, Op::StandDown, {}});
    return CommandResult::success();
}
CommandResult Go2Motion::balanceStand(core::Timestamp t) {
    pending_.push_back({t + cfg_.command_latency_s, Op::Balance, {}});
    return CommandResult::success();
}
CommandResult Go2Motion::recoveryStand(core::Timestamp t) {
    pending_.push_back({t + cfg_.command_latency_s, Op::Recovery, {}});
    return CommandResult::success();
}
CommandResult Go2Motion::damp(core::Timestamp t) {
    // The emergency stop takes the short path: no queueing behind other commands.
    Pending p{t, Op::Damp, {}};
    apply(p);
    return CommandResult::success();
}

void Go2Motion::apply(const Pending& p) {
    auto posture = [&](double goal, double seconds, RobotMode mode) {
        target_.setZero();
        height_goal_ = goal;
        transition_left_ = seconds;
        height_rate_ = std::abs(goal - height_) / std::max(seconds, 1e-3);
        mode_ = mode;
    };
    switch (p.op) {
        case Op::Move: {
            const bool standing = mode_ == RobotMode::BalanceStand || mode_ == RobotMode::Locomotion;
            if (!standing || locked_ || transition_left_ > 0) return;  // ignored, as the real robot does
            target_ = Eigen::Vector3d(p.cmd.vx, p.cmd.vy, p.cmd.yaw_rate);
            const double s = std::hypot(target_.x(), target_.y());
            if (s > cfg_.hardware_max_speed) target_.head<2>() *= cfg_.hardware_max_speed / s;
            last_move_ = p.at;
            timed_out_ = false;
            mode_ = RobotMode::Locomotion;
            break;
        }
        case Op::Stop: target_.setZero(); break;
        case Op::StandUp:
            if (mode_ == RobotMode::LieDown || mode_ == RobotMode::Damping || mode_ == RobotMode::Idle) {
                posture(cfg_.stand_height, cfg_.stand_up_s, RobotMode::Idle);
                locked_ = true;
            }
            break;
        case Op::StandDown:
            if (mode_ != RobotMode::Damping) {
                vel_.setZero();
                posture(cfg_.lie_height, cfg_.lie_down_s, RobotMode::LieDown);
                locked_ = false;
            }
            break;
        case Op::Balance:
            if (mode_ == RobotMode::Idle && height_goal_ == cfg_.stand_height) {
                locked_ = false;
                if (transition_left_ <= 0) mode_ = RobotMode::BalanceStand;
            } else if (mode_ == RobotMode::Locomotion) {
                target_.setZero();
            }
            break;
        case Op::Recovery:
            if (mode_ == RobotMode::Damping || mode_ == RobotMode::LieDown || mode_ == RobotMode::Idle) {
                posture(cfg_.stand_height, cfg_.recovery_s, RobotMode::RecoveryStand);
                locked_ = false;
            }
            break;
        case Op::Damp:
            pending_.clear();
            target_.setZero();
            vel_.setZero();
            locked_ = false;
            height_goal_ = cfg_.lie_height * 0.8;
            height_rate_ = 0.6;
            transition_left_ = 0;
            mode_ = RobotMode::Damping;
            break;
    }
}

void Go2Motion::step(double dt) {
    if (dt <= 0) return;
    now_ = now_ + dt;
    while (!pending_.empty() && pending_.front().at <= now_) {
        apply(pending_.front());
        pending_.pop_front();
    }
    // The command time-out: no Move for 0.25 s brings the robot to a stop.
    if (!timed_out_ && now_ - last_move_ > cfg_.command_timeout_s) {
        target_.setZero();
        timed_out_ = true;
    }
    // Posture transitions.
    if (transition_left_ > 0) {
        transition_left_ -= dt;
        if (transition_left_ <= 0) {
            transition_left_ = 0;
            height_ = height_goal_;
            if (mode_ == RobotMode::RecoveryStand) mode_ = RobotMode::BalanceStand;
            if (mode_ == RobotMode::Idle && !locked_) mode_ = RobotMode::BalanceStand;
        }
    }
    height_ = approach(height_, height_goal_, height_rate_ * dt);
    // Accelerate towards the target velocity.
    vel_.x() = approach(vel_.x(), target_.x(), cfg_.max_linear_accel * dt);
    vel_.y() = approach(vel_.y(), target_.y(), cfg_.max_linear_accel * dt);
    vel_.z() = approach(vel_.z(), target_.z(), cfg_.max_yaw_accel * dt);
    if (mode_ == RobotMode::Locomotion && target_.isZero() && vel_.isZero()) mode_ = RobotMode::BalanceStand;
    // Integrate the planar pose (body-frame velocity, midpoint heading).
    const double yaw_mid = planar_.yaw + 0.5 * vel_.z() * dt;
    planar_.x += (std::cos(yaw_mid) * vel_.x() - std::sin(yaw_mid) * vel_.y()) * dt;
    planar_.y += (std::sin(yaw_mid) * vel_.x() + std::cos(yaw_mid) * vel_.y()) * dt;
    planar_.yaw = core::wrapAngle(planar_.yaw + vel_.z() * dt);
    // Gait: a trot keeps stepping while the robot walks, and fades out when it stops.
    const bool walking = mode_ == RobotMode::Locomotion &&
                         (vel_.head<2>().norm() > 0.005 || std::abs(vel_.z()) > 0.02 || !target_.isZero());
    gait_amp_ = approach(gait_amp_, walking ? 1.0 : 0.0, dt / 0.3);
    gait_phase_ = std::fmod(gait_phase_ + 2 * std::numbers::pi * cfg_.gait_hz * dt, 2 * std::numbers::pi * 16);
    constexpr double kDeg = std::numbers::pi / 180;
    roll_ = gait_amp_ * cfg_.roll_deg * kDeg * std::sin(gait_phase_ * 0.5);
    pitch_ = gait_amp_ * cfg_.pitch_deg * kDeg * std::sin(gait_phase_ + 0.7);
    // Battery.
    double drain = cfg_.battery_drain_lie;
    if (mode_ == RobotMode::BalanceStand || mode_ == RobotMode::Locomotion || mode_ == RobotMode::Idle ||
        mode_ == RobotMode::RecoveryStand)
        drain = cfg_.battery_drain_stand + cfg_.battery_drain_walk * vel_.head<2>().norm();
    battery_ = std::max(0.0, battery_ - drain * dt);
}

core::Pose3 Go2Motion::basePose() const {
    const double z = height_ + gait_amp_ * cfg_.bob_m * std::sin(gait_phase_);
    core::Pose3 T = core::Pose3::Identity();
    T.linear() = (Eigen::AngleAxisd(planar_.yaw, Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(pitch_, Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(roll_, Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    T.translation() = Eigen::Vector3d(planar_.x, planar_.y, z);
    return T;
}

}  // namespace sitewalk::robot::sim
