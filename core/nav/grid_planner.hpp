#pragma once
// The global planner: Dijkstra (as in the paper) or A* on an 8-connected costmap, with a
// bucket queue on integer costs over flat arrays (no allocation once warmed up), so a
// 1000x1000 grid plans in milliseconds; both stop as soon as the goal is expanded. A step
// costs its length (12 straight, 17 diagonal: 17/12 ~ sqrt 2) times the entered cell's
// multiplier (16 when free, growing with the cost). Cells at or above `blocked_cost` (inscribed by default) are walls; no corner cutting.
// One planner per thread: it keeps its scratch buffers between calls.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/nav/costmap.hpp"
#include "core/nav/path.hpp"

namespace sitewalk::core::nav {

enum class PlannerAlgorithm { Dijkstra, AStar };
const char* toString(PlannerAlgorithm a);

struct PlannerConfig {
    PlannerAlgorithm algorithm = PlannerAlgorithm::Dijkstra;
    bool allow_unknown = false;       // plan through unexplored cells
    std::uint8_t unknown_cost = 128;  // the cost unexplored cells count as when allowed
    double cost_weight = 3.0;         // a cell at 252 costs 1 + cost_weight times a free one
    std::uint8_t blocked_cost = kInscribedCost;  // cells >= this are not traversable
    double goal_tolerance = 0.0;      // m: a blocked goal may move to a free cell this close
    double start_escape_radius = 0.5; // m: a start inside inflation may leave through it
};

struct PlanResult {
    bool ok = false;
    std::string error;                 // plain words when !ok
    std::vector<CellIndex> cells;      // start to goal
    Path path;                         // cell centres, map frame
    std::uint64_t cost = 0;            // in planner units (see cellMultiplier)
    std::size_t expanded = 0;          // cells taken off the queue
};

class GridPlanner {
public:
    static constexpr int kStraightUnits = 12;
    static constexpr int kDiagonalUnits = 17;

    explicit GridPlanner(PlannerConfig config = {});

    const PlannerConfig& config() const { return config_; }
    void setConfig(const PlannerConfig& config);
    // Step-cost multiplier for entering a cell of this cost; 0 when it is not traversable.
    int cellMultiplier(std::uint8_t cost) const { return multiplier_[cost]; }

    PlanResult plan(const Costmap2D& map, const Eigen::Vector2d& start, const Eigen::Vector2d& goal);
    PlanResult planCells(const Costmap2D& map, CellIndex start, CellIndex goal);

private:
    // A bucket of the queue: a plain array that only grows (reused across calls).
    struct Bucket {
        std::uint32_t* items = nullptr;  // into storage_
        std::uint32_t size = 0, capacity = 0;
    };
    void buildMultipliers();
    void grow(std::size_t bucket);
    bool findGoalNear(const Costmap2D& map, CellIndex& goal) const;
    void prepare(const Costmap2D& map, CellIndex start);
    template <bool kAStar>
    bool search(std::uint32_t start, std::uint32_t goal, CellIndex goal_cell, std::size_t& expanded);

    PlannerConfig config_;
    std::array<std::uint8_t, 256> multiplier_{};
    // Scratch over the grid padded by one wall cell on each side, kept between calls, so
    // neighbours are fixed offsets and need no bounds checks.
    int pw_ = 0, ph_ = 0;
    std::vector<std::uint8_t> weight_;    // multiplier per padded cell, 0 = wall
    std::vector<std::uint32_t> dist_;     // best cost so far; walls and the border hold 0
    std::vector<std::uint8_t> state_;     // A*: 1 once expanded
    std::vector<Bucket> buckets_;         // a ring: queued keys span less than its size
    std::vector<std::vector<std::uint32_t>> storage_;  // each bucket's items
};

}  // namespace sitewalk::core::nav
