// Recording a route in the console: the inspector drives the simulated Go2 (scene A) by
// keyboard teleop with Record route on; waypoints appear as it walks, stopping leaves a
// route that saves to JSON, loads back and runs, and the speed limit changes mid-mission.
#include <gtest/gtest.h>

#include <QAbstractButton>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <cmath>

#include "app/gui/link_factory.hpp"
#include "app/gui/main_window.hpp"
#include "app/gui/map_view.hpp"
#include "app/gui/mission_control.hpp"
#include "app/gui/mission_panel.hpp"
#include "app/gui/robot_panel.hpp"
#include "app/gui/verdict_timeline.hpp"
#include "gui_test_support.hpp"

using namespace sitewalk;
using namespace sitewalk::gui;

namespace {

MainWindowServices simServices() {
    MainWindowServices s;
    s.ask_on_start = false;
    s.make_link = &makeRobotLink;
    return s;
}

std::optional<core::Pose2> robotPose(MainWindow& w) { return w.mapView()->scene().robot; }

// Distance from p to the segment a-b.
double toSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const Eigen::Vector2d ab = b - a;
    const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    return (a + t * ab - p).norm();
}

// Holds Shift + `key` (the dead-man key and a motion key) until `done`, then lets go of the key.
bool drive(MainWindow& w, int key, const std::function<bool()>& done, int ms) {
    QTest::keyPress(w.timeline(), static_cast<Qt::Key>(key), Qt::ShiftModifier);
    const bool ok = test::waitFor(done, ms);
    QTest::keyRelease(w.timeline(), static_cast<Qt::Key>(key), Qt::ShiftModifier);
    return ok;
}

// Says yes to the next question box that opens (the "replace the route?" question).
void answerYesSoon() {
    QTimer::singleShot(200, [] {
        if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget()))
            box->button(QMessageBox::Yes)->click();
    });
}

}  // namespace

TEST(RouteRecording, without_a_robot_the_toggle_says_what_to_do_and_stays_off) {
    test::app();
    MainWindowServices s;
    s.ask_on_start = false;
    MainWindow w(s);
    MissionPanel* panel = w.missionPanel();
    ASSERT_NE(panel->recordButton(), nullptr);
    EXPECT_FALSE(panel->recordButton()->toolTip().isEmpty());
    panel->recordButton()->click();
    EXPECT_FALSE(panel->recording());
    EXPECT_FALSE(panel->recordButton()->isChecked());
    EXPECT_FALSE(w.missionControl()->recording());
    EXPECT_TRUE(panel->statusText().contains("Connect a robot")) << panel->statusText().toStdString();
}

// Records an L by teleop on scene A, checks the waypoints, saves and loads them; with
// `run`, then runs the route and lowers the speed limit mid-mission.
static void recordAnL(bool run) {
    test::app();
    SITEWALK_REQUIRE_DISPLAY();
    MainWindow w(simServices());
    w.resize(1400, 900);
    w.show();
    w.activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(&w));
    QSignalSpy connected(&w, &MainWindow::robotConnected);
    StartChoice a;
    a.kind = StartChoice::Kind::Simulator;
    a.scene = "A";
    w.start(a);
    ASSERT_TRUE(test::waitFor([&] { return connected.count() > 0; }, 30000)) << "the simulator did not connect";
    // The scene's own route arrives first; recording replaces it after asking.
    ASSERT_TRUE(test::waitFor([&] { return !w.mapView()->waypoints().empty() && robotPose(w); }, 30000));
    const int scene_waypoints = w.mapView()->waypoints().size();
    ASSERT_TRUE(test::waitFor([&] { return w.missionControl()->mapTracking(); }, 30000)) << "SLAM never tracked";
    test::waitFor([] { return false; }, 500);  // the robot's next pose is in the SLAM map

    w.robotPanel()->setSpeedLimit(0.5);
    MissionPanel* panel = w.missionPanel();
    answerYesSoon();
    QTest::keyClick(&w, Qt::Key_R, Qt::ControlModifier);  // Ctrl+R: Record route
    ASSERT_TRUE(test::waitFor([&] { return panel->recording(); }, 3000)) << panel->statusText().toStdString();
    EXPECT_TRUE(w.missionControl()->recording());
    EXPECT_TRUE(panel->recordButton()->isChecked());
    EXPECT_FALSE(panel->runButton()->isEnabled()) << "no run while recording";
    ASSERT_EQ(w.mapView()->waypoints().size(), 1) << "the old route (" << scene_waypoints << ") is replaced by the start";

    // Drive an L: 2.5 m ahead, a quarter turn left, 2 m ahead.
    emit w.robotPanel()->teleopToggled(true);
    QTest::keyPress(w.timeline(), Qt::Key_Shift, Qt::ShiftModifier);
    const core::Pose2 start = *robotPose(w);
    ASSERT_TRUE(drive(w, Qt::Key_W, [&] { return robotPose(w)->distanceTo(start) > 2.5; }, 30000))
        << "teleop did not move the robot";
    test::waitFor([] { return false; }, 600);  // it stops (the link's command time-out)
    const core::Pose2 corner = *robotPose(w);
    ASSERT_TRUE(drive(w, Qt::Key_Q, [&] {
        return core::wrapAngle(robotPose(w)->yaw - corner.yaw) > M_PI / 2 - 0.12;
    }, 20000)) << "teleop did not turn the robot";
    test::waitFor([] { return false; }, 600);
    const core::Pose2 turned = *robotPose(w);
    ASSERT_TRUE(drive(w, Qt::Key_W, [&] { return robotPose(w)->distanceTo(turned) > 2.0; }, 30000));
    QTest::keyRelease(w.timeline(), Qt::Key_Shift);
    test::waitFor([] { return false; }, 800);
    const core::Pose2 end = *robotPose(w);
    const int live = w.mapView()->waypoints().size();
    EXPECT_GE(live, 4) << "waypoints appear while driving";
    EXPECT_EQ(panel->table()->rowCount(), live) << "the table fills live";

    w.activateWindow();  // the question box took the focus (a window manager gives it back)
    ASSERT_TRUE(QTest::qWaitForWindowActive(&w));
    QTest::keyClick(&w, Qt::Key_R, Qt::ControlModifier);  // Ctrl+R again: stop
    ASSERT_TRUE(test::waitFor([&] { return !panel->recording(); }, 3000));
    EXPECT_TRUE(panel->statusText().contains("Route recorded")) << panel->statusText().toStdString();
    const std::vector<core::Pose2> route = w.mapView()->waypoints().poses();
    ASSERT_GE(route.size(), 5u);
    for (const auto& p : route) std::printf("[ route ] waypoint (%.2f, %.2f, %.0f deg)\n", p.x, p.y, p.yaw * 180 / M_PI);
    std::printf("[ route ] driven: start (%.2f, %.2f), corner (%.2f, %.2f), end (%.2f, %.2f)\n", start.x, start.y,
                corner.x, corner.y, end.x, end.y);
    EXPECT_EQ(panel->table()->rowCount(), static_cast<int>(route.size()));
    // The waypoints follow the driven L: on its two legs, about a metre apart, start to end.
    const Eigen::Vector2d s(start.x, start.y), c(corner.x, corner.y), t(turned.x, turned.y), e(end.x, end.y);
    EXPECT_LT((Eigen::Vector2d(route.front().x, route.front().y) - s).norm(), 0.25);
    EXPECT_LT((Eigen::Vector2d(route.back().x, route.back().y) - e).norm(), 0.10) << "the final pose is kept";
    bool near_corner = false;
    for (std::size_t i = 0; i < route.size(); ++i) {
        const Eigen::Vector2d p(route[i].x, route[i].y);
        const double off = std::min({toSegment(p, s, c), toSegment(p, c, t), toSegment(p, t, e)});
        EXPECT_LT(off, 0.25) << "waypoint " << i + 1 << " at (" << p.x() << ", " << p.y() << ") is off the path";
        near_corner = near_corner || (p - c).norm() < 0.5;
        if (i > 0) {
            const double gap = (p - Eigen::Vector2d(route[i - 1].x, route[i - 1].y)).norm();
            EXPECT_LT(gap, 1.0 + 0.3) << "between waypoints " << i << " and " << i + 1;
        }
    }
    EXPECT_TRUE(near_corner) << "the turn left a waypoint at the corner";

    // Saved as JSON and loaded back: the same route.
    QTemporaryDir dir;
    const QString file = dir.filePath("recorded.json");
    ASSERT_TRUE(w.mapView()->waypoints().save(file).isEmpty());
    WaypointList loaded;
    ASSERT_TRUE(loaded.load(file).isEmpty());
    ASSERT_EQ(loaded.size(), static_cast<int>(route.size()));
    for (std::size_t i = 0; i < route.size(); ++i) EXPECT_LT(loaded.poses()[i].distanceTo(route[i]), 1e-6);

    if (!run) return;
    // It runs; the speed limit lowered mid-mission takes effect on the running mission.
    emit w.robotPanel()->teleopToggled(false);
    ASSERT_TRUE(panel->runButton()->isEnabled());
    panel->runButton()->click();
    ASSERT_TRUE(test::waitFor([&] { return w.missionControl()->missionActive(); }, 5000));
    auto speedOver = [&](int ms) {  // map-frame speed over the next `ms`
        const core::Pose2 a0 = *robotPose(w);
        test::waitFor([] { return false; }, ms);
        return robotPose(w)->distanceTo(a0) / (ms / 1000.0);
    };
    double fast = 0;
    test::waitFor([&] { return (fast = std::max(fast, speedOver(500))) > 0.3 || !w.missionControl()->missionActive(); },
                  20000);
    EXPECT_GT(fast, 0.3) << "the route runs at the 0.5 m/s limit; " << panel->statusText().toStdString();
    ASSERT_TRUE(w.missionControl()->missionActive()) << panel->statusText().toStdString();
    w.robotPanel()->setSpeedLimit(0.1);
    test::waitFor([] { return false; }, 1000);  // it slows down
    double slow = 0, moved = 0;
    for (int i = 0; i < 4 && w.missionControl()->missionActive(); ++i) {
        const double v = speedOver(750);
        slow = std::max(slow, v);
        moved += v * 0.75;
    }
    // Map-frame speed carries SLAM's small corrections and the gait's sway: well under the old
    // 0.5 m/s is what tells that the running mission took the new 0.1 m/s limit.
    EXPECT_LT(slow, 0.2) << "the new limit holds mid-mission";
    EXPECT_GT(moved, 0.05) << "and the mission goes on";
    w.missionControl()->stopRoute();
    EXPECT_TRUE(test::waitFor([&] { return !w.missionControl()->missionActive(); }, 5000));
}

TEST(RouteRecording, driving_by_teleop_records_the_walked_path_which_saves_and_loads) { recordAnL(false); }

TEST(RouteRecording, a_recorded_route_runs_and_takes_a_speed_limit_changed_mid_mission) { recordAnL(true); }
