#include "app/gui/map_accumulator.hpp"

#include <cmath>

namespace sitewalk::gui {

std::size_t MapAccumulator::add(const core::PointCloud& sweep, const core::Pose3& sensor_in_map,
                                double max_range) {
    std::size_t added = 0;
    const double r2 = max_range * max_range;
    const Eigen::Isometry3f T = sensor_in_map.cast<float>();
    for (const auto& p : sweep.points) {
        if (!p.allFinite() || p.squaredNorm() > r2 || p.squaredNorm() < 0.04) continue;
        if (points_.size() >= max_points_) break;
        const Eigen::Vector3f w = T * p;
        // 21 bits per axis (±100 km at 10 cm) packed into one key.
        auto cell = [this](float v) {
            return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v / voxel_)) + (1 << 20)) & 0x1FFFFF;
        };
        const std::uint64_t key = (cell(w.x()) << 42) | (cell(w.y()) << 21) | cell(w.z());
        if (!occupied_.insert(key).second) continue;
        points_.push_back(w);
        ++added;
    }
    if (added) ++version_;
    return added;
}

void MapAccumulator::clear() {
    occupied_.clear();
    points_.clear();
    ++version_;
}

}  // namespace sitewalk::gui
