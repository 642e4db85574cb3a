#pragma once
// The ground-truth occupancy grid of a simulated scene: every triangle clipped to the height
// band the Go2's body sweeps through and rasterised conservatively (any cell the clipped
// triangle touches is occupied). The map the navigation plans on in the simulator while
// SLAM is not in the loop; at a fine resolution, the collision oracle of the nav tests.
#include "core/slam/occupancy_grid.hpp"
#include "robot/sim/scene.hpp"

namespace sitewalk::robot::sim {

struct HeightBand {
    double min = 0.08;  // m above the floor
    double max = 0.60;
};

core::slam::OccupancyGrid sceneOccupancy(const Scene& scene, double resolution, HeightBand band = {},
                                         double margin = 1.0);

}  // namespace sitewalk::robot::sim
