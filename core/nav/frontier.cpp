#include "core/nav/frontier.hpp"

#include <algorithm>

namespace sitewalk::core::nav {

namespace {

bool isFrontierCell(const Costmap2D& m, int x, int y) {
    if (m.at(x, y) >= kInscribedCost) return false;  // unknown, lethal or inscribed
    constexpr int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k)
        if (m.get(x + dx[k], y + dy[k], kFreeCost) == kUnknownCost) return true;
    return false;
}

}  // namespace

std::vector<Frontier> findFrontiers(const Costmap2D& map, const FrontierConfig& config) {
    std::vector<Frontier> out;
    std::vector<std::uint8_t> seen(map.size(), 0);
    std::vector<CellIndex> stack, members;
    for (int y = 0; y < map.height(); ++y) {
        for (int x = 0; x < map.width(); ++x) {
            if (seen[map.index(x, y)] || !isFrontierCell(map, x, y)) continue;
            // Flood the 8-connected frontier this cell belongs to.
            members.clear();
            stack.assign(1, {x, y});
            seen[map.index(x, y)] = 1;
            while (!stack.empty()) {
                const CellIndex c = stack.back();
                stack.pop_back();
                members.push_back(c);
                for (int ny = c.y - 1; ny <= c.y + 1; ++ny)
                    for (int nx = c.x - 1; nx <= c.x + 1; ++nx) {
                        if (!map.contains(nx, ny) || seen[map.index(nx, ny)] || !isFrontierCell(map, nx, ny)) continue;
                        seen[map.index(nx, ny)] = 1;
                        stack.push_back({nx, ny});
                    }
            }
            if (static_cast<int>(members.size()) < config.min_size) continue;
            Frontier f;
            f.size = static_cast<int>(members.size());
            for (const CellIndex& c : members) f.centroid += map.cellCenter(c.x, c.y);
            f.centroid /= f.size;
            double best = 1e18;
            for (const CellIndex& c : members) {
                const double d = (map.cellCenter(c.x, c.y) - f.centroid).squaredNorm();
                if (d < best) best = d, f.goal = map.cellCenter(c.x, c.y);
            }
            out.push_back(f);
        }
    }
    return out;
}

FrontierExplorer::FrontierExplorer(FrontierConfig config, PlannerConfig planner)
    : config_(config), planner_(planner) {}

std::optional<Frontier> FrontierExplorer::nextGoal(const Costmap2D& map, const Pose2& robot) {
    std::vector<Frontier> frontiers = findFrontiers(map, config_);
    const Eigen::Vector2d r(robot.x, robot.y);
    // Best ratio first by straight-line distance; the first one a plan reaches wins.
    std::sort(frontiers.begin(), frontiers.end(), [&](const Frontier& a, const Frontier& b) {
        return a.size / (1.0 + (a.goal - r).norm()) > b.size / (1.0 + (b.goal - r).norm());
    });
    for (const Frontier& f : frontiers) {
        if ((f.goal - r).norm() < config_.min_distance) continue;
        if (planner_.plan(map, r, f.goal).ok) return f;
    }
    return std::nullopt;
}

}  // namespace sitewalk::core::nav
