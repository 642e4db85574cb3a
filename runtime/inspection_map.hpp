#pragma once
// The SLAM map kept with the inspection: written into its maps/ folder (points, OctoMap,
// pose graph) and recorded in its store, so a past inspection shows where it was walked.
#include <filesystem>
#include <string>

#include "core/store/inspection_store.hpp"
#include "runtime/localization.hpp"

namespace sitewalk::runtime {

// The folder an inspection (its folder `inspection_dir`) keeps its map files in.
inline std::filesystem::path mapsFolder(const std::filesystem::path& inspection_dir) { return inspection_dir / "maps"; }

// True when written and recorded; false with a sentence in `error` (nothing mapped yet, the disk).
bool saveInspectionMap(const Localization& localization, core::InspectionStore& store, std::string* error);

// Records in the store the map files that sit in maps/ and are not recorded yet (the
// console's SLAM thread writes them, the thread that owns the store records them).
void recordMapFiles(core::InspectionStore& store);

}  // namespace sitewalk::runtime
