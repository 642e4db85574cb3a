#pragma once
// OctoMap from keyframes: each keyframe's cloud, pre-voxelised and range-capped, inserted
// with its sensor origin (full-rate ray insertion is far too slow on two cores).
#include <memory>
#include <octomap/OcTree.h>
#include <vector>

#include "core/slam/preprocessing.hpp"
#include "core/types/pose.hpp"

namespace sitewalk::core::slam {

struct OctoMapConfig {
    double resolution = 0.1;  // m
    double max_range = 8.0;   // m
};

// Inserts more keyframes into `tree` (then updates its inner nodes): a map kept up to date
// as keyframes arrive costs one keyframe each, not a rebuild.
void insertIntoOctoMap(octomap::OcTree& tree, const std::vector<const Points*>& clouds,
                       const std::vector<Pose3>& sensor_poses, const OctoMapConfig& config);

std::unique_ptr<octomap::OcTree> buildOctoMap(const std::vector<const Points*>& clouds,
                                              const std::vector<Pose3>& sensor_poses, const OctoMapConfig& config);

}  // namespace sitewalk::core::slam
