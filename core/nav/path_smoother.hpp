#pragma once
// Turns a planner's staircase of cells into a path a legged robot can follow: shortcuts
// across cells never costlier than those the planner chose (so the result stays as safe as
// the plan and never enters a blocked cell), then resampled at even spacing.
#include <vector>

#include "core/nav/costmap.hpp"
#include "core/nav/path.hpp"

namespace sitewalk::core::nav {

struct SmootherConfig {
    double max_shortcut = 2.0;  // m, the longest straight segment a shortcut may make
    double spacing = 0.05;      // m between output points
};

Path smoothPath(const Costmap2D& map, const std::vector<CellIndex>& cells, const SmootherConfig& config = {});
// Evenly spaced points along a polyline (keeps its first and last points).
Path resamplePath(const std::vector<Eigen::Vector2d>& polyline, double spacing);
// Highest cost met along the straight segment a-b (255 when it leaves the map).
std::uint8_t segmentMaxCost(const Costmap2D& map, const Eigen::Vector2d& a, const Eigen::Vector2d& b);

}  // namespace sitewalk::core::nav
