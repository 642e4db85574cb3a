#include "core/nav/costmap.hpp"

#include <algorithm>
#include <cmath>

namespace sitewalk::core::nav {

Costmap2D::Costmap2D(int width, int height, double resolution, Eigen::Vector2d origin, std::uint8_t fill)
    : width_(std::max(0, width)), height_(std::max(0, height)), resolution_(resolution), origin_(origin),
      cells_(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_), fill) {}

CellIndex Costmap2D::worldToCellUnchecked(double x, double y) const {
    return {static_cast<int>(std::floor((x - origin_.x()) / resolution_)),
            static_cast<int>(std::floor((y - origin_.y()) / resolution_))};
}

std::optional<CellIndex> Costmap2D::worldToCell(double x, double y) const {
    const CellIndex c = worldToCellUnchecked(x, y);
    if (!contains(c.x, c.y)) return std::nullopt;
    return c;
}

std::uint8_t Costmap2D::costAt(double x, double y, std::uint8_t outside) const {
    const CellIndex c = worldToCellUnchecked(x, y);
    return get(c.x, c.y, outside);
}

void Costmap2D::fill(std::uint8_t cost) { std::fill(cells_.begin(), cells_.end(), cost); }

void Costmap2D::overlayMax(const Costmap2D& other) {
    if (other.empty() || empty()) return;
    // Offset of other's cell (0,0) in our cells (rounded: both grids share the resolution).
    const int dx = static_cast<int>(std::lround((other.origin_.x() - origin_.x()) / resolution_));
    const int dy = static_cast<int>(std::lround((other.origin_.y() - origin_.y()) / resolution_));
    const int y0 = std::max(0, -dy), y1 = std::min(other.height_, height_ - dy);
    const int x0 = std::max(0, -dx), x1 = std::min(other.width_, width_ - dx);
    for (int oy = y0; oy < y1; ++oy) {
        const std::uint8_t* src = other.cells_.data() + other.index(0, oy);
        std::uint8_t* dst = cells_.data() + index(0, oy + dy);
        for (int ox = x0; ox < x1; ++ox) {
            const std::uint8_t c = src[ox];
            if (c == kUnknownCost) continue;
            std::uint8_t& d = dst[ox + dx];
            if (d == kUnknownCost || c > d) d = c;
        }
    }
}

void Costmap2D::shiftOrigin(const Eigen::Vector2d& new_origin, std::uint8_t fill) {
    const int dx = static_cast<int>(std::lround((new_origin.x() - origin_.x()) / resolution_));
    const int dy = static_cast<int>(std::lround((new_origin.y() - origin_.y()) / resolution_));
    if (dx == 0 && dy == 0) return;
    std::vector<std::uint8_t> moved(cells_.size(), fill);
    for (int y = 0; y < height_; ++y) {
        const int sy = y + dy;
        if (sy < 0 || sy >= height_) continue;
        for (int x = 0; x < width_; ++x) {
            const int sx = x + dx;
            if (sx >= 0 && sx < width_) moved[index(x, y)] = cells_[index(sx, sy)];
        }
    }
    cells_.swap(moved);
    origin_ += resolution_ * Eigen::Vector2d(dx, dy);
}

}  // namespace sitewalk::core::nav
