#include <gtest/gtest.h>

#include "robot/sim/camera_renderer.hpp"
#include "robot/sim/sim_mission.hpp"
#include "robot/sim/sim_sequence.hpp"

#include <memory>
#include <optional>

using namespace sitewalk::robot::sim;

TEST(SimMission, captures_frames_with_ground_truth_while_walking_the_route) {
    if (auto why = CameraRenderer::displayProblem()) FAIL() << *why;
    MissionConfig cfg;
    cfg.sim.lidar = false;
    cfg.sim.camera_config.width = 160;
    cfg.sim.camera_config.height = 90;
    cfg.sim.camera_config.rate_hz = 1;
    cfg.max_duration_s = 40;
    SimMission mission(loadSceneShared("A"), cfg);
    std::vector<SimCameraFrame> frames;
    int progress_calls = 0;
    mission.addFrameSink([&](const SimCameraFrame& f) { frames.push_back(f); });
    mission.setProgress([&](double p, const std::string&) {
        ++progress_calls;
        EXPECT_GE(p, 0.0);
        EXPECT_LE(p, 1.0);
    });
    const MissionSummary s = mission.run();
    EXPECT_FALSE(s.route_completed);  // 40 s is not enough for the whole route
    EXPECT_NEAR(s.sim_seconds, 40.0, 0.1);
    ASSERT_EQ(static_cast<int>(frames.size()), s.frames);
    EXPECT_NEAR(s.frames, 40, 1);
    EXPECT_GT(s.distance_m, 3.0);
    EXPECT_GT(progress_calls, 30);
    // Frames are in capture order; the truth's count of unsafe frames is the summary's.
    int unsafe = 0;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        if (i > 0) {
            EXPECT_GT(frames[i].frame.image.stamp, frames[i - 1].frame.image.stamp);
        }
        if (!frames[i].visible_hazards.empty()) ++unsafe;
    }
    EXPECT_EQ(unsafe, s.unsafe_frames);
    // Walking east from the start the robot faces the cord in the wet area (A4) at 13 m.
    EXPECT_GT(s.hazard_frames.count("A4"), 0u);
}

namespace {

// A driver that walks nowhere and gives up after a while, the way the navigation stack
// does when a waypoint is unreachable; it counts the LiDAR sweeps it is handed.
class GivingUpDriver : public MotionDriver {
public:
    sitewalk::robot::VelocityCommand update(const Input& in) override {
        if (!start_) start_ = in.stamp;
        if (in.stamp - *start_ >= 3.0) failed_ = true;
        if (!first_reached_ && in.stamp - *start_ >= 1.0) first_reached_ = in.stamp.seconds();
        return {};
    }
    bool finished() const override { return failed_; }
    double progress() const override { return first_reached_ ? 0.5 : 0.0; }
    void onSweep(const LidarSweep& s) override {
        ++sweeps;
        EXPECT_FALSE(s.cloud.points.empty());
    }
    DriveOutcome outcome() const override {
        DriveOutcome o;
        o.finished = failed_;
        o.failure = failed_ ? "waypoint 2 unreachable: blocked at (4.00, 2.50)" : "";
        o.waypoints = {{1, "gate", first_reached_.has_value(), first_reached_.value_or(-1)}, {2, "", false, -1}};
        return o;
    }
    int sweeps = 0;

private:
    std::optional<sitewalk::core::Timestamp> start_;
    std::optional<double> first_reached_;
    bool failed_ = false;
};

MissionConfig smallMission(double seconds) {
    MissionConfig cfg;
    cfg.sim.camera_config.width = 64;
    cfg.sim.camera_config.height = 48;
    cfg.sim.camera_config.rate_hz = 0.5;
    cfg.max_duration_s = seconds;
    return cfg;
}

}  // namespace

TEST(SimMission, a_driver_that_gives_up_ends_the_mission_as_failed_not_as_route_completed) {
    if (auto why = CameraRenderer::displayProblem()) FAIL() << *why;
    SimMission mission(loadSceneShared("A"), smallMission(60));
    auto driver = std::make_unique<GivingUpDriver>();
    GivingUpDriver* d = driver.get();
    mission.setDriver(std::move(driver));
    const MissionSummary s = mission.run();
    EXPECT_FALSE(s.route_completed);
    EXPECT_EQ(s.end, MissionEnd::NavigationFailed);
    EXPECT_STREQ(toString(s.end), "navigation_failed");
    EXPECT_EQ(s.failure, "waypoint 2 unreachable: blocked at (4.00, 2.50)");
    ASSERT_EQ(s.waypoints.size(), 2u);
    EXPECT_TRUE(s.waypoints[0].reached);
    EXPECT_EQ(s.waypoints[0].name, "gate");
    // Reached 1 s after walking began, which starts after the 1 s settle: ~2 s into the mission.
    EXPECT_NEAR(s.waypoints[0].reached_at_s, 2.0, 0.1);
    EXPECT_FALSE(s.waypoints[1].reached);
    EXPECT_EQ(s.waypoints_reached, 1);
    EXPECT_LT(s.sim_seconds, 10.0);  // it ended when the driver gave up, not at the time limit
    // The LiDAR (10 Hz) reached the driver all along.
    EXPECT_NEAR(d->sweeps, 10.0 * s.sim_seconds, 3.0);
}

TEST(SimMission, the_route_follower_reports_the_waypoints_it_reached_before_the_time_limit) {
    if (auto why = CameraRenderer::displayProblem()) FAIL() << *why;
    MissionConfig cfg = smallMission(45);
    cfg.sim.lidar = false;
    SimMission mission(loadSceneShared("A"), cfg);
    const MissionSummary s = mission.run();
    EXPECT_FALSE(s.route_completed);
    EXPECT_EQ(s.end, MissionEnd::TimeLimit);
    EXPECT_TRUE(s.failure.empty());
    ASSERT_FALSE(s.waypoints.empty());
    EXPECT_GE(s.waypoints_reached, 1);
    EXPECT_LT(s.waypoints_reached, static_cast<int>(s.waypoints.size()));
    EXPECT_TRUE(s.waypoints.front().reached);
    EXPECT_GT(s.waypoints.front().reached_at_s, 1.0);
    EXPECT_LT(s.waypoints.front().reached_at_s, 45.0);
    EXPECT_FALSE(s.waypoints.back().reached);
}
