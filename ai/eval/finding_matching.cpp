#include "ai/eval/finding_matching.hpp"

#include <algorithm>
#include <tuple>

#include "ai/eval/inspection_eval.hpp"

namespace sitewalk::ai::eval {

std::optional<Eigen::Vector3d> placedPosition(const std::optional<core::HazardPlace>& place) {
    if (!place || place->kind == core::PlacementKind::Bearing) return std::nullopt;
    return place->position;
}

std::vector<FindingMatch> matchFindings(const std::vector<FindingOutcome>& findings,
                                        const std::vector<TrueHazard>& hazards) {
    struct Candidate {
        FindingMatch match;
        int shared_frames = 0;
    };
    std::vector<Candidate> candidates;
    for (std::size_t f = 0; f < findings.size(); ++f) {
        const auto category = core::fromString<core::HazardCategory>(findings[f].category);
        const auto at = placedPosition(findings[f].place);
        for (std::size_t h = 0; h < hazards.size(); ++h) {
            const TrueHazard& hazard = hazards[h];
            if (hazard.category && category != hazard.category) continue;
            int shared = 0;
            for (const core::Id id : findings[f].frame_ids)
                if (std::find(hazard.frames.begin(), hazard.frames.end(), id) != hazard.frames.end()) ++shared;
            if (shared == 0) continue;
            std::optional<double> distance;
            if (at && hazard.position) distance = (*at - *hazard.position).norm();
            if (distance && *distance > kMatchRadiusM) continue;
            candidates.push_back({{f, h, distance}, shared});
        }
    }
    // Nearest first; pairs without a distance last, most shared frames first; then by index,
    // so the matching does not depend on the sort's whims.
    std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
        const auto key = [](const Candidate& c) {
            return std::make_tuple(!c.match.distance_m.has_value(), c.match.distance_m.value_or(0.0), -c.shared_frames,
                                   c.match.finding, c.match.hazard);
        };
        return key(a) < key(b);
    });
    std::vector<bool> finding_used(findings.size(), false), hazard_used(hazards.size(), false);
    std::vector<FindingMatch> out;
    for (const Candidate& c : candidates) {
        if (finding_used[c.match.finding] || hazard_used[c.match.hazard]) continue;
        finding_used[c.match.finding] = hazard_used[c.match.hazard] = true;
        out.push_back(c.match);
    }
    return out;
}

}  // namespace sitewalk::ai::eval
