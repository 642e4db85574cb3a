#pragma once
// The robot's footprint (a rectangle centred on the base, long side along body x) and the
// collision test against a costmap: any lethal cell under the rectangle is a collision.
#include <array>

#include "core/nav/costmap.hpp"
#include "core/types/pose.hpp"

namespace sitewalk::core::nav {

struct Footprint {
    double length = 0.82;  // m, along body x (Go2)
    double width = 0.70;   // m, along body y

    double inscribedRadius() const;      // the largest circle inside: half the short side
    double circumscribedRadius() const;  // the smallest circle around it: half the diagonal
    std::array<Eigen::Vector2d, 4> corners(const Pose2& pose) const;  // map frame, CCW
};

// Collision when any cell whose centre lies inside the footprint (grown by `padding` metres)
// is lethal; unknown counts as free here (the planner decides about unknown space).
bool footprintCollides(const Costmap2D& map, const Footprint& fp, const Pose2& pose, double padding = 0.0);
// Highest cost under the footprint (unknown ignored); kFreeCost when off the grid.
std::uint8_t footprintMaxCost(const Costmap2D& map, const Footprint& fp, const Pose2& pose, double padding = 0.0);

}  // namespace sitewalk::core::nav
