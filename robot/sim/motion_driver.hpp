#pragma once
// Where a mission's velocity commands come from. The simulator ships a simple waypoint
// follower (RouteFollower); the navigation stack (planner + controller) plugs in behind this
// same interface. Called on the mission's thread at the control rate; implementations keep
// no reference to the caller's data past the call.
#include <string>
#include <vector>

#include "core/types/pose.hpp"
#include "core/types/time.hpp"
#include "robot/link/robot_link.hpp"

namespace sitewalk::robot::sim {

struct LidarSweep;

// How the walk went, waypoint by waypoint: what a mission summary reports.
struct WaypointOutcome {
    int index = 0;              // 1-based, as the UI counts
    std::string name;           // may be empty
    bool reached = false;
    double reached_at_s = -1;   // robot clock (s) when reached, -1 if never
};

struct DriveOutcome {
    bool finished = false;      // the driver stopped (succeeded or gave up)
    bool succeeded = false;     // every waypoint reached
    std::string failure;        // plain words when it gave up, e.g. "waypoint 4 unreachable: blocked at (x, y)"
    std::vector<WaypointOutcome> waypoints;
};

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
    // Each LiDAR sweep as the robot delivers it (sensor frame, with the simulator's poses),
    // before the next update(); drivers that use the robot's sensors override this.
    virtual void onSweep(const LidarSweep& sweep) { (void)sweep; }
    // The result so far. The default knows only finished(): drivers that can fail say how.
    virtual DriveOutcome outcome() const {
        DriveOutcome o;
        o.finished = finished();
        o.succeeded = o.finished;
        return o;
    }
};

}  // namespace sitewalk::robot::sim
