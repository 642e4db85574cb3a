#pragma once
// Navigation as both programs run it: the core/nav MissionExecutor on the robot's
// odometry placed in the navigation frame by localization's correction, planning on a
// global costmap (SLAM's, or a known site map) grown to cover every waypoint, with a
// rolling local costmap from the newest sweep so obstacles the map does not have (a worker,
// a moved pallet) make it replan or stop. While localization is lost the executor gets no
// pose and the robot stands. Everything here is in one frame, the navigation frame: the
// SLAM map frame in the console, the site's frame in the CLI.
// Plain class, one thread at a time (the CLI's mission loop, the console's mission worker).
#include <memory>
#include <optional>
#include <vector>

#include "core/nav/costmap.hpp"
#include "core/nav/local_costmap.hpp"
#include "core/nav/mission_executor.hpp"
#include "core/slam/occupancy_grid_builder.hpp"
#include "runtime/odometry_history.hpp"

namespace sitewalk::runtime {

// Planning on a map that grows as the robot walks: through unknown space, and a waypoint on
// a mapped obstacle (a few noisy points, a cell of drift) approached at the nearest free
// cell instead of failing the route.
core::nav::ExecutorConfig growingMapExecutorConfig();

struct NavigationConfig {
    core::nav::ExecutorConfig executor = growingMapExecutorConfig();
    core::nav::LocalCostmapConfig local;
    bool use_sweeps = true;     // LiDAR into the local costmap
    // The base origin's height above the floor under the robot: the local costmap's floor
    // is taken there, so a drifting map height never lifts the floor into the obstacle band.
    double base_height = -core::slam::GridConfig{}.floor_z;
    double cover_margin = 2.0;  // m of unknown space added round waypoints beyond the map
};

class Navigation {
public:
    explicit Navigation(NavigationConfig config = {});

    // Where the robot's odometry sits in the navigation frame; nothing while lost.
    void setCorrection(const std::optional<core::Pose3>& nav_from_odom) { nav_from_odom_ = nav_from_odom; }
    const std::optional<core::Pose3>& correction() const { return nav_from_odom_; }
    // The inflated global costmap in the navigation frame (kept as given for display; the
    // executor plans on it grown to cover the mission's waypoints).
    void setGlobalCostmap(std::shared_ptr<const core::nav::Costmap2D> global);
    bool hasMap() const { return planning_map_ != nullptr; }

    // A sweep (sensor frame) into the local costmap, placed by the correction and the
    // odometry at its first and last firing (or, without them, at `odom_at_arrival`).
    void onSweep(const core::PointCloud& sweep, const SweepOdometry& motion, const core::Pose3& odom_at_arrival,
                 const core::Pose3& lidar_extrinsic);
    // The same with the sensor's poses already known (the simulator's truth, for tests and
    // benchmarks of the planner alone); `floor_z` in the navigation frame.
    void onPlacedSweep(const core::PointCloud& sweep, const core::Pose3& nav_from_sensor_start,
                       const core::Pose3& nav_from_sensor_end, double floor_z);

    // One control cycle on the robot's clock. Without a map yet it waits (no command, no
    // event). `pose`: the base in the navigation frame; the overload places the odometry.
    core::nav::ExecutorOutput tick(core::Timestamp now, const core::Pose3& odom_base);
    core::nav::ExecutorOutput tick(core::Timestamp now, const std::optional<core::Pose2>& pose);

    bool start(const core::nav::Mission& mission);
    bool goTo(const core::Pose2& goal, bool use_yaw);
    void pause() { exec_.pause(); }
    void resume() { exec_.resume(); }
    void abort() { exec_.abort(); }
    void setSpeedLimits(double linear, double yaw_rate) { exec_.setSpeedLimits(linear, yaw_rate); }
    // Forgets maps and the correction (a new robot, a new map).
    void reset();

    bool active() const;  // running or paused
    const core::nav::MissionExecutor& executor() const { return exec_; }
    const core::nav::LocalCostmap& localCostmap() const { return local_; }
    // The planned path (navigation frame), empty when no mission runs.
    std::vector<Eigen::Vector3d> path() const;

private:
    void coverMission();

    NavigationConfig config_;
    core::nav::MissionExecutor exec_;
    core::nav::LocalCostmap local_;
    bool have_local_ = false;
    std::shared_ptr<const core::nav::Costmap2D> global_, planning_map_;
    std::optional<core::Pose3> nav_from_odom_;
};

// `map` grown with unknown cells to cover every waypoint of `mission` by `margin`, so a
// waypoint not mapped yet is planned towards through unexplored space, not "off the map".
std::shared_ptr<const core::nav::Costmap2D> coverWaypoints(std::shared_ptr<const core::nav::Costmap2D> map,
                                                           const core::nav::Mission& mission, double margin);

}  // namespace sitewalk::runtime
