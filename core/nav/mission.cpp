#include "core/nav/mission.hpp"

namespace sitewalk::core::nav {

const char* toString(WaypointAction::Type t) {
    switch (t) {
        case WaypointAction::Type::CaptureBurst: return "capture_burst";
        case WaypointAction::Type::Turn360: return "turn_360";
        case WaypointAction::Type::Pause: return "pause";
    }
    return "?";
}

std::optional<WaypointAction::Type> actionTypeFromString(const std::string& s) {
    for (auto t : {WaypointAction::Type::CaptureBurst, WaypointAction::Type::Turn360, WaypointAction::Type::Pause})
        if (s == toString(t)) return t;
    return std::nullopt;
}

Mission Mission::toGoal(const Pose2& goal, bool use_yaw, std::string name) {
    Mission m;
    m.name = std::move(name);
    m.waypoints.push_back({goal, use_yaw, "goal", {}});
    return m;
}

double Mission::routeLength() const {
    double l = 0;
    for (std::size_t i = 1; i < waypoints.size(); ++i) l += waypoints[i - 1].pose.distanceTo(waypoints[i].pose);
    return l;
}

}  // namespace sitewalk::core::nav
