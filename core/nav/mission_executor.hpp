#pragma once
// Runs a mission: each tick (~20 Hz, autonomy thread) it takes the pose and the costmaps and
// returns a velocity command plus what happened (events for the UI and the capture logic).
// It plans on the global costmap with the local obstacles laid over it, follows with the
// PathFollower, replans when the path gets blocked or periodically, runs waypoint actions,
// climbs the recovery ladder when stuck and fails with a plain message when that runs out.
// No threads, no clocks of its own: time comes in with each tick.
#include <optional>
#include <string>
#include <vector>

#include "core/nav/controller.hpp"
#include "core/nav/grid_planner.hpp"
#include "core/nav/mission.hpp"
#include "core/nav/path_smoother.hpp"
#include "core/nav/recovery.hpp"
#include "core/types/time.hpp"

namespace sitewalk::core::nav {

struct ExecutorConfig {
    PlannerConfig planner;
    SmootherConfig smoother;
    ControllerConfig controller;
    RecoveryConfig recovery;
    double replan_period = 2.0;          // s between routine replans (dynamic obstacles)
    double blocked_replan_period = 0.5;  // s between replans while the path ahead is blocked
    double blocked_patience = 1.5;       // s stopped in front of an obstacle before recovering
    double stuck_timeout = 20.0;         // s without progress before recovering
    double progress_distance = 0.15;     // m closer to the waypoint that counts as progress
    double localization_timeout = 10.0;  // s without a pose before the mission fails
};

enum class MissionState { Idle, Running, Paused, Succeeded, Failed, Aborted };
enum class MissionPhase { Planning, Following, Acting, Recovering, LocalizationLost };
const char* toString(MissionState s);
const char* toString(MissionPhase p);

struct MissionEvent {
    enum class Type {
        Started, PathPlanned, Replanned, WaypointReached, ActionStarted, CaptureFrame, ActionFinished,
        RecoveryStarted, ClearCostmaps, LocalizationLost, LocalizationRestored, Paused, Resumed,
        LoopCompleted, Succeeded, Failed, Aborted
    };
    Type type;
    int waypoint = -1;     // 0-based index, -1 when not about one
    std::string message;   // for the UI log
};
const char* toString(MissionEvent::Type t);

struct ExecutorInput {
    Timestamp now;
    std::optional<Pose2> pose;          // map frame; nothing while localization is lost
    const Costmap2D* global = nullptr;  // inflated global costmap
    const Costmap2D* local = nullptr;   // inflated rolling local costmap
};

struct ExecutorOutput {
    VelocityCommand cmd;
    std::vector<MissionEvent> events;
};

class MissionExecutor {
public:
    explicit MissionExecutor(ExecutorConfig config = {});

    const ExecutorConfig& config() const { return config_; }
    // Starts (or restarts) a mission; false with lastError() when it has no waypoints.
    bool start(Mission mission);
    // A goal clicked in the map: a one-waypoint mission.
    bool goTo(const Pose2& goal, bool use_yaw = false);
    void pause();
    void resume();
    void abort();
    // New speed limits, taking effect on the next tick, also mid-mission (the UI's speed
    // slider); clamped to the robot's (kRobotMaxLinear, kRobotMaxYawRate).
    void setSpeedLimits(double max_linear, double max_yaw_rate);

    ExecutorOutput tick(const ExecutorInput& in);

    MissionState state() const { return state_; }
    MissionPhase phase() const { return phase_; }
    const Mission& mission() const { return mission_; }
    int currentWaypoint() const { return waypoint_; }
    int loopsDone() const { return loops_done_; }
    const Path& currentPath() const { return follower_.path(); }
    const std::string& lastError() const { return error_; }
    int recoveryAttempts() const { return recovery_.attempts(); }

private:
    struct PlanOutcome {
        bool ok = false;
        bool map_has_no_way = false;  // the global map alone has no path either
        std::string error;
    };
    PlanOutcome planToWaypoint(const ExecutorInput& in, const Pose2& pose);
    void follow(const ExecutorInput& in, const Pose2& pose, double dt, ExecutorOutput& out);
    void act(const Pose2& pose, const ExecutorInput& in, ExecutorOutput& out);
    void recover(const ExecutorInput& in, const Pose2& pose, double dt, ExecutorOutput& out);
    void beginRecovery(const Pose2& pose, const Eigen::Vector2d& blocked_at);
    void afterPlanFailure(const PlanOutcome& r, const Pose2& pose);
    void arrive(ExecutorOutput& out);
    void advance();
    void fail(std::string message);
    void post(MissionEvent::Type type, std::string message = {}, int waypoint = -2);
    const Waypoint& waypoint() const { return mission_.waypoints[static_cast<std::size_t>(waypoint_)]; }
    std::string where(const Eigen::Vector2d& p) const;

    ExecutorConfig config_;
    GridPlanner planner_;
    PathFollower follower_;
    RecoveryLadder recovery_;
    Costmap2D merged_;

    Mission mission_;
    MissionState state_ = MissionState::Idle;
    MissionPhase phase_ = MissionPhase::Planning;
    MissionPhase phase_before_loss_ = MissionPhase::Planning;
    int waypoint_ = 0;
    int loops_done_ = 0;
    std::string error_;
    std::vector<MissionEvent> pending_;

    Timestamp now_;
    std::optional<Timestamp> last_tick_;
    Timestamp last_plan_;
    std::optional<Timestamp> blocked_since_;
    std::optional<Timestamp> lost_since_;
    Timestamp progress_mark_;
    double best_distance_ = 1e18;
    Eigen::Vector2d blocked_at_ = Eigen::Vector2d::Zero();
    Eigen::Vector2d recovery_anchor_ = Eigen::Vector2d::Zero();  // where the last recovery began

    // The behaviour (recovery or action) in progress.
    std::optional<RecoveryBehavior> behavior_;
    std::size_t action_ = 0;
    bool action_running_ = false;
    Timestamp behavior_start_;
    double turned_ = 0;
    double last_yaw_ = 0;
    Eigen::Vector2d behavior_origin_ = Eigen::Vector2d::Zero();
    int captures_ = 0;
};

}  // namespace sitewalk::core::nav
