// Screenshot and behaviour tests of the whole window on a stored inspection and on a
// (fake) live robot.
#include <gtest/gtest.h>

#include <QAction>
#include <QDockWidget>
#include <QLabel>
#include <QMenuBar>
#include <QProgressBar>
#include <QSettings>
#include <QSignalSpy>
#include <QTest>
#include <QToolBar>
#include <QTreeWidget>
#include <sqlite3.h>
#include <algorithm>
#include <cmath>
#include <mutex>

#include "app/gui/camera_panel.hpp"
#include "app/gui/findings_panel.hpp"
#include "app/gui/latency_probe.hpp"
#include "app/gui/link_factory.hpp"
#include "app/gui/language.hpp"
#include "app/gui/main_window.hpp"
#include "app/gui/map_view.hpp"
#include "app/gui/mission_control.hpp"
#include "app/gui/robot_panel.hpp"
#include "app/gui/settings_dialog.hpp"
#include "app/gui/status_indicators.hpp"
#include "app/gui/start_dialog.hpp"
#include "app/gui/trace_panel.hpp"
#include "app/gui/verdict_timeline.hpp"
#include "app/gui/vtk_view.hpp"
#include "fake_robot_link.hpp"
#include "gui_test_support.hpp"
#include "test_inspection.hpp"

using namespace sitewalk;
using namespace sitewalk::gui;

namespace {
MainWindowServices quietServices() {
    MainWindowServices s;
    s.ask_on_start = false;
    return s;
}

bool openAndWait(MainWindow& w, const std::filesystem::path& dir) {
    QSignalSpy opened(&w, &MainWindow::inspectionOpened);
    w.openInspection(QString::fromStdString(dir.string()));
    return test::waitFor([&] { return opened.count() > 0; }) && opened.at(0).at(0).toString().isEmpty();
}
}  // namespace

TEST(MainWindow, has_every_panel_and_an_emergency_stop_that_cannot_be_hidden) {
    test::app();
    MainWindow w(quietServices());
    for (const char* name : {"mapDock", "cameraDock", "timelineDock", "reportDock", "traceDock", "missionDock", "robotDock"})
        EXPECT_NE(w.findChild<QDockWidget*>(name), nullptr) << name;
    ASSERT_NE(w.emergencyStopAction(), nullptr);
    auto* bar = w.findChild<QToolBar*>("safetyBar");
    ASSERT_NE(bar, nullptr);
    EXPECT_FALSE(bar->toggleViewAction()->isEnabled());
}

// The endpoint in the settings is the one the status bar judges: plain HTTP to another
// machine is marked "unencrypted" there, with the whole warning in the tooltip.
// Until the inspector picks a language in Settings, the console speaks the system's (the
// same rule as the CLI: SITEWALK_LANG, then LANGUAGE and the locale), English when we have
// no translation for it; a language picked in Settings wins.
TEST(MainWindow, opens_in_the_systems_language_until_one_is_chosen) {
    test::app();
    const QByteArray before = qgetenv("SITEWALK_LANG");
    MainWindow w(quietServices());
    auto* file_menu = w.menuBar()->actions().front();
    AppSettings s = w.settings();
    s.language.clear();
    qputenv("SITEWALK_LANG", "es");
    w.applySettings(s);
    EXPECT_EQ(w.languages()->language(), "es");
    EXPECT_TRUE(test::waitFor([&] { return file_menu->text() == "&Archivo"; }, 3000)) << file_menu->text().toStdString();
    {
        SettingsDialog dialog(w.settings(), {});
        EXPECT_EQ(dialog.settings().language, "") << "the system's language stays the choice";
    }
    qputenv("SITEWALK_LANG", "fr");  // no French: English, without a complaint
    w.applySettings(s);
    EXPECT_EQ(w.languages()->language(), "en");
    s.language = "es";  // chosen in Settings: kept whatever the system says
    w.applySettings(s);
    EXPECT_EQ(w.languages()->language(), "es");
    s.language = "en";
    w.applySettings(s);
    EXPECT_EQ(w.languages()->language(), "en");
    qputenv("SITEWALK_LANG", before);
}

TEST(MainWindow, the_status_bar_marks_a_plain_http_endpoint_on_another_machine) {
    test::app();
    MainWindow w(quietServices());
    auto* ollama = w.findChild<QLabel*>("statusOllama");
    ASSERT_NE(ollama, nullptr);
    EXPECT_FALSE(ollama->text().contains("unencrypted")) << ollama->text().toStdString();
    AppSettings s = w.settings();
    s.ollama_endpoint = "http://192.0.2.7:11434";  // TEST-NET-1: never answers
    w.applySettings(s);
    EXPECT_TRUE(ollama->text().contains("unencrypted")) << ollama->text().toStdString();
    EXPECT_TRUE(ollama->toolTip().contains("http://192.0.2.7:11434 is another machine")) << ollama->toolTip().toStdString();
    s.ollama_endpoint = "http://127.0.0.1:11434";
    w.applySettings(s);
    EXPECT_FALSE(ollama->text().contains("unencrypted")) << ollama->text().toStdString();
}

TEST(MainWindow, opens_a_past_inspection_and_traces_a_report_line) {
    test::app();
    auto insp = test::makeInspection(24);
    MainWindow w(quietServices());
    w.resize(1400, 900);
    w.show();
    ASSERT_TRUE(openAndWait(w, insp.dir));
    EXPECT_EQ(w.timeline()->frames().size(), 24u);
    EXPECT_EQ(w.findingsPanel()->count(), 2);

    // Timeline has coloured cells: safe, unsafe, failed and pending all appear.
    const QImage timeline = w.timeline()->grab().toImage();
    EXPECT_GE(test::distinctColours(timeline, 2), 4);

    QSignalSpy traced(&w, &MainWindow::traceShown);
    w.findingsPanel()->selectRow(0);
    ASSERT_TRUE(test::waitFor([&] { return traced.count() > 0; }));
    const QStringList labels = w.tracePanel()->labels();
    EXPECT_TRUE(labels.contains("4.1")) << labels.join(' ').toStdString();
    EXPECT_TRUE(labels.contains("B0")) << labels.join(' ').toStdString();
    EXPECT_TRUE(labels.contains("B0-3AB")) << labels.join(' ').toStdString();
    EXPECT_TRUE(labels.contains("B5-2A")) << labels.join(' ').toStdString();
    EXPECT_TRUE(labels.contains("B10-1")) << labels.join(' ').toStdString();
    EXPECT_TRUE(labels.contains("1926.100(a)")) << labels.join(' ').toStdString();
    EXPECT_TRUE(w.tracePanel()->detailText().contains("Ladder use without head protection"));
    EXPECT_TRUE(w.cameraPanel()->hasImage());

    // A clause step shows the clause's full text.
    auto* tree = w.tracePanel()->tree();
    const auto hits = tree->findItems("1926.100(a)", Qt::MatchRecursive | Qt::MatchExactly, 0);
    ASSERT_FALSE(hits.isEmpty());
    tree->setCurrentItem(hits.front());
    EXPECT_TRUE(w.tracePanel()->detailText().contains("protective helmets"));

    SITEWALK_REQUIRE_DISPLAY();
    // Frames render on their own thread; wait for one drawn after the scene arrived.
    auto* view = w.mapView()->view();
    EXPECT_TRUE(test::waitFor([&] { return test::distinctColours(view->lastFrame()) > 10; }, 15000))
        << "3D view is blank";
    w.grab().save(test::artifactPath("main_window_trace.png"));
}

TEST(MainWindow, selecting_a_frame_on_the_timeline_shows_its_image_and_trace) {
    test::app();
    auto insp = test::makeInspection(12, false);
    MainWindow w(quietServices());
    w.show();
    ASSERT_TRUE(openAndWait(w, insp.dir));
    QSignalSpy traced(&w, &MainWindow::traceShown);
    w.timeline()->selectFrame(insp.frame_ids[5], true);
    ASSERT_TRUE(test::waitFor([&] { return traced.count() > 0; }));
    EXPECT_TRUE(w.cameraPanel()->hasImage());
    EXPECT_EQ(w.cameraPanel()->verdict().verdict, Verdict::Unsafe);
    EXPECT_TRUE(w.tracePanel()->labels().contains("B5-3AB"));
    EXPECT_TRUE(w.tracePanel()->showsImage());
}

// The trace shows the frame's place on the map: the frame selected on the timeline, the
// first frame of a selected finding, then whichever frame step the inspector moves to.
TEST(MainWindow, a_selected_frame_is_marked_on_the_map_where_it_was_taken) {
    test::app();
    auto insp = test::makeInspection(24);
    MainWindow w(quietServices());
    w.show();
    ASSERT_TRUE(openAndWait(w, insp.dir));
    EXPECT_FALSE(w.mapView()->scene().selected_frame.has_value());
    const auto placeOf = [&](core::Id id) {
        const auto it = std::find(insp.frame_ids.begin(), insp.frame_ids.end(), id);
        const int i = static_cast<int>(it - insp.frame_ids.begin());
        return core::Pose2{0.3 * i, std::sin(i * 0.3) * 2.0, 0.1 * i};  // as test::makeInspection places them
    };
    const auto expectAt = [&](core::Id id) {
        const auto& marked = w.mapView()->scene().selected_frame;
        ASSERT_TRUE(marked.has_value());
        const core::Pose2 want = placeOf(id);
        EXPECT_NEAR(marked->x, want.x, 1e-6);
        EXPECT_NEAR(marked->y, want.y, 1e-6);
        EXPECT_NEAR(marked->yaw, want.yaw, 1e-6);
    };
    QSignalSpy traced(&w, &MainWindow::traceShown);
    w.timeline()->selectFrame(insp.frame_ids[5], true);
    ASSERT_TRUE(test::waitFor([&] { return traced.count() > 0; }));
    expectAt(insp.frame_ids[5]);

    w.findingsPanel()->selectRow(0);
    ASSERT_TRUE(test::waitFor([&] { return traced.count() > 1; }));
    auto* tree = w.tracePanel()->tree();
    ASSERT_GT(tree->topLevelItemCount(), 0);
    QTreeWidgetItem* finding = tree->topLevelItem(0);
    ASSERT_GE(finding->childCount(), 2);
    const auto frameOf = [](QTreeWidgetItem* item) { return static_cast<core::Id>(item->data(0, Qt::UserRole + 3).toLongLong()); };
    expectAt(frameOf(finding->child(0)));
    QTreeWidgetItem* last = finding->child(finding->childCount() - 1);
    ASSERT_NE(frameOf(last), frameOf(finding->child(0)));
    ASSERT_GT(last->childCount(), 0);
    tree->setCurrentItem(last->child(0));  // a step of the finding's last frame
    expectAt(frameOf(last));
}

TEST(MainWindow, explains_a_folder_that_is_not_an_inspection) {
    test::app();
    QTemporaryDir empty;
    MainWindow w(quietServices());
    QSignalSpy opened(&w, &MainWindow::inspectionOpened);
    w.openInspection(empty.path());
    ASSERT_TRUE(test::waitFor([&] { return opened.count() > 0; }));
    EXPECT_TRUE(opened.at(0).at(0).toString().contains("not a SiteWalk inspection"));
}

TEST(MainWindow, saves_its_layout_on_close) {
    test::app();
    {
        MainWindow w(quietServices());
        w.show();
        w.close();
    }
    QSettings s;
    EXPECT_FALSE(s.value("window/state").toByteArray().isEmpty());
}

// The layout saved on close comes back at the next start (a panel the inspector closed stays
// closed), and View > Reset layout brings the default back.
TEST(MainWindow, restores_the_saved_layout_at_the_next_start_and_resets_it) {
    test::app();
    {
        MainWindow w(quietServices());
        w.show();
        QDockWidget* trace = w.findChild<QDockWidget*>("traceDock");
        ASSERT_NE(trace, nullptr);
        ASSERT_FALSE(trace->isHidden());
        trace->close();
        ASSERT_TRUE(trace->isHidden());
        w.close();
    }
    MainWindow w(quietServices());
    w.show();
    QDockWidget* trace = w.findChild<QDockWidget*>("traceDock");
    ASSERT_NE(trace, nullptr);
    EXPECT_TRUE(trace->isHidden()) << "the closed panel came back: the saved layout was not restored";
    EXPECT_FALSE(w.findChild<QDockWidget*>("cameraDock")->isHidden());
    QAction* reset = nullptr;
    for (QAction* a : w.findChildren<QAction*>())
        if (a->text() == "&Reset layout") reset = a;
    ASSERT_NE(reset, nullptr);
    reset->trigger();
    EXPECT_FALSE(trace->isHidden()) << "Reset layout did not bring the trace panel back";
    w.close();
}

TEST(MainWindow, live_robot_fills_status_map_and_camera_and_space_stops_it) {
    test::app();
    test::FakeRobotLink* link = nullptr;
    MainWindowServices services = quietServices();
    services.make_link = [&link](const StartChoice&) {
        auto l = std::make_unique<test::FakeRobotLink>();
        link = l.get();
        return l;
    };
    MainWindow w(services);
    w.resize(1400, 900);
    w.show();
    w.activateWindow();
    QSignalSpy connected(&w, &MainWindow::robotConnected);
    StartChoice sim;
    w.start(sim);
    ASSERT_TRUE(test::waitFor([&] { return connected.count() > 0; }));
    ASSERT_TRUE(test::waitFor([&] { return w.cameraPanel()->hasImage() && w.mapView()->scene().points && !w.mapView()->scene().points->empty(); }));
    EXPECT_TRUE(w.mapView()->scene().robot.has_value());
    EXPECT_GT(w.mapView()->scene().trajectory.size(), 1u);
    EXPECT_TRUE(w.indicators()->linkText().contains("Fake Go2"));

    // Space from anywhere in the window is the emergency stop.
    w.timeline()->setFocus();
    QTest::keyClick(w.timeline(), Qt::Key_Space);
    ASSERT_TRUE(test::waitFor([&] { return link && link->damp_calls.load() > 0; }, 3000));

    // Teleop moves only with the dead-man key held.
    emit w.robotPanel()->teleopToggled(true);
    QTest::keyPress(w.timeline(), Qt::Key_W);
    test::waitFor([] { return false; }, 250);
    EXPECT_EQ(link->last_vx.load(), 0.0);
    QTest::keyPress(w.timeline(), Qt::Key_Shift, Qt::ShiftModifier);
    QTest::keyPress(w.timeline(), Qt::Key_W, Qt::ShiftModifier);
    ASSERT_TRUE(test::waitFor([&] { return link->last_vx.load() > 0; }, 3000));
    QTest::keyRelease(w.timeline(), Qt::Key_Shift);
    QTest::keyRelease(w.timeline(), Qt::Key_W);
    SITEWALK_REQUIRE_DISPLAY();
    EXPECT_TRUE(test::waitFor([&] { return test::distinctColours(w.mapView()->view()->lastFrame()) > 10; }, 15000))
        << "3D view is blank";
    w.grab().save(test::artifactPath("main_window_live.png"));
}

// Robot ▸ Connect (Ctrl+K) after a disconnect reconnects what was connected: a Go2 on its
// network interface, not the simulator (which would also record the inspection as simulated).
TEST(MainWindow, connect_after_a_go2_session_reconnects_the_go2_not_the_simulator) {
    test::app();
    std::mutex made_mutex;
    std::vector<StartChoice> made;  // make_link runs on the robot thread
    MainWindowServices services = quietServices();
    services.make_link = [&](const StartChoice& c) {
        const std::lock_guard<std::mutex> lock(made_mutex);
        made.push_back(c);
        return std::make_unique<test::FakeRobotLink>();
    };
    MainWindow w(services);
    w.show();
    QSignalSpy connected(&w, &MainWindow::robotConnected);
    StartChoice go2;
    go2.kind = StartChoice::Kind::Go2;
    go2.go2_interface = "enp3s0";
    go2.go2_domain = 3;
    go2.go2_lidar_topic = "rt/utlidar/cloud";
    w.start(go2);
    ASSERT_TRUE(test::waitFor([&] { return connected.count() > 0; }));
    auto* disconnect = w.findChild<QAction*>("disconnectAction");
    auto* reconnect = w.findChild<QAction*>("connectAction");
    ASSERT_TRUE(disconnect && reconnect);
    disconnect->trigger();
    EXPECT_TRUE(w.indicators()->linkText().isEmpty());
    reconnect->trigger();
    ASSERT_TRUE(test::waitFor([&] { return connected.count() > 1; }));
    const std::lock_guard<std::mutex> lock(made_mutex);
    ASSERT_EQ(made.size(), 2u);
    EXPECT_EQ(made[1].kind, StartChoice::Kind::Go2);
    EXPECT_EQ(made[1].go2_interface, "enp3s0");
    EXPECT_EQ(made[1].go2_domain, 3);
}

// The robot's trail starts where SLAM puts the robot, not in the odometry's frame: the
// fake robot's odometry starts at (2, 0), SLAM's map at the robot's first sweep (0, 0).
// Drawn before SLAM's first correction, the trail began with a stray 2 m jump.
TEST(MainWindow, the_live_trajectory_starts_where_slam_puts_the_robot) {
    test::app();
    MainWindowServices services = quietServices();
    services.make_link = [](const StartChoice&) { return std::make_unique<test::FakeRobotLink>(); };
    MainWindow w(services);
    w.show();
    QSignalSpy connected(&w, &MainWindow::robotConnected);
    w.start(StartChoice{});
    ASSERT_TRUE(test::waitFor([&] { return connected.count() > 0; }));
    ASSERT_TRUE(test::waitFor([&] { return w.mapView()->scene().trajectory.size() > 3; }, 15000));
    const Eigen::Vector3d first = w.mapView()->scene().trajectory.front();
    EXPECT_LT(first.head<2>().norm(), 0.5) << "trail starts at (" << first.x() << ", " << first.y() << ")";
    for (std::size_t i = 1; i < w.mapView()->scene().trajectory.size(); ++i) {
        const auto& t = w.mapView()->scene().trajectory;
        EXPECT_LT((t[i] - t[i - 1]).norm(), 0.5) << "jump at point " << i;
    }
}

TEST(MainWindow, a_live_verdict_reaches_the_camera_panel) {
    test::app();
    MainWindow w(quietServices());
    FrameVerdict v;
    v.index = 4;
    v.verdict = Verdict::Safe;
    v.severity = 1;
    emit w.missionControl()->frameAnalysed(v);
    EXPECT_EQ(w.cameraPanel()->liveVerdict().index, 4);
    EXPECT_EQ(w.cameraPanel()->liveVerdict().verdict, Verdict::Safe);
}

TEST(MainWindow, gui_thread_does_not_stall_during_a_simulated_mission) {
    test::app();
    MainWindowServices services = quietServices();
    services.make_link = [](const StartChoice&) { return std::make_unique<test::FakeRobotLink>(); };
    MainWindow w(services);
    w.resize(1280, 800);
    w.show();
    QSignalSpy connected(&w, &MainWindow::robotConnected);
    w.start(StartChoice{});
    ASSERT_TRUE(test::waitFor([&] { return connected.count() > 0; }));
    w.mapView()->setFollowRobot(true);
    LatencyProbe probe(5);
    probe.start();
    test::waitFor([] { return false; }, 4000);
    probe.stop();
    std::printf("[ latency ] GUI event loop during a simulated mission: worst stall %.1f ms (GUI thread's own %.1f ms, "
                "%.0f ms waiting for a CPU), mean %.2f ms, %d samples, %d frames rendered\n",
                probe.worstMs(), probe.worstOwnMs(), probe.waitedForCpuMs(), probe.meanMs(), probe.samples(),
                w.mapView()->view()->framesRendered());
    EXPECT_GT(probe.samples(), 100);
    // 50 ms is the product's bound for the GUI thread's own work; time the thread waited for
    // a CPU held by other processes (a shared machine) is not ours. Strict: the whole stall.
    EXPECT_LT(probe.worstOwnMs(), 50.0);
    EXPECT_LT(probe.worstMs(), qEnvironmentVariableIsSet("SITEWALK_STRICT_LATENCY") ? 50.0 : 400.0);
}

TEST(MainWindow, switches_to_spanish_and_back_without_losing_the_open_work) {
    test::app();
    auto insp = test::makeInspection(20);
    MainWindow w(quietServices());
    w.show();
    ASSERT_TRUE(openAndWait(w, insp.dir));
    QSignalSpy traced(&w, &MainWindow::traceShown);
    w.findingsPanel()->selectRow(1);
    ASSERT_TRUE(test::waitFor([&] { return traced.count() > 0; }));
    const QStringList labels = w.tracePanel()->labels();
    auto* file_menu = w.menuBar()->actions().front();
    EXPECT_EQ(file_menu->text(), "&File");

    AppSettings es = w.settings();
    es.language = "es";
    w.applySettings(es);
    ASSERT_TRUE(test::waitFor([&] { return file_menu->text() == "&Archivo"; }, 3000)) << file_menu->text().toStdString();
    EXPECT_EQ(w.tracePanel()->tree()->headerItem()->text(0), "Paso");
    EXPECT_EQ(w.timeline()->frames().size(), 20u);
    // The trace on screen is kept, rebuilt in Spanish: same citable steps, translated words.
    const QStringList es_labels = w.tracePanel()->labels();
    EXPECT_EQ(es_labels.size(), labels.size());
    EXPECT_TRUE(es_labels.contains("4.2") && es_labels.contains("B15-3AB")) << es_labels.join(' ').toStdString();
    EXPECT_TRUE(es_labels.contains(QString::fromUtf8("Cláusulas"))) << es_labels.join(' ').toStdString();
    w.grab().save(test::artifactPath("main_window_es.png"));

    AppSettings en = w.settings();
    en.language = "en";
    w.applySettings(en);
    EXPECT_TRUE(test::waitFor([&] { return file_menu->text() == "&File"; }, 3000));
}

TEST(MainWindow, simulated_scene_a_fills_the_map_and_camera) {
    test::app();
    MainWindowServices services = quietServices();
    services.make_link = &makeRobotLink;
    MainWindow w(services);
    w.resize(1400, 900);
    w.show();
    QSignalSpy connected(&w, &MainWindow::robotConnected);
    StartChoice a;
    a.kind = StartChoice::Kind::Simulator;
    a.scene = "A";
    w.start(a);
    ASSERT_TRUE(test::waitFor([&] { return connected.count() > 0; }, 30000)) << "the simulator did not connect";
    ASSERT_TRUE(test::waitFor([&] {
        const auto& pts = w.mapView()->scene().points;
        return pts && pts->size() > 500;
    }, 30000)) << "no LiDAR map from the simulator";
    EXPECT_TRUE(w.mapView()->scene().robot.has_value());
    if (test::haveDisplay()) {
        EXPECT_TRUE(test::waitFor([&] { return w.cameraPanel()->hasImage(); }, 30000)) << "no simulated camera frame";
        w.mapView()->resetView();
        EXPECT_TRUE(test::waitFor([&] { return test::distinctColours(w.mapView()->view()->lastFrame()) > 10; }, 15000));
    }
    w.grab().save(test::artifactPath("main_window_scene_a.png"));
}

// A frame the frame selection skipped is stored as such: File ▸ Open shows it "skipped" (the
// pale cell, not grey "pending"), its trace says why, in English and in Spanish.
TEST(MainWindow, a_reopened_inspection_shows_the_frames_the_selection_skipped_as_skipped) {
    test::app();
    auto insp = test::makeInspection(24);  // frames 22 and 23 have no verdict
    {
        auto store = core::InspectionStore::open(insp.dir);
        store->markSkipped(insp.frame_ids[23], "near-duplicate of frame 22 (image distance 0.01, moved 0.02 m)");
    }
    MainWindow w(quietServices());
    w.resize(1400, 900);
    w.show();
    ASSERT_TRUE(openAndWait(w, insp.dir));
    const auto& frames = w.timeline()->frames();
    ASSERT_EQ(frames.size(), 24u);
    EXPECT_EQ(frames[23].verdict, Verdict::Skipped);
    EXPECT_EQ(frames[22].verdict, Verdict::Pending);
    EXPECT_EQ(frames[0].verdict, Verdict::Unsafe);
    EXPECT_EQ(frames[23].reason, "Not analysed: nearly the same image and place as the frame before it.");
    // The skipped cell is drawn in its own colour.
    const QImage strip = w.timeline()->grab().toImage().convertToFormat(QImage::Format_RGB32);
    const QRgb pale = VerdictTimeline::colourFor(frames[23]).rgb();
    bool drawn = false;
    for (int y = 0; y < strip.height() && !drawn; ++y)
        for (int x = 0; x < strip.width() && !drawn; ++x) drawn = strip.pixel(x, y) == pale;
    EXPECT_TRUE(drawn) << "no cell in the skipped colour";

    QSignalSpy traced(&w, &MainWindow::traceShown);
    w.timeline()->selectFrame(insp.frame_ids[23], true);
    ASSERT_TRUE(test::waitFor([&] { return traced.count() > 0; }));
    EXPECT_EQ(w.cameraPanel()->verdict().verdict, Verdict::Skipped);
    EXPECT_TRUE(w.tracePanel()->labels().contains("Skipped")) << w.tracePanel()->labels().join(' ').toStdString();
    auto* tree = w.tracePanel()->tree();
    auto hits = tree->findItems("Skipped", Qt::MatchRecursive | Qt::MatchExactly, 0);
    ASSERT_FALSE(hits.isEmpty());
    tree->setCurrentItem(hits.front());
    EXPECT_TRUE(w.tracePanel()->detailText().contains("near-duplicate of frame 22")) << w.tracePanel()->detailText().toStdString();

    AppSettings es = w.settings();
    es.language = "es";
    w.applySettings(es);
    auto* file_menu = w.menuBar()->actions().front();
    ASSERT_TRUE(test::waitFor([&] { return file_menu->text() == "&Archivo"; }, 3000));
    EXPECT_EQ(verdictName(Verdict::Skipped), "omitido");
    ASSERT_TRUE(test::waitFor([&] { return w.tracePanel()->labels().contains("Omitido"); }, 3000))
        << w.tracePanel()->labels().join(' ').toStdString();
    hits = tree->findItems("Omitido", Qt::MatchRecursive | Qt::MatchExactly, 0);
    ASSERT_FALSE(hits.isEmpty());
    tree->setCurrentItem(hits.front());
    EXPECT_TRUE(w.tracePanel()->detailText().contains(QString::fromUtf8("No analizado: casi la misma imagen")))
        << w.tracePanel()->detailText().toStdString();
    // Opened again in Spanish, the skipped cell's reason is Spanish too.
    ASSERT_TRUE(openAndWait(w, insp.dir));
    EXPECT_EQ(w.timeline()->frames()[23].verdict, Verdict::Skipped);
    EXPECT_TRUE(w.timeline()->frames()[23].reason.startsWith(QString::fromUtf8("No analizado")));

    AppSettings en = w.settings();
    en.language = "en";
    w.applySettings(en);
    EXPECT_TRUE(test::waitFor([&] { return file_menu->text() == "&File"; }, 3000));
}

// An inspection written before skips were stored (schema 3) still opens: the reader opens it
// read-only as it is (the Report dock, which edits, upgrades it with a backup); its frames
// without a verdict are pending as before.
TEST(MainWindow, opens_an_inspection_written_before_skips_were_stored) {
    test::app();
    auto insp = test::makeInspection(20);
    {
        sqlite3* db = nullptr;
        ASSERT_EQ(sqlite3_open((insp.dir / "inspection.sqlite").c_str(), &db), SQLITE_OK);
        ASSERT_EQ(sqlite3_exec(db, "DROP TABLE frame_skips; PRAGMA user_version = 3;", nullptr, nullptr, nullptr), SQLITE_OK);
        sqlite3_close(db);
    }
    MainWindow w(quietServices());
    w.show();
    ASSERT_TRUE(openAndWait(w, insp.dir));
    ASSERT_EQ(w.timeline()->frames().size(), 20u);
    EXPECT_EQ(w.timeline()->frames()[19].verdict, Verdict::Pending);
    EXPECT_EQ(w.findingsPanel()->count(), 2);
}

// The status bar and the Robot panel name a simulated robot by its scene as the Start dialog
// does, in the interface language, and follow a language switch (the scene file's own name,
// "Scenario A: unsecured ladder ...", is English).
TEST(MainWindow, names_the_simulated_robot_by_its_scene_in_the_interface_language) {
    test::app();
    MainWindowServices services = quietServices();
    services.make_link = &makeRobotLink;
    MainWindow w(services);
    w.resize(1400, 900);
    w.show();
    QSignalSpy connected(&w, &MainWindow::robotConnected);
    StartChoice a;
    a.kind = StartChoice::Kind::Simulator;
    a.scene = "A";
    w.start(a);
    ASSERT_TRUE(test::waitFor([&] { return connected.count() > 0; }, 30000)) << "the simulator did not connect";
    const auto robotPanelSays = [&](const QString& text) {
        for (auto* label : w.findChild<RobotPanel*>()->findChildren<QLabel*>())
            if (label->text().contains(text)) return true;
        return false;
    };
    const QString en = "Simulated Go2 (Scene A: ladder beside a forklift, bricks, no PPE, cords in water)";
    ASSERT_TRUE(test::waitFor([&] { return w.indicators()->linkText().startsWith(en); }, 5000))
        << w.indicators()->linkText().toStdString();
    EXPECT_FALSE(w.indicators()->linkText().contains("Scenario")) << w.indicators()->linkText().toStdString();
    EXPECT_TRUE(robotPanelSays(en));

    AppSettings es = w.settings();
    es.language = "es";
    w.applySettings(es);
    const QString es_name = QString::fromUtf8(
        "Go2 simulado (Escena A: escalera junto a una carretilla elevadora, ladrillos, sin EPI, cables en el agua)");
    ASSERT_TRUE(test::waitFor([&] { return w.indicators()->linkText().startsWith(es_name); }, 5000))
        << w.indicators()->linkText().toStdString();
    EXPECT_TRUE(robotPanelSays(es_name));
    EXPECT_EQ(StartDialog::sceneTitle("A"),
              QString::fromUtf8("Escena A: escalera junto a una carretilla elevadora, ladrillos, sin EPI, cables en el agua"));

    AppSettings back = w.settings();
    back.language = "en";
    w.applySettings(back);
    EXPECT_TRUE(test::waitFor([&] { return w.indicators()->linkText().startsWith(en); }, 5000))
        << w.indicators()->linkText().toStdString();
}

// While hybrid retrieval embeds the regulations (first analysis), the analysis bar says so in
// words instead of a count stuck at 0, with the whole story in its tooltip and the status
// bar; when it is done the count is back. In Spanish too.
TEST(MainWindow, the_analysis_bar_says_when_the_regulations_are_being_embedded) {
    test::app();
    MainWindow w(quietServices());
    w.resize(1400, 900);
    w.show();
    QSignalSpy said(&w, &MainWindow::statusMessage);
    AiWorker* ai = w.missionControl()->aiWorker();
    QProgressBar* bar = w.indicators()->queueBar();
    emit ai->queueChanged(0, 3);
    emit ai->retrievalPreparing("nomic-embed-text");
    ASSERT_TRUE(test::waitFor([&] { return bar->text() == "Embedding regulations…"; }, 3000)) << bar->text().toStdString();
    EXPECT_TRUE(bar->isVisible());
    EXPECT_TRUE(bar->toolTip().contains("embedded with nomic-embed-text, once")) << bar->toolTip().toStdString();
    ASSERT_FALSE(said.isEmpty());
    EXPECT_TRUE(said.last().at(0).toString().contains("Preparing hybrid retrieval"));
    // Then it counts the clauses, filling the bar, and keeps the sentence in the tooltip.
    emit ai->retrievalProgress(64, 412);
    ASSERT_TRUE(test::waitFor([&] { return bar->text() == "Embedding regulations 64/412"; }, 3000)) << bar->text().toStdString();
    EXPECT_EQ(bar->value(), 64);
    EXPECT_EQ(bar->maximum(), 412);
    EXPECT_TRUE(bar->toolTip().contains("embedded with nomic-embed-text, once")) << bar->toolTip().toStdString();
    emit ai->retrievalPrepared(true, 42.0);
    ASSERT_TRUE(test::waitFor([&] { return bar->text() == "Analysis 0/3"; }, 3000)) << bar->text().toStdString();
    EXPECT_TRUE(bar->toolTip().isEmpty());
    EXPECT_TRUE(said.last().at(0).toString().contains("ready")) << said.last().at(0).toString().toStdString();
    EXPECT_TRUE(said.last().at(0).toString().contains("42.0 s"));

    AppSettings es = w.settings();
    es.language = "es";
    w.applySettings(es);
    ASSERT_TRUE(test::waitFor([&] { return bar->text() == QString::fromUtf8("Análisis 0/3"); }, 3000)) << bar->text().toStdString();
    emit ai->retrievalPreparing("nomic-embed-text");
    ASSERT_TRUE(test::waitFor([&] { return bar->text() == QString::fromUtf8("Preparando normas…"); }, 3000))
        << bar->text().toStdString();
    EXPECT_TRUE(said.last().at(0).toString().contains(QString::fromUtf8("Preparando la búsqueda híbrida")));
    emit ai->retrievalProgress(400, 412);
    ASSERT_TRUE(test::waitFor([&] { return bar->text() == QString::fromUtf8("Preparando normas 400/412"); }, 3000))
        << bar->text().toStdString();
    emit ai->retrievalPrepared(false, 1.0);  // fell back: problem() says why, no "ready"
    ASSERT_TRUE(test::waitFor([&] { return bar->text() == QString::fromUtf8("Análisis 0/3"); }, 3000));
    EXPECT_FALSE(said.last().at(0).toString().contains(QString::fromUtf8("lista")));
    AppSettings en = w.settings();
    en.language = "en";
    w.applySettings(en);
    EXPECT_TRUE(test::waitFor([&] { return bar->text() == "Analysis 0/3"; }, 3000));
}
