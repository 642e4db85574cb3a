#pragma once
// Reads a real OctoMap (.bt) into the scene's voxels, for the corridor scene built from the
// FR-079 map Debian ships. Voxels at floor level are dropped: the scene's analytic floor
// plane replaces them, so the LiDAR sees one clean floor.
#include <filesystem>

#include "robot/sim/scene.hpp"
#include "robot/sim/scene_fields.hpp"

namespace sitewalk::robot::sim {

// Reads the `octomap` object of a scene file: {"file", "floor_z", "drop_below", "color",
// "crop_min", "crop_max"}. A relative file name is taken from the scene's folder.
void readOctomapVoxels(const Fields& f, const std::filesystem::path& scene_dir, Scene& scene);

}  // namespace sitewalk::robot::sim
