#pragma once
// The runtime's autonomy (Localization -> costmaps -> Navigation) as a simulator
// MotionDriver, a drop-in for robot::sim::RouteFollower in SimMission: the CLI's `mission
// --nav`, the navigation tests and benchmarks. Everything is in the scene's frame; the SLAM
// map frame (the base where mapping started) is tied to it by `start_pose`, where the robot
// was put down. Localization is SLAM on the sweeps (the robot's odometry carries its pose
// between sweeps; while SLAM is lost the robot stands) or, for the planner alone, the
// simulator's truth. The global costmap is SLAM's own grid or the scene's true occupancy.
// With `watch_collisions` the true footprint is checked against the scene every cycle, for
// the CLI's report (the robot never sees it). Runs on the mission's thread.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/nav/costmap.hpp"
#include "core/nav/mission_executor.hpp"
#include "robot/sim/motion_driver.hpp"
#include "robot/sim/scene.hpp"
#include "runtime/localization.hpp"
#include "runtime/navigation.hpp"

namespace sitewalk::runtime {

enum class NavLocalization { GroundTruth, Slam };

struct NavDriverOptions {
    core::nav::ExecutorConfig executor;
    core::nav::LocalCostmapConfig local;
    bool use_sweeps = true;                        // LiDAR into the local costmap
    NavLocalization localization = NavLocalization::GroundTruth;
    bool slam_map = false;                         // plan on SLAM's grid instead of the scene map
    core::Pose3 lidar_extrinsic = core::Pose3::Identity();  // base <- lidar
    core::slam::LidarProfile lidar = core::slam::LidarProfile::Spinning;
    // scene <- the SLAM map frame: the base at the start, or with a site's map to localize on,
    // where that map's frame lies in the scene (the site's first walk's start).
    core::Pose3 start_pose = core::Pose3::Identity();
    std::optional<core::nav::Mission> mission;     // what to run; default: the scene's route
    bool watch_collisions = false;                 // count cycles the true footprint touches the scene
};

// What the CLI reports besides the outcome.
struct NavDriverStats {
    int sweeps = 0;
    int replans = 0;
    int recoveries = 0;
    int localization_lost = 0;         // times the executor lost its pose
    int slam_lost_sweeps = 0;          // sweeps SLAM reported TrackingState::Lost
    double slam_cpu_ms_median = 0;     // per sweep, thread CPU time
    // SLAM pose against ground truth along the route, at each processed sweep (m, rad).
    double pose_error_rms = 0, pose_error_max = 0, pose_error_final = 0, yaw_error_max = 0;
    int pose_samples = 0;
    int map_rebuilds = 0;
    double map_rebuild_cpu_ms_median = 0;  // SLAM grid + costmap, thread CPU time
    // With watch_collisions: control cycles the true footprint touched the scene's geometry.
    int collision_cycles = 0;
    std::optional<core::Pose2> first_collision;
};

class NavMotionDriver : public robot::sim::MotionDriver {
public:
    explicit NavMotionDriver(const robot::sim::Scene& scene, core::nav::ExecutorConfig config = {});
    NavMotionDriver(const robot::sim::Scene& scene, NavDriverOptions options);
    ~NavMotionDriver() override;

    robot::VelocityCommand update(const Input& in) override;
    void onSweep(const robot::sim::LidarSweep& sweep) override;
    bool finished() const override;
    double progress() const override;
    std::string status() const override;
    robot::sim::DriveOutcome outcome() const override;

    const core::nav::MissionExecutor& executor() const { return nav_.executor(); }
    NavDriverStats stats() const;
    // SLAM, when the driver localizes with it (the map and the pose the robot believed).
    const Localization* localization() const { return slam_.get(); }
    // With SLAM: localize on a saved map (a site's) instead of mapping; false with a sentence.
    bool loadMap(const std::filesystem::path& dir, std::string* error);

private:
    NavDriverOptions options_;
    double floor_z_ = 0;
    Navigation nav_;
    std::unique_ptr<Localization> slam_;
    std::vector<double> reached_at_;   // per waypoint, robot clock s (-1 not yet)
    std::string last_event_;
    NavDriverStats stats_;
    std::vector<double> slam_ms_, pose_err_, rebuild_ms_;
    std::optional<core::nav::Costmap2D> truth_;  // watch_collisions: the scene at 2.5 cm
};

}  // namespace sitewalk::runtime
