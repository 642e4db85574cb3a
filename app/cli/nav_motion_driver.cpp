#include "app/cli/nav_motion_driver.hpp"

#include "app/cli/scene_occupancy.hpp"
#include "core/nav/global_costmap.hpp"

namespace sitewalk::cli {

using namespace core::nav;

Mission NavMotionDriver::routeMission(const robot::sim::Scene& scene) {
    Mission m;
    m.name = "scene " + scene.id + " route";
    for (const auto& w : scene.route) {
        Waypoint wp{w.pose, w.face, {}, {}};
        if (w.dwell_s > 0) wp.actions.push_back(WaypointAction::pause(w.dwell_s));
        m.waypoints.push_back(std::move(wp));
    }
    return m;
}

NavMotionDriver::NavMotionDriver(const robot::sim::Scene& scene, ExecutorConfig config)
    : global_(GlobalCostmapBuilder().build(sceneOccupancy(scene, 0.05))), exec_(config) {
    exec_.start(routeMission(scene));
}

robot::VelocityCommand NavMotionDriver::update(const Input& in) {
    ExecutorInput input;
    input.now = in.stamp;
    input.pose = in.pose;
    input.global = &global_;
    const ExecutorOutput out = exec_.tick(input);
    for (const MissionEvent& e : out.events) {
        if (e.type == MissionEvent::Type::WaypointReached) ++reached_;
        last_event_ = e.message;
    }
    return {out.cmd.vx, out.cmd.vy, out.cmd.yaw_rate};
}

bool NavMotionDriver::finished() const {
    return exec_.state() != MissionState::Running && exec_.state() != MissionState::Paused;
}

double NavMotionDriver::progress() const {
    const std::size_t n = exec_.mission().waypoints.size();
    return n ? std::min(1.0, double(reached_) / double(n)) : 1.0;
}

std::string NavMotionDriver::status() const {
    if (exec_.state() == MissionState::Failed) return "navigation failed: " + exec_.lastError();
    if (finished()) return std::string("navigation ") + toString(exec_.state());
    return "to waypoint " + std::to_string(exec_.currentWaypoint() + 1) + " of " +
           std::to_string(exec_.mission().waypoints.size()) + " (" + toString(exec_.phase()) + ")" +
           (last_event_.empty() ? "" : ", " + last_event_);
}

}  // namespace sitewalk::cli
