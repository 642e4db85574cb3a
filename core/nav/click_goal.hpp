#pragma once
// Goals by click: the UI hands a pose in the map frame; this checks it against the global
// costmap and says in plain words why it cannot be used, or moves it to the nearest spot
// the robot fits within `snap_radius`.
#include <string>

#include "core/nav/costmap.hpp"
#include "core/nav/mission.hpp"

namespace sitewalk::core::nav {

struct GoalCheck {
    bool ok = false;
    bool moved = false;  // the goal was snapped to a free spot nearby
    Pose2 goal;          // the goal to use
    std::string message; // why not (when !ok) or what was changed
};

GoalCheck checkClickedGoal(const Costmap2D& global, const Pose2& clicked, bool allow_unknown = false,
                           double snap_radius = 0.5);

}  // namespace sitewalk::core::nav
