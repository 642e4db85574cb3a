#pragma once
// The SLAM map saved with an inspection (core/slam map_io): map.pcd points and the
// map.bt OctoMap, found through the store's map file records or in the usual places
// (maps/, maps/<name>/, the folder itself). Runs on the reader thread.
#include <Eigen/Core>
#include <QString>
#include <filesystem>
#include <memory>
#include <vector>

#include "app/gui/voxel_layer.hpp"

namespace sitewalk::core {
class InspectionStore;
}

namespace sitewalk::gui {

struct SavedMap {
    std::shared_ptr<const std::vector<Eigen::Vector3f>> points;  // null when there is none
    std::shared_ptr<const VoxelSet> voxels;                       // null when there is no .bt
    std::filesystem::path pcd, bt;                                // the files used
    QString note;  // a problem with a file that is there, for the status bar; empty if fine
};

inline constexpr std::size_t kMaxMapPoints = 2'000'000;

SavedMap loadSavedMap(const core::InspectionStore& store, std::size_t max_points = kMaxMapPoints,
                      std::size_t max_voxels = kMaxVoxels);
// The same for a folder without a store (tests, a map folder on its own).
SavedMap loadSavedMap(const std::filesystem::path& dir, std::size_t max_points = kMaxMapPoints,
                      std::size_t max_voxels = kMaxVoxels);

}  // namespace sitewalk::gui
