#pragma once
// The path follower: regulated pure pursuit for a holonomic quadruped. It walks towards a
// look-ahead point on the path (strafing as needed) while turning to face the way it goes,
// slows near obstacles and near the goal, and checks the footprint's next second of motion
// against the local costmap every cycle: it stops rather than collide. Runs at ~20 Hz on the
// autonomy thread; one instance per robot.
#include <optional>

#include "core/nav/costmap.hpp"
#include "core/nav/footprint.hpp"
#include "core/nav/path.hpp"
#include "core/nav/velocity.hpp"
#include "core/types/pose.hpp"

namespace sitewalk::core::nav {

// The most the Go2 accepts from the controller (sport mode: lateral 1.0 m/s, yaw 4 rad/s;
// the controller's linear limit applies per axis and in norm, so the lateral bound rules).
inline constexpr double kRobotMaxLinear = 1.0;   // m/s
inline constexpr double kRobotMaxYawRate = 4.0;  // rad/s

struct ControllerConfig {
    double max_linear = 0.15;       // m/s, per axis and in norm (the paper's limit)
    double max_yaw_rate = 1.0;      // rad/s
    double max_accel = 0.6;         // m/s^2
    double lookahead = 0.45;        // m
    double goal_tolerance = 0.10;   // m
    double yaw_tolerance = 0.12;    // rad, when the goal has a heading
    double approach_distance = 0.5; // m: slow down linearly inside this distance of the goal
    double min_speed = 0.03;        // m/s: the slowest it creeps when regulated
    double heading_gain = 2.0;      // yaw rate per radian of heading error
    double turn_first_angle = 1.0;  // rad: with a larger heading error it turns on the spot
    std::uint8_t slow_cost = 100;   // cost at the centre where slowing down starts
    double collision_horizon = 1.2; // s of motion checked ahead
    double min_check_distance = 0.2;// m checked ahead even when slow
    double path_check_distance = 2.0; // m of path ahead checked for new obstacles
    Footprint footprint;

    // The same with the speed limits clamped to what the robot accepts (and not negative).
    ControllerConfig withinRobotLimits() const;
};

enum class ControlStatus { NoPath, Following, GoalReached, Blocked };
const char* toString(ControlStatus s);

struct ControlOutput {
    VelocityCommand cmd;
    ControlStatus status = ControlStatus::NoPath;
    double distance_to_goal = 0;                // m along the path
    bool path_blocked = false;                  // an obstacle sits on the path ahead
    Eigen::Vector2d blocked_at = Eigen::Vector2d::Zero();  // where (map frame)
};

class PathFollower {
public:
    explicit PathFollower(ControllerConfig config = {});

    const ControllerConfig& config() const { return config_; }
    // Limits above the robot's are clamped (see kRobotMaxLinear); safe between cycles.
    void setConfig(const ControllerConfig& config) { config_ = config.withinRobotLimits(); }
    // A new path (keeps the current speed for a smooth hand-over). goal_yaw: final heading.
    void setPath(Path path, std::optional<double> goal_yaw = std::nullopt);
    void clear();
    bool hasPath() const { return !path_.empty(); }
    const Path& path() const { return path_; }

    // One control cycle. `local` may be null (no obstacle checks). dt: seconds since the last.
    ControlOutput compute(const Pose2& pose, const Costmap2D* local, double dt);

    // Whether moving with `cmd` for `seconds` from `pose` keeps the footprint clear.
    bool motionIsFree(const Pose2& pose, const VelocityCommand& cmd, double seconds, const Costmap2D& local,
                      Eigen::Vector2d* hit = nullptr) const;

private:
    void updateProgress(const Pose2& pose);

    ControllerConfig config_;
    Path path_;
    std::optional<double> goal_yaw_;
    std::size_t progress_ = 0;
    double speed_ = 0;  // last commanded linear speed
};

}  // namespace sitewalk::core::nav
