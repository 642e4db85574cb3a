#pragma once
// The OctoMap voxels the 3D view can show: cube centres and edge lengths, read from an
// OctoMap file (.bt) or made from the live point map. Capped so the view stays cheap
// (one glyph per voxel); beyond the cap the set is thinned evenly. Plain functions, any thread.
#include <Eigen/Core>
#include <QString>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <vector>

namespace sitewalk::gui {

struct VoxelSet {
    std::vector<Eigen::Vector3f> centres;
    std::vector<float> sizes;  // edge length of each cube, m
    std::size_t total = 0;     // occupied voxels before the cap
    bool capped() const { return total > centres.size(); }
};

inline constexpr std::size_t kMaxVoxels = 20000;

// Occupied leaves of an OctoMap binary file; null with `error` set when it can't be read.
std::shared_ptr<const VoxelSet> readOctoMapVoxels(const std::filesystem::path& bt, std::size_t cap, QString* error);
// One cube of `size` m per cell of a point map that holds at least one point.
std::shared_ptr<const VoxelSet> voxelsFromPoints(const std::vector<Eigen::Vector3f>& points, double size,
                                                 std::size_t cap);

}  // namespace sitewalk::gui
