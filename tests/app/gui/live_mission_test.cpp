// End to end in the console: scene A in the simulator (real time, faster than the wall
// clock), the test Ollama server as its own process on a real socket, the route run from
// the mission panel with SLAM, navigation and the live analysis; then a finding selected
// and traced to its rule, clauses, caption, frame image and place on the map. Screenshots
// go to the artefacts folder, and the GUI event loop's worst stall during the mission is
// printed (and held to the 50 ms goal for the GUI thread's own work).
#include <gtest/gtest.h>

#include <QLabel>
#include <QStatusBar>
#include <QTextDocumentFragment>
#include <QListWidget>
#include <QProgressBar>
#include <QRegularExpression>
#include <QTableWidget>
#include <QTreeWidgetItemIterator>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <QTreeWidget>
#include <atomic>
#include <filesystem>
#include <thread>
#include <unordered_map>

#include "ai/eval/pose_agreement.hpp"
#include "app/common/load_average.hpp"
#include "runtime/autonomy_worker.hpp"
#include "app/gui/camera_panel.hpp"
#include "app/gui/floor_plan_view.hpp"
#include "app/gui/findings_panel.hpp"
#include "app/gui/latency_probe.hpp"
#include "app/gui/main_window.hpp"
#include "app/gui/map_view.hpp"
#include "app/gui/mission_control.hpp"
#include "app/gui/mission_panel.hpp"
#include "app/gui/robot_panel.hpp"
#include "app/gui/status_indicators.hpp"
#include "app/gui/trace_panel.hpp"
#include "app/gui/verdict_timeline.hpp"
#include "app/gui/vtk_view.hpp"
#include "gui_test_support.hpp"
#include "stall_sampler.hpp"
#include "robot/sim/scene_loader.hpp"
#include "robot/sim/sim_link.hpp"
#include "runtime/headless_mission.hpp"

using namespace sitewalk;
using namespace sitewalk::gui;
using namespace sitewalk::runtime;
using sitewalk::app::loadAverage;

namespace {

// Simulated seconds per wall second: real time, as on site. Faster leaves SLAM, navigation
// and the camera less slack on a loaded machine (SITEWALK_E2E_SPEED=2 tries it).
double simSpeed() {
    const double v = qEnvironmentVariable("SITEWALK_E2E_SPEED").toDouble();
    return v > 0 ? v : 1.0;
}

// The console on the simulator: real time times `speed`, a 640 x 360 camera at 2 frames/s.
MainWindowServices simulatorServices(std::uint64_t seed, double speed) {
    MainWindowServices services;
    services.ask_on_start = false;
    services.make_link = [seed, speed](const StartChoice& choice) -> std::unique_ptr<robot::RobotLink> {
        auto scene = std::make_shared<const robot::sim::Scene>(robot::sim::loadSceneByName(choice.scene.toStdString()));
        robot::sim::SimConfig cfg;
        cfg.seed = seed;
        cfg.camera = true;
        cfg.camera_config.width = 640;
        cfg.camera_config.height = 360;
        cfg.camera_config.rate_hz = 2;
        return std::make_unique<robot::sim::SimLink>(scene, cfg, robot::sim::SimLink::Clock::RealTime, speed);
    };
    return services;
}

struct FakeOllamaProcess {
    QProcess process;
    QString url;
    bool start() {
        process.start(QStringLiteral(SITEWALK_BINARY_DIR "/tests/ai/fake_ollama/fake-ollama"), {"--port", "0"});
        if (!process.waitForStarted(5000) || !process.waitForReadyRead(5000)) return false;
        url = QString::fromUtf8(process.readLine()).trimmed().section(' ', 2);
        return url.startsWith("http://127.0.0.1:");
    }
    ~FakeOllamaProcess() {
        process.terminate();
        process.waitForFinished(2000);
    }
};

}  // namespace

// The route's first three waypoints (about 11 m, 40 s simulated): past the water container
// and the stored bricks to the work light whose cord lies in a puddle (hazard A4), where the
// robot stands 3 s facing it. The fake server sees standing water and brick red in the
// frames (tests/ai/fake_ollama/fake_replies.cpp), so frames there are unsafe.
// SITEWALK_E2E_WAYPOINTS=N runs N of the 12 waypoints, SITEWALK_E2E_ROUTE_S=S allows S simulated
// seconds for them, SITEWALK_E2E_KEEP keeps the inspection folder.
// The GUI-stall check counts the GUI thread's own time only: the probe leaves out its waits
// for a CPU, the machine's own pauses (a bystander thread that only sleeps sees them: this VM
// stops processes for ~100 ms under load) and its waits for Qt's painting helpers while they
// wait for a CPU (Qt 6.4's raster painter splits big fills over Qt's global pool). Measured
// (session 5): 9 of 9 runs pass at load 4.5-9.5 (4 of them with two busy loops beside),
// GUI thread's own worst 1.9-14.6 ms. SITEWALK_STALL_SAMPLER=1 prints the GUI thread's stacks
// during every stall over 25 ms; SITEWALK_STRICT_LATENCY=1 also bounds the whole stall.
TEST(LiveMission, scene_a_route_with_the_test_ollama_server_gives_findings_that_trace_to_rules_clauses_image_and_map) {
    SITEWALK_REQUIRE_DISPLAY();  // the simulated camera renders with VTK
    test::app();
    FakeOllamaProcess ollama;
    ASSERT_TRUE(ollama.start()) << "fake-ollama did not start";
    QTemporaryDir inspections;
    inspections.setAutoRemove(!qEnvironmentVariableIsSet("SITEWALK_E2E_KEEP"));  // to look at the frames

    MainWindow w(simulatorServices(1, simSpeed()));
    AppSettings settings = w.settings();
    settings.ollama_endpoint = ollama.url;
    settings.frame_rate = 2.0;
    settings.language = "en";
    w.applySettings(settings);
    w.missionControl()->setInspectionsDir(inspections.path());
    w.resize(1600, 1000);
    w.show();

    QSignalSpy connected(&w, &MainWindow::robotConnected);
    StartChoice a;
    a.kind = StartChoice::Kind::Simulator;
    a.scene = "A";
    w.start(a);
    ASSERT_TRUE(test::waitFor([&] { return connected.count() > 0; }, 30000)) << "the simulator did not connect";
    // The scene's route arrives as waypoints in the SLAM map frame; the first three keep the
    // run short.
    MissionPanel* panel = w.missionPanel();
    ASSERT_TRUE(test::waitFor([&] { return w.mapView()->waypoints().size() == 12; }, 15000));
    const int keep = qEnvironmentVariableIntValue("SITEWALK_E2E_WAYPOINTS") > 0
                         ? qEnvironmentVariableIntValue("SITEWALK_E2E_WAYPOINTS") : 3;
    while (w.mapView()->waypoints().size() > keep) w.mapView()->waypoints().remove(w.mapView()->waypoints().size() - 1);
    w.mapView()->refreshWaypoints();
    EXPECT_EQ(panel->table()->rowCount(), keep);
    w.robotPanel()->setSpeedLimit(0.5);
    ASSERT_TRUE(test::waitFor([&] { return w.mapView()->scene().points && w.mapView()->scene().points->size() > 500; }, 20000))
        << "no SLAM map";

    // SITEWALK_STALL_SAMPLER=1: the stacks of the GUI thread during every stall over 25 ms.
    std::unique_ptr<test::StallSampler> sampler;
    if (qEnvironmentVariableIsSet("SITEWALK_STALL_SAMPLER")) {
        sampler = std::make_unique<test::StallSampler>(qEnvironmentVariableIntValue("SITEWALK_STALL_SAMPLER") > 1
                                                           ? qEnvironmentVariableIntValue("SITEWALK_STALL_SAMPLER") : 25);
        sampler->start();
    }
    test::PaintCounter paints;
    if (sampler) qApp->installEventFilter(&paints);
    LatencyProbe probe(5);
    probe.start();
    QSignalSpy finished(w.missionControl(), &MissionControl::missionFinished);
    QSignalSpy report(w.missionControl(), &MissionControl::reportReady);
    // About 40 s of walking; 90 s of simulated time allowed (longer routes: set the bound).
    const int route_ms = static_cast<int>(1000 / simSpeed() *
                                          (qEnvironmentVariableIntValue("SITEWALK_E2E_ROUTE_S") > 0
                                               ? qEnvironmentVariableIntValue("SITEWALK_E2E_ROUTE_S") : 90));
    QTest::mouseClick(panel->runButton(), Qt::LeftButton);
    bool saw_path = false, saw_queue = false;
    // Mid-mission, the floor plan shows the map as it grows with the robot on it: a screenshot
    // once the robot has walked a little, checked for its marker at its pose.
    int robot_pixels = -1;
    ASSERT_TRUE(test::waitFor([&] {
        saw_path = saw_path || w.mapView()->scene().planned_path.size() > 1;
        saw_queue = saw_queue || w.indicators()->queueBar()->isVisible();
        FloorPlanView* plan = w.floorPlan();
        if (robot_pixels < 0 && plan->liveMode() && plan->hasLiveMap() && plan->liveRobot() && plan->liveWalkedPoints() > 20) {
            const QImage shot = plan->grab().toImage();
            shot.save(test::artifactPath("live_mission_floor_plan.png"));
            const core::Pose2 r = *plan->liveRobot();
            const QPointF at = *plan->toWidget({r.x, r.y});
            robot_pixels = 0;
            for (int dy = -7; dy <= 7; ++dy)
                for (int dx = -7; dx <= 7; ++dx) {
                    const QColor c = shot.pixelColor(int(at.x()) + dx, int(at.y()) + dy);
                    robot_pixels += std::abs(c.red() - 20) < 30 && std::abs(c.green() - 150) < 30 && std::abs(c.blue() - 60) < 30;
                }
        }
        return finished.count() > 0;
    }, route_ms)) << "the route did not finish: " << panel->statusText().toStdString();
    EXPECT_GT(robot_pixels, 30) << "the live floor plan shows the robot at its pose (-1: never shown with a map)";
    QStringList status;
    // The indicators' labels belong to the status bar (the indicators object only fills them).
    for (const QLabel* l : w.statusBar()->findChildren<QLabel*>())
        if (!l->text().isEmpty()) status << QTextDocumentFragment::fromHtml(l->text()).toPlainText();
    std::printf("[ mission ] %s; status bar: %s\n", qPrintable(panel->statusText()), qPrintable(status.join(" | ")));
    EXPECT_TRUE(finished.at(0).at(0).toBool()) << panel->statusText().toStdString();
    EXPECT_TRUE(panel->statusText().contains("Route complete")) << panel->statusText().toStdString();
    EXPECT_TRUE(saw_path) << "the planned path is drawn while the robot walks";
    EXPECT_TRUE(saw_queue) << "the analysis queue shows in the status bar";
    EXPECT_GT(w.mapView()->scene().trajectory.size(), 10u);

    const bool reported = test::waitFor([&] { return report.count() > 0; }, 40000);
    test::waitFor([&] { return w.findingsPanel()->count() > 0; }, 10000);  // read back on the reader's thread
    probe.stop();
    if (sampler) {
        sampler->stop();
        sampler->report();
        qApp->removeEventFilter(&paints);
        paints.report();
    }
    std::printf("[ latency ] worst stall %.1f ms, GUI thread's own %.1f ms (ended %.2f s after Run), %.0f ms waiting "
                "for a CPU, machine paused %d times for %.0f ms (longest %.1f ms), %.0f ms blocked on Qt's painting helpers "
                "waiting for a CPU, load %.1f\n",
                probe.worstMs(), probe.worstOwnMs(), probe.worstOwnAtMs() / 1000, probe.waitedForCpuMs(),
                probe.machinePauses(), probe.machinePausedMs(), probe.longestMachinePauseMs(),
                probe.paintHelpersWaitedMs(), loadAverage());
    const int analysed = static_cast<int>(std::count_if(w.timeline()->frames().begin(), w.timeline()->frames().end(),
                                                        [](const FrameVerdict& f) { return f.verdict != Verdict::Pending; }));
    const int unsafe = static_cast<int>(std::count_if(w.timeline()->frames().begin(), w.timeline()->frames().end(),
                                                      [](const FrameVerdict& f) { return f.verdict == Verdict::Unsafe; }));
    if (!inspections.autoRemove()) std::printf("[ mission ] inspection kept in %s\n", qPrintable(inspections.path()));
    std::printf("[ mission ] %zu frames recorded, %d analysed, %d unsafe, %d finding(s)\n",
                w.timeline()->frames().size(), analysed, unsafe, w.findingsPanel()->count());
    ASSERT_TRUE(reported) << "no report";
    ASSERT_GT(w.findingsPanel()->count(), 0) << "no findings";
    EXPECT_GE(w.timeline()->frames().size(), 8u);
    EXPECT_GT(unsafe, 0);
    EXPECT_EQ(w.indicators()->queueBar()->value(), w.indicators()->queueBar()->maximum()) << "every frame analysed";
    w.grab().save(test::artifactPath("live_mission_done.png"));

    // The findings come from frames the fake server called unsafe; the simulator's ground
    // truth says whether a hazard was really in view in them. The crude colour detector can be
    // fooled by a look-alike, so one finding with such a frame is enough; that one is traced.
    const InspectionSnapshot& snap = w.snapshot();
    ASSERT_EQ(static_cast<int>(snap.findings.size()), w.findingsPanel()->count());
    std::unordered_map<core::Id, const core::FrameRecord*> frame_by_id;
    for (const auto& f : snap.frames) frame_by_id[f.id] = &f;
    // The simulator's truth, read apart from the frames (as only evaluation does).
    const std::filesystem::path dir = w.missionControl()->analysisDir().toStdString();
    const std::vector<core::FrameTruth> truths =
        core::InspectionStore::open(dir, core::InspectionStore::Mode::ReadOnly)->frameTruths();
    std::unordered_map<core::Id, const core::FrameTruth*> truth_by_id;
    for (const auto& t : truths) truth_by_id[t.frame_id] = &t;
    ASSERT_EQ(truths.size(), snap.frames.size()) << "the simulator's truth is kept for every frame";
    int row = -1;
    for (std::size_t i = 0; i < snap.findings.size(); ++i) {
        const auto& f = snap.findings[i];
        int gt_unsafe = 0;
        for (core::Id id : f.frame_ids)
            if (auto it = truth_by_id.find(id); it != truth_by_id.end() && it->second->label == core::SafetyLabel::Unsafe)
                ++gt_unsafe;
        std::printf("[ finding ] 4.%zu %s (%s, severity %d): %zu frame(s), %d with a hazard in view by the simulator\n",
                    i + 1, f.title.c_str(), f.category.c_str(), f.severity, f.frame_ids.size(), gt_unsafe);
        EXPECT_FALSE(f.frame_ids.empty()) << f.title;
        if (gt_unsafe > 0 && row < 0) row = static_cast<int>(i);
    }
    ASSERT_GE(row, 0) << "no finding has a frame that shows a hazard by the simulator's ground truth";

    // Select that report line: its trace (finding → frames → assessment → rules → clauses →
    // caption → image) and its place on the map.
    QSignalSpy traced(&w, &MainWindow::traceShown);
    w.findingsPanel()->selectRow(row);
    ASSERT_TRUE(test::waitFor([&] { return traced.count() > 0; }, 10000));
    EXPECT_EQ(w.findingsPanel()->list()->currentRow(), row) << "the report line is selected";
    const core::FindingRecord& finding = snap.findings[static_cast<std::size_t>(row)];
    const QStringList labels = w.tracePanel()->labels();
    const std::string all = labels.join(' ').toStdString();
    EXPECT_EQ(labels.value(0), QStringLiteral("4.%1").arg(row + 1)) << "the trace starts at the report line: " << all;
    // Every frame of the finding is a step "B<index>", with its assessment "B<index>-3...".
    for (core::Id id : finding.frame_ids) {
        ASSERT_TRUE(frame_by_id.count(id)) << "finding frame " << id << " is not in the inspection";
        const QString frame_label = QStringLiteral("B%1").arg(frame_by_id[id]->index);
        EXPECT_TRUE(labels.contains(frame_label)) << frame_label.toStdString() << " in " << all;
        EXPECT_TRUE(std::any_of(labels.begin(), labels.end(),
                                [&](const QString& l) { return l.startsWith(frame_label + "-3"); }))
            << "the assessment of " << frame_label.toStdString() << ": " << all;
    }
    EXPECT_TRUE(std::any_of(labels.begin(), labels.end(), [](const QString& l) { return l.startsWith("1926."); }))
        << "a regulation clause: " << all;
    EXPECT_TRUE(w.cameraPanel()->hasImage()) << "the finding's frame image in the camera panel";

    // The map marks the finding at its hazard, where its frames' boxes were cast onto the map;
    // a finding with no place is marked where its frames were taken, on the robot's path.
    const auto& markers = w.mapView()->scene().findings;
    const auto& trajectory = w.mapView()->scene().trajectory;
    const bool placed = finding.place && finding.place->kind != core::PlacementKind::Bearing;
    int selected = 0;
    for (const FindingMarker& m : markers) {
        if (!m.selected) continue;
        ++selected;
        EXPECT_EQ(m.finding_id, finding.id);
        if (placed) {
            EXPECT_LT((m.position - finding.place->position).norm(), 1e-9) << "the marker is not at the hazard";
            continue;
        }
        const bool at_a_frame = std::any_of(finding.frame_ids.begin(), finding.frame_ids.end(), [&](core::Id id) {
            const auto* f = frame_by_id[id];
            return f->pose && (f->pose->translation() - m.position).norm() < 1e-6;
        });
        EXPECT_TRUE(at_a_frame) << "a highlighted marker at (" << m.position.x() << ", " << m.position.y()
                                << ") is not at one of the finding's frames";
        double nearest = 1e9;
        for (const auto& p : trajectory) nearest = std::min(nearest, (p - m.position).head<2>().norm());
        EXPECT_LT(nearest, 0.5) << "the marker lies off the robot's trajectory";
    }
    if (placed) {
        EXPECT_EQ(selected, 1) << "one marker per placed finding";
    }
    EXPECT_GT(selected, 0) << "the finding's place is marked on the map";

    // Each step shows its content: the assessment its verdict, a rule its text, a clause its
    // full text, the caption the fake server's scene description, the image step the frame.
    auto* tree = w.tracePanel()->tree();
    bool assessment = false, rule = false, clause = false, caption = false, image = false;
    for (QTreeWidgetItemIterator it(tree); *it; ++it) {
        tree->setCurrentItem(*it);
        const QString label = (*it)->text(0), detail = w.tracePanel()->detailText();
        assessment = assessment || (label.contains(QRegularExpression("^B\\d+-3")) && detail.contains("unsafe"));
        rule = rule || (label.contains(QRegularExpression("^B\\d+-2[A-Z]*\\.u\\d")) && detail.contains("Principle"));
        clause = clause || (label.startsWith("1926.") && detail.contains(label) && detail.size() > label.size() + 60);
        caption = caption || (label.contains(QRegularExpression("^B\\d+-1$")) && detail.contains("Indoor construction area"));
        image = image || (label == "Image" && w.tracePanel()->showsImage());
    }
    EXPECT_TRUE(assessment) << "an unsafe assessment step: " << all;
    EXPECT_TRUE(rule) << "an unsafe rule with its principle: " << all;
    EXPECT_TRUE(clause) << "a clause with its full text: " << all;
    EXPECT_TRUE(caption) << "the caption: " << all;
    EXPECT_TRUE(image) << "the frame image";
    EXPECT_TRUE(test::waitFor([&] { return test::distinctColours(w.mapView()->view()->lastFrame()) > 10; }, 15000));
    w.grab().save(test::artifactPath("live_mission_trace.png"));

    std::printf("[ latency ] GUI event loop during the live mission: worst stall %.1f ms (GUI thread's own: %.1f ms; "
                "%.0f ms in all waiting for a CPU, %.0f ms of machine pauses), mean %.2f ms, %d samples, load average "
                "%.1f%s\n",
                probe.worstMs(), probe.worstOwnMs(), probe.waitedForCpuMs(), probe.machinePausedMs(), probe.meanMs(),
                probe.samples(), loadAverage(), probe.measuresCpuWait() ? "" : " (CPU wait not measurable here)");
    EXPECT_GT(probe.samples(), 500);
    // The goal: the GUI thread's own work never holds the event loop for more than 50 ms
    // (time it waited for a CPU, for Qt's painting helpers waiting for one, or while the whole
    // machine stood still, is not its own).
    EXPECT_LT(probe.worstOwnMs(), 50.0);
    if (qEnvironmentVariableIsSet("SITEWALK_STRICT_LATENCY")) {
        EXPECT_LT(probe.worstMs(), 50.0);
    }

    // The runtime kept what the robot believed and what was true apart: every frame has the
    // pose SLAM estimated, close to the simulator's truth (its own table) but not equal to it,
    // and the SLAM map is in the inspection's maps/.
    const ai::eval::PoseAgreement console = ai::eval::storedPosesAgainstTruth(snap.frames, truths);
    std::printf("[ runtime ] console: %d frames, stored pose vs truth RMS %.3f m, max %.3f m\n", console.frames,
                console.rms, console.max);
    EXPECT_EQ(console.frames, static_cast<int>(snap.frames.size())) << "a frame without a pose or truth";
    EXPECT_LT(console.rms, 0.05);
    EXPECT_GT(console.rms, 0.0) << "the stored poses are the truth's, not SLAM's";
    ASSERT_TRUE(test::waitFor([&] { return std::filesystem::is_regular_file(dir / "maps" / "map.pcd"); }, 10000))
        << "no SLAM map in " << dir;
    ASSERT_TRUE(test::waitFor([&] {
        auto store = core::InspectionStore::open(dir, core::InspectionStore::Mode::ReadOnly);
        return !store->mapFiles().empty();
    }, 10000)) << "the map files are not recorded in the store";

    // The same route and seed walked headless, as `sitewalk-cli mission --nav --slam-map` does:
    // the same waypoints reached, its frames as close to the truth, its map in maps/ too.
    runtime::HeadlessMissionOptions headless;
    headless.scene = "A";
    headless.seed = 1;
    headless.fps = 2;
    headless.max_seconds = 120;
    core::nav::Mission route;
    const robot::sim::Scene scene_a = robot::sim::loadSceneByName("A");
    for (int i = 0; i < keep; ++i) route.waypoints.push_back({scene_a.route[static_cast<std::size_t>(i)].pose,
                                                              scene_a.route[static_cast<std::size_t>(i)].face, {}, {}});
    headless.navigation = runtime::HeadlessNavigation{runtime::NavLocalization::Slam, true, route};
    runtime::HeadlessMission cli_run(std::filesystem::path(inspections.path().toStdString()) / "headless", headless);
    const runtime::HeadlessMissionResult r = cli_run.run();
    std::printf("[ runtime ] headless: %d of %zu waypoints, %d frames, stored pose vs truth RMS %.3f m\n",
                r.walk.waypoints_reached, r.walk.waypoints.size(), r.pose_error.frames, r.pose_error.rms);
    EXPECT_EQ(r.walk.waypoints_reached, keep) << r.walk.failure;
    EXPECT_EQ(w.missionControl()->progress().state, core::nav::MissionState::Succeeded) << "the console reached them all";
    const ai::eval::PoseAgreement cli =
        ai::eval::storedPosesAgainstTruth(cli_run.store().frames(), cli_run.store().frameTruths());
    EXPECT_LT(cli.rms, 0.05);
    EXPECT_TRUE(r.map_error.empty()) << r.map_error;
    EXPECT_TRUE(std::filesystem::is_regular_file(cli_run.store().dir() / "maps" / "map.pcd"));
}

// The console's runtime with a CPU-bound job beside it on the same two cores: the route still
// completes, SLAM's pose (stored with every frame) stays within 5 cm RMS of the simulator's
// truth (read from the truth table, the side channel), and every sweep SLAM had to drop is
// counted on the status bar. (That the robot stands while localization is lost is
// MissionWorker's and NavDriver's tests.)
TEST(LiveMission, with_a_cpu_bound_job_beside_it_slam_keeps_the_pose_and_the_status_bar_counts_dropped_sweeps) {
    SITEWALK_REQUIRE_DISPLAY();
    test::app();
    QTemporaryDir inspections;
    MainWindow w(simulatorServices(2, 1.0));
    AppSettings settings = w.settings();
    settings.ollama_endpoint = QStringLiteral("http://127.0.0.1:9");  // nobody: frames are stored and wait
    settings.frame_rate = 2.0;
    settings.language = "en";
    w.applySettings(settings);
    w.missionControl()->setInspectionsDir(inspections.path());
    w.resize(1366, 768);
    w.show();

    // The job: one thread that never sleeps, started before the robot.
    std::atomic<bool> stop{false};
    std::atomic<std::uint64_t> spins{0};
    std::thread job([&] {
        while (!stop) spins.fetch_add(1, std::memory_order_relaxed);
    });
    struct Joiner {
        std::atomic<bool>& stop;
        std::thread& t;
        ~Joiner() {
            stop = true;
            if (t.joinable()) t.join();
        }
    } joiner{stop, job};

    QSignalSpy connected(&w, &MainWindow::robotConnected);
    StartChoice a;
    a.kind = StartChoice::Kind::Simulator;
    a.scene = "A";
    w.start(a);
    ASSERT_TRUE(test::waitFor([&] { return connected.count() > 0; }, 30000)) << "the simulator did not connect";
    ASSERT_TRUE(test::waitFor([&] { return w.mapView()->waypoints().size() == 12; }, 15000));
    while (w.mapView()->waypoints().size() > 2) w.mapView()->waypoints().remove(w.mapView()->waypoints().size() - 1);
    w.mapView()->refreshWaypoints();
    w.robotPanel()->setSpeedLimit(0.5);
    ASSERT_TRUE(test::waitFor([&] { return w.mapView()->scene().points && w.mapView()->scene().points->size() > 500; }, 20000))
        << "no SLAM map";
    QSignalSpy finished(w.missionControl(), &MissionControl::missionFinished);
    QTest::mouseClick(w.missionPanel()->runButton(), Qt::LeftButton);
    ASSERT_TRUE(test::waitFor([&] { return finished.count() > 0; }, 90000))
        << "the route did not finish: " << w.missionPanel()->statusText().toStdString();
    EXPECT_TRUE(finished.at(0).at(0).toBool()) << w.missionPanel()->statusText().toStdString();
    ASSERT_GT(spins.load(), 1000000u) << "the job ran";

    // The status bar tells every dropped sweep. It refreshes twice a second and the robot keeps
    // sending sweeps while it stands, so its count lies between the worker's count before and
    // after it was read.
    AutonomyWorker* slam = w.autonomyWorker();
    const int before = slam->droppedSweeps();
    test::waitFor([] { return false; }, 1500);
    const QString state = w.indicators()->localizationText();
    const int after = slam->droppedSweeps();
    const QRegularExpression counted("\\((\\d+) sweep(s|\\(s\\))? dropped\\)");
    const auto m = counted.match(state);
    const int shown = m.hasMatch() ? m.captured(1).toInt() : 0;
    std::printf("[ runtime ] under load: %d sweeps processed, %d-%d dropped; status bar: %s\n", slam->processedSweeps(),
                before, after, qPrintable(state));
    EXPECT_GT(slam->processedSweeps(), 100);
    EXPECT_EQ(m.hasMatch(), shown > 0) << state.toStdString();
    EXPECT_GE(shown, before) << state.toStdString();
    EXPECT_LE(shown, after) << state.toStdString();
    EXPECT_FALSE(state.startsWith("lost")) << state.toStdString();

    const std::filesystem::path dir = w.missionControl()->analysisDir().toStdString();
    ASSERT_FALSE(dir.empty());
    auto store = core::InspectionStore::open(dir, core::InspectionStore::Mode::ReadOnly);
    const ai::eval::PoseAgreement agreement = ai::eval::storedPosesAgainstTruth(store->frames(), store->frameTruths());
    std::printf("[ runtime ] under load: %d frames, stored pose vs truth RMS %.3f m, max %.3f m\n", agreement.frames,
                agreement.rms, agreement.max);
    EXPECT_GE(agreement.frames, 20);
    EXPECT_LT(agreement.rms, 0.05);
}
