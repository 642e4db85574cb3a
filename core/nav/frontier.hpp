#pragma once
// Frontier exploration (beyond the paper): frontiers are free cells next to unknown space;
// neighbouring ones form a frontier; the next goal is the reachable frontier with the best
// size-to-distance ratio, so a new site can be mapped without a route.
#include <optional>
#include <vector>

#include "core/nav/costmap.hpp"
#include "core/nav/grid_planner.hpp"
#include "core/types/pose.hpp"

namespace sitewalk::core::nav {

struct Frontier {
    Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
    Eigen::Vector2d goal = Eigen::Vector2d::Zero();  // the frontier cell closest to the centroid
    int size = 0;                                    // cells
};

struct FrontierConfig {
    int min_size = 8;              // cells: smaller frontiers are noise
    double min_distance = 0.5;     // m: frontiers closer than this to the robot are ignored
};

std::vector<Frontier> findFrontiers(const Costmap2D& map, const FrontierConfig& config = {});

class FrontierExplorer {
public:
    explicit FrontierExplorer(FrontierConfig config = {}, PlannerConfig planner = {});
    // The next frontier to visit, or nothing when the reachable space is fully explored.
    std::optional<Frontier> nextGoal(const Costmap2D& map, const Pose2& robot);

private:
    FrontierConfig config_;
    GridPlanner planner_;
};

}  // namespace sitewalk::core::nav
