// `mission --nav` as the CLI runs it: SimMission with the navigation stack as its driver,
// fed by the simulated LiDAR; ground truth or SLAM localization.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "runtime/nav_motion_driver.hpp"
#include "core/nav/footprint.hpp"
#include "robot/sim/camera_renderer.hpp"
#include "robot/sim/mesh.hpp"
#include "robot/sim/scene_loader.hpp"
#include "robot/sim/scene_occupancy.hpp"
#include "robot/sim/sim_mission.hpp"

using namespace sitewalk;
using namespace sitewalk::robot::sim;
using runtime::NavDriverOptions;
using runtime::NavLocalization;
using runtime::NavMotionDriver;

namespace {

// Scene A's first leg, east along y ~ 2.9 (short, so SLAM runs stay fast).
Scene firstLeg() {
    Scene s = loadSceneByName("A");
    s.route = {{{5.0, 2.8, 0.0}, false, 0.0}, {{9.0, 3.0, 0.0}, false, 0.0}};
    return s;
}

// The beams that see the body's height band, 1 degree apart: lighter than the Helios-32.
LidarConfig lightLidar() {
    LidarConfig c;
    c.elevations_deg = {-30, -24, -19, -15, -12, -9, -7, -5, -3, -1, 1, 4, 8, 12};
    c.columns = 360;
    return c;
}

MissionConfig missionConfig(double seconds) {
    MissionConfig cfg;
    cfg.sim.camera_config.width = 64;
    cfg.sim.camera_config.height = 48;
    cfg.sim.camera_config.rate_hz = 0.2;
    cfg.sim.lidar_config = lightLidar();
    cfg.max_duration_s = seconds;
    return cfg;
}

// Wraps the nav driver: checks the true footprint against the world's geometry every cycle,
// tracks how far the robot moves, and can blind the LiDAR from a given time on.
class Watched : public MotionDriver {
public:
    Watched(std::unique_ptr<NavMotionDriver> inner, const Scene& world) : inner_(std::move(inner)) {
        truth_ = core::nav::costmapFromOccupancy(sceneOccupancy(world, 0.025));
    }
    sitewalk::robot::VelocityCommand update(const Input& in) override {
        if (!t0_) t0_ = in.stamp;
        now_ = in.stamp - *t0_;
        if (core::nav::footprintCollides(truth_, core::nav::Footprint{}, in.pose)) collided = true;
        if (last_ && blind_from_s >= 0 && now_ > blind_from_s + 2.0)
            moved_while_blind += std::hypot(in.pose.x - last_->x, in.pose.y - last_->y);
        last_ = in.pose;
        return inner_->update(in);
    }
    void onSweep(const LidarSweep& sweep) override {
        if (blind_from_s >= 0 && now_ >= blind_from_s) {
            LidarSweep blind = sweep;  // a LiDAR that stopped returning points
            blind.cloud.points.clear();
            blind.cloud.time_offset.clear();
            blind.cloud.intensity.clear();
            blind.cloud.ring.clear();
            inner_->onSweep(blind);
            return;
        }
        inner_->onSweep(sweep);
    }
    bool finished() const override { return inner_->finished(); }
    double progress() const override { return inner_->progress(); }
    std::string status() const override { return inner_->status(); }
    DriveOutcome outcome() const override { return inner_->outcome(); }
    const NavMotionDriver& nav() const { return *inner_; }

    bool collided = false;
    double blind_from_s = -1;
    double moved_while_blind = 0;

private:
    std::unique_ptr<NavMotionDriver> inner_;
    core::nav::Costmap2D truth_;
    std::optional<core::Timestamp> t0_;
    std::optional<core::Pose2> last_;
    double now_ = 0;
};

struct NavRun {
    MissionSummary summary;
    runtime::NavDriverStats stats;
    bool collided = false;
    double moved_while_blind = 0;
};

// Runs the mission in `world` with a nav driver that only knows `map` (the scene file).
NavRun runNav(const Scene& world, const Scene& map, NavLocalization loc, double seconds, double blind_from_s = -1,
              bool slam_map = false) {
    auto shared = std::make_shared<const Scene>(world);
    SimMission mission(shared, missionConfig(seconds));
    NavDriverOptions o;
    o.localization = loc;
    o.slam_map = slam_map;
    o.lidar_extrinsic = mission.world().lidarExtrinsic();
    o.start_pose = mission.world().gtBasePose();
    auto watched = std::make_unique<Watched>(std::make_unique<NavMotionDriver>(map, o), world);
    watched->blind_from_s = blind_from_s;
    Watched* w = watched.get();
    mission.setDriver(std::move(watched));
    NavRun r;
    r.summary = mission.run();
    r.stats = w->nav().stats();
    r.collided = w->collided;
    r.moved_while_blind = w->moved_while_blind;
    return r;
}

}  // namespace

TEST(NavDriver, an_obstacle_missing_from_the_map_is_seen_by_the_lidar_and_walked_around) {
    if (auto why = CameraRenderer::displayProblem()) FAIL() << *why;
    const Scene map = firstLeg();
    Scene world = map;  // a pallet stack on the line the map says is free
    SceneObject pallet;
    pallet.id = "unmapped_pallets";
    pallet.kind = "box";
    pallet.parts.push_back({makeBoxBetween({6.7, 2.55, 0.0}, {7.3, 3.25, 1.0}), {}});
    world.objects.push_back(pallet);
    const NavRun r = runNav(world, map, NavLocalization::GroundTruth, 150);
    EXPECT_TRUE(r.summary.route_completed) << r.summary.failure;
    EXPECT_EQ(r.summary.end, MissionEnd::RouteCompleted);
    EXPECT_EQ(r.summary.waypoints_reached, 2);
    EXPECT_FALSE(r.collided);
    EXPECT_GT(r.stats.replans, 0);  // the map alone would have walked straight through
    EXPECT_GT(r.stats.sweeps, 100);
}

TEST(NavDriver, with_slam_it_navigates_on_the_slam_pose_and_stays_close_to_the_truth) {
    if (auto why = CameraRenderer::displayProblem()) FAIL() << *why;
    const Scene scene = firstLeg();
    const NavRun r = runNav(scene, scene, NavLocalization::Slam, 150);
    EXPECT_TRUE(r.summary.route_completed) << r.summary.failure;
    EXPECT_FALSE(r.collided);
    EXPECT_GT(r.stats.pose_samples, 100);
    EXPECT_LT(r.stats.pose_error_max, 0.3) << "RMS " << r.stats.pose_error_rms;
    RecordProperty("pose_error_rms_m", std::to_string(r.stats.pose_error_rms));
    RecordProperty("pose_error_max_m", std::to_string(r.stats.pose_error_max));
}

TEST(NavDriver, mapping_as_it_goes_it_plans_on_the_slam_keyframe_map_and_reaches_the_goals) {
    if (auto why = CameraRenderer::displayProblem()) FAIL() << *why;
    const Scene scene = firstLeg();
    const NavRun r = runNav(scene, scene, NavLocalization::Slam, 150, -1, /*slam_map=*/true);
    EXPECT_TRUE(r.summary.route_completed) << r.summary.failure;
    EXPECT_FALSE(r.collided);
    EXPECT_GT(r.stats.map_rebuilds, 2);  // the map grew while it walked
    EXPECT_LT(r.stats.pose_error_max, 0.3);
}

TEST(NavDriver, when_slam_loses_tracking_the_robot_stops_and_the_mission_fails_honestly) {
    if (auto why = CameraRenderer::displayProblem()) FAIL() << *why;
    const Scene scene = firstLeg();
    const NavRun r = runNav(scene, scene, NavLocalization::Slam, 150, /*blind_from_s=*/12.0);
    EXPECT_GT(r.stats.slam_lost_sweeps, 0);
    EXPECT_GE(r.stats.localization_lost, 1);
    EXPECT_LT(r.moved_while_blind, 0.05);  // a little sway, no walking
    EXPECT_FALSE(r.summary.route_completed);
    EXPECT_EQ(r.summary.end, MissionEnd::NavigationFailed);
    EXPECT_NE(r.summary.failure.find("localization lost"), std::string::npos) << r.summary.failure;
    EXPECT_LT(r.summary.sim_seconds, 40.0);
}
