#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "robot/sim/scene_loader.hpp"
#include "robot/sim/sim_link.hpp"
#include "test_scenes.hpp"

using namespace sitewalk::robot;
using namespace sitewalk::robot::sim;

namespace {
std::shared_ptr<const Scene> room() { return std::make_shared<const Scene>(parseScene(test::roomScene(), "room.json")); }
}  // namespace

TEST(SimLink, stepped_clock_delivers_states_and_sweeps_on_the_callers_thread) {
    SimLink link(room(), SimConfig{}, SimLink::Clock::Stepped);
    int states = 0, sweeps = 0;
    const auto me = std::this_thread::get_id();
    bool same_thread = true;
    link.setListener({.on_state = [&](const RobotState&) { ++states; same_thread &= std::this_thread::get_id() == me; },
                      .on_sweep = [&](const sitewalk::core::PointCloud& c) { ++sweeps; EXPECT_GT(c.size(), 40000u); },
                      .on_camera = {},
                      .on_alarm = {}});
    EXPECT_FALSE(link.move({0.1, 0, 0}).ok);  // not connected yet
    ASSERT_TRUE(link.connect().ok);
    for (int i = 0; i < 20; ++i) {
        ASSERT_TRUE(link.move({0.1, 0, 0}).ok);
        link.step(0.05);
    }
    EXPECT_NEAR(states, 50, 2);
    EXPECT_NEAR(sweeps, 10, 1);
    EXPECT_TRUE(same_thread);
    EXPECT_GT(link.groundTruthPose().translation().x(), 5.05);
    EXPECT_EQ(link.latestState().health, LinkHealth::Ok);
    EXPECT_NEAR(link.now().seconds(), 2.0, 0.03);
}

TEST(SimLink, clamps_moves_to_its_limits_and_stops_after_the_time_out) {
    SimLink link(room(), SimConfig{}, SimLink::Clock::Stepped);
    link.connect();
    link.setLimits({0.1, 0.5});
    for (int i = 0; i < 40; ++i) {
        link.move({1.0, 0, 0});
        link.step(0.05);
    }
    EXPECT_NEAR(link.latestState().velocity.x(), 0.1, 1e-6);
    link.step(1.0);
    EXPECT_NEAR(link.latestState().velocity.x(), 0.0, 1e-9);
}

TEST(SimLink, real_time_clock_runs_on_its_own_thread) {
    SimConfig cfg;
    cfg.lidar = false;
    SimLink link(room(), cfg, SimLink::Clock::RealTime, 4.0);
    std::atomic<int> states{0};
    link.setListener({.on_state = [&](const RobotState&) { ++states; }, .on_sweep = {}, .on_camera = {}, .on_alarm = {}});
    link.connect();
    // Wait (bounded) for half a simulated second at 4x real time.
    for (int i = 0; i < 200 && link.now().seconds() < 1.5; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    link.disconnect();
    EXPECT_GE(link.now().seconds(), 1.5);
    EXPECT_GT(states.load(), 10);
    EXPECT_FALSE(link.isConnected());
}

TEST(SimLink, damp_is_accepted_in_every_state) {
    SimLink link(room(), SimConfig{}, SimLink::Clock::Stepped);
    EXPECT_TRUE(link.damp().ok);  // even before connect
    link.connect();
    link.step(0.1);
    EXPECT_EQ(link.latestState().mode, RobotMode::Damping);
    EXPECT_FALSE(link.move({0.1, 0, 0}).ok);
}

TEST(SimLink, warns_once_when_the_battery_runs_low) {
    SimConfig cfg;
    cfg.lidar = false;
    cfg.motion.battery_start_percent = 15.05;
    SimLink link(room(), cfg, SimLink::Clock::Stepped);
    std::vector<std::string> alarms;
    link.setListener({.on_state = {}, .on_sweep = {}, .on_camera = {},
                      .on_alarm = [&](const std::string& a) { alarms.push_back(a); }});
    link.connect();
    link.step(30.0);  // 0.012 %/s standing
    ASSERT_EQ(alarms.size(), 1u);
    EXPECT_NE(alarms[0].find("battery low"), std::string::npos);
}
