#include "core/nav/grid_planner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace sitewalk::core::nav {

namespace {

constexpr int kFreeMultiplier = 16;
constexpr int kEscapeMultiplier = 255;
// Below 2^31, so signed SIMD comparisons order every distance correctly.
constexpr std::uint32_t kUnreached = 0x7FFFFFFFu;
// Direction d moves by (kDx[d], kDy[d]); 0-3 straight, 4-7 diagonal.
constexpr int kDx[8] = {1, 0, -1, 0, 1, -1, -1, 1};
constexpr int kDy[8] = {0, 1, 0, -1, 1, 1, -1, -1};

}  // namespace

const char* toString(PlannerAlgorithm a) { return a == PlannerAlgorithm::AStar ? "astar" : "dijkstra"; }

GridPlanner::GridPlanner(PlannerConfig config) : config_(config) { buildMultipliers(); }

void GridPlanner::setConfig(const PlannerConfig& config) {
    config_ = config;
    buildMultipliers();
}

void GridPlanner::buildMultipliers() {
    for (int c = 0; c < 256; ++c) {
        int m = 0;
        const bool unknown = c == kUnknownCost;
        const int cost = unknown ? config_.unknown_cost : c;
        const bool passable = unknown ? config_.allow_unknown : (c < config_.blocked_cost && c != kLethalCost);
        if (passable && cost < kLethalCost) {
            const double scaled = kFreeMultiplier * config_.cost_weight * std::min(cost, 252) / 252.0;
            m = std::clamp(kFreeMultiplier + static_cast<int>(std::lround(scaled)), kFreeMultiplier, 200);
        }
        multiplier_[c] = static_cast<std::uint8_t>(m);
    }
    // Room for the largest step plus the largest heuristic drop (A* keys), as a power of two.
    const int span = kDiagonalUnits * (kEscapeMultiplier + kFreeMultiplier) + 1;
    std::size_t n = 1;
    while (n < static_cast<std::size_t>(span)) n <<= 1;
    buckets_.assign(n, Bucket{});
    storage_.assign(n, {});
    for (std::size_t b = 0; b < n; ++b) grow(b);
}

void GridPlanner::grow(std::size_t b) {
    std::vector<std::uint32_t>& s = storage_[b];
    s.resize(std::max<std::size_t>(32, 2 * s.size()));
    buckets_[b].items = s.data();
    buckets_[b].capacity = static_cast<std::uint32_t>(s.size());
}

void GridPlanner::prepare(const Costmap2D& map, CellIndex start) {
    pw_ = map.width() + 2;
    ph_ = map.height() + 2;
    const std::size_t n = static_cast<std::size_t>(pw_) * static_cast<std::size_t>(ph_);
    // Sized once per grid size; every cell is written below, so there is no clearing pass.
    // Four spare cells at the end: the vector loads read a 4-cell window around each neighbour row.
    weight_.resize(n + 4);
    dist_.resize(n + 4);
    if (config_.algorithm == PlannerAlgorithm::AStar) state_.assign(n, 0);
    // Walls and the border get distance 0: no step improves on it, so relaxing a step needs
    // no separate test for walls (nor for expanded cells, whose distance is at most the key).
    std::fill_n(weight_.data(), pw_, std::uint8_t{0});
    std::fill_n(dist_.data(), pw_, 0u);
    std::fill_n(weight_.data() + n - pw_, pw_, std::uint8_t{0});
    std::fill_n(dist_.data() + n - pw_, pw_, 0u);
    const std::uint8_t* cells = map.data();
    for (int y = 0; y < map.height(); ++y) {
        const std::uint8_t* src = cells + map.index(0, y);
        const std::size_t row = static_cast<std::size_t>(y + 1) * pw_;
        std::uint8_t* w = weight_.data() + row;
        std::uint32_t* d = dist_.data() + row;
        w[0] = w[pw_ - 1] = 0;
        d[0] = d[pw_ - 1] = 0;
        for (int x = 0; x < map.width(); ++x) {
            const std::uint8_t m = multiplier_[src[x]];
            w[x + 1] = m;
            d[x + 1] = m ? kUnreached : 0u;
        }
    }
    // A start inside the inflated zone (not in an obstacle) may walk out of it, expensively.
    const std::size_t s = static_cast<std::size_t>(start.y + 1) * pw_ + start.x + 1;
    if (weight_[s] != 0) return;
    const int r = static_cast<int>(std::ceil(config_.start_escape_radius / map.resolution()));
    for (int y = std::max(0, start.y - r); y <= std::min(map.height() - 1, start.y + r); ++y) {
        for (int x = std::max(0, start.x - r); x <= std::min(map.width() - 1, start.x + r); ++x) {
            const std::uint8_t c = map.at(x, y);
            const int dx = x - start.x, dy = y - start.y;
            if (dx * dx + dy * dy > r * r || c == kLethalCost || c == kUnknownCost) continue;
            const std::size_t i = static_cast<std::size_t>(y + 1) * pw_ + x + 1;
            if (weight_[i] == 0) {
                weight_[i] = kEscapeMultiplier;
                dist_[i] = kUnreached;
            }
        }
    }
}

bool GridPlanner::findGoalNear(const Costmap2D& map, CellIndex& goal) const {
    const int r = static_cast<int>(std::floor(config_.goal_tolerance / map.resolution()));
    int best_d2 = std::numeric_limits<int>::max();
    CellIndex best = goal;
    for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
            const int d2 = dx * dx + dy * dy, x = goal.x + dx, y = goal.y + dy;
            if (d2 > r * r || d2 >= best_d2 || !map.contains(x, y)) continue;
            if (weight_[static_cast<std::size_t>(y + 1) * pw_ + x + 1] == 0) continue;
            best_d2 = d2;
            best = {x, y};
        }
    }
    if (best_d2 == std::numeric_limits<int>::max()) return false;
    goal = best;
    return true;
}

PlanResult GridPlanner::plan(const Costmap2D& map, const Eigen::Vector2d& start, const Eigen::Vector2d& goal) {
    const auto s = map.worldToCell(start.x(), start.y());
    const auto g = map.worldToCell(goal.x(), goal.y());
    PlanResult r;
    if (!s) {
        r.error = "the robot is outside the map";
        return r;
    }
    if (!g) {
        r.error = "the goal is outside the map";
        return r;
    }
    r = planCells(map, *s, *g);
    if (r.ok && !r.path.points.empty()) {
        r.path.points.front() = start;  // start exactly where the robot is
        if (r.cells.back() == *g) r.path.points.back() = goal;
    }
    return r;
}

template <bool kAStar>
bool GridPlanner::search(std::uint32_t s, std::uint32_t gi, CellIndex goal, std::size_t& expanded) {
    const std::uint32_t upw = static_cast<std::uint32_t>(pw_);
    const int gx = goal.x + 1, gy = goal.y + 1;
    auto heuristic = [gx, gy](int x, int y) -> std::uint32_t {
        const int ax = std::abs(x - gx), ay = std::abs(y - gy);
        const int lo = std::min(ax, ay), hi = std::max(ax, ay);
        return static_cast<std::uint32_t>(kFreeMultiplier * (kStraightUnits * hi + (kDiagonalUnits - kStraightUnits) * lo));
    };
    const std::uint32_t mask = static_cast<std::uint32_t>(buckets_.size() - 1);
    const std::uint8_t* weight = weight_.data();
    std::uint32_t* dist = dist_.data();
    std::uint8_t* closed = state_.data();
    Bucket* buckets = buckets_.data();
    auto push = [this, buckets, mask](std::uint32_t key, std::uint32_t cell) {
        Bucket* b = buckets + (key & mask);
        if (b->size == b->capacity) [[unlikely]] grow(key & mask);
        b->items[b->size++] = cell;
    };

    dist[s] = 0;
    std::uint32_t cur = 0;
    if constexpr (kAStar) cur = heuristic(static_cast<int>(s % upw), static_cast<int>(s / upw));
    push(cur, s);
    std::size_t pending = 1, done = 0;
    bool found = false;
    int cx = 0, cy = 0;
    // The step from the cell being expanded (at `base`) into n: `units` times n's weight;
    // `open` is false when a diagonal would cut a corner.
    auto relax = [&](std::uint32_t n, std::uint32_t units, std::uint32_t base, bool open, int dx,
                     int dy) __attribute__((always_inline)) {
        const std::uint32_t nd = base + units * weight[n];
        // One branch: walls hold 0 and expanded cells at most the current key.
        if (!((nd < dist[n]) & open)) return;
        dist[n] = nd;
        std::uint32_t key = nd;
        if constexpr (kAStar) key += heuristic(cx + dx, cy + dy);
        push(key, n);
        ++pending;
    };
    while (pending > 0 && !found) {
        Bucket& bucket = buckets[cur & mask];
        while (bucket.size > 0) {
            const std::uint32_t idx = bucket.items[--bucket.size];
            --pending;
            const std::uint32_t base = dist[idx];
            if constexpr (kAStar) {
                if (closed[idx]) continue;  // a stale duplicate
                closed[idx] = 1;
                cy = static_cast<int>(idx / upw);
                cx = static_cast<int>(idx - static_cast<std::uint32_t>(cy) * upw);
            } else {
                if (base != cur) continue;  // a stale duplicate: its cell was reached cheaper
            }
            ++done;
            if (idx == gi) {  // the goal's distance is final: stop here
                found = true;
                break;
            }
            const bool e = weight[idx + 1] != 0, no = weight[idx + upw] != 0;
            const bool w = weight[idx - 1] != 0, so = weight[idx - upw] != 0;
#if defined(__SSE2__)
            if constexpr (!kAStar) {
                // All eight steps at once: the three neighbour rows as 4-cell windows
                // [x-1, x+2]; a lane improves when base + units * weight beats its distance
                // (walls hold 0). Only the improved ones (about one per cell) are queued.
                const __m128i vbase = _mm_set1_epi32(static_cast<int>(base));
                const __m128i zero = _mm_setzero_si128();
                const __m128i diag_units = _mm_setr_epi32(kDiagonalUnits, kStraightUnits, kDiagonalUnits, 0);
                const __m128i mid_units = _mm_setr_epi32(kStraightUnits, 0, kStraightUnits, 0);
                alignas(16) std::uint32_t nd[12];
                auto row = [&](std::uint32_t first, __m128i units, std::uint32_t* out) {
                    std::uint32_t w4;
                    std::memcpy(&w4, weight + first, 4);
                    __m128i wv = _mm_unpacklo_epi16(_mm_unpacklo_epi8(_mm_cvtsi32_si128(static_cast<int>(w4)), zero), zero);
                    // weight <= 255 and units <= 17: the 16-bit product is exact.
                    const __m128i v = _mm_add_epi32(vbase, _mm_mullo_epi16(wv, units));
                    _mm_store_si128(reinterpret_cast<__m128i*>(out), v);
                    const __m128i old = _mm_loadu_si128(reinterpret_cast<const __m128i*>(dist + first));
                    return static_cast<unsigned>(_mm_movemask_ps(_mm_castsi128_ps(_mm_cmplt_epi32(v, old))));
                };
                unsigned m = row(idx - upw - 1, diag_units, nd) | (row(idx - 1, mid_units, nd + 4) << 4) |
                             (row(idx + upw - 1, diag_units, nd + 8) << 8);
                // Lanes: 0-2 the row below (SW, S, SE), 4 and 6 west and east, 8-10 above (NW,
                // N, NE); diagonals need both straight cells beside them open.
                const unsigned allowed = 0x2u | (w && so ? 0x1u : 0u) | (e && so ? 0x4u : 0u) | 0x50u | 0x200u |
                                         (w && no ? 0x100u : 0u) | (e && no ? 0x400u : 0u);
                m &= allowed;
                while (m) {
                    const int k = __builtin_ctz(m);
                    m &= m - 1;
                    const std::uint32_t n = idx + static_cast<std::uint32_t>((k >> 2) - 1) * upw +
                                            static_cast<std::uint32_t>(k & 3) - 1u;
                    dist[n] = nd[k];
                    push(nd[k], n);
                    ++pending;
                }
                continue;
            }
#endif
            relax(idx + 1, kStraightUnits, base, true, 1, 0);
            relax(idx + upw, kStraightUnits, base, true, 0, 1);
            relax(idx - 1, kStraightUnits, base, true, -1, 0);
            relax(idx - upw, kStraightUnits, base, true, 0, -1);
            // A diagonal needs both straight cells beside it open (no corner cutting).
            relax(idx + upw + 1, kDiagonalUnits, base, e & no, 1, 1);
            relax(idx + upw - 1, kDiagonalUnits, base, w & no, -1, 1);
            relax(idx - upw - 1, kDiagonalUnits, base, w & so, -1, -1);
            relax(idx - upw + 1, kDiagonalUnits, base, e & so, 1, -1);
        }
        ++cur;
    }
    for (Bucket& b : buckets_) b.size = 0;
    expanded += done;
    return found;
}

PlanResult GridPlanner::planCells(const Costmap2D& map, CellIndex start, CellIndex goal) {
    PlanResult r;
    if (!map.contains(start.x, start.y) || !map.contains(goal.x, goal.y)) {
        r.error = "start or goal is outside the map";
        return r;
    }
    prepare(map, start);
    const int pw = pw_;
    auto pidx = [pw](CellIndex c) { return static_cast<std::uint32_t>((c.y + 1) * pw + c.x + 1); };
    if (weight_[pidx(goal)] == 0 && !(goal == start)) {
        const std::uint8_t c = map.at(goal.x, goal.y);
        if (config_.goal_tolerance <= 0 || !findGoalNear(map, goal)) {
            r.error = c == kUnknownCost ? "the goal is in unexplored space" : "the goal is inside an obstacle";
            return r;
        }
    }

    const std::uint32_t s = pidx(start), gi = pidx(goal);
    const bool found = config_.algorithm == PlannerAlgorithm::AStar ? search<true>(s, gi, goal, r.expanded)
                                                                     : search<false>(s, gi, goal, r.expanded);
    if (!found) {
        r.error = "no path: the goal is cut off from the robot";
        return r;
    }

    // Walk back from the goal along steps whose cost explains the difference in distance:
    // every reached cell's distance is the cost of a real walk, and the search has stopped.
    r.ok = true;
    r.cost = dist_[gi];
    std::uint32_t idx = gi;
    auto open = [this](std::uint32_t i) { return weight_[i] != 0; };
    while (true) {
        const int y = static_cast<int>(idx) / pw;
        r.cells.push_back({static_cast<int>(idx) - y * pw - 1, y - 1});
        if (idx == s) break;
        const std::uint32_t w = weight_[idx], here = dist_[idx];
        std::uint32_t prev = idx;
        for (int d = 0; d < 8 && prev == idx; ++d) {
            const std::uint32_t n = idx - kDx[d] - kDy[d] * pw;  // the step d that would arrive here
            if (dist_[n] == kUnreached || (!open(n) && n != s)) continue;
            if (d >= 4 && (!open(n + kDx[d]) || !open(n + kDy[d] * pw))) continue;
            const std::uint32_t step = (d < 4 ? kStraightUnits : kDiagonalUnits) * w;
            if (dist_[n] + step == here) prev = n;
        }
        if (prev == idx) {  // cannot happen; guard against an endless loop all the same
            r = {};
            r.error = "internal planner error: broken path";
            return r;
        }
        idx = prev;
    }
    std::reverse(r.cells.begin(), r.cells.end());
    r.path.points.reserve(r.cells.size());
    for (const CellIndex& c : r.cells) r.path.points.push_back(map.cellCenter(c.x, c.y));
    return r;
}

}  // namespace sitewalk::core::nav
