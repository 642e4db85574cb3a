#include <gtest/gtest.h>

#include "robot/sim/camera_renderer.hpp"
#include "robot/sim/sim_mission.hpp"
#include "robot/sim/sim_sequence.hpp"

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
    // Frames are in capture order, carry poses and labels that agree with the visible ids.
    for (std::size_t i = 1; i < frames.size(); ++i) {
        EXPECT_GT(frames[i].frame.image.stamp, frames[i - 1].frame.image.stamp);
        ASSERT_TRUE(frames[i].frame.gt_pose.has_value());
        EXPECT_EQ(frames[i].frame.gt_unsafe.value(), !frames[i].frame.gt_visible_hazards.empty());
    }
    // Walking east from the start the robot faces the cord in the wet area (A4) at 13 m.
    EXPECT_GT(s.hazard_frames.count("A4"), 0u);
}
