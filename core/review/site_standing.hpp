#pragma once
// Where an inspection stands in its site's hazard register, for the report's summary: of the
// register's hazards, what this visit found new, what it saw still open, what was not seen
// where it was or not covered, and what the inspector resolved since the visit before. Read
// from the site store (core/store/site_store.hpp) by the caller that exports, kept in the
// snapshot as numbers; the renderers put it in words ("2 new, 3 still open, 1 resolved since
// 14 Dec"). Any thread that owns the stores.
#include <optional>
#include <string>

#include "core/store/site_store.hpp"

namespace sitewalk::core::review {

struct SiteStanding {
    std::string site;              // the site's name
    int visit_number = 0;          // 1-based among the site's visits
    int visits = 0;                // the site's visits so far
    bool registered = false;       // this visit was compared with the register
    int created = 0, still_open = 0, not_seen = 0, not_covered = 0, suppressed = 0;
    int resolved_since = 0;        // resolved after the visit before started (and before the next)
    std::optional<Timestamp> since;  // the visit before's start
};

// None when the inspection is not a visit of any site in `sites`.
std::optional<SiteStanding> siteStanding(const SiteStore& sites, const std::string& inspection_uuid);

// "Site register (Tower 3, visit 3 of 3): 2 new, 3 still open, 1 not seen where they were,
// 0 not covered, 1 resolved since 14 Dec." in the reports' language (English).
std::string siteStandingLine(const SiteStanding& standing);

}  // namespace sitewalk::core::review
