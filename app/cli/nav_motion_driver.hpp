#pragma once
// The navigation stack as a simulator MotionDriver: a drop-in for robot::sim::RouteFollower
// in SimMission. Each LiDAR sweep rebuilds the rolling local costmap, so obstacles the map
// does not have (a worker, a moved pallet) make it replan or stop. Localization is either
// the simulator's ground truth (default) or SLAM: core/slam's SlamSystem runs on the sweeps
// and the executor gets its pose (carried forward between sweeps by the robot's odometry);
// while SLAM reports tracking lost the executor gets no pose and the robot stands. The global
// costmap is the scene's ground-truth occupancy, or with `slam_map` SlamSystem's own
// occupancy grid (keyframes at their loop-corrected poses, the floor taken under each
// keyframe; unknown space allowed). The SLAM map frame is the base where mapping started;
// `start_pose` (where the robot was put down on the site) ties it to the scene.
// With `watch_collisions` the true footprint is checked against the scene's geometry every
// cycle (the simulator's ground truth; the robot does not use it), for the CLI's report.
// Runs on the mission's thread; the outcome says which waypoints were reached and why not.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/nav/costmap.hpp"
#include "core/nav/global_costmap.hpp"
#include "core/nav/local_costmap.hpp"
#include "core/nav/mission_executor.hpp"
#include "core/slam/preprocessing.hpp"
#include "robot/sim/motion_driver.hpp"
#include "robot/sim/scene.hpp"

namespace sitewalk::core::slam {
class SlamSystem;
}

namespace sitewalk::cli {

enum class NavLocalization { GroundTruth, Slam };

struct NavDriverOptions {
    core::nav::ExecutorConfig executor;
    core::nav::LocalCostmapConfig local;
    bool use_sweeps = true;                        // LiDAR into the local costmap
    NavLocalization localization = NavLocalization::GroundTruth;
    bool slam_map = false;                         // plan on SLAM's grid instead of the scene map
    core::Pose3 lidar_extrinsic = core::Pose3::Identity();  // base <- lidar
    core::Pose3 start_pose = core::Pose3::Identity();       // scene <- base at the start
    double map_rebuild_period = 2.0;               // s between global costmaps from SLAM's grid
    // How fast the grid's obstacle band rises with range (m per m). SLAM's pitch drifts a
    // degree or so on a walk (its height ~9 cm in the first 20 s of scene A), and at core's
    // 1.5 cm/m the LiDAR's floor rings 3-4 m ahead became obstacles (scene A seed 1, B seed 2).
    double slam_grid_floor_slope = 0.03;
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

    const core::nav::MissionExecutor& executor() const { return exec_; }
    NavDriverStats stats() const;
    // The scene's route as a mission: `face` keeps the heading, dwell becomes a pause.
    static core::nav::Mission routeMission(const robot::sim::Scene& scene);

private:
    std::optional<core::Pose2> slamPoseNow(const core::Pose3& odom_now) const;
    void rebuildGlobalFromSlam(double now_s);

    NavDriverOptions options_;
    Eigen::AlignedBox2d site_;
    double floor_z_ = 0;
    core::nav::Costmap2D global_;
    core::nav::LocalCostmap local_;
    bool have_local_ = false;
    core::nav::MissionExecutor exec_;
    std::vector<double> reached_at_;   // per waypoint, robot clock s (-1 not yet)
    std::string last_event_;
    NavDriverStats stats_;

    // SLAM
    std::unique_ptr<core::slam::SlamSystem> slam_;
    core::nav::GlobalCostmapBuilder global_builder_;
    bool tracking_ = false;            // SLAM has a usable pose
    core::Pose3 map_from_base_;        // SLAM pose at slam_stamp_
    core::Pose3 odom_at_slam_;         // robot odometry at slam_stamp_
    double last_rebuild_s_ = -1e9;
    std::size_t keyframes_at_rebuild_ = 0;
    std::vector<double> slam_ms_, pose_err_, rebuild_ms_;
    std::optional<core::nav::Costmap2D> truth_;  // watch_collisions: the scene at 2.5 cm
};

}  // namespace sitewalk::cli
