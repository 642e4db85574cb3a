#include "core/nav/mission_executor.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace sitewalk::core::nav {

const char* toString(MissionState s) {
    switch (s) {
        case MissionState::Idle: return "idle";
        case MissionState::Running: return "running";
        case MissionState::Paused: return "paused";
        case MissionState::Succeeded: return "succeeded";
        case MissionState::Failed: return "failed";
        case MissionState::Aborted: return "aborted";
    }
    return "?";
}

const char* toString(MissionPhase p) {
    switch (p) {
        case MissionPhase::Planning: return "planning";
        case MissionPhase::Following: return "following";
        case MissionPhase::Acting: return "acting";
        case MissionPhase::Recovering: return "recovering";
        case MissionPhase::LocalizationLost: return "localization lost";
    }
    return "?";
}

const char* toString(MissionEvent::Type t) {
    using T = MissionEvent::Type;
    switch (t) {
        case T::Started: return "started";
        case T::PathPlanned: return "path_planned";
        case T::Replanned: return "replanned";
        case T::WaypointReached: return "waypoint_reached";
        case T::ActionStarted: return "action_started";
        case T::CaptureFrame: return "capture_frame";
        case T::ActionFinished: return "action_finished";
        case T::RecoveryStarted: return "recovery_started";
        case T::ClearCostmaps: return "clear_costmaps";
        case T::LocalizationLost: return "localization_lost";
        case T::LocalizationRestored: return "localization_restored";
        case T::Paused: return "paused";
        case T::Resumed: return "resumed";
        case T::LoopCompleted: return "loop_completed";
        case T::Succeeded: return "succeeded";
        case T::Failed: return "failed";
        case T::Aborted: return "aborted";
    }
    return "?";
}

MissionExecutor::MissionExecutor(ExecutorConfig config)
    : config_(config), planner_(config.planner), follower_(config.controller), recovery_(config.recovery) {
    config_.controller = follower_.config();  // limits as clamped to the robot's
}

void MissionExecutor::setSpeedLimits(double max_linear, double max_yaw_rate) {
    ControllerConfig c = config_.controller;
    c.max_linear = max_linear;
    c.max_yaw_rate = max_yaw_rate;
    follower_.setConfig(c);
    config_.controller = follower_.config();
}

std::string MissionExecutor::where(const Eigen::Vector2d& p) const {
    char buf[64];
    std::snprintf(buf, sizeof buf, "(%.2f, %.2f)", p.x(), p.y());
    return buf;
}

void MissionExecutor::post(MissionEvent::Type type, std::string message, int waypoint) {
    pending_.push_back({type, waypoint == -2 ? waypoint_ : waypoint, std::move(message)});
}

bool MissionExecutor::start(Mission mission) {
    if (mission.waypoints.empty()) {
        error_ = "the mission has no waypoints: add at least one";
        return false;
    }
    mission_ = std::move(mission);
    state_ = MissionState::Running;
    phase_ = MissionPhase::Planning;
    waypoint_ = 0;
    loops_done_ = 0;
    error_.clear();
    follower_.clear();
    recovery_.reset();
    behavior_.reset();
    action_running_ = false;
    blocked_since_.reset();
    lost_since_.reset();
    best_distance_ = 1e18;
    progress_mark_ = now_;
    post(MissionEvent::Type::Started, "mission '" + mission_.name + "' started: " +
                                          std::to_string(mission_.waypoints.size()) + " waypoints");
    return true;
}

bool MissionExecutor::goTo(const Pose2& goal, bool use_yaw) { return start(Mission::toGoal(goal, use_yaw)); }

void MissionExecutor::pause() {
    if (state_ != MissionState::Running) return;
    state_ = MissionState::Paused;
    post(MissionEvent::Type::Paused, "paused");
}

void MissionExecutor::resume() {
    if (state_ != MissionState::Paused) return;
    state_ = MissionState::Running;
    // Walking resumes from wherever the robot is now; an action restarts its timers.
    if (phase_ == MissionPhase::Following || phase_ == MissionPhase::Recovering) phase_ = MissionPhase::Planning;
    behavior_.reset();
    action_running_ = false;
    blocked_since_.reset();
    progress_mark_ = now_;
    best_distance_ = 1e18;
    post(MissionEvent::Type::Resumed, "resumed");
}

void MissionExecutor::abort() {
    if (state_ != MissionState::Running && state_ != MissionState::Paused) return;
    state_ = MissionState::Aborted;
    follower_.clear();
    post(MissionEvent::Type::Aborted, "aborted by the operator");
}

void MissionExecutor::fail(std::string message) {
    state_ = MissionState::Failed;
    error_ = message;
    follower_.clear();
    post(MissionEvent::Type::Failed, std::move(message));
}

MissionExecutor::PlanOutcome MissionExecutor::planToWaypoint(const ExecutorInput& in, const Pose2& pose) {
    PlanOutcome r;
    const Costmap2D* base = in.global ? in.global : in.local;
    if (!base) {
        r.error = "no map to plan on yet";
        return r;
    }
    merged_ = *base;
    if (in.global && in.local) merged_.overlayMax(*in.local);
    const Eigen::Vector2d from(pose.x, pose.y), to(waypoint().pose.x, waypoint().pose.y);
    PlanResult plan = planner_.plan(merged_, from, to);
    if (!plan.ok) {
        r.error = plan.error;
        r.map_has_no_way = !in.global || !in.local || !planner_.plan(*in.global, from, to).ok;
        return r;
    }
    Path path = smoothPath(merged_, plan.cells, config_.smoother);
    path.points.front() = from;
    if (plan.cells.back() == *merged_.worldToCell(to.x(), to.y())) path.points.back() = to;
    const bool first = !follower_.hasPath();
    follower_.setPath(std::move(path), waypoint().use_yaw ? std::optional<double>(waypoint().pose.yaw) : std::nullopt);
    last_plan_ = now_;
    char buf[96];
    std::snprintf(buf, sizeof buf, "path to waypoint %d: %.1f m", waypoint_ + 1, follower_.path().length());
    post(first ? MissionEvent::Type::PathPlanned : MissionEvent::Type::Replanned, buf);
    r.ok = true;
    return r;
}

ExecutorOutput MissionExecutor::tick(const ExecutorInput& in) {
    ExecutorOutput out;
    now_ = in.now;
    const double dt = last_tick_ ? std::clamp(in.now - *last_tick_, 0.0, 0.5) : 0.05;
    last_tick_ = in.now;
    if (state_ == MissionState::Running) {
        if (!in.pose) {
            // Without a pose every command is a guess: stand still, and give up after a while.
            if (phase_ != MissionPhase::LocalizationLost) {
                phase_before_loss_ = phase_;
                phase_ = MissionPhase::LocalizationLost;
                lost_since_ = in.now;
                post(MissionEvent::Type::LocalizationLost, "localization lost: the robot stopped");
            } else if (in.now - *lost_since_ > config_.localization_timeout) {
                fail("localization lost for " + std::to_string(static_cast<int>(config_.localization_timeout)) +
                     " s: the mission stopped; drive the robot back to a mapped area and restart");
            }
        } else {
            const Pose2 pose = *in.pose;
            if (phase_ == MissionPhase::LocalizationLost) {
                post(MissionEvent::Type::LocalizationRestored, "localization back at " + where({pose.x, pose.y}));
                phase_ = phase_before_loss_ == MissionPhase::Acting ? MissionPhase::Acting : MissionPhase::Planning;
                action_running_ = false;
                behavior_.reset();
                progress_mark_ = in.now;
            }
            switch (phase_) {
                case MissionPhase::Planning: {
                    const PlanOutcome r = planToWaypoint(in, pose);
                    if (r.ok) {
                        phase_ = MissionPhase::Following;
                        follow(in, pose, dt, out);
                    } else {
                        afterPlanFailure(r, pose);
                    }
                    break;
                }
                case MissionPhase::Following: follow(in, pose, dt, out); break;
                case MissionPhase::Acting: act(pose, in, out); break;
                case MissionPhase::Recovering: recover(in, pose, dt, out); break;
                case MissionPhase::LocalizationLost: break;
            }
        }
    }
    if (state_ != MissionState::Running || phase_ == MissionPhase::LocalizationLost) out.cmd = {};
    out.events.swap(pending_);
    return out;
}

void MissionExecutor::afterPlanFailure(const PlanOutcome& r, const Pose2& pose) {
    error_ = r.error;
    if (phase_ != MissionPhase::Recovering) beginRecovery(pose, {pose.x, pose.y});
}

void MissionExecutor::beginRecovery(const Pose2& pose, const Eigen::Vector2d& blocked_at) {
    phase_ = MissionPhase::Recovering;
    behavior_.reset();
    blocked_at_ = blocked_at;
    recovery_anchor_ = {pose.x, pose.y};
    blocked_since_.reset();
    follower_.clear();
}

void MissionExecutor::follow(const ExecutorInput& in, const Pose2& pose, double dt, ExecutorOutput& out) {
    ControlOutput c = follower_.compute(pose, in.local, dt);
    if (c.status == ControlStatus::GoalReached) {
        arrive(out);
        return;
    }
    // Replan around what the local costmap sees, and now and then anyway.
    const double since_plan = in.now - last_plan_;
    if ((c.path_blocked && since_plan >= config_.blocked_replan_period) || since_plan >= config_.replan_period) {
        const PlanOutcome r = planToWaypoint(in, pose);
        if (r.ok) {
            c = follower_.compute(pose, in.local, 0.0);
        } else if (r.map_has_no_way) {
            afterPlanFailure(r, pose);
            return;
        } else {
            last_plan_ = in.now;  // blocked by something live: keep trying at the blocked rate
        }
    }
    if (c.status == ControlStatus::Blocked) {
        if (!blocked_since_) blocked_since_ = in.now;
        blocked_at_ = c.blocked_at;
        if (in.now - *blocked_since_ > config_.blocked_patience) {
            beginRecovery(pose, c.blocked_at);
            return;
        }
    } else {
        blocked_since_.reset();
    }
    // Progress: closer to the waypoint by progress_distance within stuck_timeout.
    if (c.distance_to_goal < best_distance_ - config_.progress_distance) {
        best_distance_ = c.distance_to_goal;
        progress_mark_ = in.now;
        if ((Eigen::Vector2d(pose.x, pose.y) - recovery_anchor_).norm() > 1.0) recovery_.reset();
    } else if (in.now - progress_mark_ > config_.stuck_timeout) {
        progress_mark_ = in.now;
        beginRecovery(pose, {pose.x, pose.y});
        return;
    }
    out.cmd = c.cmd;
}

void MissionExecutor::arrive(ExecutorOutput& out) {
    out.cmd = {};
    follower_.clear();
    recovery_.reset();
    best_distance_ = 1e18;
    const Waypoint& wp = waypoint();
    post(MissionEvent::Type::WaypointReached,
         "reached waypoint " + std::to_string(waypoint_ + 1) + (wp.name.empty() ? "" : " (" + wp.name + ")"));
    action_ = 0;
    action_running_ = false;
    if (wp.actions.empty()) {
        advance();
    } else {
        phase_ = MissionPhase::Acting;
    }
}

void MissionExecutor::advance() {
    ++waypoint_;
    phase_ = MissionPhase::Planning;
    progress_mark_ = now_;
    if (waypoint_ < static_cast<int>(mission_.waypoints.size())) return;
    ++loops_done_;
    waypoint_ = 0;
    post(MissionEvent::Type::LoopCompleted, "route completed " + std::to_string(loops_done_) + " time(s)", -1);
    if (mission_.loops != 0 && loops_done_ >= mission_.loops) {
        state_ = MissionState::Succeeded;
        waypoint_ = static_cast<int>(mission_.waypoints.size()) - 1;
        post(MissionEvent::Type::Succeeded, "mission complete", -1);
    }
}

void MissionExecutor::act(const Pose2& pose, const ExecutorInput& in, ExecutorOutput& out) {
    const auto& actions = waypoint().actions;
    if (action_ >= actions.size()) {
        advance();
        return;
    }
    const WaypointAction& a = actions[action_];
    if (!action_running_) {
        action_running_ = true;
        behavior_start_ = in.now;
        turned_ = 0;
        last_yaw_ = pose.yaw;
        captures_ = 0;
        post(MissionEvent::Type::ActionStarted, toString(a.type));
    }
    const double elapsed = in.now - behavior_start_;
    bool done = false;
    std::string note = toString(a.type);
    switch (a.type) {
        case WaypointAction::Type::CaptureBurst:
            if (captures_ < a.count && elapsed >= captures_ * a.interval - 1e-9) {
                ++captures_;
                post(MissionEvent::Type::CaptureFrame,
                     "frame " + std::to_string(captures_) + " of " + std::to_string(a.count));
            }
            done = captures_ >= a.count;
            break;
        case WaypointAction::Type::Turn360: {
            turned_ += std::abs(wrapAngle(pose.yaw - last_yaw_));
            last_yaw_ = pose.yaw;
            const double rate = 0.8 * config_.controller.max_yaw_rate;
            VelocityCommand spin{0, 0, rate};
            if (turned_ >= 2 * std::numbers::pi - 0.05) {
                done = true;
            } else if (in.local && !follower_.motionIsFree(pose, spin, 0.3, *in.local)) {
                done = true;
                note = "turn_360 cut short: no room to turn";
            } else if (elapsed > 3.0 * 2 * std::numbers::pi / rate) {
                done = true;
                note = "turn_360 cut short: the robot did not turn";
            } else {
                out.cmd = spin;
            }
            break;
        }
        case WaypointAction::Type::Pause: done = elapsed >= a.duration; break;
    }
    if (done) {
        post(MissionEvent::Type::ActionFinished, note);
        action_running_ = false;
        ++action_;
        if (action_ >= actions.size()) advance();
    }
}

void MissionExecutor::recover(const ExecutorInput& in, const Pose2& pose, double dt, ExecutorOutput& out) {
    (void)dt;
    auto try_plan = [&]() {
        const RecoveryBehavior tried = *behavior_;
        const PlanOutcome r = planToWaypoint(in, pose);
        behavior_.reset();
        if (r.ok) {
            phase_ = MissionPhase::Following;
            blocked_since_.reset();
            progress_mark_ = in.now;
            best_distance_ = 1e18;
            return;
        }
        error_ = r.error;
        // With the costmaps cleared and still no way in the map itself, spinning, waiting or
        // backing up cannot open one: say so now instead of after the whole ladder.
        if (r.map_has_no_way && tried != RecoveryBehavior::Replan) {
            fail("waypoint " + std::to_string(waypoint_ + 1) + " unreachable: " + r.error + " (goal at " +
                 where({waypoint().pose.x, waypoint().pose.y}) + ")");
        }
    };
    if (!behavior_) {
        const auto next = recovery_.next();
        if (!next) {
            fail("waypoint " + std::to_string(waypoint_ + 1) + " unreachable: blocked at " + where(blocked_at_));
            return;
        }
        behavior_ = next;
        behavior_start_ = in.now;
        behavior_origin_ = {pose.x, pose.y};
        turned_ = 0;
        last_yaw_ = pose.yaw;
        post(MissionEvent::Type::RecoveryStarted,
             std::string("recovery ") + std::to_string(recovery_.attempts()) + "/" +
                 std::to_string(recovery_.maxAttempts()) + ": " + toString(*next));
        if (*next == RecoveryBehavior::ClearCostmaps) post(MissionEvent::Type::ClearCostmaps, "clear costmaps");
    }
    const double elapsed = in.now - behavior_start_;
    const RecoveryConfig& rc = config_.recovery;
    switch (*behavior_) {
        case RecoveryBehavior::Replan: try_plan(); break;
        case RecoveryBehavior::ClearCostmaps:
            if (elapsed >= rc.settle_time) try_plan();
            break;
        case RecoveryBehavior::Spin: {
            turned_ += std::abs(wrapAngle(pose.yaw - last_yaw_));
            last_yaw_ = pose.yaw;
            const VelocityCommand spin{0, 0, config_.controller.max_yaw_rate};
            const bool room = !in.local || follower_.motionIsFree(pose, spin, 0.3, *in.local);
            if (turned_ >= rc.spin_angle || !room || elapsed > 3.0 * rc.spin_angle / spin.yaw_rate + 1.0) try_plan();
            else out.cmd = spin;
            break;
        }
        case RecoveryBehavior::Wait:
            if (elapsed >= rc.wait_time) try_plan();
            break;
        case RecoveryBehavior::BackUp: {
            const double moved = (Eigen::Vector2d(pose.x, pose.y) - behavior_origin_).norm();
            const VelocityCommand back{-rc.backup_speed, 0, 0};
            const bool room = !in.local || follower_.motionIsFree(pose, back, 0.5, *in.local);
            if (moved >= rc.backup_distance || !room || elapsed > 3.0 * rc.backup_distance / rc.backup_speed)
                try_plan();
            else
                out.cmd = back;
            break;
        }
    }
}

}  // namespace sitewalk::core::nav
