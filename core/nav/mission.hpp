#pragma once
// A mission: waypoints in the map frame, each with optional actions done on arrival
// (capture a burst of frames, turn 360 degrees in place, pause), run `loops` times.
// Plain values; save/load lives in mission_json.hpp.
#include <optional>
#include <string>
#include <vector>

#include "core/types/pose.hpp"

namespace sitewalk::core::nav {

struct WaypointAction {
    enum class Type { CaptureBurst, Turn360, Pause };
    Type type = Type::Pause;
    int count = 5;           // CaptureBurst: frames
    double interval = 0.5;   // CaptureBurst: s between frames
    double duration = 2.0;   // Pause: s

    static WaypointAction captureBurst(int count = 5, double interval = 0.5) {
        return {Type::CaptureBurst, count, interval, 0};
    }
    static WaypointAction turn360() { return {Type::Turn360, 0, 0, 0}; }
    static WaypointAction pause(double seconds) { return {Type::Pause, 0, 0, seconds}; }
    bool operator==(const WaypointAction&) const = default;
};
const char* toString(WaypointAction::Type t);
std::optional<WaypointAction::Type> actionTypeFromString(const std::string& s);

struct Waypoint {
    Pose2 pose;                    // map frame
    bool use_yaw = false;          // arrive facing pose.yaw
    std::string name;              // optional label shown in the UI
    std::vector<WaypointAction> actions;

    bool operator==(const Waypoint& o) const {
        return pose.x == o.pose.x && pose.y == o.pose.y && pose.yaw == o.pose.yaw && use_yaw == o.use_yaw &&
               name == o.name && actions == o.actions;
    }
};

struct Mission {
    std::string name;
    std::vector<Waypoint> waypoints;
    int loops = 1;  // times the route is run; 0 = until aborted

    bool empty() const { return waypoints.empty(); }
    bool operator==(const Mission&) const = default;
    // A one-waypoint mission (a goal clicked in the map).
    static Mission toGoal(const Pose2& goal, bool use_yaw, std::string name = "goal");
    // Path length through the waypoints, from the first (m).
    double routeLength() const;
};

}  // namespace sitewalk::core::nav
