#include "core/nav/click_goal.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

namespace sitewalk::core::nav {

GoalCheck checkClickedGoal(const Costmap2D& global, const Pose2& clicked, bool allow_unknown, double snap_radius) {
    GoalCheck r;
    r.goal = clicked;
    const auto cell = global.worldToCell(clicked.x, clicked.y);
    if (!cell) {
        r.message = "That spot is outside the map. Click inside the mapped area.";
        return r;
    }
    auto usable = [&](std::uint8_t c) { return c < kInscribedCost || (allow_unknown && c == kUnknownCost); };
    if (usable(global.at(cell->x, cell->y))) {
        r.ok = true;
        return r;
    }
    const int rad = static_cast<int>(std::floor(snap_radius / global.resolution()));
    int best = std::numeric_limits<int>::max();
    for (int dy = -rad; dy <= rad; ++dy)
        for (int dx = -rad; dx <= rad; ++dx) {
            const int d2 = dx * dx + dy * dy;
            if (d2 > rad * rad || d2 >= best || !usable(global.get(cell->x + dx, cell->y + dy))) continue;
            best = d2;
            const Eigen::Vector2d c = global.cellCenter(cell->x + dx, cell->y + dy);
            r.goal.x = c.x();
            r.goal.y = c.y();
        }
    if (best != std::numeric_limits<int>::max()) {
        r.ok = r.moved = true;
        char buf[128];
        std::snprintf(buf, sizeof buf, "Moved the goal %.2f m to (%.2f, %.2f), where the robot fits.",
                      std::sqrt(double(best)) * global.resolution(), r.goal.x, r.goal.y);
        r.message = buf;
        return r;
    }
    const std::uint8_t c = global.at(cell->x, cell->y);
    r.message = c == kUnknownCost ? "That spot has not been mapped yet. Click in explored space."
                                  : "The robot does not fit there: it is on or too close to an obstacle. "
                                    "Click in open space.";
    return r;
}

}  // namespace sitewalk::core::nav
