#include "core/nav/path_smoother.hpp"

#include <algorithm>
#include <cmath>

namespace sitewalk::core::nav {

namespace {

// Rank for comparing costs: unknown ranks above everything except blocked-by-obstacle cells.
int rank(std::uint8_t c) { return c == kUnknownCost ? 253 : (c >= kInscribedCost ? c + 1 : c); }

// Whether every cell on segment a-b ranks no higher than `allowed`.
bool segmentWithin(const Costmap2D& map, const Eigen::Vector2d& a, const Eigen::Vector2d& b, int allowed) {
    const double len = (b - a).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len / (map.resolution() / 3.0))));
    for (int i = 0; i <= n; ++i) {
        const Eigen::Vector2d p = a + (b - a) * (double(i) / n);
        if (rank(map.costAt(p.x(), p.y())) > allowed) return false;
    }
    return true;
}

}  // namespace

std::uint8_t segmentMaxCost(const Costmap2D& map, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const double len = (b - a).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len / (map.resolution() / 3.0))));
    std::uint8_t worst = 0;
    for (int i = 0; i <= n; ++i) {
        const Eigen::Vector2d p = a + (b - a) * (double(i) / n);
        worst = std::max(worst, map.costAt(p.x(), p.y()));
    }
    return worst;
}

Path resamplePath(const std::vector<Eigen::Vector2d>& polyline, double spacing) {
    Path out;
    if (polyline.empty()) return out;
    out.points.push_back(polyline.front());
    double carry = 0;  // distance walked since the last output point
    for (std::size_t i = 1; i < polyline.size(); ++i) {
        const Eigen::Vector2d a = polyline[i - 1], b = polyline[i];
        const double len = (b - a).norm();
        if (len <= 0) continue;
        double t = spacing - carry;
        while (t < len) {
            out.points.push_back(a + (b - a) * (t / len));
            t += spacing;
        }
        carry = len - (t - spacing);
    }
    if ((out.points.back() - polyline.back()).norm() > 1e-9) out.points.push_back(polyline.back());
    return out;
}

Path smoothPath(const Costmap2D& map, const std::vector<CellIndex>& cells, const SmootherConfig& config) {
    std::vector<Eigen::Vector2d> centres;
    centres.reserve(cells.size());
    for (const CellIndex& c : cells) centres.push_back(map.cellCenter(c.x, c.y));
    if (centres.size() <= 2) return resamplePath(centres, config.spacing);

    // Greedy string pulling: from each anchor, go as far as a straight, no-costlier line reaches.
    std::vector<Eigen::Vector2d> corners{centres.front()};
    std::size_t anchor = 0;
    while (anchor + 1 < centres.size()) {
        int allowed = rank(map.get(cells[anchor].x, cells[anchor].y));
        std::size_t best = anchor + 1;
        for (std::size_t j = anchor + 1; j < centres.size(); ++j) {
            allowed = std::max(allowed, rank(map.get(cells[j].x, cells[j].y)));
            if ((centres[j] - centres[anchor]).norm() > config.max_shortcut) break;
            if (segmentWithin(map, centres[anchor], centres[j], allowed)) best = j;
        }
        corners.push_back(centres[best]);
        anchor = best;
    }
    return resamplePath(corners, config.spacing);
}

}  // namespace sitewalk::core::nav
