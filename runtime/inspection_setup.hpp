#pragma once
// How every inspection begins, whatever records it: the folder (a new one, named by date,
// time and a label), the summary the store keeps (site, source, robot) and the settings
// snapshot. Both programs and every frame source create inspections here.
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/store/inspection_store.hpp"

namespace sitewalk::runtime {

using core::SourceKind;
using core::toString;

struct InspectionSetup {
    SourceKind kind = SourceKind::Simulator;
    std::string site;                 // "Scene A (simulated)", "Walk-through with <camera>"
    std::string source;               // scene id, camera name, robot address, video path
    std::string robot;                // empty: the usual one for the kind
    std::string inspector;
    nlohmann::json settings = nlohmann::json::object();  // a snapshot of what was used
    // The camera the frames come from, stored in the settings as "camera": the report stage
    // casts the hazards' boxes through it onto the map. None: a camera with no known mount.
    std::optional<core::CameraModel> camera;
};

// Creates the inspection in `dir` (absent or empty). Throws core::StoreError with a
// sentence a user can act on.
std::unique_ptr<core::InspectionStore> createInspection(const std::filesystem::path& dir, const InspectionSetup& setup);

// A folder under `parent` that does not exist yet: "<yyyyMMdd-HHmmss>-<label>", with "-2",
// "-3", ... when taken; the label keeps letters, digits, '-' and '_' only.
std::filesystem::path newInspectionFolder(const std::filesystem::path& parent, const std::string& label);

// The frame's source as stored with each frame: "sim:A", "go2:front", "camera:<name>".
std::string frameSource(SourceKind kind, const std::string& source);

}  // namespace sitewalk::runtime
