// Navigation in the simulator, stepped faster than real time, with ground-truth pose.
#include <gtest/gtest.h>

#include <algorithm>

#include "robot/sim/scene_loader.hpp"
#include "tests/robot/nav_sim/nav_sim_harness.hpp"

using namespace sitewalk;
using namespace sitewalk::core::nav;
using namespace sitewalk::robot::sim;
using namespace sitewalk::robot::sim::test;
using Type = MissionEvent::Type;

namespace {

bool shipped(const std::string& id) {
    const auto all = shippedScenes();
    return std::find(all.begin(), all.end(), id) != all.end();
}

}  // namespace

class SceneRoute : public ::testing::TestWithParam<std::tuple<std::string, int>> {};

TEST_P(SceneRoute, reaches_every_waypoint_without_the_footprint_touching_the_scene) {
    const auto& [scene, seed] = GetParam();
    ASSERT_TRUE(shipped(scene)) << "scene " << scene << " is missing from resources/scenes";
    NavSim sim({.scene = scene, .seed = static_cast<std::uint64_t>(seed), .executor = {}, .worker = {}});
    const Mission route = sim.sceneRouteMission();
    ASSERT_FALSE(route.empty());
    ASSERT_TRUE(sim.executor().start(route));
    sim.runFor(1800);
    EXPECT_EQ(sim.executor().state(), MissionState::Succeeded) << sim.executor().lastError();
    EXPECT_EQ(sim.count(Type::WaypointReached), static_cast<int>(route.waypoints.size()));
    EXPECT_FALSE(sim.collided_with_scene) << "at (" << sim.collision_at.x() << ", " << sim.collision_at.y() << ")";
    EXPECT_LE(sim.max_speed, 0.15 * 1.1);  // the paper's limit (plus the gait's sway)
    RecordProperty("sim_seconds", std::to_string(sim.elapsed()));
}

INSTANTIATE_TEST_SUITE_P(ScenesAbcSeeds123, SceneRoute,
                         ::testing::Combine(::testing::Values("A", "B", "C"), ::testing::Values(1, 2, 3)),
                         [](const auto& info) {
                             return "scene" + std::get<0>(info.param) + "_seed" + std::to_string(std::get<1>(info.param));
                         });

TEST(NavSim, a_worker_walking_into_the_path_makes_the_robot_replan_or_stop_never_collide) {
    // Scene A: the robot walks east along y ~ 2.8; a worker crosses that line at x = 5.5
    // from the south wall's side just as the robot gets there.
    ScriptedWorker w;
    w.from = {5.5, 0.6};
    w.to = {5.5, 5.0};
    w.start_s = 14.0;
    w.speed = 0.5;
    NavSim sim({.scene = "A", .seed = 1, .executor = {}, .worker = w});
    ASSERT_TRUE(sim.executor().goTo({8.0, 2.8, 0.0}));
    sim.runFor(200);
    EXPECT_FALSE(sim.collided_with_worker) << "at (" << sim.collision_at.x() << ", " << sim.collision_at.y() << ")";
    EXPECT_FALSE(sim.collided_with_scene);
    EXPECT_GT(sim.min_worker_gap, 0.0);
    EXPECT_LT(sim.min_worker_gap, 1.0);  // the worker really came close
    EXPECT_TRUE(sim.count(Type::Replanned) > 0 || sim.stops_near_worker > 0);
    EXPECT_EQ(sim.executor().state(), MissionState::Succeeded) << sim.executor().lastError();
}

TEST(NavSim, an_unreachable_goal_fails_cleanly_within_ten_seconds) {
    NavSim sim({.scene = "A", .seed = 2, .executor = {}, .worker = {}});
    ASSERT_TRUE(sim.executor().goTo({20.6, 7.0, 0.0}));  // beyond the east wall
    sim.runFor(30);
    EXPECT_EQ(sim.executor().state(), MissionState::Failed);
    EXPECT_LT(sim.elapsed(), 10.0);
    EXPECT_NE(sim.executor().lastError().find("waypoint 1 unreachable"), std::string::npos) << sim.executor().lastError();
    EXPECT_FALSE(sim.collided_with_scene);
}

TEST(NavSim, losing_localization_stops_the_robot) {
    NavSim sim({.scene = "A", .seed = 3, .executor = {}, .worker = {}});
    ASSERT_TRUE(sim.executor().goTo({9.0, 3.0, 0.0}));
    sim.runFor(6);
    ASSERT_GT(sim.max_speed, 0.1);  // it is walking
    sim.localization_ok = false;
    sim.runFor(1.0);
    const core::Pose2 stopped = sim.pose();
    sim.runFor(3.0);
    EXPECT_EQ(sim.max_speed_while_lost, 0.0);
    EXPECT_LT(sim.pose().distanceTo(stopped), 0.01);
    EXPECT_EQ(sim.executor().phase(), MissionPhase::LocalizationLost);
    sim.localization_ok = true;
    sim.runFor(200);
    EXPECT_EQ(sim.executor().state(), MissionState::Succeeded) << sim.executor().lastError();
    EXPECT_EQ(sim.count(Type::LocalizationLost), 1);
}
