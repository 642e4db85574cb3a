#include "core/review/site_standing.hpp"

#include <ctime>

namespace sitewalk::core::review {

std::optional<SiteStanding> siteStanding(const SiteStore& sites, const std::string& inspection_uuid) {
    const auto visit = sites.visitOfInspection(inspection_uuid);
    if (!visit) return std::nullopt;
    const auto site = sites.siteById(visit->site_id);
    if (!site) return std::nullopt;
    SiteStanding out;
    out.site = site->name;
    out.registered = visit->registered;
    const auto visits = sites.visits(site->id);
    out.visits = static_cast<int>(visits.size());
    std::optional<Timestamp> until;  // the next visit's start: decisions after it are that visit's news
    for (std::size_t i = 0; i < visits.size(); ++i) {
        if (visits[i].id != visit->id) continue;
        out.visit_number = static_cast<int>(i) + 1;
        if (i > 0) out.since = visits[i - 1].started_at;
        if (i + 1 < visits.size()) until = visits[i + 1].started_at;
    }
    for (const auto& o : sites.visitObservations(visit->id)) {
        if (o.suppressed) {
            ++out.suppressed;
            continue;
        }
        const auto entry = sites.registerEntry(o.entry_id);
        switch (o.state) {
            case RegisterState::New: ++out.created; break;
            case RegisterState::SeenAgain:
                if (entry && entry->decision == RegisterDecision::None) ++out.still_open;
                break;
            case RegisterState::NotSeen: ++out.not_seen; break;
            case RegisterState::NotCovered: ++out.not_covered; break;
        }
    }
    if (out.since)
        for (const auto& e : sites.registerEntries(site->id))
            if (e.decision == RegisterDecision::Resolved && e.decided_at.ns >= out.since->ns &&
                (!until || e.decided_at.ns < until->ns))
                ++out.resolved_since;
    return out;
}

std::string siteStandingLine(const SiteStanding& s) {
    std::string line = "Site register (" + s.site + ", visit " + std::to_string(s.visit_number) + " of " +
                       std::to_string(s.visits) + "): ";
    if (!s.registered)
        return line + "this visit was not in the site's frame, so its findings were not compared with the register.";
    line += std::to_string(s.created) + " new, " + std::to_string(s.still_open) + " still open, " +
            std::to_string(s.not_seen) + " not seen where they were, " + std::to_string(s.not_covered) + " not covered";
    if (s.suppressed) line += ", " + std::to_string(s.suppressed) + " suppressed as false alarms";
    if (s.since) {
        static const char* const kMonths[] = {"Jan", "Feb", "Mar", "Apr", "May", "Jun",
                                              "Jul", "Aug", "Sep", "Oct", "Nov", "Dec"};
        const std::time_t t = static_cast<std::time_t>(s.since->ns / 1000000000);
        std::tm tm{};
        localtime_r(&t, &tm);
        line += ", " + std::to_string(s.resolved_since) + " resolved since " + std::to_string(tm.tm_mday) + " " +
                kMonths[tm.tm_mon];
    }
    return line + ".";
}

}  // namespace sitewalk::core::review
