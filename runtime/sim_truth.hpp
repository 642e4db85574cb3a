#pragma once
// The simulator's truth about a camera frame, in the inspection's map frame (the base where
// mapping started, `scene_from_map` in the scene), for the store's truth table.
#include "core/store/records.hpp"
#include "robot/sim/sim_world.hpp"

namespace sitewalk::runtime {

inline core::FrameTruth simFrameTruth(const robot::sim::SimCameraFrame& frame, const core::Pose3& scene_from_map) {
    core::FrameTruth truth;
    truth.pose = scene_from_map.inverse() * frame.gt_base;
    truth.label = frame.visible_hazards.empty() ? core::SafetyLabel::Safe : core::SafetyLabel::Unsafe;
    truth.hazards = frame.visible_hazards;
    return truth;
}

}  // namespace sitewalk::runtime
