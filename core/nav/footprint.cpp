#include "core/nav/footprint.hpp"

#include <algorithm>
#include <cmath>

namespace sitewalk::core::nav {

double Footprint::inscribedRadius() const { return 0.5 * std::min(length, width); }
double Footprint::circumscribedRadius() const { return 0.5 * std::hypot(length, width); }

std::array<Eigen::Vector2d, 4> Footprint::corners(const Pose2& pose) const {
    const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
    const double hl = 0.5 * length, hw = 0.5 * width;
    std::array<Eigen::Vector2d, 4> out;
    const double lx[4] = {hl, -hl, -hl, hl}, ly[4] = {hw, hw, -hw, -hw};
    for (int i = 0; i < 4; ++i) out[i] = {pose.x + c * lx[i] - s * ly[i], pose.y + s * lx[i] + c * ly[i]};
    return out;
}

namespace {

// Visits the cells whose centres lie inside the (padded) footprint; stops when f returns true.
template <class F>
bool forEachCellUnder(const Costmap2D& map, const Footprint& fp, const Pose2& pose, double padding, F&& f) {
    const double hl = 0.5 * fp.length + padding, hw = 0.5 * fp.width + padding;
    const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
    const double ext = std::abs(c) * hl + std::abs(s) * hw, eyt = std::abs(s) * hl + std::abs(c) * hw;
    const CellIndex lo = map.worldToCellUnchecked(pose.x - ext, pose.y - eyt);
    const CellIndex hi = map.worldToCellUnchecked(pose.x + ext, pose.y + eyt);
    for (int y = std::max(0, lo.y); y <= std::min(map.height() - 1, hi.y); ++y) {
        for (int x = std::max(0, lo.x); x <= std::min(map.width() - 1, hi.x); ++x) {
            const Eigen::Vector2d p = map.cellCenter(x, y);
            const double dx = p.x() - pose.x, dy = p.y() - pose.y;
            const double bx = c * dx + s * dy, by = -s * dx + c * dy;  // in the body frame
            if (std::abs(bx) <= hl && std::abs(by) <= hw && f(map.at(x, y))) return true;
        }
    }
    return false;
}

}  // namespace

bool footprintCollides(const Costmap2D& map, const Footprint& fp, const Pose2& pose, double padding) {
    return forEachCellUnder(map, fp, pose, padding, [](std::uint8_t c) { return c == kLethalCost; });
}

std::uint8_t footprintMaxCost(const Costmap2D& map, const Footprint& fp, const Pose2& pose, double padding) {
    std::uint8_t best = kFreeCost;
    forEachCellUnder(map, fp, pose, padding, [&](std::uint8_t c) {
        if (c != kUnknownCost) best = std::max(best, c);
        return best == kLethalCost;
    });
    return best;
}

}  // namespace sitewalk::core::nav
