#include "robot/go2/motion_keeper.hpp"

#include <gtest/gtest.h>

namespace sitewalk::robot::go2 {
namespace {

using Action = MotionKeeper::Action;
core::Timestamp at(double s) { return core::Timestamp::fromSeconds(s); }

TEST(MotionKeeper, idle_keeper_sends_nothing) {
    MotionKeeper k;
    EXPECT_EQ(k.tick(at(1)).action, Action::None);
    EXPECT_FALSE(k.nextDeadline());
}

TEST(MotionKeeper, new_command_is_sent_at_once_then_every_period) {
    MotionKeeper k({0.05, 0.25});
    k.command({0.1, 0, 0.2}, at(10));
    auto s = k.tick(at(10));
    ASSERT_EQ(s.action, Action::SendMove);
    EXPECT_DOUBLE_EQ(s.cmd.vx, 0.1);
    EXPECT_DOUBLE_EQ(s.cmd.yaw_rate, 0.2);
    EXPECT_EQ(k.tick(at(10.03)).action, Action::None);
    EXPECT_EQ(k.tick(at(10.05)).action, Action::SendMove);
    EXPECT_EQ(k.tick(at(10.08)).action, Action::None);
    EXPECT_EQ(k.tick(at(10.10)).action, Action::SendMove);
}

TEST(MotionKeeper, held_velocity_is_resent_while_commands_keep_coming) {
    MotionKeeper k({0.05, 0.25});
    int moves = 0;
    for (int ms = 0; ms <= 1000; ms += 5) {
        if (ms % 100 == 0) k.command({0.1, 0, 0}, at(ms * 1e-3));  // 10 Hz caller
        if (k.tick(at(ms * 1e-3)).action == Action::SendMove) ++moves;
    }
    EXPECT_GE(moves, 20);  // 20 Hz for 1 s
    EXPECT_LE(moves, 22);
}

TEST(MotionKeeper, stop_follows_the_hold_time_after_the_last_command_once) {
    MotionKeeper k({0.05, 0.25});
    k.command({0.1, 0, 0}, at(0));
    EXPECT_EQ(k.tick(at(0)).action, Action::SendMove);
    EXPECT_EQ(k.tick(at(0.2)).action, Action::SendMove);
    ASSERT_TRUE(k.nextDeadline());
    EXPECT_LE(k.nextDeadline()->seconds(), 0.25 + 1e-9);
    EXPECT_EQ(k.tick(at(0.25)).action, Action::SendStop);
    EXPECT_FALSE(k.holding());
    EXPECT_EQ(k.tick(at(0.3)).action, Action::None);
}

TEST(MotionKeeper, changed_velocity_goes_out_without_waiting_for_the_period) {
    MotionKeeper k({0.05, 0.25});
    k.command({0.1, 0, 0}, at(0));
    EXPECT_EQ(k.tick(at(0)).action, Action::SendMove);
    k.command({0.0, 0.1, 0}, at(0.01));
    auto s = k.tick(at(0.01));
    ASSERT_EQ(s.action, Action::SendMove);
    EXPECT_DOUBLE_EQ(s.cmd.vy, 0.1);
}

TEST(MotionKeeper, clear_drops_the_velocity_without_a_stop) {
    MotionKeeper k({0.05, 0.25});
    k.command({0.1, 0, 0}, at(0));
    k.clear();
    EXPECT_EQ(k.tick(at(0)).action, Action::None);
    EXPECT_EQ(k.tick(at(1)).action, Action::None);
}

TEST(MotionKeeper, a_stalled_caller_does_not_get_a_burst_of_moves) {
    MotionKeeper k({0.05, 10.0});
    k.command({0.1, 0, 0}, at(0));
    EXPECT_EQ(k.tick(at(0)).action, Action::SendMove);
    EXPECT_EQ(k.tick(at(1.0)).action, Action::SendMove);  // after a 1 s stall
    EXPECT_EQ(k.tick(at(1.001)).action, Action::None);
}

}  // namespace
}  // namespace sitewalk::robot::go2
