#pragma once
// A 2D cost grid in Nav2's convention: 0 free ... 252 near obstacles, 253 inscribed (the
// robot's centre here means a collision), 254 lethal (an obstacle), 255 unknown.
// Geometry as core::slam::OccupancyGrid: row-major, cell (0,0)'s lower-left corner at origin.
// A plain value; no locking inside.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

namespace sitewalk::core::nav {

inline constexpr std::uint8_t kFreeCost = 0;
inline constexpr std::uint8_t kInscribedCost = 253;
inline constexpr std::uint8_t kLethalCost = 254;
inline constexpr std::uint8_t kUnknownCost = 255;

struct CellIndex {
    int x = 0, y = 0;
    bool operator==(const CellIndex&) const = default;
};

class Costmap2D {
public:
    Costmap2D() = default;
    Costmap2D(int width, int height, double resolution, Eigen::Vector2d origin,
              std::uint8_t fill = kFreeCost);

    int width() const { return width_; }
    int height() const { return height_; }
    double resolution() const { return resolution_; }
    const Eigen::Vector2d& origin() const { return origin_; }
    bool empty() const { return width_ <= 0 || height_ <= 0; }
    std::size_t size() const { return cells_.size(); }

    bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
    std::size_t index(int x, int y) const {
        return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x);
    }
    std::uint8_t at(int x, int y) const { return cells_[index(x, y)]; }
    // Outside the grid reads as `outside`.
    std::uint8_t get(int x, int y, std::uint8_t outside = kUnknownCost) const {
        return contains(x, y) ? cells_[index(x, y)] : outside;
    }
    void set(int x, int y, std::uint8_t cost) {
        if (contains(x, y)) cells_[index(x, y)] = cost;
    }
    std::uint8_t* data() { return cells_.data(); }
    const std::uint8_t* data() const { return cells_.data(); }
    std::vector<std::uint8_t>& cells() { return cells_; }
    const std::vector<std::uint8_t>& cells() const { return cells_; }

    // The cell holding world point (x, y) (map frame), or nothing when outside.
    std::optional<CellIndex> worldToCell(double x, double y) const;
    // Same without the bounds check (may return cells outside the grid).
    CellIndex worldToCellUnchecked(double x, double y) const;
    Eigen::Vector2d cellCenter(int x, int y) const {
        return origin_ + resolution_ * Eigen::Vector2d(x + 0.5, y + 0.5);
    }
    // Cost at a world point; `outside` when the point is off the grid.
    std::uint8_t costAt(double x, double y, std::uint8_t outside = kUnknownCost) const;

    void fill(std::uint8_t cost);
    // Every cell takes the higher of its cost and `other`'s cost at the same world point
    // (unknown in `other` never overrides; `other` may have any origin, same resolution).
    void overlayMax(const Costmap2D& other);
    // Moves the origin by whole cells (rolling window), keeping the cells that stay inside;
    // newly exposed cells get `fill`.
    void shiftOrigin(const Eigen::Vector2d& new_origin, std::uint8_t fill);

private:
    int width_ = 0, height_ = 0;
    double resolution_ = 0.05;
    Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
    std::vector<std::uint8_t> cells_;
};

}  // namespace sitewalk::core::nav
