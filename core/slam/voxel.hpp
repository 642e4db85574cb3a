#pragma once
// Integer voxel coordinates and their hash, shared by every voxel structure in the SLAM.
#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace sitewalk::core::slam {

using Voxel = Eigen::Vector3i;

inline Voxel toVoxel(const Eigen::Vector3d& p, double inv_size) {
    return {static_cast<int>(std::floor(p.x() * inv_size)), static_cast<int>(std::floor(p.y() * inv_size)),
            static_cast<int>(std::floor(p.z() * inv_size))};
}

// Spatial hash (Teschner et al. primes): cheap and spreads neighbouring voxels apart.
struct VoxelHash {
    std::size_t operator()(const Voxel& v) const {
        const auto x = static_cast<std::uint32_t>(v.x()), y = static_cast<std::uint32_t>(v.y()),
                   z = static_cast<std::uint32_t>(v.z());
        return static_cast<std::size_t>((x * 73856093u) ^ (y * 19349669u) ^ (z * 83492791u));
    }
};

}  // namespace sitewalk::core::slam
