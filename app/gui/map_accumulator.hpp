#pragma once
// A display map built from sweeps and poses: points kept one per 10 cm voxel, bounded in
// count. It is what the 3D view shows until (and beside) the SLAM map. Plain class; one
// thread at a time.
#include <Eigen/Core>
#include <cstdint>
#include <unordered_set>
#include <vector>

#include "core/types/point_cloud.hpp"
#include "core/types/pose.hpp"

namespace sitewalk::gui {

class MapAccumulator {
public:
    explicit MapAccumulator(double voxel = 0.1, std::size_t max_points = 400000)
        : voxel_(voxel), max_points_(max_points) {}

    // `sensor_in_map`: the sweep's sensor pose in the map frame. Returns points added.
    std::size_t add(const core::PointCloud& sweep, const core::Pose3& sensor_in_map,
                    double max_range = 25.0);
    const std::vector<Eigen::Vector3f>& points() const { return points_; }
    std::uint64_t version() const { return version_; }
    void clear();

private:
    double voxel_;
    std::size_t max_points_;
    std::unordered_set<std::uint64_t> occupied_;
    std::vector<Eigen::Vector3f> points_;
    std::uint64_t version_ = 0;
};

}  // namespace sitewalk::gui
