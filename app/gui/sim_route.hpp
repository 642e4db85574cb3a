#pragma once
// A simulated scene's inspection route as a mission in the SLAM map frame. SLAM's map frame
// is the robot's base at the start of mapping, which in the simulator is the scene's start
// pose, so the scene's world coordinates are moved by the inverse of that pose. The dwell of
// a waypoint becomes a pause, its heading (when given) is kept. Any thread; throws the
// scene loader's errors.
#include <string>

#include "core/nav/mission.hpp"

namespace sitewalk::gui {

core::nav::Mission simulatorRoute(const std::string& scene_name);

}  // namespace sitewalk::gui
