#pragma once
// Finding where a sweep is on a known map: loop-closure verification (a guess from the
// drifted estimate, checked by coarse-to-fine ICP) and relocalization (many guesses from
// the keyframes' places and several headings, the best one checked). Pure functions.
#include <optional>
#include <vector>

#include "core/slam/registration.hpp"
#include "core/slam/voxel_hash_map.hpp"

namespace sitewalk::core::slam {

struct PlaceConfig {
    double min_fitness = 0.6;   // share of points within quality_distance of the map
    double max_rmse = 0.08;     // m
    int yaw_steps = 8;          // headings tried per place when relocalizing
    int max_source_points = 600;  // the coarse search uses this many points
    double coarse_voxel = 0.3;    // m: verifyPlace's wide first stages run on the sweep thinned to this
};

struct PlaceMatch {
    Pose3 pose = Pose3::Identity();  // source -> map
    double fitness = 0;
    double rmse = 0;
    bool accepted = false;
};

// ICP from `guess` with a shrinking correspondence distance (1 m down to 0.15 m); the wide
// stages use the thinned sweep, the fine ones every point.
PlaceMatch verifyPlace(const Points& source, const VoxelHashMap& map, const Pose3& guess, const PlaceConfig& config);

// Tries every place x heading (position from `places`, yaw steps around z), keeps the best.
PlaceMatch relocalize(const Points& source, const VoxelHashMap& map, const std::vector<Pose3>& places,
                      const PlaceConfig& config);

}  // namespace sitewalk::core::slam
