#pragma once
// Where a hazard stands in its site's register, as the floor plan and the 3D map show it once
// the open inspection is a visit of a site (schema 9's site_visit): new, seen again, not seen
// where it was, not covered by this visit's camera, resolved, or a false alarm (the last two
// are the inspector's decisions). A colour-blind-safe palette (Okabe and Ito's) with a shape
// per state so colour is never the only cue. Plain data and painting; GUI thread for
// painting, any thread for the rest.
#include <QColor>
#include <QPainter>
#include <QString>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/store/inspection_store.hpp"
#include "core/store/records.hpp"
#include "core/store/site_store.hpp"
#include "core/store/vocabulary.hpp"

namespace sitewalk::gui {

enum class HazardState { New, SeenAgain, NotSeen, NotCovered, Resolved, FalseAlarm };
inline constexpr int kHazardStateCount = 6;

// The state an entry shows: the inspector's decision first, else what this visit said of it.
HazardState hazardStateOf(core::RegisterState visit_state, core::RegisterDecision decision, bool suppressed = false);

QColor hazardStateColour(HazardState s);
QString hazardStateTitle(HazardState s);  // in the interface language
// Whether the hazard was there on this visit (drawn solid) or is only remembered (hollow).
bool hazardStatePresent(HazardState s);

// A register entry as this visit saw it.
struct RegisterMark {
    core::Id entry_id = 0;
    core::Id finding_id = 0;          // this visit's finding that saw it (0: none)
    HazardState state = HazardState::New;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();  // site map frame (= the visit's map)
    std::optional<core::HazardCategory> category;
    std::string title;
};

// The site's register as the open inspection's visit left it (only when its poses are in the
// site's frame: else the places would not line up).
struct SiteRegisterView {
    std::string site_name;
    std::vector<RegisterMark> marks;
    const RegisterMark* forFinding(core::Id finding_id) const;
};

// The floor plan's marker number of each mark's finding (0: none of them), given the plan's
// finding ids in marker order (InspectionSnapshot::plan_finding_ids).
std::vector<int> registerMarkerNumbers(const SiteRegisterView& view, const std::vector<core::Id>& plan_finding_ids);

// Reads the register of the site `inspection` visited from the site store in `sites_root`;
// nullopt when the inspection is no site visit in the site's frame, or the store has no such
// visit. Runs on the caller's (reader) thread; throws core::StoreError on a broken store.
std::optional<SiteRegisterView> readSiteRegister(const core::InspectionStore& inspection,
                                                 const std::filesystem::path& sites_root);

// Draws a hazard of `category` in state `s` centred on `centre` (radius in pixels): present
// hazards as the category icon on a disc of the state's colour, remembered ones hollow (a
// white disc, the icon in the state's colour); then the state's outline: a solid ring (new),
// a double ring (seen again), a dashed ring (not seen), a dotted ring (not covered), a tick
// badge (resolved), a diagonal stroke (false alarm).
void paintHazardStateMark(QPainter& p, QPointF centre, double radius, std::optional<core::HazardCategory> category,
                          HazardState s);

}  // namespace sitewalk::gui
