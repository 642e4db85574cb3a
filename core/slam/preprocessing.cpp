#include "core/slam/preprocessing.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <tsl/robin_set.h>

#include "core/slam/voxel.hpp"

namespace sitewalk::core::slam {

static double timeOf(const PointCloud& cloud, std::size_t i, bool has_times) {
    const double t = has_times ? static_cast<double>(cloud.time_offset[i]) : 0.0;
    return (!std::isfinite(t) || t < -1.0 || t > 1.0) ? 0.0 : t;
}

FilteredSweep filterAndDownsample(const PointCloud& cloud, const PreprocessConfig& config, double voxel_size) {
    FilteredSweep out;
    const double inv = 1.0 / voxel_size;
    tsl::robin_set<Voxel, VoxelHash> seen;
    seen.reserve(cloud.size() / 2);
    out.points.reserve(cloud.size() / 3);
    out.times.reserve(cloud.size() / 3);
    const bool has_times = cloud.hasTimes();
    const double min2 = config.min_range * config.min_range, max2 = config.max_range * config.max_range;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        const Eigen::Vector3d p = cloud.points[i].cast<double>();
        if (!p.allFinite()) continue;
        const double r2 = p.squaredNorm();
        if (r2 < min2 || r2 > max2) continue;
        if (!seen.insert(toVoxel(p, inv)).second) continue;
        out.points.push_back(p);
        out.times.push_back(timeOf(cloud, i, has_times));
    }
    return out;
}

FilteredSweep voxelDownsample(const FilteredSweep& sweep, double voxel_size) {
    const double inv = 1.0 / voxel_size;
    tsl::robin_set<Voxel, VoxelHash> seen;
    seen.reserve(sweep.points.size() / 2);
    FilteredSweep out;
    for (std::size_t i = 0; i < sweep.points.size(); ++i)
        if (seen.insert(toVoxel(sweep.points[i], inv)).second) {
            out.points.push_back(sweep.points[i]);
            out.times.push_back(i < sweep.times.size() ? sweep.times[i] : 0.0);
        }
    return out;
}

FilteredSweep filterSweep(const PointCloud& cloud, const PreprocessConfig& config) {
    FilteredSweep out;
    out.points.reserve(cloud.size());
    out.times.reserve(cloud.size());
    const bool has_times = cloud.hasTimes();
    const double min2 = config.min_range * config.min_range, max2 = config.max_range * config.max_range;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        const Eigen::Vector3d p = cloud.points[i].cast<double>();
        if (!p.allFinite()) continue;
        const double r2 = p.squaredNorm();
        if (r2 < min2 || r2 > max2) continue;
        out.points.push_back(p);
        out.times.push_back(timeOf(cloud, i, has_times));
    }
    return out;
}

double midTime(const FilteredSweep& sweep) {
    if (sweep.times.empty()) return 0.0;
    const auto [lo, hi] = std::minmax_element(sweep.times.begin(), sweep.times.end());
    return 0.5 * (*lo + *hi);
}

Points deskew(const FilteredSweep& sweep, const Vector6d& velocity, double t_ref) {
    if (sweep.points.empty()) return {};
    const auto [lo, hi] = std::minmax_element(sweep.times.begin(), sweep.times.end());
    const double t0 = *lo - t_ref, span = *hi - *lo;
    if (span <= 0 || velocity.norm() < 1e-9) {
        Points out = sweep.points;
        if (t0 != 0) {
            const Pose3 T = exp(t0 * velocity);
            for (auto& p : out) p = T * p;
        }
        return out;
    }
    // Poses at evenly spaced times: exp() per point would cost more than all the rest.
    constexpr int kBins = 128;
    std::array<Pose3, kBins + 1> table;
    for (int b = 0; b <= kBins; ++b) table[static_cast<std::size_t>(b)] = exp((t0 + span * b / kBins) * velocity);
    Points out(sweep.points.size());
    for (std::size_t i = 0; i < sweep.points.size(); ++i) {
        const int b = static_cast<int>(std::lround((sweep.times[i] - *lo) / span * kBins));
        out[i] = table[static_cast<std::size_t>(std::clamp(b, 0, kBins))] * sweep.points[i];
    }
    return out;
}

Points voxelDownsample(const Points& points, double voxel_size) {
    const double inv = 1.0 / voxel_size;
    tsl::robin_set<Voxel, VoxelHash> seen;
    seen.reserve(points.size() / 4);
    Points out;
    out.reserve(points.size() / 4);
    for (const auto& p : points)
        if (seen.insert(toVoxel(p, inv)).second) out.push_back(p);
    return out;
}

}  // namespace sitewalk::core::slam
