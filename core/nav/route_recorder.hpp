#pragma once
// Records a route while the inspector drives the robot by hand: the first pose, then a
// waypoint each time the robot has moved more than `min_distance` (or turned more than
// `min_turn`) since the last one, and the final pose on finish().
#include "core/nav/mission.hpp"

namespace sitewalk::core::nav {

struct RouteRecorderConfig {
    double min_distance = 1.0;  // m between recorded waypoints
    double min_turn = 0.0;      // rad; 0 = turning alone never records
    // A turn records only once the robot has also moved this far since the last waypoint,
    // so spinning on the spot does not stack waypoints on one place.
    double min_turn_travel = 0.0;  // m
};

class RouteRecorder {
public:
    explicit RouteRecorder(RouteRecorderConfig config = {});

    void start(std::string name = "recorded route");
    bool recording() const { return recording_; }
    // Returns whether the pose became a waypoint.
    bool addPose(const Pose2& pose);
    // Marks the last recorded waypoint with an action (e.g. the inspector pressed "capture here").
    void addActionHere(const WaypointAction& action);
    const Mission& mission() const { return mission_; }
    // Stops recording; the last pose is kept when it differs from the last waypoint.
    Mission finish();

private:
    RouteRecorderConfig config_;
    Mission mission_;
    bool recording_ = false;
    std::optional<Pose2> last_pose_;
};

}  // namespace sitewalk::core::nav
