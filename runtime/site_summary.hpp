#pragma once
// A site's register and trend in words and JSON, as the CLI prints them and the report's
// summary and the console show them: per visit, findings by category and register state, and
// the newest visit in one line ("2 new, 3 still open, 1 resolved since 14 Dec").
#include <QCoreApplication>
#include <QString>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/store/site_store.hpp"

namespace sitewalk::runtime {

// The words of sites, in one translation context (console and CLI).
struct SiteText {
    Q_DECLARE_TR_FUNCTIONS(sitewalk::runtime::Site)
};

struct VisitTrend {
    core::Id visit_id = 0;
    core::Timestamp started_at;
    bool registered = false;
    std::map<std::string, int> by_category;   // findings this visit saw (new and seen again)
    int created = 0, seen_again = 0, not_seen = 0, not_covered = 0, suppressed = 0;
};

struct SiteTrend {
    std::vector<VisitTrend> visits;           // oldest first
    int still_open = 0;                       // seen on the newest visit before it, no decision
    int resolved_since = 0;                   // resolved after the visit before the newest
    std::optional<core::Timestamp> since;     // that visit's start
};

SiteTrend siteTrend(const core::SiteStore& store, core::Id site_id);
// The newest registered visit in one line; says so when no visit registered yet.
QString trendLine(const SiteTrend& trend);

// The register as JSON: {"site", "hazards": [{id, category, clause, title, x, y, z, zone, state,
// visits_seen, first_seen, decision, decided_by}], "visits": [{visit, started_at, by_category,
// new, seen_again, not_seen, not_covered, suppressed}], "still_open", "resolved_since", "summary"}.
nlohmann::json registerJson(const core::SiteStore& store, const core::SiteRecord& site);
// One hazard of registerJson in words.
QString registerLine(const nlohmann::json& hazard);
// The words of a register state ("seen again", "not seen where it was", ...).
QString stateWords(core::RegisterState state);

// A patrol's outcome in words ("ran", "skipped: the battery was low", ...).
QString patrolOutcomeWords(core::PatrolOutcome outcome);
// A schedule in words: "every 10 min, mon-fri 07:00-17:00, when the battery is above 30 %".
QString scheduleWords(const core::PatrolSchedule& schedule);

// The zone (by name) `xy` lies in, "" when none.
std::string zoneOf(const std::vector<core::SiteZone>& zones, const Eigen::Vector2d& xy);

}  // namespace sitewalk::runtime
