#pragma once
// Which finding reports which true hazard, one to one. A finding can report a hazard when it
// is of the hazard's category (any, when the hazard's is unknown) and cites a frame in which
// the hazard is in view. Of those pairs, the ones with the smallest distance between the
// finding's place and the hazard's true position are taken first, greedily; pairs without a
// distance come after, most shared frames first. A finding placed farther than
// kMatchRadiusM from a hazard does not report it, whatever frames they share: it points the
// reader somewhere else. So a finding that merges two hazards is matched to one of them, and
// the other is missed.
#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/store/records.hpp"

namespace sitewalk::ai::eval {

struct FindingOutcome;

// A hazard as the simulator saw it in one inspection.
struct TrueHazard {
    std::string id;
    std::optional<core::HazardCategory> category;
    std::vector<core::Id> frames;              // frames it is in view in
    std::optional<Eigen::Vector3d> position;   // map frame
};

struct FindingMatch {
    std::size_t finding = 0;  // index into the findings given
    std::size_t hazard = 0;   // index into the hazards given
    std::optional<double> distance_m;  // finding's place to the true position, when both known
};

// Where a place puts the hazard: its position for a map or floor placement; none for a
// bearing (the position is the camera's, not the hazard's).
std::optional<Eigen::Vector3d> placedPosition(const std::optional<core::HazardPlace>& place);

// Farther than this, a placed finding is not the hazard's. It is the farthest apart the report
// stage lets two observations of one hazard be (1.5 m plus their uncertainties, capped at
// 3 m), so the matching forgives a place as rough as the clustering does, not another aisle.
inline constexpr double kMatchRadiusM = 3.0;

std::vector<FindingMatch> matchFindings(const std::vector<FindingOutcome>& findings,
                                        const std::vector<TrueHazard>& hazards);

}  // namespace sitewalk::ai::eval
