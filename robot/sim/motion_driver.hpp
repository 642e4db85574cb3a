#pragma once
// Where a mission's velocity commands come from. The simulator ships a simple waypoint
// follower (RouteFollower); the navigation stack (planner + controller) plugs in behind this
// same interface. Called on the mission's thread at the control rate; implementations keep
// no reference to the caller's data past the call.
#include <string>

#include "core/types/pose.hpp"
#include "core/types/time.hpp"
#include "robot/link/robot_link.hpp"

namespace sitewalk::robot::sim {

class MotionDriver {
public:
    struct Input {
        core::Timestamp stamp;
        core::Pose2 pose;          // best estimate of the base in the map frame
        const RobotState* state = nullptr;  // latest state (odometry, IMU, mode), may be null
    };
    virtual ~MotionDriver() = default;
    // The velocity to send now (body frame); zero to stand still.
    virtual VelocityCommand update(const Input& in) = 0;
    virtual bool finished() const = 0;
    virtual double progress() const = 0;         // 0..1 along the route
    virtual std::string status() const { return {}; }  // e.g. "to waypoint 3 of 9"
};

}  // namespace sitewalk::robot::sim
