#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/nav/controller.hpp"
#include "core/nav/inflation.hpp"
#include "core/nav/path_smoother.hpp"

using namespace sitewalk::core;
using namespace sitewalk::core::nav;

namespace {

Pose2 step(const Pose2& p, const VelocityCommand& c, double dt) {
    const double cs = std::cos(p.yaw), sn = std::sin(p.yaw);
    return {p.x + (cs * c.vx - sn * c.vy) * dt, p.y + (sn * c.vx + cs * c.vy) * dt, wrapAngle(p.yaw + c.yaw_rate * dt)};
}

Path lPath() { return resamplePath({{0, 0}, {2, 0}, {2, 2}}, 0.05); }

double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    return (p - (a + t * (b - a))).norm();
}

}  // namespace

TEST(Controller, converges_to_the_goal_along_an_l_shaped_path_within_the_limits) {
    PathFollower f;
    f.setPath(lPath(), M_PI / 2);
    Pose2 pose{0, -0.1, 0.3};
    double max_dev = 0;
    ControlOutput out;
    int ticks = 0;
    for (; ticks < 20 * 120; ++ticks) {
        out = f.compute(pose, nullptr, 0.05);
        if (out.status == ControlStatus::GoalReached) break;
        EXPECT_LE(std::hypot(out.cmd.vx, out.cmd.vy), 0.15 + 1e-9);
        EXPECT_LE(std::abs(out.cmd.yaw_rate), 1.0 + 1e-9);
        pose = step(pose, out.cmd, 0.05);
        const Eigen::Vector2d p(pose.x, pose.y);
        if (pose.x > 0.3) {  // past the start offset
            const double d = std::min(distanceToSegment(p, {0, 0}, {2, 0}), distanceToSegment(p, {2, 0}, {2, 2}));
            max_dev = std::max(max_dev, d);
        }
    }
    ASSERT_EQ(out.status, ControlStatus::GoalReached);
    EXPECT_LT(std::hypot(pose.x - 2, pose.y - 2), 0.1 + 1e-9);
    EXPECT_LT(std::abs(wrapAngle(pose.yaw - M_PI / 2)), 0.13);
    EXPECT_LT(max_dev, 0.3);
    EXPECT_GT(ticks, 20 * 4.0 / 0.15 * 0.9);  // 4 m at no more than 0.15 m/s
}

TEST(Controller, slows_down_approaching_the_goal) {
    PathFollower f;
    f.setPath(resamplePath({{0, 0}, {3, 0}}, 0.05));
    Pose2 pose{0, 0, 0};
    double cruise = 0;
    for (int i = 0; i < 20 * 60; ++i) {
        const ControlOutput out = f.compute(pose, nullptr, 0.05);
        if (out.status == ControlStatus::GoalReached) break;
        if (pose.x > 1.0 && pose.x < 2.0) cruise = std::max(cruise, out.cmd.vx);
        if (pose.x > 2.85) {
            EXPECT_LT(out.cmd.vx, 0.6 * cruise);
        }
        pose = step(pose, out.cmd, 0.05);
    }
    EXPECT_NEAR(cruise, 0.15, 1e-6);
    EXPECT_NEAR(pose.x, 3.0, 0.1);
}

TEST(Controller, uses_configured_limits) {
    ControllerConfig cfg;
    cfg.max_linear = 0.5;
    cfg.max_accel = 100;
    PathFollower f(cfg);
    f.setPath(resamplePath({{0, 0}, {5, 0}}, 0.05));
    const ControlOutput out = f.compute({0, 0, 0}, nullptr, 0.05);
    EXPECT_NEAR(out.cmd.vx, 0.5, 1e-9);
}

TEST(Controller, stops_before_an_obstacle_on_the_path_and_never_touches_it) {
    Costmap2D local(120, 80, 0.05, {-1, -2});
    for (int y = 30; y < 50; ++y) local.set(60, y, kLethalCost);  // a wall across the path at x = 2.0
    Inflator().inflate(local);
    PathFollower f;
    f.setPath(resamplePath({{0, 0}, {4, 0}}, 0.05));
    Pose2 pose{0, 0, 0};
    ControlOutput out;
    bool saw_blocked_path = false;
    for (int i = 0; i < 20 * 40; ++i) {
        out = f.compute(pose, &local, 0.05);
        saw_blocked_path |= out.path_blocked;
        pose = step(pose, out.cmd, 0.05);
        ASSERT_FALSE(footprintCollides(local, f.config().footprint, pose));
    }
    EXPECT_TRUE(saw_blocked_path);
    EXPECT_EQ(out.status, ControlStatus::Blocked);
    EXPECT_TRUE(out.cmd.isZero());
    EXPECT_GT(pose.x, 1.2);  // it got close before stopping
    EXPECT_NEAR(out.blocked_at.x(), pose.x + 0.05, 0.3);
}

TEST(Controller, slows_down_beside_obstacles) {
    Costmap2D local(200, 80, 0.05, {-1, -2});
    for (int x = 60; x < 140; ++x) local.set(x, 29, kLethalCost);  // a wall 0.55 m to the right, x in [2, 6)
    Inflator({0.35, 1.0, 3.0}).inflate(local);
    PathFollower f;
    f.setPath(resamplePath({{0, 0}, {8, 0}}, 0.05));
    Pose2 pose{0, 0, 0};
    double open = 0, beside = 1;
    for (int i = 0; i < 20 * 120; ++i) {
        const ControlOutput out = f.compute(pose, &local, 0.05);
        if (out.status == ControlStatus::GoalReached) break;
        if (pose.x > 0.8 && pose.x < 1.0) open = out.cmd.vx;
        if (pose.x > 3.0 && pose.x < 5.0) beside = std::min(beside, out.cmd.vx);
        pose = step(pose, out.cmd, 0.05);
    }
    EXPECT_GT(open, 0.14);
    EXPECT_LT(beside, 0.8 * open);
    EXPECT_GT(beside, 0.0);
    EXPECT_NEAR(pose.x, 8.0, 0.1);
}

TEST(Controller, clamps_limits_above_what_the_robot_accepts) {
    ControllerConfig cfg;
    cfg.max_linear = 5.0;
    cfg.max_yaw_rate = 20.0;
    cfg.max_accel = 100;
    PathFollower f(cfg);
    EXPECT_DOUBLE_EQ(f.config().max_linear, kRobotMaxLinear);
    EXPECT_DOUBLE_EQ(f.config().max_yaw_rate, kRobotMaxYawRate);
    f.setPath(resamplePath({{0, 0}, {20, 0}}, 0.05));
    const ControlOutput out = f.compute({0, 0, 0}, nullptr, 0.05);
    EXPECT_NEAR(out.cmd.vx, kRobotMaxLinear, 1e-9);
    EXPECT_DOUBLE_EQ(ControllerConfig{}.max_linear, 0.15);  // the paper's defaults stay
    EXPECT_DOUBLE_EQ(ControllerConfig{}.max_yaw_rate, 1.0);
}
