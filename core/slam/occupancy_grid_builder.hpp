#pragma once
// Builds the navigation's 2D grid from map-frame keyframe clouds: points in the height band
// the Go2's body sweeps through are obstacles, rays from the sensor to what it saw clear the
// cells on the way, everything never seen stays unknown. Pure function, any thread.
#include <vector>

#include "core/slam/keyframe.hpp"
#include "core/slam/occupancy_grid.hpp"

namespace sitewalk::core::slam {

struct GridConfig {
    double resolution = 0.1;      // m (keyframe clouds are thinned to about this spacing)
    double floor_z = -0.32;       // m, map frame: the Go2's base origin stands ~0.32 m above the floor
    double min_height = 0.08;     // m above floor: lower things are stepped over
    double max_height = 0.50;     // m above floor: the Go2 standing is ~0.40 m tall
    double max_range = 8.0;       // m: farther points neither clear nor block
    // The band's lower edge rises this much per metre of range, so a pose whose pitch is a
    // degree off does not lift the far floor into the band.
    double floor_slope = 0.015;
    int min_hits = 1;             // band points in a cell before it is an obstacle
};

// `clouds[i]` is in the sensor frame, taken at `sensor_poses[i]` (map frame).
OccupancyGrid buildOccupancyGrid(const std::vector<const Points*>& clouds, const std::vector<Pose3>& sensor_poses,
                                 const GridConfig& config);

}  // namespace sitewalk::core::slam
