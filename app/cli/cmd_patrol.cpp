// sitewalk-cli patrol SITE [PATROL]: a site's patrol schedule run headless on the simulator,
// on a simulated clock: the clock jumps to each run that falls due (core/schedule/
// patrol_schedule.hpp), the robot walks the patrol's route as `mission --site --nav` does, and
// every due run is logged in the site store, ran or skipped (busy, lost, battery) and why.
// No wall-clock waiting: "every 10 minutes, three runs" takes the three walks' time.
#include <QCommandLineParser>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/cli/analysis_options.hpp"
#include "app/cli/cli_text.hpp"
#include "app/cli/command.hpp"
#include "app/cli/option_values.hpp"
#include "app/common/user_paths.hpp"
#include "core/nav/mission_json.hpp"
#include "core/store/site_store.hpp"
#include "robot/sim/scene_error.hpp"
#include "robot/sim/virtual_display.hpp"
#include "runtime/headless_mission.hpp"
#include "runtime/site_summary.hpp"
#include "runtime/site_visit.hpp"

namespace sitewalk::cli {

namespace {

QString when(core::EpochSeconds t) { return QString::fromStdString(core::localTimeText(t)); }

std::string folderTime(core::EpochSeconds t) {
    std::string s = core::localTimeText(t);
    std::replace(s.begin(), s.end(), ' ', '_');
    s.erase(std::remove(s.begin(), s.end(), ':'), s.end());
    return s;
}

}  // namespace

int runPatrol(const QStringList& args) {
    QCommandLineParser p;
    p.setApplicationDescription(
        tr("Run a site's patrol on the simulator with a simulated clock: each run that falls due walks the patrol's "
           "route (localized on the site's map) or is skipped and logged when the robot is busy, lost or low on battery."));
    p.addHelpOption();
    p.addPositionalArgument("site", tr("The site's name."));
    p.addPositionalArgument("patrol", tr("The patrol (needed when the site has several)."), "[patrol]");
    p.addOption({"out", tr("Folder for the runs' inspections (one folder per run inside)."), "dir"});
    p.addOption({"from", tr("Where the simulated clock starts, local time (default: now)."), "yyyy-mm-dd hh:mm"});
    p.addOption({"until", tr("Where it stops, local time (default: a day after --from)."), "yyyy-mm-dd hh:mm"});
    p.addOption({"runs", tr("Stop after this many walks (skipped runs do not count)."), "n", "1"});
    p.addOption({"battery", tr("The simulated battery at the start, percent; each walk uses what the simulator says."), "percent", "100"});
    p.addOption({"charge-per-hour", tr("Percent the simulated battery charges per hour between walks."), "percent", "0"});
    p.addOption({"busy-until", tr("The robot is busy with something else until this local time: runs due before are skipped."),
                 "yyyy-mm-dd hh:mm"});
    p.addOption({"scene", tr("Scene id (A, B, C, corridor) or a scene .json file."), "scene", "A"});
    p.addOption({"overlay", tr("A later day of the scene (an overlay file) for every walk."), "file"});
    p.addOption({"seed", tr("Simulation seed of the first walk (the next ones add 1)."), "n", "1"});
    p.addOption({"fps", tr("Camera frames per simulated second."), "f", "2"});
    p.addOption({"max-seconds", tr("Stop a walk after this many simulated seconds."), "s", "1800"});
    p.addOption({"no-ai", tr("Capture and store frames only; run no AI stage.")});
    p.addOption({"json", tr("Print the runs as JSON.")});
    addAnalysisOptions(p);
    p.process(QStringList{"sitewalk-cli patrol"} + args);
    const auto refuse = [](const QString& message) {
        std::fprintf(stderr, "%s\n", qPrintable(message));
        return 2;
    };
    const QStringList pos = p.positionalArguments();
    if (pos.isEmpty() || pos.size() > 2) return refuse(tr("sitewalk-cli patrol: give the site's name (and the patrol's). See --help."));
    if (!p.isSet("out")) return refuse(tr("sitewalk-cli patrol: give the folder for the runs' inspections with --out DIR."));
    const auto localOption = [&](const char* name) -> std::optional<core::EpochSeconds> {
        return core::parseLocalTime(p.value(name).toStdString());
    };
    core::EpochSeconds from = core::wallNow().ns / 1000000000;
    if (p.isSet("from")) {
        const auto t = localOption("from");
        if (!t) return refuse(tr("sitewalk-cli patrol: --from takes a local time as 2026-12-14 07:00 (one that exists on that day)."));
        from = *t;
    }
    core::EpochSeconds until = from + 86400;
    if (p.isSet("until")) {
        const auto t = localOption("until");
        if (!t || *t <= from) return refuse(tr("sitewalk-cli patrol: --until takes a local time after --from, as 2026-12-14 18:00."));
        until = *t;
    }
    std::optional<core::EpochSeconds> busy_until;
    if (p.isSet("busy-until")) {
        busy_until = localOption("busy-until");
        if (!busy_until) return refuse(tr("sitewalk-cli patrol: --busy-until takes a local time as 2026-12-14 07:05."));
    }
    bool ok = false;
    const int max_runs = p.value("runs").toInt(&ok);
    if (!ok || max_runs < 1 || max_runs > 1000) return refuse(tr("sitewalk-cli patrol: --runs takes a whole number from 1 to 1000."));
    const auto battery_start = numberWithin(p.value("battery"), 0, 100);
    const auto charge = numberWithin(p.value("charge-per-hour"), 0, 1000);
    if (!battery_start || !charge)
        return refuse(tr("sitewalk-cli patrol: --battery takes a percent from 0 to 100, --charge-per-hour a percent per hour from 0."));
    const auto fps = numberWithin(p.value("fps"), 0, 30);
    const auto max_s = numberWithin(p.value("max-seconds"), 0, 86400);
    if (!fps || *fps <= 0 || !max_s || *max_s <= 0)
        return refuse(tr("sitewalk-cli patrol: --fps takes a rate above 0 and up to 30, --max-seconds a number above 0 up to 86400."));
    const auto seed = p.value("seed").toULongLong(&ok);
    if (!ok) return refuse(tr("sitewalk-cli patrol: --seed takes a whole number from 0 up."));
    std::optional<ai::stages::SessionOptions> analysis;
    if (!p.isSet("no-ai")) {
        ai::stages::SessionOptions a;
        if (const auto error = readAnalysisOptions(p, a)) return refuse("sitewalk-cli patrol: " + *error);
        analysis = a;
    }
    const bool json = p.isSet("json");
    const QString site_name = pos[0];
    const std::filesystem::path out_root = p.value("out").toStdString();

    try {
        auto sites = core::SiteStore::open(app::defaultSitesDir().toStdString());
        const auto site = sites->site(site_name.toStdString());
        if (!site) {
            std::fprintf(stderr, "%s\n", qPrintable(tr("sitewalk-cli patrol: there is no site named \"%1\". See the sites with "
                                                       "'sitewalk-cli site list'.").arg(site_name)));
            return 1;
        }
        const auto patrols = sites->patrols(site->id);
        std::optional<core::SitePatrol> patrol;
        if (pos.size() == 2) patrol = sites->patrol(site->id, pos[1].toStdString());
        else if (patrols.size() == 1) patrol = patrols[0];
        if (!patrol) {
            std::fprintf(stderr, "%s\n",
                         qPrintable(patrols.empty()
                                        ? tr("sitewalk-cli patrol: site \"%1\" has no patrol. Add one with 'sitewalk-cli site patrol'.").arg(site_name)
                                        : tr("sitewalk-cli patrol: name the patrol of site \"%1\" to run (see 'sitewalk-cli site show').").arg(site_name)));
            return 1;
        }
        core::nav::Mission route;
        for (const auto& r : sites->routes(site->id))
            if (r.id == patrol->route_id) route = core::nav::missionFromJson(r.mission_json);

        robot::sim::VirtualDisplay display;
        if (auto problem = display.ensure()) {
            std::fprintf(stderr, "sitewalk-cli patrol: %s\n", problem->c_str());
            return 1;
        }
        double battery = *battery_start;
        core::EpochSeconds clock = from, charged_at = from, robot_free_at = from;
        bool lost = false;
        int walks = 0, failed = 0;
        nlohmann::json runs = nlohmann::json::array();
        while (walks < max_runs) {
            const auto due = core::nextRunAtOrAfter(patrol->schedule, clock);
            if (!due || *due >= until) break;
            clock = *due + 1;
            battery = std::min(100.0, battery + *charge * double(*due - charged_at) / 3600.0);
            charged_at = *due;
            const bool busy = *due < robot_free_at || (busy_until && *due < *busy_until);
            core::PatrolRun run;
            run.patrol_id = patrol->id;
            run.due_at = *due;
            run.simulated_clock = true;
            run.battery_percent = battery;
            run.outcome = core::decideRun(patrol->schedule, {busy, lost, battery});
            nlohmann::json j{{"due_at", core::localTimeText(*due)}, {"battery_percent", battery}};
            if (run.outcome != core::PatrolOutcome::Ran) {
                sites->addPatrolRun(run);
                j["outcome"] = core::toString(run.outcome);
                runs.push_back(j);
                if (!json) std::printf("%s\n", qPrintable(tr("%1  %2 (battery %3 %)").arg(when(*due), runtime::patrolOutcomeWords(run.outcome))
                                                               .arg(battery, 0, 'f', 1)));
                continue;
            }
            // The walk, as `mission --site --nav --mission ROUTE` runs it.
            const auto current = sites->siteById(site->id);
            const runtime::SiteStart start = runtime::planSiteStart(*sites, current->name, false);
            runtime::HeadlessMissionOptions options;
            options.scene = p.value("scene").toStdString();
            if (p.isSet("overlay")) options.overlay = p.value("overlay").toStdString();
            if (start.map_dir) {
                options.site_map = *start.map_dir;
                options.truth_origin = runtime::siteTruthOrigin(*sites, *current);
            }
            options.seed = seed + static_cast<std::uint64_t>(walks);
            options.fps = *fps;
            options.max_seconds = *max_s;
            options.navigation = runtime::HeadlessNavigation{runtime::NavLocalization::GroundTruth, false, route};
            options.analysis = analysis;
            const std::filesystem::path dir = out_root / (patrol->name + "_" + folderTime(*due));
            if (!json) std::printf("%s\n", qPrintable(tr("%1  walking route %2 (battery %3 %) into %4")
                                                         .arg(when(*due), QString::fromStdString(patrol->route_name))
                                                         .arg(battery, 0, 'f', 1)
                                                         .arg(QString::fromStdString(dir.string()))));
            std::fflush(stdout);
            runtime::HeadlessMission mission(dir, options);
            const runtime::HeadlessMissionResult result = mission.run();
            if (!start.map_dir && !result.map_error.empty()) {
                std::fprintf(stderr, "%s\n", qPrintable(tr("sitewalk-cli patrol: the first walk saved no map for the site (%1); "
                                                           "the patrol stops.").arg(QString::fromStdString(result.map_error))));
                run.outcome = core::PatrolOutcome::Failed;
                sites->addPatrolRun(run);
                return 1;
            }
            const runtime::SiteVisitOutcome visit = runtime::recordSiteVisit(
                *sites, current->name, mission.store(), {result.on_site_map, result.site_map_note});
            ++walks;
            const bool finished = result.walk.route_completed && (!result.analysis || result.analysis->ok);
            run.outcome = finished ? core::PatrolOutcome::Ran : core::PatrolOutcome::Failed;
            if (!finished) ++failed;
            run.visit_id = visit.visit_id;
            sites->addPatrolRun(run);
            battery = std::max(0.0, battery - result.walk.battery_used_percent);
            robot_free_at = *due + static_cast<core::EpochSeconds>(result.walk.sim_seconds + 0.999);
            // A walk that could not place itself on the site's map leaves the robot lost: later runs
            // are skipped until someone brings it back (a new patrol run from a known start).
            lost = !visit.frame_is_site;
            const runtime::RegisterCounts& c = visit.counts;
            j["outcome"] = core::toString(run.outcome);
            j["visit"] = visit.visit_id;
            j["inspection"] = mission.store().dir().string();
            j["frame"] = visit.frame_is_site ? "site" : "own";
            j["registered"] = visit.registered;
            j["sim_seconds"] = result.walk.sim_seconds;
            j["register"] = {{"new", c.created}, {"seen_again", c.seen_again}, {"not_seen", c.not_seen},
                             {"not_covered", c.not_covered}, {"suppressed", c.suppressed}};
            runs.push_back(j);
            if (!json) {
                std::printf("  %s\n", qPrintable(tr("visit %1, %2: %3 new, %4 seen again, %5 not seen where they were, %6 not covered")
                                                     .arg(visit.visit_id)
                                                     .arg(runtime::patrolOutcomeWords(run.outcome))
                                                     .arg(c.created).arg(c.seen_again).arg(c.not_seen).arg(c.not_covered)));
                if (lost)
                    std::printf("  %s\n", qPrintable(tr("The walk could not localize on the site's map: the robot is lost, and the "
                                                         "next runs are skipped. Start it where the site's first walk started.")));
            }
        }
        const auto next = core::nextRunAtOrAfter(patrol->schedule, std::max(clock, robot_free_at));
        if (json) {
            std::printf("%s\n", jsonOutput(nlohmann::json{{"site", site->name}, {"patrol", patrol->name}, {"route", patrol->route_name},
                                                          {"runs", runs}, {"walks", walks}, {"battery_percent", battery},
                                                          {"next_run", next ? nlohmann::json(core::localTimeText(*next)) : nlohmann::json(nullptr)},
                                                          {"summary", runtime::trendLine(runtime::siteTrend(*sites, site->id)).toStdString()}})
                                        .c_str());
        } else {
            std::printf("%s\n", qPrintable(tr("%1 walks of patrol \"%2\" on the simulated clock; next run %3.")
                                               .arg(walks)
                                               .arg(QString::fromStdString(patrol->name),
                                                    next ? when(*next) : tr("none"))));
            std::printf("%s\n", qPrintable(runtime::trendLine(runtime::siteTrend(*sites, site->id))));
        }
        if (walks == 0 && !json)
            std::printf("%s\n", qPrintable(tr("No walk ran between %1 and %2.").arg(when(from), when(until))));
        return failed > 0 || lost ? 1 : 0;
    } catch (const core::nav::MissionFileError& e) {
        std::fprintf(stderr, "sitewalk-cli patrol: %s\n", e.what());
        return 1;
    } catch (const robot::sim::SceneError& e) {
        std::fprintf(stderr, "sitewalk-cli patrol: %s %s\n", qPrintable(tr("bad scene file:")), e.what());
        return 1;
    } catch (const core::StoreError& e) {
        std::fprintf(stderr, "sitewalk-cli patrol: %s\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "sitewalk-cli patrol: %s\n", e.what());
        return 1;
    }
}

}  // namespace sitewalk::cli
