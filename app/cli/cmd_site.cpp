// sitewalk-cli site list|show|create|zone|route|patrol|register|decide: the user's sites (core/store/site_store.hpp),
// their hazard registers and the inspector's decisions. `mission --site NAME` adds the visits.
#include <QCommandLineParser>
#include <QDateTime>
#include <QFile>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "app/cli/cli_text.hpp"
#include "app/cli/command.hpp"
#include "app/cli/option_values.hpp"
#include "app/common/user_paths.hpp"
#include "core/nav/mission_json.hpp"
#include "core/store/site_store.hpp"
#include "runtime/site_summary.hpp"

namespace sitewalk::cli {

namespace {

QString date(core::Timestamp t) {
    return t.ns ? QDateTime::fromMSecsSinceEpoch(t.ns / 1000000).toString("yyyy-MM-dd HH:mm") : QString("-");
}

nlohmann::json siteJson(const core::SiteStore& store, const core::SiteRecord& s) {
    nlohmann::json zones = nlohmann::json::array(), routes = nlohmann::json::array(), visits = nlohmann::json::array();
    for (const auto& z : store.zones(s.id)) {
        nlohmann::json poly = nlohmann::json::array();
        for (const auto& p : z.polygon) poly.push_back({p.x(), p.y()});
        zones.push_back({{"name", z.name}, {"polygon", poly}});
    }
    for (const auto& r : store.routes(s.id)) routes.push_back({{"name", r.name}});
    nlohmann::json patrols = nlohmann::json::array();
    const core::EpochSeconds now = core::wallNow().ns / 1000000000;
    for (const auto& pt : store.patrols(s.id)) {
        nlohmann::json windows = nlohmann::json::array(), runs = nlohmann::json::array();
        for (const auto& w : pt.schedule.windows) windows.push_back(core::windowText(w));
        for (const auto& r : store.patrolRuns(pt.id))
            runs.push_back({{"due_at", core::localTimeText(r.due_at)}, {"clock", r.simulated_clock ? "simulated" : "wall"},
                            {"outcome", core::toString(r.outcome)},
                            {"visit", r.visit_id ? nlohmann::json(*r.visit_id) : nlohmann::json(nullptr)},
                            {"battery_percent", r.battery_percent ? nlohmann::json(*r.battery_percent) : nlohmann::json(nullptr)}});
        const auto next = core::nextRunAtOrAfter(pt.schedule, now);
        patrols.push_back({{"name", pt.name}, {"route", pt.route_name}, {"every_minutes", pt.schedule.every_minutes},
                           {"windows", windows}, {"min_battery_percent", pt.schedule.min_battery_percent},
                           {"next_run", next ? nlohmann::json(core::localTimeText(*next)) : nlohmann::json(nullptr)},
                           {"runs", runs}});
    }
    for (const auto& v : store.visits(s.id))
        visits.push_back({{"id", v.id}, {"inspection_uuid", v.inspection_uuid}, {"inspection_dir", v.inspection_dir},
                          {"started_at", date(v.started_at).toStdString()}, {"frame", v.frame_is_site ? "site" : "own"},
                          {"note", v.note}, {"registered", v.registered}});
    return {{"name", s.name}, {"uuid", s.uuid}, {"created_at", date(s.created_at).toStdString()},
            {"policy_file", s.policy_file}, {"map_dir", s.map_inspection_uuid.empty() ? "" : store.mapDir(s).string()},
            {"map_inspection_uuid", s.map_inspection_uuid}, {"zones", zones}, {"routes", routes}, {"patrols", patrols}, {"visits", visits},
            {"register_entries", store.registerEntries(s.id).size()}};
}

std::optional<core::SiteRecord> findSite(const core::SiteStore& store, const QString& name) {
    auto s = store.site(name.toStdString());
    if (!s)
        std::fprintf(stderr, "%s\n", qPrintable(tr("sitewalk-cli site: there is no site named \"%1\". "
                                                   "See the sites with 'sitewalk-cli site list'.").arg(name)));
    return s;
}

// "x,y x,y x,y" (metres on the floor plan).
std::optional<std::vector<Eigen::Vector2d>> polygonArg(const QStringList& corners) {
    std::vector<Eigen::Vector2d> out;
    for (const QString& c : corners) {
        const QStringList xy = c.split(',');
        if (xy.size() != 2) return std::nullopt;
        const auto x = finiteNumber(xy[0]), y = finiteNumber(xy[1]);
        if (!x || !y) return std::nullopt;
        out.emplace_back(*x, *y);
    }
    if (out.size() < 3) return std::nullopt;
    return out;
}

}  // namespace

int runSite(const QStringList& args) {
    QCommandLineParser p;
    p.setApplicationDescription(
        tr("Sites walked again and again. Actions:\n"
           "  list                        the sites\n"
           "  show NAME                   a site's map, zones, routes and visits\n"
           "  create NAME                 a new site (a first 'mission --site NAME' creates it too)\n"
           "  zone NAME ZONE X,Y X,Y X,Y  name an area on the floor plan (site map frame, metres)\n"
           "  route NAME ROUTE --mission FILE   a route of the site (a mission file, see 'mission --save-mission')\n"
           "  patrol NAME PATROL --route ROUTE --every 10m --window \"mon-fri 07:00-17:00\" [--min-battery 30]\n"
           "                              run a route on a schedule (see 'sitewalk-cli patrol')\n"
           "  register NAME               the site's hazard register\n"
           "  decide NAME HAZARD resolved|false-alarm   the inspector's decision on a register hazard"));
    p.addHelpOption();
    p.addOption({"json", tr("Print as JSON.")});
    p.addOption({"policy", tr("With create: the site's policy file."), "file"});
    p.addOption({"who", tr("With decide: who decides (default: the user's login name)."), "name"});
    p.addOption({"mission", tr("With route: the route's mission file (JSON)."), "file"});
    p.addOption({"route", tr("With patrol: the site's route the patrol walks."), "name"});
    p.addOption({"every", tr("With patrol: how often it runs inside its windows: minutes (10m) or hours (2h)."), "period"});
    p.addOption({"window", tr("With patrol: a daily window, e.g. \"mon-fri 07:00-17:00\" or \"daily 00:00-24:00\" "
                              "(local time; give several for several)."), "days hh:mm-hh:mm"});
    p.addOption({"min-battery", tr("With patrol: skip a run when the battery is at or below this percent (default 0)."),
                 "percent", "0"});
    p.addPositionalArgument("action", tr("list, show, create, zone, route, patrol, register or decide"));
    p.process(QStringList{"sitewalk-cli site"} + args);
    const QStringList pos = p.positionalArguments();
    const bool json = p.isSet("json");
    const auto usage = [](const QString& m) {
        std::fprintf(stderr, "%s\n", qPrintable(m));
        return 2;
    };
    if (pos.isEmpty()) return usage(tr("sitewalk-cli site: say what to do: list, show, create, zone, route, patrol, register or decide. See --help."));
    const QString action = pos[0];
    try {
        auto store = core::SiteStore::open(app::defaultSitesDir().toStdString());
        if (action == "list") {
            nlohmann::json all = nlohmann::json::array();
            for (const auto& s : store->sites()) all.push_back(siteJson(*store, s));
            if (json) {
                std::printf("%s\n", jsonOutput(all).c_str());
            } else if (all.empty()) {
                std::printf("%s\n", qPrintable(tr("No sites yet. Create one with 'sitewalk-cli site create NAME' or "
                                                  "'sitewalk-cli mission --site NAME'.")));
            } else {
                for (const auto& s : all)
                    std::printf("%s\n", qPrintable(tr("%1: %2 visits, %3 hazards in the register")
                                                       .arg(QString::fromStdString(s["name"].get<std::string>()))
                                                       .arg(s["visits"].size())
                                                       .arg(s["register_entries"].get<std::size_t>())));
            }
            return 0;
        }
        if (pos.size() < 2) return usage(tr("sitewalk-cli site %1: give the site's name.").arg(action));
        const QString name = pos[1];
        if (action == "create") {
            const auto s = store->createSite(name.toStdString(), p.value("policy").toStdString());
            std::printf("%s\n", qPrintable(tr("Site \"%1\" created. Its first mission ('sitewalk-cli mission --site "
                                              "\"%1\"') saves its map.").arg(QString::fromStdString(s.name))));
            return 0;
        }
        const auto site = findSite(*store, name);
        if (!site) return 1;
        if (action == "show") {
            const nlohmann::json j = siteJson(*store, *site);
            if (json) {
                std::printf("%s\n", jsonOutput(j).c_str());
                return 0;
            }
            std::printf("%s\n", qPrintable(tr("Site: %1 (created %2)").arg(name, date(site->created_at))));
            std::printf("  %s\n", qPrintable(site->map_inspection_uuid.empty()
                                                 ? tr("No map yet: the first mission at the site saves it.")
                                                 : tr("Map: %1").arg(QString::fromStdString(store->mapDir(*site).string()))));
            if (!site->policy_file.empty())
                std::printf("  %s\n", qPrintable(tr("Policy: %1").arg(QString::fromStdString(site->policy_file))));
            for (const auto& z : store->zones(site->id))
                std::printf("  %s\n", qPrintable(tr("Zone: %1 (%2 corners)").arg(QString::fromStdString(z.name)).arg(z.polygon.size())));
            for (const auto& r : store->routes(site->id))
                std::printf("  %s\n", qPrintable(tr("Route: %1").arg(QString::fromStdString(r.name))));
            for (const auto& pt : j["patrols"]) {
                const auto patrol = store->patrol(site->id, pt["name"].get<std::string>());
                const int runs = static_cast<int>(pt["runs"].size());
                std::printf("  %s\n", qPrintable(tr("Patrol: %1, route %2, %3; %4 runs logged; next run %5")
                                                     .arg(QString::fromStdString(patrol->name), QString::fromStdString(patrol->route_name),
                                                          runtime::scheduleWords(patrol->schedule))
                                                     .arg(runs)
                                                     .arg(pt["next_run"].is_null() ? tr("none")
                                                                                   : QString::fromStdString(pt["next_run"].get<std::string>()))));
            }
            for (const auto& v : store->visits(site->id))
                std::printf("  %s\n", qPrintable((v.frame_is_site ? tr("Visit %1, %2, in the site's frame: %3")
                                                                   : tr("Visit %1, %2, in its own frame: %3"))
                                                      .arg(v.id)
                                                      .arg(date(v.started_at), QString::fromStdString(v.inspection_dir))));
            std::printf("%s\n", qPrintable(runtime::trendLine(runtime::siteTrend(*store, site->id))));
            return 0;
        }
        if (action == "zone") {
            if (pos.size() < 6) return usage(tr("sitewalk-cli site zone: give the site, the zone's name and at least 3 corners X,Y."));
            const auto poly = polygonArg(pos.mid(3));
            if (!poly) return usage(tr("sitewalk-cli site zone: each corner is X,Y in metres (e.g. 0,0 5,0 5,4); at least 3."));
            store->addZone(site->id, {0, pos[2].toStdString(), *poly});
            std::printf("%s\n", qPrintable(tr("Zone \"%1\" added to site \"%2\".").arg(pos[2], name)));
            return 0;
        }
        if (action == "route") {
            if (pos.size() != 3 || !p.isSet("mission"))
                return usage(tr("sitewalk-cli site route: give the site, the route's name and --mission FILE."));
            try {
                const auto mission = core::nav::loadMission(p.value("mission").toStdString());
                if (mission.empty()) return usage(tr("sitewalk-cli site route: the mission file has no waypoints."));
            } catch (const core::nav::MissionFileError& e) {
                std::fprintf(stderr, "sitewalk-cli site route: %s\n", e.what());
                return 2;
            }
            QFile f(p.value("mission"));
            if (!f.open(QIODevice::ReadOnly)) return usage(tr("sitewalk-cli site route: cannot read %1.").arg(p.value("mission")));
            for (const auto& r : store->routes(site->id))
                if (QString::fromStdString(r.name).compare(pos[2], Qt::CaseInsensitive) == 0)
                    return usage(tr("sitewalk-cli site route: site \"%1\" already has a route named \"%2\".").arg(name, pos[2]));
            store->addRoute(site->id, {0, pos[2].toStdString(), f.readAll().toStdString()});
            std::printf("%s\n", qPrintable(tr("Route \"%1\" added to site \"%2\".").arg(pos[2], name)));
            return 0;
        }
        if (action == "patrol") {
            if (pos.size() != 3 || !p.isSet("route") || !p.isSet("every") || !p.isSet("window"))
                return usage(tr("sitewalk-cli site patrol: give the site, the patrol's name, --route ROUTE, --every PERIOD "
                                "and at least one --window \"DAYS HH:MM-HH:MM\"."));
            core::SitePatrol patrol;
            patrol.site_id = site->id;
            patrol.name = pos[2].toStdString();
            for (const auto& r : store->routes(site->id))
                if (r.name == p.value("route").toStdString()) patrol.route_id = r.id;
            if (!patrol.route_id)
                return usage(tr("sitewalk-cli site patrol: site \"%1\" has no route named \"%2\" (add one with "
                                "'sitewalk-cli site route').").arg(name, p.value("route")));
            const auto every = core::parsePeriodMinutes(p.value("every").toStdString());
            if (!every) return usage(tr("sitewalk-cli site patrol: --every takes minutes (10m) or hours (2h), up to 24 hours."));
            patrol.schedule.every_minutes = *every;
            for (const QString& w : p.values("window")) {
                const auto window = core::parseWindow(w.toStdString());
                if (!window)
                    return usage(tr("sitewalk-cli site patrol: the window \"%1\" is not DAYS HH:MM-HH:MM (days: mon-fri, "
                                    "sat,sun, daily; the end later than the start).").arg(w));
                patrol.schedule.windows.push_back(*window);
            }
            const auto battery = numberWithin(p.value("min-battery"), 0, 99);
            if (!battery) return usage(tr("sitewalk-cli site patrol: --min-battery takes a percent from 0 to 99."));
            patrol.schedule.min_battery_percent = *battery;
            store->addPatrol(patrol);
            const auto next = core::nextRunAtOrAfter(patrol.schedule, core::wallNow().ns / 1000000000);
            std::printf("%s\n", qPrintable(tr("Patrol \"%1\" of site \"%2\": route %3, %4. Next run: %5. Run it on the "
                                              "simulator with 'sitewalk-cli patrol \"%2\"'.")
                                              .arg(pos[2], name, p.value("route"), runtime::scheduleWords(patrol.schedule),
                                                   next ? QString::fromStdString(core::localTimeText(*next)) : tr("none"))));
            return 0;
        }
        if (action == "register") {
            const nlohmann::json j = runtime::registerJson(*store, *site);
            if (json) {
                std::printf("%s\n", jsonOutput(j).c_str());
                return 0;
            }
            if (j["hazards"].empty()) std::printf("%s\n", qPrintable(tr("The register of \"%1\" is empty.").arg(name)));
            for (const auto& h : j["hazards"])
                std::printf("%s\n", qPrintable(runtime::registerLine(h)));
            std::printf("%s\n", qPrintable(runtime::trendLine(runtime::siteTrend(*store, site->id))));
            return 0;
        }
        if (action == "decide") {
            if (pos.size() != 4) return usage(tr("sitewalk-cli site decide: give the site, the hazard's number and resolved or false-alarm."));
            bool ok = false;
            const core::Id id = pos[2].toLongLong(&ok);
            const auto entry = ok ? store->registerEntry(id) : std::nullopt;
            if (!entry || entry->site_id != site->id)
                return usage(tr("sitewalk-cli site decide: site \"%1\" has no hazard %2 (see 'sitewalk-cli site register').").arg(name, pos[2]));
            core::RegisterDecision d;
            if (pos[3] == "resolved") d = core::RegisterDecision::Resolved;
            else if (pos[3] == "false-alarm") d = core::RegisterDecision::FalseAlarm;
            else return usage(tr("sitewalk-cli site decide: the decision is resolved or false-alarm."));
            const char* user = std::getenv("USER");
            const std::string who = p.isSet("who") ? p.value("who").toStdString() : (user && *user ? user : "");
            if (who.empty()) return usage(tr("sitewalk-cli site decide: say who decides with --who NAME."));
            store->decide(id, d, who);
            std::printf("%s\n", qPrintable(tr("Hazard %1 of \"%2\" is now %3.").arg(pos[2], name, pos[3])));
            return 0;
        }
        return usage(tr("sitewalk-cli site: unknown action \"%1\" (use list, show, create, zone, route, patrol, register or decide).").arg(action));
    } catch (const core::StoreError& e) {
        std::fprintf(stderr, "sitewalk-cli site: %s\n", e.what());
        return 1;
    }
}

}  // namespace sitewalk::cli
