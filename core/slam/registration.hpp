#pragma once
// Robust point-to-point ICP of a sweep against a voxel map (Gauss-Newton on SE(3), a
// Geman-McClure kernel so outliers fade instead of pulling). Pure function, any thread.
#include "core/slam/voxel_hash_map.hpp"
#include "core/types/pose.hpp"

namespace sitewalk::core::slam {

struct IcpConfig {
    int max_iterations = 30;
    double convergence = 1e-4;      // stop when the update is smaller (m and rad)
    double quality_distance = 0.15; // m: a point closer than this to the map counts as matched
    int min_correspondences = 30;
};

struct IcpResult {
    Pose3 pose = Pose3::Identity();
    int iterations = 0;
    int correspondences = 0;
    double fitness = 0;  // share of source points within quality_distance of the map at the end
    double rmse = 0;     // m, over those matched points
    bool converged = false;
};

// `max_distance` bounds correspondences, `kernel` is the robust scale (both metres).
// `wide` searches 27 voxels per point instead of 8 (for poor initial guesses).
IcpResult alignToMap(const Points& source, const VoxelHashMap& map, const Pose3& initial, double max_distance,
                     double kernel, bool wide, const IcpConfig& config);

// Fitness and rmse of `source` placed at `pose` (no optimisation).
IcpResult scoreAlignment(const Points& source, const VoxelHashMap& map, const Pose3& pose, const IcpConfig& config);

}  // namespace sitewalk::core::slam
