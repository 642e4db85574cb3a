#pragma once
// From unsafe frames to hazards (beyond the paper, which reports per frame): each unsafe
// verdict is an observation of a hazard (its category, the clauses its rule cites, where on
// the map its box puts it, when); observations of one hazard are gathered into one hazard
// instance, which becomes one finding. Deterministic (the same observations give the same
// instances, numbered in order of first sighting). Plain functions.
//
// Two observations are the same hazard when they have the same category, compatible
// clauses (a common regulation section, or no citation on one side) and, when both are
// placed on the map, places within `radius_m` of each other (plus their uncertainties, up
// to `max_radius_m`). An observation with no place (no box, no pose, or only a bearing)
// joins the instance of its category seen last, when that was at most `max_gap_s` before;
// otherwise it starts its own.
#include <optional>
#include <string>
#include <vector>

#include "core/store/records.hpp"

namespace sitewalk::ai::stages {

struct Observation {
    core::Id frame_id = 0;
    double t_s = 0;
    core::HazardCategory category = core::HazardCategory::Other;
    int severity = 0;
    std::vector<std::string> clause_ids;
    std::optional<core::HazardPlace> place;  // Map or Floor only count as a place
    std::string reason;
};

struct HazardInstance {
    int number = 0;  // 1, 2, ... in order of first sighting: "H1", "H2" in the report prompt
    core::HazardCategory category = core::HazardCategory::Other;
    std::vector<core::Id> frame_ids;        // in time order
    std::vector<std::string> clause_ids;    // every clause its observations cite, first seen first
    std::vector<std::string> reasons;       // distinct, first seen first
    double t_begin = 0, t_end = 0;
    int max_severity = 0;
    // The weighted mean of its observations' places (weights 1/uncertainty^2), with the
    // uncertainty of that mean; none when no observation was placed.
    std::optional<core::HazardPlace> place;
    int placed_observations = 0;
    std::string id() const { return "H" + std::to_string(number); }
};

struct InstanceConfig {
    double radius_m = 1.5;
    double max_radius_m = 3.0;
    double max_gap_s = 10.0;
};

// `observations` in time order.
std::vector<HazardInstance> clusterObservations(const std::vector<Observation>& observations,
                                                const InstanceConfig& config = {});

// "1926.405(a)(2)" -> "1926.405"; a site policy "SITE-4(b)" -> "SITE-4".
std::string clauseSection(const std::string& clause_id);

}  // namespace sitewalk::ai::stages
