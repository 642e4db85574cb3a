#include "core/nav/route_recorder.hpp"

#include <cmath>

namespace sitewalk::core::nav {

RouteRecorder::RouteRecorder(RouteRecorderConfig config) : config_(config) {}

void RouteRecorder::start(std::string name) {
    mission_ = {};
    mission_.name = std::move(name);
    recording_ = true;
    last_pose_.reset();
}

bool RouteRecorder::addPose(const Pose2& pose) {
    if (!recording_) return false;
    last_pose_ = pose;
    if (!mission_.waypoints.empty()) {
        const Pose2& prev = mission_.waypoints.back().pose;
        const double travel = prev.distanceTo(pose);
        const bool moved = travel > config_.min_distance;
        const bool turned = config_.min_turn > 0 && std::abs(wrapAngle(pose.yaw - prev.yaw)) > config_.min_turn &&
                            travel >= config_.min_turn_travel;
        if (!moved && !turned) return false;
    }
    mission_.waypoints.push_back({pose, false, {}, {}});
    return true;
}

void RouteRecorder::addActionHere(const WaypointAction& action) {
    if (!recording_) return;
    // The action belongs where the robot is now: record that spot if it moved since.
    if (last_pose_ && (mission_.waypoints.empty() || mission_.waypoints.back().pose.distanceTo(*last_pose_) > 0.05))
        mission_.waypoints.push_back({*last_pose_, false, {}, {}});
    if (mission_.waypoints.empty()) return;
    mission_.waypoints.back().use_yaw = true;
    mission_.waypoints.back().actions.push_back(action);
}

Mission RouteRecorder::finish() {
    if (recording_ && last_pose_ &&
        (mission_.waypoints.empty() || mission_.waypoints.back().pose.distanceTo(*last_pose_) > 0.05))
        mission_.waypoints.push_back({*last_pose_, true, {}, {}});
    recording_ = false;
    return mission_;
}

}  // namespace sitewalk::core::nav
