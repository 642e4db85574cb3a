#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "robot/sim/scene_loader.hpp"
#include "robot/sim/sim_world.hpp"
#include "test_scenes.hpp"

using namespace sitewalk::robot;
using namespace sitewalk::robot::sim;

namespace {

std::unique_ptr<SimWorld> world(std::uint64_t seed = 1, bool lidar = false) {
    auto scene = std::make_shared<const Scene>(parseScene(test::roomScene(), "room.json"));
    SimConfig cfg;
    cfg.seed = seed;
    cfg.lidar = lidar;
    return std::make_unique<SimWorld>(scene, cfg);
}

// Keeps sending a Move at 20 Hz for `seconds`.
void drive(SimWorld& w, VelocityCommand cmd, double seconds) {
    for (double t = 0; t < seconds; t += 0.05) {
        w.move(cmd);
        w.step(0.05);
    }
}

}  // namespace

TEST(Go2Motion, walks_at_the_commanded_speed_within_the_limits) {
    auto w = world();
    drive(*w, {0.5, 0, 0}, 4.0);  // asks 0.5 m/s; the link's limit is 0.15
    EXPECT_NEAR(w->motion().bodyVelocity().x(), 0.15, 1e-6);
    EXPECT_NEAR(w->gtPlanar().x, 5.0 + 0.15 * 4.0, 0.08);
    EXPECT_EQ(w->state().mode, RobotMode::Locomotion);
}

TEST(Go2Motion, command_time_out_stops_the_robot_after_a_quarter_second) {
    auto w = world();
    drive(*w, {0.15, 0, 0.5}, 2.0);
    ASSERT_GT(w->motion().bodyVelocity().x(), 0.14);
    // No more commands: it keeps going up to the time-out (plus latency), then stops.
    w->step(0.2);
    EXPECT_GT(w->motion().bodyVelocity().x(), 0.1);
    w->step(0.5);
    EXPECT_TRUE(w->motion().timedOut());
    EXPECT_NEAR(w->motion().bodyVelocity().x(), 0.0, 1e-9);
    EXPECT_NEAR(w->motion().yawRate(), 0.0, 1e-9);
    const double x = w->gtPlanar().x;
    w->step(2.0);
    EXPECT_NEAR(w->gtPlanar().x, x, 1e-9);
}

TEST(Go2Motion, acceleration_is_limited_and_commands_arrive_late) {
    auto w = world();
    w->move({0.15, 0, 0});
    w->step(0.03);  // inside the 40 ms latency: nothing yet
    EXPECT_EQ(w->motion().bodyVelocity().x(), 0.0);
    w->move({0.15, 0, 0});
    w->step(0.08);
    const double v = w->motion().bodyVelocity().x();
    EXPECT_GT(v, 0.0);
    EXPECT_LT(v, 0.15);  // 0.8 m/s^2 needs ~0.19 s to reach 0.15 m/s
}

TEST(Go2Motion, damp_stops_at_once_and_refuses_moves_until_recovery) {
    auto w = world();
    drive(*w, {0.15, 0, 0}, 2.0);
    w->damp();
    w->step(0.01);
    EXPECT_EQ(w->motion().bodyVelocity().x(), 0.0);
    EXPECT_EQ(w->state().mode, RobotMode::Damping);
    EXPECT_FALSE(w->move({0.1, 0, 0}).ok);
    w->step(1.0);
    EXPECT_LT(w->motion().bodyHeight(), 0.1);
    w->recoveryStand();
    w->step(2.0);
    EXPECT_EQ(w->state().mode, RobotMode::BalanceStand);
    EXPECT_TRUE(w->move({0.1, 0, 0}).ok);
}

TEST(Go2Motion, lying_down_then_standing_up_needs_balance_stand_before_moving) {
    auto w = world();
    w->standDown();
    w->step(1.5);
    EXPECT_EQ(w->state().mode, RobotMode::LieDown);
    EXPECT_NEAR(w->motion().bodyHeight(), 0.09, 1e-6);
    EXPECT_FALSE(w->move({0.1, 0, 0}).ok);
    w->standUp();
    w->step(2.0);
    EXPECT_NEAR(w->motion().bodyHeight(), 0.32, 1e-6);
    EXPECT_FALSE(w->move({0.1, 0, 0}).ok);  // joints locked after stand up
    w->balanceStand();
    w->step(0.2);
    EXPECT_EQ(w->state().mode, RobotMode::BalanceStand);
    EXPECT_TRUE(w->move({0.1, 0, 0}).ok);
}

TEST(Go2Motion, the_body_bobs_and_rocks_while_walking_only) {
    auto w = world();
    double zmin = 1e9, zmax = -1e9, rmax = 0;
    for (double t = 0; t < 3.0; t += 0.05) {
        w->move({0.15, 0, 0});
        w->step(0.05);
        if (t > 1.0) {
            const auto T = w->gtBasePose();
            zmin = std::min(zmin, T.translation().z());
            zmax = std::max(zmax, T.translation().z());
            rmax = std::max(rmax, std::abs(w->motion().rollPitch().x()));
        }
    }
    EXPECT_GT(zmax - zmin, 0.02);  // a few centimetres
    EXPECT_LT(zmax - zmin, 0.06);
    EXPECT_GT(rmax, 1.0 * M_PI / 180);
    w->step(2.0);  // time-out, gait fades
    EXPECT_NEAR(w->gtBasePose().translation().z(), 0.32, 1e-3);
}

TEST(Go2Motion, battery_drains_faster_when_walking) {
    auto a = world(), b = world();
    drive(*a, {0.15, 0, 0}, 20.0);
    b->step(20.0);
    EXPECT_LT(a->state().battery_percent, b->state().battery_percent);
    EXPECT_LT(b->state().battery_percent, 95.0);
}

TEST(Odometry, drifts_from_the_truth_and_depends_on_the_seed) {
    auto a = world(1), b = world(2);
    drive(*a, {0.15, 0, 0.2}, 30.0);
    drive(*b, {0.15, 0, 0.2}, 30.0);
    const auto ta = a->gtPlanar(), oa = a->odometry().planar();
    const double err = std::hypot(ta.x - oa.x, ta.y - oa.y);
    EXPECT_GT(err, 0.005);
    EXPECT_LT(err, 0.5);  // 4.5 m walked: a few percent at most
    EXPECT_NE(a->odometry().planar().x, b->odometry().planar().x);
    // IMU: gravity on z while standing level-ish.
    EXPECT_NEAR(a->state().accel.z(), 9.81, 1.0);
}

TEST(Odometry, the_first_sweep_has_the_standing_robots_height_and_tilt_at_both_ends) {
    auto w = world(3, /*lidar=*/true);
    std::vector<LidarSweep> sweeps;
    w->setSink({.on_state = {}, .on_sweep = [&](const LidarSweep& s) { sweeps.push_back(s); }, .on_camera = {}});
    w->step(0.25);
    ASSERT_GE(sweeps.size(), 1u);
    const LidarSweep& s = sweeps.front();
    // The odometry frame has the true height, roll and pitch (the IMU knows them) from the start:
    // no 0.3 m jump inside the first sweep.
    for (const sitewalk::core::Pose3* odom : {&s.odom_start, &s.odom_middle, &s.odom_end}) {
        EXPECT_NEAR(odom->translation().z(), s.gt_base_start.translation().z(), 0.02);
        EXPECT_LT((odom->linear().col(2) - s.gt_base_start.linear().col(2)).norm(), 0.02);
    }
    EXPECT_GT(s.gt_base_start.translation().z(), 0.2);  // the robot stands
}
