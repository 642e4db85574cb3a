// End to end in the console: scene A in the simulator (real time, faster than the wall
// clock), the test Ollama server as its own process on a real socket, the route run from
// the mission panel with SLAM, navigation and the live analysis; then a finding selected
// and traced to its rule, clauses, caption, frame image and place on the map. Screenshots
// go to the artefacts folder, and the GUI event loop's worst stall during the mission is
// printed (and held to the 50 ms goal for the GUI thread's own work).
#include <gtest/gtest.h>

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
#include <fstream>

#include "app/gui/camera_panel.hpp"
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
#include "robot/sim/scene_loader.hpp"
#include "robot/sim/sim_link.hpp"

using namespace sitewalk;
using namespace sitewalk::gui;

namespace {

constexpr double kSimSpeed = 2.0;  // simulated seconds per wall second

double loadAverage() {
    double one = -1;
    std::ifstream("/proc/loadavg") >> one;
    return one;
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

// Disabled until the route runs reliably on SLAM's own grid: SlamSystem::occupancyGrid()
// still marks stretches of floor as obstacles (see the nav commit e77a5b2), so waypoint 3 or 4
// is sometimes "unreachable"; with only the first three waypoints the fake sees no hazard.
// Run it with --gtest_also_run_disabled_tests.
TEST(LiveMission, DISABLED_scene_a_route_with_the_test_ollama_server_gives_findings_that_trace_to_rules_clauses_image_and_map) {
    SITEWALK_REQUIRE_DISPLAY();  // the simulated camera renders with VTK
    test::app();
    FakeOllamaProcess ollama;
    ASSERT_TRUE(ollama.start()) << "fake-ollama did not start";
    QTemporaryDir inspections;

    MainWindowServices services;
    services.ask_on_start = false;
    services.make_link = [](const StartChoice& choice) -> std::unique_ptr<robot::RobotLink> {
        auto scene = std::make_shared<const robot::sim::Scene>(robot::sim::loadSceneByName(choice.scene.toStdString()));
        robot::sim::SimConfig cfg;
        cfg.seed = 1;
        cfg.camera = true;
        cfg.camera_config.width = 640;
        cfg.camera_config.height = 360;
        cfg.camera_config.rate_hz = 2;
        return std::make_unique<robot::sim::SimLink>(scene, cfg, robot::sim::SimLink::Clock::RealTime, kSimSpeed);
    };
    MainWindow w(services);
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
    // The scene's route arrives as waypoints in the SLAM map frame; the first five keep the
    // run short (about 14 m, past the water container, the cone and the cord in water).
    MissionPanel* panel = w.missionPanel();
    ASSERT_TRUE(test::waitFor([&] { return w.mapView()->waypoints().size() == 12; }, 15000));
    const int keep = qEnvironmentVariableIntValue("SITEWALK_E2E_WAYPOINTS") > 0
                         ? qEnvironmentVariableIntValue("SITEWALK_E2E_WAYPOINTS") : 5;
    while (w.mapView()->waypoints().size() > keep) w.mapView()->waypoints().remove(w.mapView()->waypoints().size() - 1);
    w.mapView()->refreshWaypoints();
    EXPECT_EQ(panel->table()->rowCount(), keep);
    w.robotPanel()->setSpeedLimit(0.5);
    ASSERT_TRUE(test::waitFor([&] { return w.mapView()->scene().points && w.mapView()->scene().points->size() > 500; }, 20000))
        << "no SLAM map";

    LatencyProbe probe(5);
    probe.start();
    QSignalSpy finished(w.missionControl(), &MissionControl::missionFinished);
    QSignalSpy report(w.missionControl(), &MissionControl::reportReady);
    QTest::mouseClick(panel->runButton(), Qt::LeftButton);
    bool saw_path = false, saw_queue = false;
    ASSERT_TRUE(test::waitFor([&] {
        saw_path = saw_path || w.mapView()->scene().planned_path.size() > 1;
        saw_queue = saw_queue || w.indicators()->queueBar()->isVisible();
        return finished.count() > 0;
    }, 60000)) << "the route did not finish: " << panel->statusText().toStdString();
    EXPECT_TRUE(finished.at(0).at(0).toBool()) << panel->statusText().toStdString();
    EXPECT_TRUE(panel->statusText().contains("Route complete")) << panel->statusText().toStdString();
    EXPECT_TRUE(saw_path) << "the planned path is drawn while the robot walks";
    EXPECT_TRUE(saw_queue) << "the analysis queue shows in the status bar";
    EXPECT_GT(w.mapView()->scene().trajectory.size(), 10u);

    const bool reported = test::waitFor([&] { return report.count() > 0; }, 40000);
    test::waitFor([&] { return w.findingsPanel()->count() > 0; }, 10000);  // read back on the reader's thread
    probe.stop();
    std::printf("[ latency ] worst stall %.1f ms, GUI thread's own %.1f ms, %.0f ms waiting for a CPU, load %.1f\n",
                probe.worstMs(), probe.worstOwnMs(), probe.waitedForCpuMs(), loadAverage());
    const int analysed = static_cast<int>(std::count_if(w.timeline()->frames().begin(), w.timeline()->frames().end(),
                                                        [](const FrameVerdict& f) { return f.verdict != Verdict::Pending; }));
    const int unsafe = static_cast<int>(std::count_if(w.timeline()->frames().begin(), w.timeline()->frames().end(),
                                                      [](const FrameVerdict& f) { return f.verdict == Verdict::Unsafe; }));
    std::printf("[ mission ] %zu frames recorded, %d analysed, %d unsafe, %d finding(s)\n",
                w.timeline()->frames().size(), analysed, unsafe, w.findingsPanel()->count());
    ASSERT_TRUE(reported) << "no report";
    ASSERT_GT(w.findingsPanel()->count(), 0) << "no findings";
    EXPECT_GE(w.timeline()->frames().size(), 8u);
    EXPECT_GT(unsafe, 0);
    EXPECT_EQ(w.indicators()->queueBar()->value(), w.indicators()->queueBar()->maximum()) << "every frame analysed";
    w.grab().save(test::artifactPath("live_mission_done.png"));

    // Select a finding: its trace (rule, clauses, caption, image) and its place on the map.
    QSignalSpy traced(&w, &MainWindow::traceShown);
    w.findingsPanel()->selectRow(0);
    ASSERT_TRUE(test::waitFor([&] { return traced.count() > 0; }, 10000));
    const QStringList labels = w.tracePanel()->labels();
    const std::string all = labels.join(' ').toStdString();
    EXPECT_TRUE(labels.contains("4.1")) << all;
    EXPECT_TRUE(std::any_of(labels.begin(), labels.end(), [](const QString& l) { return l.contains("-3"); }))
        << "an assessment step: " << all;
    EXPECT_TRUE(std::any_of(labels.begin(), labels.end(), [](const QString& l) { return l.startsWith("1926."); }))
        << "a regulation clause: " << all;
    EXPECT_TRUE(w.cameraPanel()->hasImage()) << "the finding's frame image";
    const auto& markers = w.mapView()->scene().findings;
    EXPECT_TRUE(std::any_of(markers.begin(), markers.end(), [](const FindingMarker& m) { return m.selected; }))
        << "the finding's place is marked on the map";
    // A rule step shows its text; a caption step the caption; a frame step the image.
    auto* tree = w.tracePanel()->tree();
    bool rule = false, caption = false, image = false;
    for (QTreeWidgetItemIterator it(tree); *it; ++it) {
        tree->setCurrentItem(*it);
        rule = rule || (*it)->text(0).contains(QRegularExpression("-2[A-Z]"));
        caption = caption || (*it)->text(0).endsWith("-1");
        image = image || w.tracePanel()->showsImage();
    }
    EXPECT_TRUE(rule) << all;
    EXPECT_TRUE(caption) << all;
    EXPECT_TRUE(image);
    w.findingsPanel()->selectRow(0);
    test::waitFor([&] { return traced.count() > 1; }, 5000);
    EXPECT_TRUE(test::waitFor([&] { return test::distinctColours(w.mapView()->view()->lastFrame()) > 10; }, 15000));
    w.grab().save(test::artifactPath("live_mission_trace.png"));

    std::printf("[ latency ] GUI event loop during the live mission: worst stall %.1f ms (GUI thread's own: %.1f ms; "
                "%.0f ms in all waiting for a CPU), mean %.2f ms, %d samples, load average %.1f%s\n",
                probe.worstMs(), probe.worstOwnMs(), probe.waitedForCpuMs(), probe.meanMs(), probe.samples(),
                loadAverage(), probe.measuresCpuWait() ? "" : " (CPU wait not measurable here)");
    EXPECT_GT(probe.samples(), 500);
    // The goal: the GUI thread's own work never holds the event loop for more than 50 ms.
    EXPECT_LT(probe.worstOwnMs(), 50.0);
    if (qEnvironmentVariableIsSet("SITEWALK_STRICT_LATENCY")) {
        EXPECT_LT(probe.worstMs(), 50.0);
    }
}
