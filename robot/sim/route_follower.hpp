#pragma once
// The simulator's simple waypoint follower: turn towards the next waypoint, walk to it,
// face the waypoint's heading when it has one, dwell, go on. No obstacle avoidance: scene
// routes are laid out free of obstacles. A plain class; see MotionDriver.
#include <vector>

#include "robot/sim/motion_driver.hpp"
#include "robot/sim/scene.hpp"

namespace sitewalk::robot::sim {

struct FollowerConfig {
    double max_speed = 0.15;         // m/s (the paper's navigation limit)
    double max_yaw_rate = 0.6;       // rad/s
    double arrive_radius = 0.12;     // m
    double heading_gain = 1.8;
    double turn_in_place_deg = 30;   // turn on the spot beyond this heading error
    double yaw_tolerance_deg = 4;
};

class RouteFollower : public MotionDriver {
public:
    RouteFollower(std::vector<RouteWaypoint> route, FollowerConfig cfg = {});

    VelocityCommand update(const Input& in) override;
    bool finished() const override { return index_ >= route_.size(); }
    double progress() const override;
    std::string status() const override;
    DriveOutcome outcome() const override;
    std::size_t waypointIndex() const { return index_; }

private:
    enum class Phase { Walk, Face, Dwell };
    std::vector<RouteWaypoint> route_;
    FollowerConfig cfg_;
    std::size_t index_ = 0;
    Phase phase_ = Phase::Walk;
    core::Timestamp dwell_until_;
    std::vector<double> reached_at_;  // stamp (s) each waypoint was reached
};

}  // namespace sitewalk::robot::sim
