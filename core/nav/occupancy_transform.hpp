#pragma once
// Re-grids an occupancy grid into another frame: the SLAM map (its frame is the robot base
// where mapping started, 0.1 m cells) laid onto the site's frame at the navigation's
// resolution, so the global costmap, the local costmap and the route share one frame. Each
// target cell takes the source cell under its centre (nearest neighbour); outside the source
// it is unknown. Pure function, any thread.
#include <Eigen/Geometry>

#include "core/slam/occupancy_grid.hpp"
#include "core/types/pose.hpp"

namespace sitewalk::core::nav {

// `target_from_source`: where the source frame sits in the target frame. The result covers
// `bounds` (target frame) at `resolution`.
slam::OccupancyGrid transformGrid(const slam::OccupancyGrid& source, const Pose2& target_from_source,
                                  const Eigen::AlignedBox2d& bounds, double resolution);

}  // namespace sitewalk::core::nav
