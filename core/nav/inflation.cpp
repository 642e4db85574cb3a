#include "core/nav/inflation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sitewalk::core::nav {

Inflator::Inflator(InflationConfig config) : config_(config) {}

std::uint8_t Inflator::costAtDistance(double distance) const {
    if (distance <= 0.0) return kLethalCost;
    if (distance <= config_.inscribed_radius + 1e-9) return kInscribedCost;
    if (distance > config_.inflation_radius) return kFreeCost;
    const double factor = std::exp(-config_.cost_scaling_factor * (distance - config_.inscribed_radius));
    return static_cast<std::uint8_t>((kInscribedCost - 1) * factor);
}

void Inflator::buildTable(double resolution) {
    table_resolution_ = resolution;
    radius_cells_ = static_cast<int>(std::ceil(config_.inflation_radius / resolution));
    const int max_d2 = radius_cells_ * radius_cells_;
    cost_by_d2_.assign(static_cast<std::size_t>(max_d2) + 1, kFreeCost);
    for (int d2 = 0; d2 <= max_d2; ++d2) cost_by_d2_[d2] = costAtDistance(std::sqrt(double(d2)) * resolution);
}

void Inflator::inflate(Costmap2D& map) {
    if (map.empty()) return;
    if (table_resolution_ != map.resolution()) buildTable(map.resolution());
    const int w = map.width(), h = map.height();
    const int cap = radius_cells_ + 1;  // distances beyond the radius need not be exact
    g_.assign(static_cast<std::size_t>(w) * h, cap);
    std::uint8_t* cells = map.data();

    // Distance along each column to the nearest lethal cell (two scans), capped.
    for (int x = 0; x < w; ++x) {
        int d = cap;
        for (int y = 0; y < h; ++y) {
            const std::size_t i = static_cast<std::size_t>(y) * w + x;
            d = cells[i] == kLethalCost ? 0 : std::min(cap, d + 1);
            g_[i] = d;
        }
        d = cap;
        for (int y = h - 1; y >= 0; --y) {
            const std::size_t i = static_cast<std::size_t>(y) * w + x;
            d = g_[i] == 0 ? 0 : std::min(cap, d + 1);
            g_[i] = std::min(g_[i], d);
        }
    }

    // Along each row: lower envelope of parabolas (x - q)^2 + g(q)^2 gives exact squared distances.
    v_.resize(w);
    z_.resize(static_cast<std::size_t>(w) + 1);
    row_.resize(w);
    const int max_d2 = radius_cells_ * radius_cells_;
    for (int y = 0; y < h; ++y) {
        int* g = g_.data() + static_cast<std::size_t>(y) * w;
        bool any = false;
        for (int x = 0; x < w; ++x) {
            row_[x] = g[x] * g[x];
            any |= g[x] < cap;
        }
        if (!any) continue;
        int k = 0;
        v_[0] = 0;
        z_[0] = -std::numeric_limits<double>::infinity();
        z_[1] = std::numeric_limits<double>::infinity();
        for (int q = 1; q < w; ++q) {
            double s = 0;
            while (true) {  // z_[0] is -inf, so this stops at k == 0 at the latest
                const int p = v_[k];
                s = (double(row_[q] + q * q) - double(row_[p] + p * p)) / (2.0 * (q - p));
                if (s > z_[k]) break;
                --k;
            }
            ++k;
            v_[k] = q;
            z_[k] = s;
            z_[k + 1] = std::numeric_limits<double>::infinity();
        }
        k = 0;
        std::uint8_t* out = cells + static_cast<std::size_t>(y) * w;
        for (int x = 0; x < w; ++x) {
            while (z_[k + 1] < x) ++k;
            const int dx = x - v_[k];
            const int d2 = dx * dx + row_[v_[k]];
            if (d2 > max_d2) continue;
            const std::uint8_t c = cost_by_d2_[d2];
            std::uint8_t& cell = out[x];
            if (cell == kUnknownCost) {
                if (c >= kInscribedCost) cell = c;
            } else if (c > cell) {
                cell = c;
            }
        }
    }
}

}  // namespace sitewalk::core::nav
