#pragma once
// A LiDAR sweep in the sensor frame, structure-of-arrays so algorithms can take the
// points alone. Optional channels are either empty or as long as `points`.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/types/time.hpp"

namespace sitewalk::core {

struct PointCloud {
    Timestamp stamp;                    // start of the sweep
    std::vector<Eigen::Vector3f> points;
    std::vector<float> intensity;       // optional
    std::vector<float> time_offset;     // optional: seconds after `stamp`, per point (deskew)
    std::vector<std::uint16_t> ring;    // optional: laser index

    std::size_t size() const { return points.size(); }
    bool empty() const { return points.empty(); }
    bool hasTimes() const { return time_offset.size() == points.size() && !points.empty(); }
    void reserve(std::size_t n) {
        points.reserve(n);
        intensity.reserve(n);
        time_offset.reserve(n);
        ring.reserve(n);
    }
};

}  // namespace sitewalk::core
