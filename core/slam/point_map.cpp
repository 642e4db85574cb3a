#include "core/slam/point_map.hpp"

namespace sitewalk::core::slam {

std::size_t PointMap::add(const Points& points) {
    ++version_;
    std::size_t added = 0;
    for (const auto& p : points)
        if (voxels_.try_emplace(toVoxel(p, inv_size_), Entry{p.cast<float>(), version_}).second) ++added;
    return added;
}

void PointMap::clear() {
    voxels_.clear();
    ++version_;
    reset_version_ = version_;
}

void PointMap::replaceWith(PointMap&& other) {
    ++version_;
    reset_version_ = version_;
    voxels_ = std::move(other.voxels_);
    other.voxels_.clear();
    for (auto it = voxels_.begin(); it != voxels_.end(); ++it) it.value().version = version_;
}

PointMapDelta PointMap::deltaSince(std::uint64_t since) const {
    PointMapDelta d;
    d.from_version = since;
    d.to_version = version_;
    d.reset = since < reset_version_ || since > version_;
    for (const auto& [v, e] : voxels_)
        if (d.reset || e.version > since) d.points.push_back(e.point);
    return d;
}

std::vector<Eigen::Vector3f> PointMap::points() const {
    std::vector<Eigen::Vector3f> out;
    out.reserve(voxels_.size());
    for (const auto& [v, e] : voxels_) out.push_back(e.point);
    return out;
}

}  // namespace sitewalk::core::slam
