#include "ai/eval/pose_agreement.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace sitewalk::ai::eval {

PoseAgreement storedPosesAgainstTruth(const std::vector<core::FrameRecord>& frames,
                                      const std::vector<core::FrameTruth>& truths) {
    std::unordered_map<core::Id, const core::FrameTruth*> truth_of;
    for (const auto& t : truths) truth_of[t.frame_id] = &t;
    PoseAgreement a;
    double squared = 0;
    for (const auto& f : frames) {
        const auto it = truth_of.find(f.id);
        if (!f.pose || it == truth_of.end() || !it->second->pose) continue;
        const double e = (f.pose->translation() - it->second->pose->translation()).norm();
        squared += e * e;
        a.max = std::max(a.max, e);
        ++a.frames;
    }
    if (a.frames > 0) a.rms = std::sqrt(squared / a.frames);
    return a;
}

}  // namespace sitewalk::ai::eval
