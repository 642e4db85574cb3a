#pragma once
// How far an inspection's stored poses (what the robot believed) lie from the simulator's
// truth for the same frames, both in the inspection's map frame. Evaluation only.
#include <vector>

#include "core/store/records.hpp"

namespace sitewalk::ai::eval {

struct PoseAgreement {
    int frames = 0;          // frames with both a stored pose and a true one
    double rms = 0, max = 0; // m, position
};

PoseAgreement storedPosesAgainstTruth(const std::vector<core::FrameRecord>& frames,
                                      const std::vector<core::FrameTruth>& truths);

}  // namespace sitewalk::ai::eval
