// Smaller panels and dialogs: the map's goal and waypoint gestures, settings, start choice.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QMainWindow>
#include <QProgressBar>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStatusBar>
#include <QTemporaryDir>

#include "app/gui/camera_panel.hpp"
#include "app/gui/language.hpp"
#include "app/gui/map_view.hpp"
#include "app/gui/mission_control.hpp"
#include "app/gui/robot_panel.hpp"
#include "app/gui/settings_dialog.hpp"
#include "app/gui/start_dialog.hpp"
#include "app/gui/status_indicators.hpp"
#include "app/gui/verdict_timeline.hpp"
#include "gui_test_support.hpp"

using namespace sitewalk;
using namespace sitewalk::gui;

TEST(MapView, click_sets_a_goal_and_drag_sets_its_heading) {
    test::app();
    MapView map;
    map.setMode(MapView::Mode::Goal);
    QSignalSpy goals(&map, &MapView::goalRequested);
    map.floorPress({2, 1});
    map.floorDrag({2, 2});  // drag north: heading +90°
    map.floorRelease({2, 2});
    ASSERT_EQ(goals.count(), 1);
    const auto goal = goals.at(0).at(0).value<core::Pose2>();
    EXPECT_DOUBLE_EQ(goal.x, 2);
    EXPECT_DOUBLE_EQ(goal.y, 1);
    EXPECT_NEAR(goal.yaw, M_PI / 2, 1e-9);
    ASSERT_TRUE(map.scene().goal.has_value());
}

TEST(MapView, waypoint_mode_adds_moves_and_deletes_waypoints) {
    test::app();
    MapView map;
    map.setMode(MapView::Mode::Waypoints);
    map.floorPress({0, 0});
    map.floorRelease({0, 0});
    map.floorPress({3, 0});
    map.floorRelease({3, 0});
    ASSERT_EQ(map.waypoints().size(), 2);
    EXPECT_NEAR(map.waypoints().poses()[1].yaw, 0, 1e-9);  // faces away from the previous one
    map.floorPress({3.1, 0.1});  // grabs the second one
    map.floorDrag({4, 1});
    map.floorRelease({4, 1});
    ASSERT_EQ(map.waypoints().size(), 2);
    EXPECT_DOUBLE_EQ(map.waypoints().poses()[1].x, 4);
    map.deleteSelectedWaypoint();
    EXPECT_EQ(map.waypoints().size(), 1);
    EXPECT_EQ(map.scene().waypoints.size(), 1u);
}

TEST(SettingsDialog, returns_what_the_user_edited) {
    test::app();
    AppSettings s;
    SettingsDialog dialog(s, {"gemma3:12b", "llama3.3", "qwen2.5vl:7b"});
    dialog.findChild<QLineEdit*>()->setText("http://10.0.0.5:11434");
    dialog.findChild<QDoubleSpinBox*>()->setValue(2.5);
    const auto boxes = dialog.findChildren<QComboBox*>();
    ASSERT_GE(boxes.size(), 4);
    boxes[0]->setCurrentText("qwen2.5vl:7b");  // B1 model, chosen from the installed list
    EXPECT_EQ(boxes[0]->count(), 3);
    const AppSettings out = dialog.settings();
    EXPECT_EQ(out.ollama_endpoint, "http://10.0.0.5:11434");
    EXPECT_DOUBLE_EQ(out.frame_rate, 2.5);
    EXPECT_EQ(out.model_b1, "qwen2.5vl:7b");
    EXPECT_EQ(out.model_b2, s.model_b2);
}

// The waits for a model's first token are settings, as in the CLI: saved, read back within
// their range, and handed to the analysis (a first load never waits less than a later request).
TEST(SettingsDialog, the_waits_for_a_loading_model_and_a_first_answer_are_settings) {
    test::app();
    AppSettings s;
    SettingsDialog dialog(s, {});
    auto* load = dialog.findChild<QSpinBox*>("firstLoadTimeout");
    auto* token = dialog.findChild<QSpinBox*>("firstTokenTimeout");
    ASSERT_NE(load, nullptr);
    ASSERT_NE(token, nullptr);
    EXPECT_EQ(load->value(), 300);
    EXPECT_EQ(token->value(), 60);
    EXPECT_EQ(load->maximum(), 3600);
    load->setValue(900);
    token->setValue(90);
    const AppSettings out = dialog.settings();
    EXPECT_EQ(out.first_load_timeout_s, 900);
    EXPECT_EQ(out.first_token_timeout_s, 90);
    QTemporaryDir tmp;
    ASSERT_TRUE(tmp.isValid());
    {
        QSettings ini(tmp.filePath("s.ini"), QSettings::IniFormat);
        out.save(ini);
    }
    {
        QSettings ini(tmp.filePath("s.ini"), QSettings::IniFormat);
        const AppSettings back = AppSettings::load(ini);
        EXPECT_EQ(back.first_load_timeout_s, 900);
        EXPECT_EQ(back.first_token_timeout_s, 90);
        const AiWorkerOptions o = analysisWorkerOptions(back, StartChoice{}, tmp.path());
        EXPECT_EQ(o.session.ollama.first_load_timeout_ms, 900'000);
        EXPECT_EQ(o.session.ollama.first_token_timeout_ms, 90'000);
    }
    // A hand-edited file: out of range keeps the default; a load wait below the answer wait
    // is raised to it.
    QSettings ini(tmp.filePath("s.ini"), QSettings::IniFormat);
    ini.setValue("settings/first_load_timeout_s", 0);
    ini.setValue("settings/first_token_timeout_s", "soon");
    const AppSettings bad = AppSettings::load(ini);
    EXPECT_EQ(bad.first_load_timeout_s, 300);
    EXPECT_EQ(bad.first_token_timeout_s, 60);
    ini.setValue("settings/first_load_timeout_s", 30);
    ini.setValue("settings/first_token_timeout_s", 120);
    const AiWorkerOptions raised = analysisWorkerOptions(AppSettings::load(ini), StartChoice{}, tmp.path());
    EXPECT_EQ(raised.session.ollama.first_load_timeout_ms, 120'000);
}

// Only the CLI used to say that plain HTTP to another machine sends the camera frames
// unencrypted; the console's settings say it too, as the endpoint is typed, in its language.
TEST(SettingsDialog, warns_while_the_endpoint_is_plain_http_to_another_machine) {
    test::app();
    AppSettings s;
    SettingsDialog dialog(s, {});
    auto* edit = dialog.findChild<QLineEdit*>();
    auto* warning = dialog.findChild<QLabel*>("endpointWarning");
    ASSERT_NE(warning, nullptr);
    dialog.show();
    EXPECT_FALSE(warning->isVisible()) << "the default endpoint is this machine";
    edit->setText("http://inspector:Pa55w0rd@192.168.1.20:11434");
    EXPECT_TRUE(warning->isVisible());
    EXPECT_TRUE(warning->text().contains("unencrypted")) << warning->text().toStdString();
    EXPECT_TRUE(warning->text().contains("http://inspector@192.168.1.20:11434")) << warning->text().toStdString();
    EXPECT_FALSE(warning->text().contains("Pa55w0rd")) << "the password is never shown";
    for (const char* safe : {"http://localhost:11434", "http://[::1]:11434", "https://gpu-box.example:443"}) {
        edit->setText(safe);
        EXPECT_FALSE(warning->isVisible()) << safe;
    }
    edit->setText("http://10.0.0.5:11434");
    LanguageManager languages;
    ASSERT_TRUE(languages.setLanguage("es"));
    EXPECT_TRUE(test::waitFor([&] { return warning->text().contains("sin cifrar"); }, 3000))
        << warning->text().toStdString();
    EXPECT_TRUE(warning->text().contains("http://10.0.0.5:11434"));
    ASSERT_TRUE(languages.setLanguage("en"));
    EXPECT_TRUE(test::waitFor([&] { return warning->text().contains("unencrypted"); }, 3000));
}

TEST(StatusIndicators, mark_a_plain_http_endpoint_on_another_machine_as_unencrypted) {
    test::app();
    QMainWindow window;
    StatusIndicators indicators(window.statusBar());
    auto* label = window.findChild<QLabel*>("statusOllama");
    ASSERT_NE(label, nullptr);
    indicators.setOllama("3 model(s)", true);
    indicators.setOllamaEndpoint(QUrl("http://127.0.0.1:11434"));
    EXPECT_FALSE(label->text().contains("unencrypted")) << label->text().toStdString();
    EXPECT_TRUE(label->toolTip().isEmpty());
    indicators.setOllamaEndpoint(QUrl("http://192.168.1.20:11434"));
    EXPECT_TRUE(label->text().contains("unencrypted")) << label->text().toStdString();
    EXPECT_TRUE(label->toolTip().contains("plain HTTP")) << label->toolTip().toStdString();
    EXPECT_TRUE(label->text().contains("#c40000")) << "not the green dot of a safe connection";
}

// A hand-edited settings file: what the dialog could not have saved falls back to the default.
TEST(AppSettings, values_the_dialog_cannot_save_fall_back_to_the_defaults) {
    test::app();
    QTemporaryDir tmp;
    ASSERT_TRUE(tmp.isValid());
    const AppSettings defaults;
    for (const char* rate : {"nan", "inf", "-1", "0", "1000", "fast"}) {
        QSettings ini(tmp.filePath("s.ini"), QSettings::IniFormat);
        ini.setValue("settings/frame_rate", rate);
        ini.setValue("settings/threshold_falls", 99);
        ini.setValue("settings/threshold_ppe", "high");
        const AppSettings a = AppSettings::load(ini);
        EXPECT_EQ(a.frame_rate, defaults.frame_rate) << rate;
        EXPECT_EQ(a.severity_threshold.at(sitewalk::core::HazardCategory::Falls), 4) << rate;
        EXPECT_EQ(a.severity_threshold.at(sitewalk::core::HazardCategory::Ppe), 4) << rate;
    }
    QSettings ini(tmp.filePath("s.ini"), QSettings::IniFormat);
    ini.setValue("settings/frame_rate", 2.5);
    ini.setValue("settings/threshold_falls", 2);
    const AppSettings a = AppSettings::load(ini);
    EXPECT_EQ(a.frame_rate, 2.5);
    EXPECT_EQ(a.severity_threshold.at(sitewalk::core::HazardCategory::Falls), 2);
}

TEST(StartDialog, defaults_to_the_simulator_and_round_trips_a_go2_choice) {
    test::app();
    AppSettings s;
    StartDialog dialog(s, {"A", "B", "C"}, false);
    EXPECT_EQ(dialog.choice().kind, StartChoice::Kind::Simulator);
    EXPECT_EQ(dialog.choice().scene, "A");
    StartChoice go2;
    go2.kind = StartChoice::Kind::Go2;
    go2.go2_interface = "enp3s0";
    go2.go2_domain = 7;
    go2.go2_lidar_topic = "rt/utlidar/cloud";
    dialog.setChoice(go2);
    const auto c = dialog.choice();
    EXPECT_EQ(c.kind, StartChoice::Kind::Go2);
    EXPECT_EQ(c.go2_interface, "enp3s0");
    EXPECT_EQ(c.go2_domain, 7);
}

// The robot's mode and link health come from robot/ as English words: the panel says them
// in the interface language.
TEST(RobotPanel, says_the_robots_mode_and_link_health_in_spanish) {
    test::app();
    LanguageManager languages;
    ASSERT_TRUE(languages.setLanguage("es"));
    RobotPanel panel;
    panel.setLinkName("Go2");
    robot::RobotState state;
    state.mode = robot::RobotMode::Damping;
    state.health = robot::LinkHealth::Degraded;
    panel.setState(state);
    QStringList texts;
    for (auto* label : panel.findChildren<QLabel*>()) texts << label->text();
    EXPECT_TRUE(texts.contains(QString::fromUtf8("amortiguado (parada de emergencia)"))) << texts.join(" | ").toStdString();
    EXPECT_TRUE(texts.contains(QString::fromUtf8("Go2 (degradado)"))) << texts.join(" | ").toStdString();
    EXPECT_EQ(RobotPanel::healthName(robot::LinkHealth::Lost), QString::fromUtf8("perdido"));
    ASSERT_TRUE(languages.setLanguage("en"));
    EXPECT_EQ(RobotPanel::modeName(robot::RobotMode::Locomotion), "walking");
}

// The live feed carries the newest verdict of the live analysis: its badge (verdict,
// severity, frame), the border in its colour and its reason, until a newer one comes.
TEST(CameraPanel, the_live_feed_shows_the_newest_verdict_with_its_severity_and_reason) {
    test::app();
    CameraPanel camera;
    camera.resize(480, 360);
    QImage feed(640, 360, QImage::Format_RGB32);
    feed.fill(QColor(128, 128, 128));
    FrameVerdict live;
    live.index = -1;
    camera.showFrame(feed, live, true);
    FrameVerdict unsafe;
    unsafe.frame_id = 7;
    unsafe.index = 12;
    unsafe.t_seconds = 12.0;
    unsafe.verdict = Verdict::Unsafe;
    unsafe.severity = 5;
    unsafe.reason = "Worker on the ladder without a helmet";
    const QColor shade = VerdictTimeline::colourFor(unsafe);
    const auto pixels = [&](const QImage& image) {
        int n = 0;
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x) n += QColor(image.pixel(x, y)) == shade;
        return n;
    };
    EXPECT_EQ(pixels(camera.grab().toImage()), 0);
    camera.setLiveVerdict(unsafe);
    const QImage shown = camera.grab().toImage();
    shown.save(test::artifactPath("camera_live_verdict.png"));
    EXPECT_GT(pixels(shown), 2000);  // a 6 px border round the feed and the badge
    EXPECT_EQ(camera.liveVerdict().index, 12);
    // A frame still pending does not hide the last answer; a new inspection clears it.
    FrameVerdict pending;
    pending.index = 13;
    camera.setLiveVerdict(pending);
    EXPECT_EQ(camera.liveVerdict().index, 12);
    camera.clearFrame();
    EXPECT_EQ(camera.liveVerdict().verdict, Verdict::Pending);
}

// A simulated scene's full title as the robot's name pushed the analysis bar off the status
// bar's end and squeezed its text onto two cut lines (seen at 1440 px, in Spanish).
TEST(StatusIndicators, a_long_robot_name_is_shortened_and_the_analysis_bar_keeps_its_text_on_one_line) {
    test::app();
    QMainWindow w;
    w.resize(1440, 900);
    StatusIndicators indicators(w.statusBar());
    const QString name = "Simulated Go2 (Scenario A: unsecured ladder beside a forklift, scattered bricks, no PPE, cords in water) (ok)";
    indicators.setLink(name, true);
    indicators.setBattery(89);
    indicators.setLocalization("tracking (433 sweeps dropped)");
    indicators.setOllama("4 models", true);
    indicators.setQueue(376, 376);
    w.show();
    ASSERT_TRUE(test::waitFor([&] { return indicators.queueBar()->isVisible(); }));
    auto* link = w.statusBar()->findChild<QLabel*>("statusLink");
    ASSERT_NE(link, nullptr);
    EXPECT_TRUE(link->toolTip().contains(name)) << "the whole name is in the tooltip";
    EXPECT_LT(link->sizeHint().width(), 520) << qPrintable(link->text());
    QProgressBar* queue = indicators.queueBar();
    const int text_width = queue->fontMetrics().horizontalAdvance(queue->text());
    EXPECT_GE(queue->width(), text_width) << qPrintable(queue->text());
    const QRect bar = queue->geometry();
    EXPECT_LE(bar.right(), w.statusBar()->width()) << "the analysis bar is on the status bar";
    // A short name is left whole, with no tooltip
    indicators.setLink("Go2 (ok)", true);
    EXPECT_TRUE(link->toolTip().isEmpty());
    EXPECT_TRUE(link->text().contains("Go2 (ok)"));
}

// The scene picker says what each scene holds (it listed bare ids "A", "B", "C"), in the
// interface language, and still hands the id to the simulator.
TEST(StartDialog, names_each_scene_in_the_inspectors_language_and_returns_its_id) {
    test::app();
    AppSettings s;
    s.scene = "B";
    StartDialog dialog(s, {"A", "B", "C", "corridor", "my_site"}, false);
    auto* picker = dialog.findChild<QComboBox*>();
    ASSERT_NE(picker, nullptr);
    EXPECT_TRUE(picker->itemText(0).startsWith("Scene A: ladder")) << qPrintable(picker->itemText(0));
    EXPECT_TRUE(picker->itemText(3).contains("Freiburg")) << qPrintable(picker->itemText(3));
    EXPECT_EQ(picker->itemText(4), "my_site");  // a scene file of one's own shows its id
    EXPECT_EQ(dialog.choice().scene, "B");      // the saved scene is preselected
    StartChoice c = dialog.choice();
    c.scene = "corridor";
    dialog.setChoice(c);
    EXPECT_EQ(dialog.choice().scene, "corridor");
    LanguageManager languages;
    ASSERT_TRUE(languages.setLanguage("es"));  // the switch arrives through the event loop
    EXPECT_TRUE(test::waitFor([&] { return picker->itemText(0).startsWith("Escena A: escalera"); }, 3000))
        << qPrintable(picker->itemText(0));
    EXPECT_EQ(dialog.choice().scene, "corridor");
    ASSERT_TRUE(languages.setLanguage("en"));
    EXPECT_TRUE(test::waitFor([&] { return picker->itemText(0).startsWith("Scene A:"); }, 3000));
}
