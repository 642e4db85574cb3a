#include "core/nav/global_costmap.hpp"

namespace sitewalk::core::nav {

Costmap2D costmapFromOccupancy(const slam::OccupancyGrid& grid, int occupied_threshold) {
    Costmap2D map(grid.width, grid.height, grid.resolution, grid.origin, kUnknownCost);
    const std::size_t n = std::min(map.size(), grid.cells.size());
    std::uint8_t* out = map.data();
    for (std::size_t i = 0; i < n; ++i) {
        const int v = grid.cells[i];
        out[i] = v < 0 ? kUnknownCost : (v >= occupied_threshold ? kLethalCost : kFreeCost);
    }
    return map;
}

GlobalCostmapBuilder::GlobalCostmapBuilder(GlobalCostmapConfig config)
    : config_(config), inflator_(config.inflation) {}

Costmap2D GlobalCostmapBuilder::build(const slam::OccupancyGrid& grid) {
    Costmap2D map = costmapFromOccupancy(grid, config_.occupied_threshold);
    inflator_.inflate(map);
    return map;
}

}  // namespace sitewalk::core::nav
