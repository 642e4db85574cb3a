#pragma once
// The 2D occupancy grid the navigation plans on, built by the SLAM map from the height band
// the Go2's body sweeps through. Conventions as ROS nav_msgs/OccupancyGrid: row-major cells,
// cell (0, 0) has its lower-left corner at `origin`, x grows with column, y with row.
// A plain value: whoever holds a copy owns it; no locking inside.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/types/time.hpp"

namespace sitewalk::core::slam {

struct OccupancyGrid {
    static constexpr std::int8_t kUnknown = -1;
    static constexpr std::int8_t kFree = 0;
    static constexpr std::int8_t kOccupied = 100;

    double resolution = 0.05;                        // metres per cell side
    Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // world (map frame) x, y of cell (0,0)'s corner
    int width = 0;                                   // cells along x
    int height = 0;                                  // cells along y
    std::vector<std::int8_t> cells;                  // width * height, index y * width + x
    Timestamp stamp;                                 // time of the newest data in it
    std::uint64_t version = 0;                       // grows with every rebuild

    bool empty() const { return width <= 0 || height <= 0; }
    bool contains(int cx, int cy) const { return cx >= 0 && cy >= 0 && cx < width && cy < height; }
    std::size_t index(int cx, int cy) const {
        return static_cast<std::size_t>(cy) * static_cast<std::size_t>(width) + static_cast<std::size_t>(cx);
    }
    // Outside the grid is unknown.
    std::int8_t at(int cx, int cy) const { return contains(cx, cy) ? cells[index(cx, cy)] : kUnknown; }
    void set(int cx, int cy, std::int8_t v) {
        if (contains(cx, cy)) cells[index(cx, cy)] = v;
    }
    // The cell holding world point (x, y), or nothing when outside the grid.
    std::optional<Eigen::Vector2i> worldToCell(double x, double y) const {
        const int cx = static_cast<int>(std::floor((x - origin.x()) / resolution));
        const int cy = static_cast<int>(std::floor((y - origin.y()) / resolution));
        if (!contains(cx, cy)) return std::nullopt;
        return Eigen::Vector2i(cx, cy);
    }
    Eigen::Vector2d cellCenter(int cx, int cy) const {
        return origin + resolution * Eigen::Vector2d(cx + 0.5, cy + 0.5);
    }
    // All cells unknown, sized to cover [min, max] in the map frame.
    static OccupancyGrid covering(const Eigen::Vector2d& min, const Eigen::Vector2d& max, double resolution) {
        OccupancyGrid g;
        g.resolution = resolution;
        g.origin = Eigen::Vector2d(std::floor(min.x() / resolution), std::floor(min.y() / resolution)) * resolution;
        g.width = std::max(1, static_cast<int>(std::ceil((max.x() - g.origin.x()) / resolution)));
        g.height = std::max(1, static_cast<int>(std::ceil((max.y() - g.origin.y()) / resolution)));
        g.cells.assign(static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height), kUnknown);
        return g;
    }
};

}  // namespace sitewalk::core::slam
