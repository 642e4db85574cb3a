#pragma once
// The simulated Go2's body: holonomic motion (vx, vy, yaw rate) with acceleration limits,
// command latency and the 0.25 s command time-out, the stand / lie / damp states, the gait's
// bob and rock, and the battery. A plain class stepped by its owner (SimWorld); no clock,
// no thread. Ground truth only: sensors add their own noise.
#include <Eigen/Core>
#include <deque>
#include <string>

#include "core/types/pose.hpp"
#include "core/types/time.hpp"
#include "robot/link/robot_link.hpp"

namespace sitewalk::robot::sim {

struct Go2MotionConfig {
    double max_linear_accel = 0.8;     // m/s^2 per axis
    double max_yaw_accel = 3.0;        // rad/s^2
    double hardware_max_speed = 1.5;   // m/s, what the body can do whatever the link allows
    double command_latency_s = 0.04;   // DDS + sport service
    double command_timeout_s = 0.25;   // stops when no Move arrives for this long
    double stand_height = 0.32;        // base height above the floor when standing
    double lie_height = 0.09;
    double stand_up_s = 1.2;           // lie -> stand
    double lie_down_s = 1.0;
    double recovery_s = 1.6;
    double gait_hz = 2.0;              // trot rhythm
    double bob_m = 0.02;               // vertical amplitude while walking
    double roll_deg = 2.5;
    double pitch_deg = 1.5;
    double battery_start_percent = 95;
    double battery_drain_stand = 0.012;  // %/s standing
    double battery_drain_walk = 0.02;    // %/s extra at 1 m/s
    double battery_drain_lie = 0.002;
};

class Go2Motion {
public:
    explicit Go2Motion(Go2MotionConfig cfg, core::Pose2 start, core::Timestamp t0);

    // Robot-side commands, arriving after the command latency. Move is ignored unless the
    // robot is standing and unlocked; returns why not.
    CommandResult move(const VelocityCommand& cmd, core::Timestamp sent_at);
    CommandResult stopMove(core::Timestamp sent_at);
    CommandResult standUp(core::Timestamp sent_at);
    CommandResult standDown(core::Timestamp sent_at);
    CommandResult balanceStand(core::Timestamp sent_at);
    CommandResult recoveryStand(core::Timestamp sent_at);
    CommandResult damp(core::Timestamp sent_at);

    void step(double dt);

    core::Timestamp now() const { return now_; }
    core::Pose2 planar() const { return planar_; }
    core::Pose3 basePose() const;               // with gait bob / roll / pitch
    Eigen::Vector3d bodyVelocity() const { return {vel_.x(), vel_.y(), 0}; }
    double yawRate() const { return vel_.z(); }
    double bodyHeight() const { return height_; }
    Eigen::Vector3d rollPitch() const { return {roll_, pitch_, 0}; }
    RobotMode mode() const { return mode_; }
    double batteryPercent() const { return battery_; }
    bool timedOut() const { return timed_out_; }
    const Go2MotionConfig& config() const { return cfg_; }

private:
    enum class Op { Move, Stop, StandUp, StandDown, Balance, Recovery, Damp };
    struct Pending {
        core::Timestamp at;
        Op op;
        VelocityCommand cmd;
    };
    void apply(const Pending& p);

    Go2MotionConfig cfg_;
    core::Timestamp now_;
    core::Pose2 planar_;
    Eigen::Vector3d vel_ = Eigen::Vector3d::Zero();     // vx, vy (body), yaw rate
    Eigen::Vector3d target_ = Eigen::Vector3d::Zero();
    core::Timestamp last_move_;                          // robot-side arrival of the last Move
    bool timed_out_ = true;
    RobotMode mode_ = RobotMode::BalanceStand;
    bool locked_ = false;                                // after StandUp, until BalanceStand
    double height_;
    double height_goal_;
    double height_rate_ = 0;                             // m/s towards the goal
    double transition_left_ = 0;                         // s left in a stand/lie/recovery move
    double gait_phase_ = 0, gait_amp_ = 0;
    double roll_ = 0, pitch_ = 0;
    double battery_;
    std::deque<Pending> pending_;
};

}  // namespace sitewalk::robot::sim
