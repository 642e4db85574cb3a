#include "robot/sim/route_follower.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sitewalk::robot::sim {

RouteFollower::RouteFollower(std::vector<RouteWaypoint> route, FollowerConfig cfg)
    : route_(std::move(route)), cfg_(cfg) {}

double RouteFollower::progress() const {
    return route_.empty() ? 1.0 : std::min(1.0, double(index_) / double(route_.size()));
}

std::string RouteFollower::status() const {
    if (finished()) return "route finished";
    return "to waypoint " + std::to_string(index_ + 1) + " of " + std::to_string(route_.size());
}

DriveOutcome RouteFollower::outcome() const {
    DriveOutcome o;
    o.finished = o.succeeded = finished();
    for (std::size_t i = 0; i < route_.size(); ++i) {
        WaypointOutcome w;
        w.index = static_cast<int>(i) + 1;
        w.reached = i < reached_at_.size();
        w.reached_at_s = w.reached ? reached_at_[i] : -1;
        o.waypoints.push_back(w);
    }
    return o;
}

VelocityCommand RouteFollower::update(const Input& in) {
    constexpr double kDeg = std::numbers::pi / 180;
    VelocityCommand cmd;
    while (!finished()) {
        const RouteWaypoint& wp = route_[index_];
        if (phase_ == Phase::Walk) {
            const double dx = wp.pose.x - in.pose.x, dy = wp.pose.y - in.pose.y;
            const double dist = std::hypot(dx, dy);
            if (dist <= cfg_.arrive_radius) {
                if (reached_at_.size() == index_) reached_at_.push_back(in.stamp.seconds());
                phase_ = wp.face ? Phase::Face : Phase::Dwell;
                dwell_until_ = in.stamp + wp.dwell_s;
                continue;
            }
            const double err = core::wrapAngle(std::atan2(dy, dx) - in.pose.yaw);
            cmd.yaw_rate = std::clamp(cfg_.heading_gain * err, -cfg_.max_yaw_rate, cfg_.max_yaw_rate);
            if (std::abs(err) < cfg_.turn_in_place_deg * kDeg)
                cmd.vx = std::min(cfg_.max_speed, 0.6 * dist + 0.03) * std::cos(err);
            return cmd;
        }
        if (phase_ == Phase::Face) {
            const double err = core::wrapAngle(wp.pose.yaw - in.pose.yaw);
            if (std::abs(err) > cfg_.yaw_tolerance_deg * kDeg) {
                cmd.yaw_rate = std::clamp(cfg_.heading_gain * err, -cfg_.max_yaw_rate, cfg_.max_yaw_rate);
                if (std::abs(cmd.yaw_rate) < 0.08) cmd.yaw_rate = std::copysign(0.08, err);
                return cmd;
            }
            phase_ = Phase::Dwell;
            dwell_until_ = in.stamp + wp.dwell_s;
        }
        if (in.stamp < dwell_until_) return cmd;  // look around: stand still
        ++index_;
        phase_ = Phase::Walk;
    }
    return cmd;
}

}  // namespace sitewalk::robot::sim
