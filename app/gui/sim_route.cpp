#include "app/gui/sim_route.hpp"

#include "robot/sim/scene_loader.hpp"

namespace sitewalk::gui {

core::nav::Mission simulatorRoute(const std::string& scene_name) {
    const robot::sim::Scene scene = robot::sim::loadSceneByName(scene_name.empty() ? "A" : scene_name);
    const core::Pose2 start = scene.start;
    const core::Pose2 to_map = start.inverse();
    core::nav::Mission m;
    m.name = "scene " + scene.id + " route";
    for (const auto& w : scene.route) {
        core::nav::Waypoint wp;
        wp.pose = to_map.compose(w.pose);
        wp.use_yaw = w.face;
        if (w.dwell_s > 0) wp.actions.push_back(core::nav::WaypointAction::pause(w.dwell_s));
        m.waypoints.push_back(std::move(wp));
    }
    return m;
}

}  // namespace sitewalk::gui
