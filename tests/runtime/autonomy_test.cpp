// The runtime's localization and navigation, the parts both programs run, on a synthetic room.
#include <gtest/gtest.h>

#include "runtime/localization.hpp"
#include "runtime/navigation.hpp"
#include "tests/runtime/room.hpp"

using namespace sitewalk;
using namespace sitewalk::runtime;

namespace {
core::Timestamp at(double s) { return core::Timestamp::fromSeconds(s); }
}  // namespace

// The robot walks 1.5 m and turns a little; its odometry over-reads by 4 % and drifts sideways.
// SLAM's correction places the odometry back where the walls say it is. (The odometry at
// arrival only: with the odometry at the firing times SLAM trusts this synthetic room's
// odometry more and ends 0.1 m short; the worker test below holds that to 0.15 m.)
TEST(Localization, corrects_drifting_odometry_and_gives_a_costmap_at_most_every_two_seconds) {
    Localization loc;
    EXPECT_FALSE(loc.tracking());
    EXPECT_FALSE(loc.mapPose(core::Pose3::Identity())) << "no pose before the first sweep";
    int costmaps = 0;
    double last_costmap = -10;
    for (int i = 0; i < 30; ++i) {
        const double t = 1.0 + 0.1 * i;
        const core::Pose3 truth = core::toPose3(core::Pose2{0.05 * i, 0.0, 0.01 * i});
        const core::Pose3 odom = core::toPose3(core::Pose2{0.052 * i, 0.001 * i, 0.01 * i});
        const LocalizationUpdate u = loc.onSweep(test::roomSweep(truth, at(t), false), SweepOdometry{}, odom);
        EXPECT_FALSE(u.with_odometry);
        EXPECT_TRUE(u.tracking) << "sweep " << i << ": " << u.slam.note;
        if (auto costmap = loc.costmapIfDue(at(t))) {
            ++costmaps;
            EXPECT_GE(t - last_costmap, 2.0 - 1e-9);
            last_costmap = t;
            EXPECT_GT(costmap->width(), 100) << "the room at 5 cm";
        }
    }
    EXPECT_EQ(loc.sweeps(), 30);
    EXPECT_EQ(loc.sweepsWithOdometry(), 0);
    EXPECT_EQ(costmaps, 2) << "at 1.0 s and 3.0 s of a 2.9 s walk";
    const core::Pose3 last_odom = core::toPose3(core::Pose2{0.052 * 29, 0.001 * 29, 0.29});
    const auto pose = loc.mapPose(last_odom);
    ASSERT_TRUE(pose);
    EXPECT_NEAR(pose->translation().x(), 0.05 * 29, 0.03) << "the odometry said " << 0.052 * 29;
    EXPECT_NEAR(pose->translation().y(), 0.0, 0.03);
}

// With the odometry at the firing times SLAM takes it (deskew, the IMU's "up"); a sweep of
// nothing leaves the pose as it was; a pose with no odometry at all places nothing.
TEST(Localization, takes_the_odometry_at_the_firing_times_and_keeps_its_pose_over_an_empty_sweep) {
    Localization loc;
    const core::Pose3 odom = core::Pose3::Identity();
    const LocalizationUpdate first = loc.onSweep(test::roomSweep(odom, at(1.0)), SweepOdometry{odom, odom, odom});
    EXPECT_TRUE(first.with_odometry);
    EXPECT_TRUE(first.tracking);
    EXPECT_EQ(loc.sweepsWithOdometry(), 1);
    core::PointCloud empty;
    empty.stamp = at(1.1);
    const LocalizationUpdate skipped = loc.onSweep(empty, SweepOdometry{}, odom);
    EXPECT_FALSE(skipped.slam.processed);
    EXPECT_TRUE(loc.tracking()) << "one empty sweep does not lose the robot";
    // Without any odometry a pose cannot be tied to the robot's motion: nothing is placed.
    Localization blind;
    EXPECT_FALSE(blind.onSweep(test::roomSweep(odom, at(1.0)), SweepOdometry{}).tracking);
}

TEST(Navigation, waits_for_a_map_then_plans_and_stops_when_localization_is_lost) {
    Navigation nav;
    core::nav::Mission m = core::nav::Mission::toGoal({2.0, 0.0, 0.0}, false);
    ASSERT_TRUE(nav.start(m));
    nav.setCorrection(core::Pose3::Identity());
    core::nav::ExecutorOutput out = nav.tick(at(1.0), core::Pose3::Identity());
    EXPECT_TRUE(out.events.empty()) << "no map yet: it waits";
    EXPECT_FALSE(nav.hasMap());

    // A free 2 x 2 m map around the start; the goal at 2 m lies beyond it.
    auto map = std::make_shared<core::nav::Costmap2D>(40, 40, 0.05, Eigen::Vector2d(-1, -1), core::nav::kFreeCost);
    nav.setGlobalCostmap(map);
    ASSERT_TRUE(nav.hasMap());
    bool planned = false;
    for (int i = 0; i < 10 && !planned; ++i) {
        out = nav.tick(at(1.1 + 0.05 * i), core::Pose3::Identity());
        for (const auto& e : out.events) planned |= e.type == core::nav::MissionEvent::Type::PathPlanned;
    }
    EXPECT_TRUE(planned) << "through the unknown cells added round the goal";
    EXPECT_FALSE(nav.path().empty());

    nav.setCorrection(std::nullopt);  // SLAM lost
    bool lost = false;
    for (int i = 0; i < 10; ++i) {
        out = nav.tick(at(2.0 + 0.05 * i), core::Pose3::Identity());
        for (const auto& e : out.events) lost |= e.type == core::nav::MissionEvent::Type::LocalizationLost;
        if (lost) {
            EXPECT_EQ(out.cmd.vx, 0.0);
            EXPECT_EQ(out.cmd.yaw_rate, 0.0);
        }
    }
    EXPECT_TRUE(lost);
}

TEST(Navigation, grows_the_map_to_cover_every_waypoint_cell_for_cell) {
    auto map = std::make_shared<core::nav::Costmap2D>(20, 20, 0.05, Eigen::Vector2d(0, 0), core::nav::kFreeCost);
    core::nav::Mission m;
    m.waypoints.push_back({{3.0, -1.0, 0.0}, false, {}, {}});
    const auto grown = coverWaypoints(map, m, 1.0);
    ASSERT_NE(grown, map);
    EXPECT_LE(grown->origin().y(), -2.0 + 1e-9);
    EXPECT_GE(grown->origin().x() + grown->resolution() * grown->width(), 4.0 - 1e-9);
    // The old cells keep their cost at the same place.
    const Eigen::Vector2d p(0.52, 0.52);
    const int ox = static_cast<int>((p.x() - grown->origin().x()) / grown->resolution());
    const int oy = static_cast<int>((p.y() - grown->origin().y()) / grown->resolution());
    EXPECT_EQ(grown->data()[grown->index(ox, oy)], core::nav::kFreeCost);
    EXPECT_EQ(grown->data()[grown->index(grown->width() - 1, 0)], core::nav::kUnknownCost);
    EXPECT_EQ(coverWaypoints(map, core::nav::Mission{}, 1.0), map) << "nothing to cover";
}
