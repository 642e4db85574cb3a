#pragma once
// Where a hazard seen in a frame is on the map. The box's centre (or the middle of its bottom
// edge, for a hazard on the floor) is cast from the camera, at the pose the frame was taken
// from, through the OctoMap of the LiDAR map. The first occupied voxel is the place; a ray
// that meets the floor plane first ends there; one that meets neither within range keeps only
// its bearing, and says so. Plain function; the OctoMap is only read.
#include <Eigen/Core>

#include "core/store/records.hpp"
#include "core/types/camera_model.hpp"
#include "core/types/pose.hpp"

namespace octomap {
class OcTree;
}

namespace sitewalk::core::slam {

// The place (its uncertainty: the box's half extent at that range plus a voxel) and how far
// it is from the camera (0 when only the bearing is known).
struct MapPlacement {
    HazardPlace place;
    double range_m = 0;
};

// Whether a hazard of this category is placed by its box's bottom edge (a thin thing standing
// on the floor, where a ray through the box's centre would pass it: a ladder, a person) or by
// its centre (material, a cord in a puddle, a raised load: the centre ray meets it).
bool placedByBottomEdge(HazardCategory category);

// `map` may be null (no LiDAR map yet): only the floor plane then, or the bearing.
MapPlacement placeOnMap(const CameraModel& camera, const Pose3& map_T_base, const ImageBox& box, bool on_floor,
                        const octomap::OcTree* map, double floor_z, double max_range_m = 15.0);

}  // namespace sitewalk::core::slam
