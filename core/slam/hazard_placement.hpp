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

// The place (its uncertainty: the box's half extent at that range plus a voxel, times
// kCutBoxFactor when the box touches the image's border) and how far it is from the camera
// (0 when only the bearing is known).
struct MapPlacement {
    HazardPlace place;
    double range_m = 0;
};

// Which ray of the box finds the hazard:
// - BottomEdge: the middle of its bottom edge, for a thin thing standing on the floor that a
//   ray through the centre would pass (a person);
// - Footprint: the middle of what it covers on the floor, between where its bottom and top
//   edges meet the floor, for a flat thing lying there (a puddle, scattered debris, a pile);
//   a ray through the box's centre would land short of it, as the far half of a flat thing
//   looks smaller; when the top edge meets nothing, the centre ray;
// - Centre: the ray through its centre, for a raised thing (a load on forks) or one that is
//   itself the hazard (a leaning ladder, a machine's top).
enum class PlaceBy { Centre, BottomEdge, Footprint };

// A box that touches the image's border (within 1 %) shows only the part of the hazard in
// view: its centre lies toward the image's middle from the hazard's. Such a place counts as
// this many times less certain, so views that show the whole hazard outweigh it (on scenes A,
// B and C with the test server the findings' median position error went from 0.51 / 0.34 /
// 0.43 m to 0.42 / 0.14 / 0.29 m: docs/BENCHMARKS.md).
inline constexpr double kCutBoxFactor = 3.0;
bool boxIsCut(const ImageBox& box);
PlaceBy placeByFor(HazardCategory category);

// `map` may be null (no LiDAR map yet): only the floor plane then, or the bearing.
MapPlacement placeOnMap(const CameraModel& camera, const Pose3& map_T_base, const ImageBox& box, PlaceBy by,
                        const octomap::OcTree* map, double floor_z, double max_range_m = 15.0);

}  // namespace sitewalk::core::slam
