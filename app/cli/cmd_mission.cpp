// sitewalk-cli mission --scene A --out DIR: a whole inspection walk on the simulator,
// headless, run by the runtime's HeadlessMission (the walk, SLAM, the recorder, the live
// analysis, the map); this file reads the options and prints the summary.
#include <QCommandLineParser>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <nlohmann/json.hpp>

#include "app/cli/analysis_options.hpp"
#include "app/cli/cli_text.hpp"
#include "app/cli/command.hpp"
#include "app/cli/option_values.hpp"
#include "core/nav/mission_json.hpp"
#include "robot/sim/scene_error.hpp"
#include "robot/sim/virtual_display.hpp"
#include "app/common/user_paths.hpp"
#include "core/store/site_store.hpp"
#include "runtime/headless_mission.hpp"
#include "runtime/site_visit.hpp"

namespace sitewalk::cli {

int runMission(const QStringList& args) {
    QCommandLineParser p;
    p.setApplicationDescription(tr("Run an inspection walk on the simulator and store its frames."));
    p.addHelpOption();
    p.addOption({"scene", tr("Scene id (A, B, C, corridor) or a scene .json file."), "scene", "A"});
    p.addOption({"overlay", tr("A later day of the scene: an overlay file that removes, moves or adds hazards and objects."), "file"});
    p.addOption({"site", tr("The site this walk visits: created from this mission if new, otherwise the walk localizes on its map and its findings go to the site's hazard register."), "name"});
    p.addOption({"new-map", tr("With --site: start a new map instead of localizing on the site's (the visit is then in its own frame and not compared with the register).")});
    p.addOption({"out", tr("New inspection folder (must be empty or absent)."), "dir"});
    p.addOption({"seed", tr("Simulation seed (same seed, same mission)."), "n", "1"});
    p.addOption({"speedup", tr("Pace to this many times real time (0 = as fast as possible)."), "x", "0"});
    p.addOption({"fps", tr("Camera frames per simulated second."), "f", "2"});
    p.addOption({"no-ai", tr("Capture and store frames only; run no AI stage.")});
    p.addOption({"snapshots", tr("Also save every frame's JPEG into this folder, for a look."), "dir"});
    p.addOption({"max-seconds", tr("Stop after this many simulated seconds."), "s", "1800"});
    p.addOption({"json", tr("Print the summary as JSON.")});
    p.addOption({"record", tr("Also record the walk for Foxglove as it runs: every LiDAR sweep, camera frame, "
                              "transform and verdict into this MCAP file."), "file.mcap"});
    p.addOption({"record-points", tr("With --record: keep at most this many points of each LiDAR sweep (evenly thinned; "
                                     "default 4096)."), "n", "4096"});
    p.addOption({"lidar", tr("LiDAR to simulate: l1 (the Go2's built-in Unitree L1) or 32beam; default: the scene's."),
                 "l1|32beam"});
    p.addOption({"nav", tr("Walk the route with the navigation stack (planner, controller, recovery) instead of the simple follower.")});
    p.addOption({"slam", tr("With --nav: localize with SLAM on the LiDAR sweeps instead of the simulator's ground truth.")});
    p.addOption({"slam-map", tr("With --nav: localize with SLAM and plan on the map it builds as it walks instead of the scene's map.")});
    p.addOption({"mission", tr("With --nav: run this mission file (JSON, see --save-mission) instead of the scene's route."), "file"});
    p.addOption({"goal", tr("With --nav: walk to one goal instead of the route (x,y or x,y,yaw_deg in the scene frame)."), "x,y[,yaw]"});
    p.addOption({"save-mission", tr("With --nav: write the mission that runs (the scene's route by default) to this JSON file, to edit and run again with --mission."), "file"});
    addAnalysisOptions(p);
    p.process(QStringList{"sitewalk-cli mission"} + args);
    if (!p.isSet("out")) {
        std::fprintf(stderr, "%s\n", qPrintable(tr("sitewalk-cli mission: give the inspection folder with --out DIR. See --help.")));
        return 2;
    }
    const auto refuse = [](const QString& message) {
        std::fprintf(stderr, "%s\n", qPrintable(message));
        return 2;
    };
    bool ok_seed = false;
    const auto seed = p.value("seed").toULongLong(&ok_seed);
    if (!ok_seed) return refuse(tr("sitewalk-cli mission: --seed takes a whole number from 0 up."));
    const std::optional<double> speedup_value = numberWithin(p.value("speedup"), 0, 1000);
    if (!speedup_value)
        return refuse(tr("sitewalk-cli mission: --speedup takes a number from 0 (as fast as possible) "
                         "to 1000 (times real time)."));
    const std::optional<double> fps_value = numberWithin(p.value("fps"), 0, 30);
    if (!fps_value || *fps_value <= 0)
        return refuse(tr("sitewalk-cli mission: --fps takes a rate above 0 and up to 30 frames per simulated second."));
    const std::optional<double> max_value = numberWithin(p.value("max-seconds"), 0, 86400);
    if (!max_value || *max_value <= 0)
        return refuse(tr("sitewalk-cli mission: --max-seconds takes a number of simulated seconds above 0 "
                         "and up to 86400 (a day)."));
    const double speedup = *speedup_value, fps = *fps_value, max_s = *max_value;
    std::optional<robot::sim::LidarKind> lidar;
    if (p.isSet("lidar")) {
        lidar = robot::sim::lidarKindFromName(p.value("lidar").toStdString());
        if (!lidar) return refuse(tr("sitewalk-cli mission: --lidar takes l1 or 32beam."));
    }
    const bool json = p.isSet("json");
    if ((p.isSet("slam") || p.isSet("slam-map") || p.isSet("mission") || p.isSet("goal") || p.isSet("save-mission")) &&
        !p.isSet("nav")) {
        std::fprintf(stderr, "%s\n", qPrintable(tr("sitewalk-cli mission: --slam, --slam-map, --mission, --goal and --save-mission need --nav.")));
        return 2;
    }
    std::optional<core::nav::Mission> nav_mission;
    if (p.isSet("mission") && p.isSet("goal")) {
        std::fprintf(stderr, "%s\n", qPrintable(tr("sitewalk-cli mission: give either --mission or --goal, not both.")));
        return 2;
    }
    if (p.isSet("mission")) {
        try {
            nav_mission = core::nav::loadMission(p.value("mission").toStdString());
        } catch (const core::nav::MissionFileError& e) {
            std::fprintf(stderr, "sitewalk-cli mission: %s\n", e.what());
            return 2;
        }
        if (nav_mission->empty()) {
            std::fprintf(stderr, "%s\n", qPrintable(tr("sitewalk-cli mission: the mission file has no waypoints.")));
            return 2;
        }
    }
    if (p.isSet("goal")) {
        const QStringList parts = p.value("goal").split(',');
        bool ok = parts.size() == 2 || parts.size() == 3;
        double v[3] = {0, 0, 0};
        for (int i = 0; ok && i < parts.size(); ++i) {
            const std::optional<double> n = finiteNumber(parts[i]);
            ok = n.has_value();
            v[i] = n.value_or(0);
        }
        if (!ok) {
            std::fprintf(stderr, "%s\n", qPrintable(tr("sitewalk-cli mission: --goal wants x,y or x,y,yaw_deg (metres, degrees), e.g. --goal 9,3,90.")));
            return 2;
        }
        nav_mission = core::nav::Mission::toGoal({v[0], v[1], v[2] * M_PI / 180.0}, parts.size() == 3);
    }
    const std::string scene_name = p.value("scene").toStdString();
    const std::filesystem::path out = p.value("out").toStdString();
    std::filesystem::path snapshots;
    if (p.isSet("snapshots")) {
        snapshots = p.value("snapshots").toStdString();
        std::error_code ec;
        std::filesystem::create_directories(snapshots, ec);
        if (ec) {
            std::fprintf(stderr, "sitewalk-cli mission: %s %s\n", qPrintable(tr("cannot create the snapshots folder:")), ec.message().c_str());
            return 1;
        }
    }

    if (p.isSet("new-map") && !p.isSet("site"))
        return refuse(tr("sitewalk-cli mission: --new-map needs --site NAME."));
    std::unique_ptr<core::SiteStore> sites;
    std::optional<runtime::SiteStart> site_start;
    const std::string site_name = p.value("site").toStdString();
    if (p.isSet("site")) {
        try {
            sites = core::SiteStore::open(app::defaultSitesDir().toStdString());
            site_start = runtime::planSiteStart(*sites, site_name, p.isSet("new-map"));
        } catch (const core::StoreError& e) {
            std::fprintf(stderr, "sitewalk-cli mission: %s\n", e.what());
            return 1;
        }
        if (site_start->map_dir && p.isSet("slam-map"))
            return refuse(tr("sitewalk-cli mission: a visit of a known site localizes on the site's map and plans on the "
                             "scene's; --slam-map plans on a map built from nothing as it walks. Run it with --slam, or "
                             "with --new-map."));
        if (site_start->site && !site_start->site->map_inspection_uuid.empty() && !site_start->map_dir && !p.isSet("new-map"))
            return refuse(tr("sitewalk-cli mission: site \"%1\" has no saved map to localize on; run with --new-map to map it.")
                              .arg(QString::fromStdString(site_name)));
    }

    robot::sim::VirtualDisplay display;  // outlives the mission's render window
    if (auto problem = display.ensure()) {
        std::fprintf(stderr, "sitewalk-cli mission: %s\n", problem->c_str());
        return 1;
    }
    try {
        runtime::HeadlessMissionOptions options;
        options.scene = scene_name;
        if (p.isSet("overlay")) options.overlay = p.value("overlay").toStdString();
        if (site_start && site_start->map_dir) {
            options.site_map = *site_start->map_dir;
            options.truth_origin = runtime::siteTruthOrigin(*sites, *site_start->site);
        }
        options.seed = seed;
        options.lidar = lidar;
        options.fps = fps;
        options.speedup = speedup;
        options.max_seconds = max_s;
        options.snapshots = snapshots;
        if (p.isSet("record")) options.record = p.value("record").toStdString();
        if (p.isSet("record-points") && !p.isSet("record"))
            return refuse(tr("sitewalk-cli mission: --record-points needs --record FILE.mcap."));
        const std::optional<double> record_points = numberWithin(p.value("record-points"), 1, 1e6);
        if (!record_points || *record_points != std::floor(*record_points))
            return refuse(tr("sitewalk-cli mission: --record-points takes a whole number of points from 1 to 1000000."));
        options.record_options.max_sweep_points = static_cast<std::size_t>(*record_points);
        const bool slam = p.isSet("slam") || p.isSet("slam-map");
        if (p.isSet("nav"))
            options.navigation = runtime::HeadlessNavigation{
                slam ? runtime::NavLocalization::Slam : runtime::NavLocalization::GroundTruth, p.isSet("slam-map"),
                nav_mission};
        if (!p.isSet("no-ai")) {
            ai::stages::SessionOptions analysis;
            if (const auto error = readAnalysisOptions(p, analysis)) {
                std::fprintf(stderr, "sitewalk-cli mission: %s\n", qPrintable(*error));
                return 2;
            }
            options.analysis = analysis;
        }
        runtime::HeadlessMission run(out, options);
        if (p.isSet("nav") && p.isSet("save-mission")) {
            try {
                core::nav::saveMission(run.navigationMission(), p.value("save-mission").toStdString());
            } catch (const core::nav::MissionFileError& e) {
                std::fprintf(stderr, "sitewalk-cli mission: %s\n", e.what());
                return 1;
            }
        }
        const runtime::HeadlessMissionResult result = run.run(
            [json, last_pct = -1, &run](double progress, const std::string& status, int frames) mutable {
                const int pct = int(progress * 100);
                if (json || pct == last_pct) return;
                last_pct = pct;
                std::printf("[%3d%%] t=%6.1fs  frames %d  %s\n", pct, run.simulation().world().now().seconds(), frames,
                            status.c_str());
                std::fflush(stdout);
            },
            [json](const QString& line) {
                if (!json) std::printf("  AI %s\n", qPrintable(line));
            });
        const robot::sim::MissionSummary& sum = result.walk;
        const robot::sim::Scene& scene = run.scene();
        auto* store = &run.store();
        const std::optional<runtime::NavDriverStats>& nav = result.navigation;
        const std::optional<ai::stages::SessionOutcome>& outcome = result.analysis;

        std::optional<runtime::SiteVisitOutcome> visit;
        if (sites) {
            runtime::SiteLocalization where{result.on_site_map, result.site_map_note};
            const bool first_map = !site_start->site || site_start->site->map_inspection_uuid.empty();
            if (p.isSet("new-map")) where = {false, "a new map was started (--new-map)"};
            if (first_map && !result.map_error.empty()) {
                std::fprintf(stderr, "%s\n", qPrintable(tr("sitewalk-cli mission: the site was not created: the walk saved no map (%1).")
                                                          .arg(QString::fromStdString(result.map_error))));
                return 1;
            }
            visit = runtime::recordSiteVisit(*sites, site_name, *store, where);
        }
        nlohmann::json waypoints = nlohmann::json::array();
        for (const auto& w : sum.waypoints)
            waypoints.push_back({{"index", w.index}, {"name", w.name}, {"reached", w.reached},
                                 {"reached_at_s", w.reached ? nlohmann::json(w.reached_at_s) : nlohmann::json(nullptr)}});
        nlohmann::json hazards = nlohmann::json::object();
        for (const auto& [id, n] : sum.hazard_frames) hazards[id] = n;
        const nlohmann::json j{{"inspection", store->dir().string()},
                               {"uuid", store->info().uuid},
                               {"scene", scene.id},
                               {"overlay", scene.overlay},
                               {"seed", seed},
                               {"frames", sum.frames},
                               {"unsafe_frames", sum.unsafe_frames},
                               {"safe_frames", sum.frames - sum.unsafe_frames},
                               {"hazard_frames", hazards},
                               {"hazards_never_seen", sum.hazards_never_seen},
                               {"route_completed", sum.route_completed},
                               {"end", robot::sim::toString(sum.end)},
                               {"failure", sum.failure},
                               {"waypoints_reached", sum.waypoints_reached},
                               {"waypoints", waypoints},
                               {"sim_seconds", sum.sim_seconds},
                               {"wall_seconds", sum.wall_seconds},
                               {"speed_x_realtime", sum.wall_seconds > 0 ? sum.sim_seconds / sum.wall_seconds : 0.0},
                               {"distance_m", sum.distance_m},
                               {"battery_used_percent", sum.battery_used_percent},
                               {"localization", {{"frames_with_pose", result.pose_error.frames},
                                                 {"frames_without_pose", result.frames_without_pose},
                                                 {"frame_pose_error_rms_m", result.pose_error.rms},
                                                 {"frame_pose_error_max_m", result.pose_error.max},
                                                 {"map_saved", result.map_error.empty()},
                                                 {"map_error", result.map_error}}}};
        nlohmann::json j_out = j;
        if (nav) {
            const runtime::NavDriverStats& st = *nav;
            nlohmann::json n{{"localization", slam ? "slam" : "ground_truth"},
                             {"global_map", p.isSet("slam-map") ? "slam_grid" : "scene_ground_truth"},
                             {"sweeps", st.sweeps},
                             {"replans", st.replans},
                             {"recoveries", st.recoveries},
                             {"localization_lost", st.localization_lost},
                             {"collided", st.collision_cycles > 0},
                             {"collision_cycles", st.collision_cycles}};
            if (st.first_collision)
                n["first_collision"] = {{"x", st.first_collision->x}, {"y", st.first_collision->y}};
            if (slam)
                n["slam"] = {{"pose_error_rms_m", st.pose_error_rms}, {"pose_error_max_m", st.pose_error_max},
                             {"pose_error_final_m", st.pose_error_final}, {"yaw_error_max_rad", st.yaw_error_max},
                             {"pose_samples", st.pose_samples}, {"lost_sweeps", st.slam_lost_sweeps},
                             {"cpu_ms_per_sweep_median", st.slam_cpu_ms_median}, {"map_rebuilds", st.map_rebuilds},
                             {"map_rebuild_cpu_ms_median", st.map_rebuild_cpu_ms_median}};
            j_out["navigation"] = n;
        }
        if (result.recording) {
            const core::review::McapRecordingStats& r = *result.recording;
            j_out["recording"] = {{"file", options.record.string()}, {"bytes", r.bytes},
                                  {"start_ns", std::to_string(r.start_ns)}, {"end_ns", std::to_string(r.end_ns)},
                                  {"messages", r.messages}};
        }
        if (outcome)
            j_out["analysis"] = {{"ok", outcome->ok}, {"message", outcome->message.toStdString()},
                                 {"frames_analysed", outcome->stats.frames_analysed},
                                 {"frames_skipped", outcome->stats.frames_skipped},
                                 {"unsafe", outcome->stats.frames_unsafe}, {"failed", outcome->stats.frames_failed},
                                 {"interrupted", outcome->stats.frames_interrupted},
                                 {"model_calls", outcome->stats.model_calls},
                                 {"findings", outcome->report_id ? store->findings(*outcome->report_id).size() : 0}};
        if (visit) {
            const runtime::RegisterCounts& c = visit->counts;
            j_out["site"] = {{"name", visit->site.name}, {"uuid", visit->site.uuid}, {"visit", visit->visit_id},
                             {"created", visit->created_site}, {"frame", visit->frame_is_site ? "site" : "own"},
                             {"note", visit->note}, {"registered", visit->registered},
                             {"register", {{"new", c.created}, {"seen_again", c.seen_again}, {"not_seen", c.not_seen},
                                           {"not_covered", c.not_covered}, {"suppressed", c.suppressed},
                                           {"unplaced", c.unplaced}}}};
        }
        if (json) {
            std::printf("%s\n", jsonOutput(j_out).c_str());
        } else {
            std::printf("\n%s %s\n", qPrintable(tr("Inspection stored in")), store->dir().c_str());
            std::printf("  %s: %d (%d unsafe, %d safe by ground truth)\n", qPrintable(tr("frames")), sum.frames,
                        sum.unsafe_frames, sum.frames - sum.unsafe_frames);
            std::printf("  %s:", qPrintable(tr("hazards seen (frames)")));
            for (const auto& [id, n] : sum.hazard_frames) std::printf(" %s(%d)", id.c_str(), n);
            std::printf("\n");
            if (!sum.hazards_never_seen.empty()) {
                std::printf("  %s:", qPrintable(tr("hazards never in view")));
                for (const auto& id : sum.hazards_never_seen) std::printf(" %s", id.c_str());
                std::printf("\n");
            }
            const auto num = [](double v, int decimals) { return QString::number(v, 'f', decimals); };
            std::printf("  %s\n", qPrintable(tr("time: %1 s simulated in %2 s (%3x real time), %4 m walked, battery -%5 %")
                                                 .arg(num(sum.sim_seconds, 1), num(sum.wall_seconds, 1),
                                                      num(sum.wall_seconds > 0 ? sum.sim_seconds / sum.wall_seconds : 0.0, 2),
                                                      num(sum.distance_m, 1), num(sum.battery_used_percent, 1))));
            std::printf("  %s: %d / %zu\n", qPrintable(tr("waypoints reached")), sum.waypoints_reached, sum.waypoints.size());
            if (result.map_error.empty())
                std::printf("  %s\n", qPrintable(tr("SLAM map saved in %1; frames stored with the SLAM pose, %2 m RMS from the truth.")
                                                     .arg(QString::fromStdString((store->dir() / "maps").string()),
                                                          num(result.pose_error.rms, 3))));
            else
                std::printf("  %s %s\n", qPrintable(tr("The SLAM map was not saved:")), result.map_error.c_str());
            if (sum.end == robot::sim::MissionEnd::NavigationFailed)
                std::printf("  %s %s\n", qPrintable(tr("Navigation failed:")), sum.failure.c_str());
            else if (!sum.route_completed)
                std::printf("  %s\n", qPrintable(tr("The route was not completed (time limit reached).")));
            if (nav) {
                const runtime::NavDriverStats& st = *nav;
                std::printf("  %s: %d, %s: %d, %s: %d\n", qPrintable(tr("replans")), st.replans,
                            qPrintable(tr("recoveries")), st.recoveries, qPrintable(tr("localization lost")),
                            st.localization_lost);
                if (st.first_collision)
                    std::printf("  %s (%.2f, %.2f), %d %s\n", qPrintable(tr("The footprint touched the scene first at")),
                                st.first_collision->x, st.first_collision->y, st.collision_cycles,
                                qPrintable(tr("control cycles in contact")));
                else
                    std::printf("  %s\n", qPrintable(tr("No collision: the footprint never touched the scene.")));
                if (st.pose_samples > 0)
                    std::printf("  %s\n", qPrintable(tr("SLAM pose error: RMS %1 m, max %2 m, final %3 m, yaw max %4 rad "
                                                         "(%5 ms CPU per sweep)")
                                                         .arg(num(st.pose_error_rms, 2), num(st.pose_error_max, 2),
                                                              num(st.pose_error_final, 2), num(st.yaw_error_max, 2),
                                                              num(st.slam_cpu_ms_median, 0))));
            }
        }
        if (outcome && !json)
            std::printf("  %s: %s\n", qPrintable(tr("analysis")), qPrintable(outcome->message));
        if (result.recording && !json) {
            const auto& m = result.recording->messages;
            const auto count = [&m](const char* topic) {
                const auto it = m.find(topic);
                return it == m.end() ? 0ull : static_cast<unsigned long long>(it->second);
            };
            std::printf("  %s\n", qPrintable(tr("Recorded for Foxglove in %1: %2 LiDAR sweeps, %3 frames, %4 verdicts, %5 bytes.")
                                                 .arg(QString::fromStdString(options.record.string()))
                                                 .arg(count(core::review::mcap_topic::kLidarPoints))
                                                 .arg(count(core::review::mcap_topic::kImage))
                                                 .arg(count(core::review::mcap_topic::kVerdicts))
                                                 .arg(static_cast<qulonglong>(result.recording->bytes))));
        }
        if (visit && !json) {
            const QString site = QString::fromStdString(visit->site.name);
            if (visit->created_site)
                std::printf("  %s\n", qPrintable(tr("Site \"%1\" created from this walk; its map is this walk's.").arg(site)));
            if (visit->registered) {
                const runtime::RegisterCounts& c = visit->counts;
                std::printf("  %s\n", qPrintable(tr("Site \"%1\", visit %2: %3 new, %4 seen again, %5 not seen where they were, "
                                                     "%6 not covered, %7 suppressed false alarms, %8 findings without a place")
                                                     .arg(site).arg(visit->visit_id).arg(c.created).arg(c.seen_again)
                                                     .arg(c.not_seen).arg(c.not_covered).arg(c.suppressed).arg(c.unplaced)));
            } else if (p.isSet("new-map")) {
                std::printf("  %s\n", qPrintable(tr("Site \"%1\", visit %2: a new map, so the visit is in its own frame and "
                                                     "its findings were not compared with the register.")
                                                     .arg(site).arg(visit->visit_id)));
            } else {
                std::printf("  %s\n", qPrintable(tr("The walk could not be placed on the map of site \"%1\" (%2): its poses are "
                                                     "in its own frame and its findings were not compared with the register. "
                                                     "Start the walk where the site's first walk started, or run it with "
                                                     "--new-map to map the site again.")
                                                     .arg(site, QString::fromStdString(visit->note))));
            }
        }
        if (visit && !visit->frame_is_site && !p.isSet("new-map")) return 1;  // said above: not in the site's frame
        return sum.route_completed && (!outcome || outcome->ok) ? 0 : 1;
    } catch (const robot::sim::SceneError& e) {
        std::fprintf(stderr, "sitewalk-cli mission: %s %s\n", qPrintable(tr("bad scene file:")), e.what());
        return 1;
    } catch (const core::StoreError& e) {
        std::fprintf(stderr, "sitewalk-cli mission: %s\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "sitewalk-cli mission: %s\n", e.what());
        return 1;
    }
}

}  // namespace sitewalk::cli
