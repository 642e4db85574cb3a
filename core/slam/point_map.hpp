#pragma once
// The global point map for display: one point per voxel in the map frame, each stamped with
// the map version that added it, so a viewer asks only for what is new since its version.
// A loop closure rebuilds it: then the delta says `reset` and carries everything.
// Not thread-safe; one owner (the SLAM); viewers get copies of deltas.
#include <Eigen/Core>
#include <cstdint>
#include <tsl/robin_map.h>
#include <vector>

#include "core/slam/preprocessing.hpp"
#include "core/slam/voxel.hpp"

namespace sitewalk::core::slam {

struct PointMapDelta {
    std::uint64_t from_version = 0;  // what the caller had
    std::uint64_t to_version = 0;    // what it has after applying this
    bool reset = false;              // drop what you had: `points` is the whole map
    std::vector<Eigen::Vector3f> points;
};

class PointMap {
public:
    explicit PointMap(double voxel_size = 0.1) : inv_size_(1.0 / voxel_size), voxel_size_(voxel_size) {}

    // Adds map-frame points; returns how many voxels were new.
    std::size_t add(const Points& points);
    // Starts over (after a loop closure moves keyframes); the next delta is a reset.
    void clear();
    // Takes `other`'s points (a map rebuilt elsewhere); the next delta is a reset.
    void replaceWith(PointMap&& other);
    std::uint64_t version() const { return version_; }
    std::size_t size() const { return voxels_.size(); }
    double voxelSize() const { return voxel_size_; }

    PointMapDelta deltaSince(std::uint64_t version) const;
    std::vector<Eigen::Vector3f> points() const;

private:
    struct Entry {
        Eigen::Vector3f point;
        std::uint64_t version;
    };
    double inv_size_, voxel_size_;
    tsl::robin_map<Voxel, Entry, VoxelHash> voxels_;
    std::uint64_t version_ = 0;
    std::uint64_t reset_version_ = 0;  // versions before this need a reset
};

}  // namespace sitewalk::core::slam
