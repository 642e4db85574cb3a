#pragma once
// Inflation in Nav2's convention: lethal cells (254) stay lethal, cells within the inscribed
// radius of one become 253, farther cells get 252 * exp(-k (d - r_inscribed)) up to the
// inflation radius. Unknown cells (255) stay unknown unless they are inscribed or worse.
// Distances are exact Euclidean (a separable distance transform), O(cells).
#include <vector>

#include "core/nav/costmap.hpp"

namespace sitewalk::core::nav {

struct InflationConfig {
    double inscribed_radius = 0.35;    // m, half the Go2's 0.70 m width
    double inflation_radius = 0.90;    // m, cost is 0 beyond this distance
    double cost_scaling_factor = 4.0;  // 1/m, the exponential decay rate
};

class Inflator {
public:
    explicit Inflator(InflationConfig config = {});

    const InflationConfig& config() const { return config_; }
    // The cost a cell at `distance` metres from the nearest obstacle gets.
    std::uint8_t costAtDistance(double distance) const;
    // Inflates `map` in place around its lethal cells.
    void inflate(Costmap2D& map);

private:
    void buildTable(double resolution);

    InflationConfig config_;
    double table_resolution_ = -1;
    int radius_cells_ = 0;
    std::vector<std::uint8_t> cost_by_d2_;  // index: squared distance in cells
    std::vector<int> g_;                    // scratch: column distances, then squared distances
    std::vector<int> v_;                    // scratch for the lower envelope
    std::vector<double> z_;
    std::vector<int> row_;
};

}  // namespace sitewalk::core::nav
