#pragma once
// Nearest-rank percentile the SLAM benches print (median = 0.5, p95 = 0.95).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace sitewalk::bench {

inline double nearestRankPercentile(std::vector<double> v, double p) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    const double last = static_cast<double>(v.size() - 1);
    return v[static_cast<std::size_t>(std::min(last, std::floor(p * last + 0.5)))];
}

}  // namespace sitewalk::bench
