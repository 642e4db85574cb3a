#include "core/nav/controller.hpp"

#include <algorithm>
#include <cmath>

namespace sitewalk::core::nav {

namespace {

constexpr double kCollisionPadding = 0.02;  // m added around the footprint when checking motion
constexpr double kSimStep = 0.05;           // s between checked poses

Pose2 integrate(const Pose2& p, const VelocityCommand& cmd, double dt) {
    const double c = std::cos(p.yaw), s = std::sin(p.yaw);
    return {p.x + (c * cmd.vx - s * cmd.vy) * dt, p.y + (s * cmd.vx + c * cmd.vy) * dt,
            wrapAngle(p.yaw + cmd.yaw_rate * dt)};
}

}  // namespace

const char* toString(ControlStatus s) {
    switch (s) {
        case ControlStatus::NoPath: return "no path";
        case ControlStatus::Following: return "following";
        case ControlStatus::GoalReached: return "goal reached";
        case ControlStatus::Blocked: return "blocked";
    }
    return "?";
}

ControllerConfig ControllerConfig::withinRobotLimits() const {
    ControllerConfig c = *this;
    c.max_linear = std::clamp(c.max_linear, 0.0, kRobotMaxLinear);
    c.max_yaw_rate = std::clamp(c.max_yaw_rate, 0.0, kRobotMaxYawRate);
    c.min_speed = std::min(c.min_speed, c.max_linear);
    return c;
}

PathFollower::PathFollower(ControllerConfig config) : config_(config.withinRobotLimits()) {}

void PathFollower::setPath(Path path, std::optional<double> goal_yaw) {
    path_ = std::move(path);
    goal_yaw_ = goal_yaw;
    progress_ = 0;
}

void PathFollower::clear() {
    path_ = {};
    goal_yaw_.reset();
    progress_ = 0;
    speed_ = 0;
}

void PathFollower::updateProgress(const Pose2& pose) {
    const Eigen::Vector2d p(pose.x, pose.y);
    const auto& pts = path_.points;
    auto search = [&](std::size_t from, std::size_t to) {
        std::size_t best = from;
        double best_d = (pts[from] - p).squaredNorm();
        for (std::size_t i = from + 1; i < to; ++i) {
            const double d = (pts[i] - p).squaredNorm();
            if (d < best_d) best_d = d, best = i;
        }
        return std::pair{best, best_d};
    };
    auto [best, d2] = search(progress_, std::min(pts.size(), progress_ + 60));
    if (d2 > 0.5 * 0.5) best = search(progress_, pts.size()).first;  // far off: look along all of it
    progress_ = best;
}

bool PathFollower::motionIsFree(const Pose2& pose, const VelocityCommand& cmd, double seconds,
                                const Costmap2D& local, Eigen::Vector2d* hit) const {
    Pose2 p = pose;
    const int steps = std::max(1, static_cast<int>(std::ceil(seconds / kSimStep)));
    for (int i = 0; i < steps; ++i) {
        p = integrate(p, cmd, kSimStep);
        if (footprintCollides(local, config_.footprint, p, kCollisionPadding)) {
            if (hit) *hit = {p.x, p.y};
            return false;
        }
    }
    return true;
}

ControlOutput PathFollower::compute(const Pose2& pose, const Costmap2D* local, double dt) {
    ControlOutput out;
    if (path_.empty()) {
        speed_ = 0;
        return out;
    }
    updateProgress(pose);
    const auto& pts = path_.points;
    const Eigen::Vector2d pos(pose.x, pose.y);
    double remaining = (pts[progress_] - pos).norm();
    for (std::size_t i = progress_ + 1; i < pts.size(); ++i) remaining += (pts[i] - pts[i - 1]).norm();
    out.distance_to_goal = remaining;
    out.status = ControlStatus::Following;

    // New obstacles on the path ahead: the executor replans around them.
    if (local) {
        double walked = 0;
        for (std::size_t i = progress_; i < pts.size() && walked < config_.path_check_distance; ++i) {
            if (i > progress_) walked += (pts[i] - pts[i - 1]).norm();
            const std::uint8_t c = local->costAt(pts[i].x(), pts[i].y(), kFreeCost);
            if (c >= kInscribedCost && c != kUnknownCost) {
                out.path_blocked = true;
                out.blocked_at = pts[i];
                break;
            }
        }
    }

    // At the goal position: turn to the goal heading, then stop.
    const double to_end = (pts.back() - pos).norm();
    if (to_end <= config_.goal_tolerance && remaining <= config_.goal_tolerance + 0.2) {
        speed_ = 0;
        const double e = goal_yaw_ ? wrapAngle(*goal_yaw_ - pose.yaw) : 0.0;
        if (std::abs(e) <= config_.yaw_tolerance) {
            out.status = ControlStatus::GoalReached;
            return out;
        }
        const double w = std::clamp(config_.heading_gain * e, -config_.max_yaw_rate, config_.max_yaw_rate);
        out.cmd.yaw_rate = std::copysign(std::max(std::abs(w), 0.25), e);
        if (local && !motionIsFree(pose, out.cmd, 0.5, *local, &out.blocked_at)) {
            out.cmd = {};
            out.status = ControlStatus::Blocked;
        }
        return out;
    }

    // Look-ahead point and the heading to face.
    std::size_t look = progress_;
    while (look + 1 < pts.size() && (pts[look] - pos).norm() < config_.lookahead) ++look;
    const Eigen::Vector2d d = pts[look] - pos;
    const bool final_turn = goal_yaw_ && remaining < 0.5 * config_.approach_distance;
    double heading = d.norm() > 1e-6 ? std::atan2(d.y(), d.x()) : pose.yaw;
    if (final_turn) heading = *goal_yaw_;
    const double e = wrapAngle(heading - pose.yaw);
    out.cmd.yaw_rate = std::clamp(config_.heading_gain * e, -config_.max_yaw_rate, config_.max_yaw_rate);

    // Regulated speed: heading error, goal approach, obstacle proximity, acceleration.
    double v = config_.max_linear;
    if (!final_turn) {
        if (std::abs(e) >= config_.turn_first_angle) v = 0;
        else v *= std::max(0.25, 1.0 - std::abs(e) / config_.turn_first_angle);
    }
    v = std::min(v, std::max(config_.min_speed, config_.max_linear * remaining / config_.approach_distance));
    if (local) {
        // The cost at the centre already measures clearance against the inscribed radius.
        const std::uint8_t c = local->costAt(pose.x, pose.y, kFreeCost);
        if (c > config_.slow_cost && c != kUnknownCost) {
            const double scale = 1.0 - double(c - config_.slow_cost) / double(kLethalCost - config_.slow_cost);
            v = std::min(v, std::max(config_.min_speed, config_.max_linear * scale));
        }
    }
    v = std::min(v, speed_ + config_.max_accel * dt);
    if (d.norm() < 1e-6) v = 0;
    speed_ = v;

    if (v > 0) {
        const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
        const Eigen::Vector2d u = d.normalized();
        out.cmd.vx = v * (c * u.x() + s * u.y());
        out.cmd.vy = v * (-s * u.x() + c * u.y());
    }

    // Never drive the footprint into an obstacle: stop instead.
    if (local) {
        const double seconds =
            v > 1e-3 ? std::min(4.0, std::max(config_.collision_horizon, config_.min_check_distance / v)) : 0.5;
        if (!motionIsFree(pose, out.cmd, seconds, *local, &out.blocked_at)) {
            out.cmd = {};
            speed_ = 0;
            out.status = ControlStatus::Blocked;
        }
    }
    return out;
}

}  // namespace sitewalk::core::nav
