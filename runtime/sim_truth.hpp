#pragma once
// The simulator's truth about a camera frame, in the inspection's map frame (the base where
// mapping started, `scene_from_map` in the scene), for the store's truth table: the hazards in
// view, each with its box in the image and its place.
#include "core/store/records.hpp"
#include "robot/sim/sim_world.hpp"

namespace sitewalk::runtime {

inline core::FrameTruth simFrameTruth(const robot::sim::SimCameraFrame& frame, const core::Pose3& scene_from_map) {
    core::FrameTruth truth;
    truth.pose = scene_from_map.inverse() * frame.gt_base;
    truth.label = frame.visible_hazards.empty() ? core::SafetyLabel::Safe : core::SafetyLabel::Unsafe;
    truth.hazards = frame.visible_hazards;
    const core::Pose3 map_from_scene = scene_from_map.inverse();
    for (const auto& view : frame.hazard_views) {
        if (!view.is_visible) continue;
        truth.views.push_back({view.hazard_id, view.box, map_from_scene * view.position});
    }
    return truth;
}

}  // namespace sitewalk::runtime
