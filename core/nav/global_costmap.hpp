#pragma once
// The global costmap: the SLAM occupancy grid turned into costs (occupied -> lethal,
// unknown kept unknown, free -> free) and inflated. Rebuilt whenever the map changes.
#include "core/nav/costmap.hpp"
#include "core/nav/inflation.hpp"
#include "core/slam/occupancy_grid.hpp"

namespace sitewalk::core::nav {

struct GlobalCostmapConfig {
    int occupied_threshold = 65;  // occupancy >= this is an obstacle (0..100)
    InflationConfig inflation;
};

// Costs before inflation.
Costmap2D costmapFromOccupancy(const slam::OccupancyGrid& grid, int occupied_threshold = 65);

class GlobalCostmapBuilder {
public:
    explicit GlobalCostmapBuilder(GlobalCostmapConfig config = {});
    const GlobalCostmapConfig& config() const { return config_; }
    Costmap2D build(const slam::OccupancyGrid& grid);

private:
    GlobalCostmapConfig config_;
    Inflator inflator_;
};

}  // namespace sitewalk::core::nav
