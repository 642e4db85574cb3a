// Smaller panels and dialogs: the map's goal and waypoint gestures, settings, start choice.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QSignalSpy>

#include "app/gui/map_view.hpp"
#include "app/gui/settings_dialog.hpp"
#include "app/gui/start_dialog.hpp"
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
