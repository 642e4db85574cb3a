#include "ai/stages/observation_places.hpp"

#include <filesystem>
#include <map>
#include <memory>
#include <octomap/OcTree.h>

#include "core/review/record_json.hpp"
#include "core/slam/hazard_placement.hpp"
#include "core/slam/occupancy_grid_builder.hpp"

namespace sitewalk::ai::stages {

namespace fs = std::filesystem;

namespace {

// Larger OctoMap files are not read: a saved walk of a building floor is a few MB.
constexpr std::uintmax_t kMaxOctomapBytes = 256ull << 20;

// The newest recorded OctoMap inside the inspection folder, or null.
std::unique_ptr<octomap::OcTree> loadOctomap(const core::InspectionStore& store) {
    const fs::path bt = store.latestMapFile(core::MapFileKind::OctomapBt);
    std::error_code ec;
    if (bt.empty() || fs::file_size(bt, ec) > kMaxOctomapBytes) return nullptr;
    auto tree = std::make_unique<octomap::OcTree>(0.1);
    if (!tree->readBinary(bt.string())) return nullptr;
    return tree;
}

bool sameHazardPlace(const std::optional<core::HazardPlace>& a, const core::HazardPlace& b) {
    return a && a->kind == b.kind && (a->position - b.position).norm() < 1e-6 &&
           std::abs(a->uncertainty_m - b.uncertainty_m) < 1e-6;
}

}  // namespace

PlacementSummary placeObservations(core::InspectionStore& store) {
    PlacementSummary out;
    const auto camera = core::review::cameraFromSettings(store.info().settings_json);
    std::map<core::Id, core::FrameRecord> frames;
    for (auto& f : store.frames()) frames.emplace(f.id, std::move(f));
    std::unique_ptr<octomap::OcTree> map;
    bool map_tried = false;
    // The floor is this far below the base origin (the Go2 standing), in the map frame.
    const double floor_below_base = core::slam::GridConfig{}.floor_z;
    store.transaction([&] {
        for (const auto& a : store.latestAssessments()) {
            if (a.status == core::AssessmentStatus::Failed || a.label != core::SafetyLabel::Unsafe) continue;
            if (!a.box) {
                ++out.no_box;
                continue;
            }
            const auto f = frames.find(a.frame_id);
            if (f == frames.end() || !f->second.pose || !camera) {
                ++out.no_pose;
                continue;
            }
            if (!map_tried) {
                map = loadOctomap(store);
                map_tried = true;
                out.used_map = map != nullptr;
            }
            const core::Pose3& pose = *f->second.pose;
            const auto by = core::slam::placeByFor(a.category.value_or(core::HazardCategory::Other));
            const auto placement = core::slam::placeOnMap(*camera, pose, *a.box, by, map.get(),
                                                          pose.translation().z() + floor_below_base);
            if (placement.place.kind == core::PlacementKind::Bearing) ++out.bearing_only;
            else ++out.placed;
            if (!sameHazardPlace(a.place, placement.place)) store.setAssessmentPlace(a.id, placement.place);
        }
    });
    if (out.placed == 0 && out.bearing_only == 0 && (out.no_box || out.no_pose)) {
        out.note = !camera && out.no_pose ? "the inspection does not record its camera's mount, so no hazard was placed on the map"
                   : out.no_pose          ? "the frames have no pose, so no hazard was placed on the map"
                                          : "the assessments gave no box, so no hazard was placed on the map";
    }
    return out;
}

}  // namespace sitewalk::ai::stages
