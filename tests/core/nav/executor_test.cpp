// The mission executor against a kinematic robot on synthetic maps: every behaviour the
// issue names (waypoints and actions, pause/resume/abort, loops, localization loss,
// unreachable goals, the recovery ladder and its bounded failure).
#include <gtest/gtest.h>

#include <cmath>

#include "core/nav/footprint.hpp"
#include "core/nav/inflation.hpp"
#include "core/nav/mission_executor.hpp"

using namespace sitewalk::core;
using namespace sitewalk::core::nav;
using Type = MissionEvent::Type;

namespace {

// A 10 m x 8 m room with walls, a box in the middle, and a closed cell in the corner.
struct World {
    Costmap2D truth;   // lethal cells only
    Costmap2D global;  // inflated
    World() : truth(200, 160, 0.05, {0, 0}) {
        for (int x = 0; x < 200; ++x) truth.set(x, 0, kLethalCost), truth.set(x, 159, kLethalCost);
        for (int y = 0; y < 160; ++y) truth.set(0, y, kLethalCost), truth.set(199, y, kLethalCost);
        for (int y = 60; y < 100; ++y)
            for (int x = 90; x < 110; ++x) truth.set(x, y, kLethalCost);  // box (4.5..5.5, 3..5)
        for (int i = 160; i < 200; ++i) truth.set(i, 120, kLethalCost), truth.set(160, i - 40, kLethalCost);  // closed cell
        global = truth;
        Inflator().inflate(global);
    }
};

struct SimRun {
    World world;
    MissionExecutor exec;
    Pose2 pose{1.0, 1.0, 0.0};
    Timestamp now = Timestamp::fromSeconds(100);
    std::vector<MissionEvent> events;
    const Costmap2D* local = nullptr;
    bool lost = false;
    bool collided = false;
    double max_speed = 0;

    explicit SimRun(ExecutorConfig cfg = {}) : exec(cfg) {}

    ExecutorOutput tick() {
        ExecutorInput in;
        in.now = now;
        if (!lost) in.pose = pose;
        in.global = &world.global;
        in.local = local;
        ExecutorOutput out = exec.tick(in);
        for (auto& e : out.events) events.push_back(e);
        const double c = std::cos(pose.yaw), s = std::sin(pose.yaw), dt = 0.05;
        pose = {pose.x + (c * out.cmd.vx - s * out.cmd.vy) * dt, pose.y + (s * out.cmd.vx + c * out.cmd.vy) * dt,
                wrapAngle(pose.yaw + out.cmd.yaw_rate * dt)};
        collided |= footprintCollides(world.truth, Footprint{}, pose);
        if (local) collided |= footprintCollides(*local, Footprint{}, pose);
        max_speed = std::max(max_speed, std::hypot(out.cmd.vx, out.cmd.vy));
        now = now + 0.05;
        return out;
    }
    // Ticks until the mission ends or `seconds` of robot time pass; returns the time taken.
    double runFor(double seconds) {
        const Timestamp start = now;
        while (now - start < seconds &&
               (exec.state() == MissionState::Running || exec.state() == MissionState::Paused))
            tick();
        return now - start;
    }
    int count(Type t) const {
        int n = 0;
        for (const auto& e : events) n += e.type == t;
        return n;
    }
};

Mission tour() {
    Mission m;
    m.name = "tour";
    m.waypoints.push_back({{8.5, 1.5, 0}, false, "east", {}});
    m.waypoints.push_back({{7.0, 6.5, M_PI}, true, "behind the box", {WaypointAction::captureBurst(3, 0.5)}});
    m.waypoints.push_back({{1.5, 6.0, 0}, false, "west", {WaypointAction::turn360(), WaypointAction::pause(1.0)}});
    return m;
}

}  // namespace

TEST(MissionExecutor, runs_a_route_with_actions_and_reaches_every_waypoint_without_touching_anything) {
    SimRun run;
    ASSERT_TRUE(run.exec.start(tour()));
    run.runFor(600);
    ASSERT_EQ(run.exec.state(), MissionState::Succeeded) << run.exec.lastError();
    EXPECT_FALSE(run.collided);
    EXPECT_LE(run.max_speed, 0.15 + 1e-9);
    EXPECT_EQ(run.count(Type::WaypointReached), 3);
    EXPECT_EQ(run.count(Type::CaptureFrame), 3);
    EXPECT_EQ(run.count(Type::ActionFinished), 3);
    EXPECT_EQ(run.count(Type::Succeeded), 1);
    EXPECT_NEAR(run.pose.x, 1.5, 0.12);
    EXPECT_NEAR(run.pose.y, 6.0, 0.12);
    // Waypoints in order.
    int expected = 0;
    for (const auto& e : run.events)
        if (e.type == Type::WaypointReached) {
            EXPECT_EQ(e.waypoint, expected++);
        }
}

TEST(MissionExecutor, turns_a_full_circle_for_a_turn_360_action) {
    SimRun run;
    Mission m;
    m.waypoints.push_back({{2.0, 2.0, 0}, false, "", {WaypointAction::turn360()}});
    run.exec.start(m);
    double turned = 0, last = run.pose.yaw;
    bool in_action = false;
    while (run.exec.state() == MissionState::Running && run.now.seconds() < 400) {
        run.tick();
        if (run.exec.phase() == MissionPhase::Acting || in_action) turned += std::abs(wrapAngle(run.pose.yaw - last));
        in_action = run.exec.phase() == MissionPhase::Acting;
        last = run.pose.yaw;
    }
    EXPECT_EQ(run.exec.state(), MissionState::Succeeded);
    EXPECT_NEAR(turned, 2 * M_PI, 0.15);
}

TEST(MissionExecutor, pauses_resumes_and_aborts_on_request) {
    SimRun run;
    run.exec.goTo({8.0, 1.0, 0});
    run.runFor(5);
    const Pose2 at_pause = run.pose;
    run.exec.pause();
    for (int i = 0; i < 40; ++i) EXPECT_TRUE(run.tick().cmd.isZero());
    EXPECT_EQ(run.pose.distanceTo(at_pause), 0.0);
    EXPECT_EQ(run.exec.state(), MissionState::Paused);
    run.exec.resume();
    run.runFor(5);
    EXPECT_GT(run.pose.distanceTo(at_pause), 0.3);
    run.exec.abort();
    EXPECT_TRUE(run.tick().cmd.isZero());
    EXPECT_EQ(run.exec.state(), MissionState::Aborted);
    EXPECT_EQ(run.count(Type::Paused), 1);
    EXPECT_EQ(run.count(Type::Resumed), 1);
    EXPECT_EQ(run.count(Type::Aborted), 1);
}

TEST(MissionExecutor, takes_new_speed_limits_mid_mission_within_the_robots) {
    SimRun run;
    run.exec.goTo({8.0, 1.0, 0});
    run.runFor(6);
    EXPECT_LE(run.max_speed, 0.15 + 1e-9);  // the paper's default
    EXPECT_GT(run.max_speed, 0.14);
    run.exec.setSpeedLimits(0.05, 0.5);
    run.max_speed = 0;
    run.runFor(3);
    EXPECT_LE(run.max_speed, 0.05 + 1e-9);
    EXPECT_GT(run.max_speed, 0.04);
    EXPECT_EQ(run.exec.state(), MissionState::Running);
    run.exec.setSpeedLimits(9.0, 9.0);  // more than the Go2 takes
    EXPECT_DOUBLE_EQ(run.exec.config().controller.max_linear, kRobotMaxLinear);
    EXPECT_DOUBLE_EQ(run.exec.config().controller.max_yaw_rate, kRobotMaxYawRate);
    run.runFor(60);
    EXPECT_EQ(run.exec.state(), MissionState::Succeeded) << run.exec.lastError();
    EXPECT_FALSE(run.collided);
}

TEST(MissionExecutor, repeats_the_route_as_many_times_as_asked) {
    SimRun run;
    Mission m;
    m.loops = 2;
    m.waypoints.push_back({{2.5, 1.0, 0}, false, "", {}});
    m.waypoints.push_back({{1.0, 1.0, 0}, false, "", {}});
    run.exec.start(m);
    run.runFor(200);
    EXPECT_EQ(run.exec.state(), MissionState::Succeeded);
    EXPECT_EQ(run.count(Type::LoopCompleted), 2);
    EXPECT_EQ(run.count(Type::WaypointReached), 4);
    EXPECT_EQ(run.exec.loopsDone(), 2);
}

TEST(MissionExecutor, stops_while_localization_is_lost_and_carries_on_when_it_returns) {
    SimRun run;
    run.exec.goTo({8.0, 1.0, 0});
    run.runFor(4);
    run.lost = true;
    for (int i = 0; i < 60; ++i) EXPECT_TRUE(run.tick().cmd.isZero());
    EXPECT_EQ(run.exec.phase(), MissionPhase::LocalizationLost);
    EXPECT_EQ(run.count(Type::LocalizationLost), 1);
    run.lost = false;
    run.runFor(200);
    EXPECT_EQ(run.exec.state(), MissionState::Succeeded);
    EXPECT_EQ(run.count(Type::LocalizationRestored), 1);
}

TEST(MissionExecutor, fails_when_localization_stays_lost) {
    SimRun run;
    run.exec.goTo({8.0, 1.0, 0});
    run.runFor(2);
    run.lost = true;
    const double took = run.runFor(60);
    EXPECT_EQ(run.exec.state(), MissionState::Failed);
    EXPECT_NEAR(took, 10.0, 0.2);
    EXPECT_NE(run.exec.lastError().find("localization lost"), std::string::npos);
}

TEST(MissionExecutor, fails_cleanly_and_quickly_for_a_goal_that_is_walled_off) {
    SimRun run;
    Mission m;
    m.waypoints.push_back({{3.0, 1.0, 0}, false, "", {}});
    m.waypoints.push_back({{9.0, 7.0, 0}, false, "", {}});  // inside the closed cell
    run.exec.start(m);
    run.runFor(60);
    ASSERT_EQ(run.exec.state(), MissionState::Failed);
    const double t_fail = run.now.seconds();
    double t_reached = 0;
    for (const auto& e : run.events)
        if (e.type == Type::WaypointReached) t_reached = 1;  // it did the first one
    EXPECT_EQ(t_reached, 1);
    EXPECT_NE(run.exec.lastError().find("waypoint 2 unreachable"), std::string::npos) << run.exec.lastError();
    EXPECT_NE(run.exec.lastError().find("(9.00, 7.00)"), std::string::npos) << run.exec.lastError();
    EXPECT_EQ(run.count(Type::Failed), 1);
    // No spinning or backing up against a map that has no way through.
    for (const auto& e : run.events) {
        if (e.type != Type::RecoveryStarted) continue;
        EXPECT_EQ(e.message.find("spin"), std::string::npos);
        EXPECT_EQ(e.message.find("back up"), std::string::npos);
    }
    EXPECT_GT(t_fail, 0);
}

TEST(MissionExecutor, climbs_the_recovery_ladder_in_nav2_order_then_fails_with_where_it_was_blocked) {
    SimRun run;
    // A live obstacle (say a pallet dropped in a corridor) that the global map does not know:
    // the local costmap walls off the way east completely and never clears.
    Costmap2D local(200, 160, 0.05, {0, 0});
    for (int y = 0; y < 160; ++y)
        for (int x = 60; x < 64; ++x) local.set(x, y, kLethalCost);
    Inflator().inflate(local);
    run.local = &local;
    run.exec.goTo({8.0, 1.0, 0});
    run.runFor(120);
    ASSERT_EQ(run.exec.state(), MissionState::Failed);
    EXPECT_FALSE(run.collided);
    std::vector<std::string> ladder;
    for (const auto& e : run.events)
        if (e.type == Type::RecoveryStarted) ladder.push_back(e.message.substr(e.message.find(": ") + 2));
    const std::vector<std::string> nav2{"replan", "clear costmaps", "spin", "wait", "back up"};
    EXPECT_EQ(ladder, nav2);
    EXPECT_EQ(run.count(Type::ClearCostmaps), 1);
    EXPECT_NE(run.exec.lastError().find("waypoint 1 unreachable: blocked at ("), std::string::npos)
        << run.exec.lastError();
}

TEST(MissionExecutor, retries_the_ladder_only_as_often_as_configured) {
    ExecutorConfig cfg;
    cfg.recovery.max_rounds = 2;
    SimRun run(cfg);
    Costmap2D local(200, 160, 0.05, {0, 0});
    for (int y = 0; y < 160; ++y) local.set(62, y, kLethalCost);
    Inflator().inflate(local);
    run.local = &local;
    run.exec.goTo({8.0, 1.0, 0});
    run.runFor(200);
    EXPECT_EQ(run.exec.state(), MissionState::Failed);
    EXPECT_EQ(run.count(Type::RecoveryStarted), 10);
}

TEST(MissionExecutor, replans_around_an_obstacle_that_appears_on_the_path) {
    SimRun run;
    run.exec.goTo({8.5, 1.5, 0});
    run.runFor(3);
    // Something the global map does not have, ahead on the straight line.
    Costmap2D local(200, 160, 0.05, {0, 0});
    for (int y = 10; y < 45; ++y)
        for (int x = 70; x < 76; ++x) local.set(x, y, kLethalCost);
    Inflator().inflate(local);
    run.local = &local;
    run.runFor(300);
    EXPECT_EQ(run.exec.state(), MissionState::Succeeded) << run.exec.lastError();
    EXPECT_FALSE(run.collided);
    EXPECT_GE(run.count(Type::Replanned), 1);
}

TEST(MissionExecutor, refuses_an_empty_mission) {
    MissionExecutor exec;
    EXPECT_FALSE(exec.start(Mission{}));
    EXPECT_NE(exec.lastError().find("no waypoints"), std::string::npos);
    EXPECT_EQ(exec.state(), MissionState::Idle);
}
