// The odometry history: the pose at a sweep's firing times from the link's stamped states.
#include <gtest/gtest.h>

#include "runtime/odometry_history.hpp"

using namespace sitewalk;
using namespace sitewalk::runtime;

// The odometry at a sweep's firing times, from the link's stamped states.
TEST(OdometryHistory, interpolates_between_states_and_says_nothing_outside_what_it_saw) {
    using core::Timestamp;
    OdometryHistory h;
    EXPECT_FALSE(h.at(Timestamp::fromSeconds(1.0)).has_value()) << "no states yet";
    for (int i = 0; i <= 10; ++i)  // 50 Hz, 1 m/s along x
        h.add(Timestamp::fromSeconds(1.0 + 0.02 * i), core::toPose3(core::Pose2{0.02 * i, 0.0, 0.0}));
    h.add(Timestamp::fromSeconds(1.1), core::toPose3(core::Pose2{9, 9, 0}));  // out of order: ignored
    ASSERT_TRUE(h.at(Timestamp::fromSeconds(1.05)).has_value());
    EXPECT_NEAR(h.at(Timestamp::fromSeconds(1.05))->translation().x(), 0.05, 1e-9);
    EXPECT_NEAR(h.at(Timestamp::fromSeconds(1.2))->translation().x(), 0.2, 1e-9);
    EXPECT_NEAR(h.at(Timestamp::fromSeconds(1.23))->translation().x(), 0.2, 1e-9) << "just past the newest: the newest";
    EXPECT_FALSE(h.at(Timestamp::fromSeconds(1.5)).has_value()) << "far past the newest";
    EXPECT_FALSE(h.at(Timestamp::fromSeconds(0.9)).has_value()) << "before the oldest";

    // A sweep firing from 1.1 s to 1.2 s (per-point times): first, middle and last.
    core::PointCloud sweep;
    sweep.stamp = Timestamp::fromSeconds(1.1);
    for (int i = 0; i <= 10; ++i) {
        sweep.points.push_back(Eigen::Vector3f(1, 0, 0));
        sweep.time_offset.push_back(0.01f * static_cast<float>(i));
    }
    const SweepOdometry o = h.forSweep(sweep);
    ASSERT_TRUE(o.complete());
    EXPECT_NEAR(o.first->translation().x(), 0.1, 1e-6);
    EXPECT_NEAR(o.middle->translation().x(), 0.15, 1e-6);
    EXPECT_NEAR(o.last->translation().x(), 0.2, 1e-6);

    // A link that sends states with a gap (lost packets) gives nothing inside the gap.
    h.add(Timestamp::fromSeconds(2.0), core::toPose3(core::Pose2{1.0, 0.0, 0.0}));
    EXPECT_FALSE(h.at(Timestamp::fromSeconds(1.6)).has_value());
    // A clock that goes back further than a gap (a new link, a restarted robot) starts afresh.
    h.add(Timestamp::fromSeconds(0.1), core::Pose3::Identity());
    EXPECT_EQ(h.size(), 1u);
    // Old states are forgotten after keep_s.
    for (int i = 1; i <= 200; ++i) h.add(Timestamp::fromSeconds(0.1 + 0.02 * i), core::Pose3::Identity());
    EXPECT_FALSE(h.at(Timestamp::fromSeconds(0.5)).has_value());
    EXPECT_TRUE(h.at(Timestamp::fromSeconds(3.0)).has_value());
}
