#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "core/nav/grid_planner.hpp"
#include "core/nav/inflation.hpp"
#include "core/nav/path_smoother.hpp"

using namespace sitewalk::core::nav;

namespace {

constexpr int kDx[8] = {1, 0, -1, 0, 1, -1, -1, 1};
constexpr int kDy[8] = {0, 1, 0, -1, 1, 1, -1, -1};

// Optimal cost by relaxing every edge until nothing changes (Bellman-Ford), with the
// planner's published step costs: independent of its queue and its bookkeeping.
std::uint64_t bruteForceCost(const Costmap2D& m, const GridPlanner& p, CellIndex s, CellIndex g) {
    const std::uint64_t inf = std::numeric_limits<std::uint64_t>::max();
    std::vector<std::uint64_t> d(m.size(), inf);
    d[m.index(s.x, s.y)] = 0;
    auto passable = [&](int x, int y) { return m.contains(x, y) && p.cellMultiplier(m.at(x, y)) > 0; };
    for (bool changed = true; changed;) {
        changed = false;
        for (int y = 0; y < m.height(); ++y)
            for (int x = 0; x < m.width(); ++x) {
                const std::uint64_t dc = d[m.index(x, y)];
                if (dc == inf) continue;
                for (int k = 0; k < 8; ++k) {
                    const int nx = x + kDx[k], ny = y + kDy[k];
                    if (!passable(nx, ny)) continue;
                    if (k >= 4 && (!passable(x + kDx[k], y) || !passable(x, y + kDy[k]))) continue;
                    const std::uint64_t nd = dc + std::uint64_t(k < 4 ? 12 : 17) * p.cellMultiplier(m.at(nx, ny));
                    if (nd < d[m.index(nx, ny)]) d[m.index(nx, ny)] = nd, changed = true;
                }
            }
    }
    return d[m.index(g.x, g.y)];
}

// Recomputes a returned path's cost and checks it is a legal 8-connected walk.
std::uint64_t walkCost(const Costmap2D& m, const GridPlanner& p, const std::vector<CellIndex>& cells) {
    std::uint64_t c = 0;
    for (std::size_t i = 1; i < cells.size(); ++i) {
        const int dx = cells[i].x - cells[i - 1].x, dy = cells[i].y - cells[i - 1].y;
        EXPECT_LE(std::abs(dx), 1);
        EXPECT_LE(std::abs(dy), 1);
        EXPECT_GT(p.cellMultiplier(m.at(cells[i].x, cells[i].y)), 0);
        c += std::uint64_t(dx != 0 && dy != 0 ? 17 : 12) * p.cellMultiplier(m.at(cells[i].x, cells[i].y));
    }
    return c;
}

Costmap2D randomMap(int w, int h, double obstacle_fraction, std::uint32_t seed, bool with_costs) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    std::uniform_int_distribution<int> cost(1, 252);
    Costmap2D m(w, h, 0.05, {0, 0});
    for (auto& c : m.cells()) c = u(rng) < obstacle_fraction ? kLethalCost : (with_costs && u(rng) < 0.4 ? cost(rng) : 0);
    m.set(0, 0, 0);
    m.set(w - 1, h - 1, 0);
    return m;
}

}  // namespace

class PlannerOptimality : public ::testing::TestWithParam<PlannerAlgorithm> {};

TEST_P(PlannerOptimality, finds_the_cheapest_path_that_brute_force_finds_on_small_random_grids) {
    for (std::uint32_t seed = 1; seed <= 25; ++seed) {
        const Costmap2D m = randomMap(24, 18, 0.25, seed, seed % 2 == 0);
        PlannerConfig cfg;
        cfg.algorithm = GetParam();
        GridPlanner p(cfg);
        std::mt19937 rng(seed * 7);
        const CellIndex s{0, 0}, g{int(rng() % 24), int(rng() % 18)};
        if (m.at(g.x, g.y) == kLethalCost) continue;
        const std::uint64_t best = bruteForceCost(m, p, s, g);
        const PlanResult r = p.planCells(m, s, g);
        if (best == std::numeric_limits<std::uint64_t>::max()) {
            EXPECT_FALSE(r.ok) << "seed " << seed;
            continue;
        }
        ASSERT_TRUE(r.ok) << "seed " << seed << ": " << r.error;
        EXPECT_EQ(r.cost, best) << "seed " << seed;
        EXPECT_EQ(walkCost(m, p, r.cells), best) << "seed " << seed;
        EXPECT_EQ(r.cells.front(), s);
        EXPECT_EQ(r.cells.back(), g);
    }
}

INSTANTIATE_TEST_SUITE_P(Both, PlannerOptimality,
                         ::testing::Values(PlannerAlgorithm::Dijkstra, PlannerAlgorithm::AStar),
                         [](const auto& info) { return std::string(toString(info.param)); });

// The planner keeps its buffers between calls (walls hold distance 0, nothing is cleared
// that the next fill does not overwrite): one instance, reused on grids of changing size,
// costs and unknown space, with random ends, must match brute force every time.
TEST_P(PlannerOptimality, stays_optimal_when_one_instance_is_reused_on_changing_random_grids) {
    PlannerConfig cfg;
    cfg.algorithm = GetParam();
    cfg.allow_unknown = true;
    GridPlanner p(cfg);
    std::mt19937 rng(GetParam() == PlannerAlgorithm::AStar ? 11 : 12);
    int planned = 0;
    for (int round = 0; round < 40; ++round) {
        const int w = 5 + int(rng() % 30), h = 5 + int(rng() % 30);
        Costmap2D m = randomMap(w, h, 0.05 + 0.3 * double(rng() % 100) / 100.0, rng(), round % 3 != 0);
        for (auto& c : m.cells())
            if (rng() % 10 == 0) c = kUnknownCost;
        if (round % 4 == 1) Inflator({0.1, 0.3, 3.0}).inflate(m);
        const CellIndex s{int(rng() % w), int(rng() % h)}, g{int(rng() % w), int(rng() % h)};
        if (p.cellMultiplier(m.at(s.x, s.y)) == 0 || p.cellMultiplier(m.at(g.x, g.y)) == 0) continue;
        const std::uint64_t best = bruteForceCost(m, p, s, g);
        const PlanResult r = p.planCells(m, s, g);
        if (best == std::numeric_limits<std::uint64_t>::max()) {
            EXPECT_FALSE(r.ok) << "round " << round;
            continue;
        }
        ++planned;
        ASSERT_TRUE(r.ok) << "round " << round << ": " << r.error;
        EXPECT_EQ(r.cost, best) << "round " << round;
        EXPECT_EQ(walkCost(m, p, r.cells), best) << "round " << round;
        EXPECT_EQ(r.cells.front(), s);
        EXPECT_EQ(r.cells.back(), g);
    }
    EXPECT_GE(planned, 15);
}

TEST(Planner, astar_expands_fewer_cells_than_dijkstra_for_the_same_cost) {
    const Costmap2D m = randomMap(200, 200, 0.15, 42, false);
    GridPlanner dijkstra({PlannerAlgorithm::Dijkstra});
    GridPlanner astar({PlannerAlgorithm::AStar});
    const PlanResult a = dijkstra.planCells(m, {0, 0}, {150, 120});
    const PlanResult b = astar.planCells(m, {0, 0}, {150, 120});
    ASSERT_TRUE(a.ok && b.ok);
    EXPECT_EQ(a.cost, b.cost);
    EXPECT_LT(b.expanded * 2, a.expanded);
}

TEST(Planner, goes_through_unknown_space_only_when_allowed) {
    Costmap2D m(40, 20, 0.05, {0, 0});
    for (int y = 0; y < 20; ++y) m.set(20, y, y < 10 ? kUnknownCost : kLethalCost);  // wall with an unknown gap
    PlannerConfig deny;
    PlannerConfig allow;
    allow.allow_unknown = true;
    EXPECT_FALSE(GridPlanner(deny).planCells(m, {2, 5}, {38, 5}).ok);
    const PlanResult r = GridPlanner(allow).planCells(m, {2, 5}, {38, 5});
    ASSERT_TRUE(r.ok);
    bool through_unknown = false;
    for (const auto& c : r.cells) through_unknown |= m.at(c.x, c.y) == kUnknownCost;
    EXPECT_TRUE(through_unknown);
    m.set(38, 5, kUnknownCost);
    const PlanResult goal_unknown = GridPlanner(deny).planCells(m, {2, 5}, {38, 5});
    EXPECT_FALSE(goal_unknown.ok);
    EXPECT_EQ(goal_unknown.error, "the goal is in unexplored space");
}

TEST(Planner, reports_a_goal_in_an_obstacle_and_a_walled_off_goal_in_plain_words) {
    Costmap2D m(30, 30, 0.05, {0, 0});
    for (int i = 10; i <= 20; ++i) {
        m.set(i, 10, kLethalCost);
        m.set(i, 20, kLethalCost);
        m.set(10, i, kLethalCost);
        m.set(20, i, kLethalCost);
    }
    GridPlanner p;
    EXPECT_EQ(p.planCells(m, {2, 2}, {10, 15}).error, "the goal is inside an obstacle");
    EXPECT_EQ(p.planCells(m, {2, 2}, {15, 15}).error, "no path: the goal is cut off from the robot");
    PlannerConfig tol;
    tol.goal_tolerance = 0.15;
    const PlanResult near = GridPlanner(tol).planCells(m, {2, 2}, {10, 12});  // on the wall
    ASSERT_TRUE(near.ok) << near.error;
    EXPECT_EQ(near.cells.back(), (CellIndex{9, 12}));  // the nearest free cell, outside
}

TEST(Planner, prefers_keeping_away_from_obstacles_when_there_is_room) {
    Costmap2D m(60, 40, 0.05, {0, 0});
    for (int x = 0; x < 60; ++x) m.set(x, 0, kLethalCost);
    Inflator({0.35, 1.5, 2.0}).inflate(m);
    const PlanResult r = GridPlanner().planCells(m, {5, 9}, {55, 9});
    ASSERT_TRUE(r.ok);
    int max_y = 0;
    for (const auto& c : r.cells) max_y = std::max(max_y, c.y);
    EXPECT_GT(max_y, 15);  // it swings away from the wall rather than hugging the inscribed line
}

TEST(Planner, leaves_a_start_inside_the_inflated_zone) {
    Costmap2D m(40, 40, 0.05, {0, 0});
    m.set(20, 20, kLethalCost);
    Inflator().inflate(m);
    ASSERT_EQ(m.at(22, 20), kInscribedCost);
    const PlanResult r = GridPlanner().planCells(m, {22, 20}, {35, 35});
    ASSERT_TRUE(r.ok) << r.error;
}

TEST(Planner, plans_again_on_the_same_instance_with_a_clean_state) {
    const Costmap2D a = randomMap(80, 80, 0.2, 3, false);
    const Costmap2D b = randomMap(50, 90, 0.1, 4, true);
    GridPlanner p({PlannerAlgorithm::AStar});
    const PlanResult first = p.planCells(a, {0, 0}, {79, 79});
    p.planCells(b, {0, 0}, {49, 89});
    const PlanResult again = p.planCells(a, {0, 0}, {79, 79});
    EXPECT_EQ(first.ok, again.ok);
    EXPECT_EQ(first.cost, again.cost);
}

TEST(Smoother, keeps_the_path_out_of_blocked_and_costlier_cells_and_shortens_it) {
    int tested = 0;
    for (std::uint32_t seed = 1; seed <= 6; ++seed) {
        Costmap2D m = randomMap(120, 120, 0.004, seed, false);
        Inflator({0.2, 0.5, 4.0}).inflate(m);
        m.set(0, 0, 0);
        GridPlanner p({PlannerAlgorithm::AStar});
        const PlanResult r = p.planCells(m, {0, 0}, {119, 119});
        if (!r.ok) continue;
        ++tested;
        const Path smooth = smoothPath(m, r.cells);
        std::uint8_t worst_plan = 0;
        for (const auto& c : r.cells) worst_plan = std::max(worst_plan, m.at(c.x, c.y));
        EXPECT_LE(smooth.length(), r.path.length() + 1e-9);
        for (std::size_t i = 0; i < smooth.size(); ++i) {
            const std::uint8_t c = m.costAt(smooth.points[i].x(), smooth.points[i].y());
            ASSERT_LT(c, kInscribedCost) << "seed " << seed << " point " << i;
            ASSERT_LE(c, worst_plan);
            if (i > 0) {
                ASSERT_LE((smooth.points[i] - smooth.points[i - 1]).norm(), 0.05 + 1e-9);
            }
        }
        EXPECT_EQ((smooth.points.back() - r.path.points.back()).norm(), 0.0);
    }
    EXPECT_GE(tested, 3);
}

TEST(Smoother, turns_a_staircase_into_a_straight_line_in_open_space) {
    Costmap2D m(100, 100, 0.05, {0, 0});
    const PlanResult r = GridPlanner().planCells(m, {0, 0}, {60, 20});
    ASSERT_TRUE(r.ok);
    const Path s = smoothPath(m, r.cells, {10.0, 0.05});
    const double straight = (m.cellCenter(60, 20) - m.cellCenter(0, 0)).norm();
    EXPECT_NEAR(s.length(), straight, 1e-6);
}
