#pragma once
// The ground-truth occupancy grid of a simulated scene: every triangle clipped to a height
// band above the floor and rasterised conservatively (any cell the clipped triangle touches
// is occupied). Stands in for the SLAM map in navigation tests, and at a fine resolution
// serves as the "did the footprint touch geometry" oracle.
#include "core/slam/occupancy_grid.hpp"
#include "robot/sim/scene.hpp"

namespace sitewalk::robot::sim::test {

struct HeightBand {
    double min = 0.08;  // m above the floor
    double max = 0.60;
};

core::slam::OccupancyGrid sceneOccupancy(const Scene& scene, double resolution, HeightBand band = {},
                                         double margin = 1.0);

}  // namespace sitewalk::robot::sim::test
