#include "runtime/site_summary.hpp"

#include <QDateTime>
#include <QLocale>
#include <QStringList>

namespace sitewalk::runtime {

namespace {

QString day(core::Timestamp t) { return QLocale().toString(QDateTime::fromMSecsSinceEpoch(t.ns / 1000000).date(), "d MMM"); }

bool inside(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
    bool in = false;
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
        if ((poly[i].y() > p.y()) != (poly[j].y() > p.y()) &&
            p.x() < (poly[j].x() - poly[i].x()) * (p.y() - poly[i].y()) / (poly[j].y() - poly[i].y()) + poly[i].x())
            in = !in;
    return in;
}

}  // namespace

std::string zoneOf(const std::vector<core::SiteZone>& zones, const Eigen::Vector2d& xy) {
    for (const auto& z : zones)
        if (z.polygon.size() >= 3 && inside(z.polygon, xy)) return z.name;
    return "";
}

QString stateWords(core::RegisterState s) {
    switch (s) {
        case core::RegisterState::New: return SiteText::tr("new");
        case core::RegisterState::SeenAgain: return SiteText::tr("seen again");
        case core::RegisterState::NotSeen: return SiteText::tr("not seen where it was");
        case core::RegisterState::NotCovered: return SiteText::tr("not covered by this visit");
    }
    return {};
}

QString patrolOutcomeWords(core::PatrolOutcome o) {
    switch (o) {
        case core::PatrolOutcome::Ran: return SiteText::tr("ran");
        case core::PatrolOutcome::Failed: return SiteText::tr("ran but did not finish the route");
        case core::PatrolOutcome::SkippedBusy: return SiteText::tr("skipped: the robot was busy");
        case core::PatrolOutcome::SkippedLost: return SiteText::tr("skipped: the robot was lost (not localized on the site's map)");
        case core::PatrolOutcome::SkippedBattery: return SiteText::tr("skipped: the battery was too low");
    }
    return {};
}

QString scheduleWords(const core::PatrolSchedule& s) {
    QStringList windows;
    for (const auto& w : s.windows) windows << QString::fromStdString(core::windowText(w));
    const QString every = s.every_minutes % 60 == 0 ? SiteText::tr("every %1 h").arg(s.every_minutes / 60)
                                                    : SiteText::tr("every %1 min").arg(s.every_minutes);
    QString out = SiteText::tr("%1, %2").arg(every, windows.join(", "));
    if (s.min_battery_percent > 0)
        out = SiteText::tr("%1, when the battery is above %2 %").arg(out).arg(s.min_battery_percent);
    return out;
}

SiteTrend siteTrend(const core::SiteStore& store, core::Id site_id) {
    SiteTrend t;
    const auto entries = store.registerEntries(site_id);
    std::map<core::Id, const core::RegisterEntry*> by_id;
    for (const auto& e : entries) by_id[e.id] = &e;
    for (const auto& v : store.visits(site_id)) {
        VisitTrend vt;
        vt.visit_id = v.id;
        vt.started_at = v.started_at;
        vt.registered = v.registered;
        for (const auto& o : store.visitObservations(v.id)) {
            const auto it = by_id.find(o.entry_id);
            if (o.suppressed) {
                ++vt.suppressed;
                continue;
            }
            switch (o.state) {
                case core::RegisterState::New: ++vt.created; break;
                case core::RegisterState::SeenAgain: ++vt.seen_again; break;
                case core::RegisterState::NotSeen: ++vt.not_seen; break;
                case core::RegisterState::NotCovered: ++vt.not_covered; break;
            }
            if (it != by_id.end() && (o.state == core::RegisterState::New || o.state == core::RegisterState::SeenAgain))
                ++vt.by_category[it->second->category];
        }
        t.visits.push_back(vt);
    }
    std::vector<const VisitTrend*> registered;
    for (const auto& v : t.visits)
        if (v.registered) registered.push_back(&v);
    if (registered.empty()) return t;
    const VisitTrend& last = *registered.back();
    if (registered.size() >= 2) t.since = registered[registered.size() - 2]->started_at;
    for (const auto& e : entries) {
        if (e.decision == core::RegisterDecision::None && e.state_visit_id == last.visit_id &&
            e.state == core::RegisterState::SeenAgain)
            ++t.still_open;
        if (e.decision == core::RegisterDecision::Resolved && t.since && e.decided_at.ns >= t.since->ns) ++t.resolved_since;
    }
    return t;
}

QString trendLine(const SiteTrend& t) {
    const VisitTrend* last = nullptr;
    for (const auto& v : t.visits)
        if (v.registered) last = &v;
    if (!last) return SiteText::tr("No visit of this site has been compared with its register yet.");
    QString line = SiteText::tr("%1 new, %2 still open, %3 not seen where they were, %4 not covered")
                       .arg(last->created)
                       .arg(t.still_open)
                       .arg(last->not_seen)
                       .arg(last->not_covered);
    if (t.since) line += SiteText::tr(", %1 resolved since %2").arg(t.resolved_since).arg(day(*t.since));
    return line;
}

nlohmann::json registerJson(const core::SiteStore& store, const core::SiteRecord& site) {
    const auto zones = store.zones(site.id);
    nlohmann::json hazards = nlohmann::json::array();
    for (const auto& e : store.registerEntries(site.id)) {
        const auto first = QDateTime::fromMSecsSinceEpoch(e.first_seen.ns / 1000000).toString(Qt::ISODate).toStdString();
        hazards.push_back({{"id", e.id}, {"category", e.category}, {"clause", e.clause_id}, {"title", e.title},
                           {"x", e.position.x()}, {"y", e.position.y()}, {"z", e.position.z()},
                           {"zone", zoneOf(zones, e.position.head<2>())}, {"state", core::toString(e.state)},
                           {"visits_seen", e.visits_seen}, {"first_seen", first},
                           {"first_visit", e.first_visit_id}, {"decision", core::toString(e.decision)},
                           {"decided_by", e.decided_by}});
    }
    // The trend: per visit, what it saw by category and what it said of the register.
    const SiteTrend trend = siteTrend(store, site.id);
    nlohmann::json visits = nlohmann::json::array();
    for (const auto& v : trend.visits)
        visits.push_back({{"visit", v.visit_id},
                          {"started_at", QDateTime::fromMSecsSinceEpoch(v.started_at.ns / 1000000).toString(Qt::ISODate).toStdString()},
                          {"registered", v.registered}, {"by_category", v.by_category}, {"new", v.created},
                          {"seen_again", v.seen_again}, {"not_seen", v.not_seen}, {"not_covered", v.not_covered},
                          {"suppressed", v.suppressed}});
    return {{"site", site.name}, {"hazards", hazards}, {"visits", visits}, {"still_open", trend.still_open},
            {"resolved_since", trend.resolved_since}, {"summary", trendLine(trend).toStdString()}};
}

QString registerLine(const nlohmann::json& h) {
    const auto state = core::registerStateFromString(h["state"].get<std::string>()).value_or(core::RegisterState::New);
    const std::string decision = h["decision"].get<std::string>();
    QString line = SiteText::tr("#%1 %2 at (%3, %4): %5, seen on %6 visits since %7")
                       .arg(h["id"].get<long long>())
                       .arg(QString::fromStdString(h["category"].get<std::string>()))
                       .arg(h["x"].get<double>(), 0, 'f', 1)
                       .arg(h["y"].get<double>(), 0, 'f', 1)
                       .arg(stateWords(state))
                       .arg(h["visits_seen"].get<int>())
                       .arg(QString::fromStdString(h["first_seen"].get<std::string>()).left(10));
    if (!h["zone"].get<std::string>().empty())
        line += SiteText::tr(" in %1").arg(QString::fromStdString(h["zone"].get<std::string>()));
    if (decision == "resolved") line += SiteText::tr(" [resolved]");
    else if (decision == "false_alarm") line += SiteText::tr(" [false alarm]");
    return line;
}

}  // namespace sitewalk::runtime
