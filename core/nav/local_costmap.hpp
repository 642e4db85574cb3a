#pragma once
// The rolling local costmap: a square window centred on the robot, rebuilt from the latest
// LiDAR sweep. Points in the height band the Go2's body sweeps through become obstacles;
// points on the robot itself are dropped. Everything else in the window is free: the global
// costmap knows the unknown space. Call from the autonomy thread.
#include "core/nav/costmap.hpp"
#include "core/nav/footprint.hpp"
#include "core/nav/inflation.hpp"
#include "core/types/point_cloud.hpp"
#include "core/types/pose.hpp"

namespace sitewalk::core::nav {

struct LocalCostmapConfig {
    double size = 8.0;          // m, side of the window
    double resolution = 0.05;   // m
    double min_height = 0.08;   // m above the floor: lower points are floor or noise
    double max_height = 0.60;   // m above the floor: the Go2 stands ~0.4 m plus the LiDAR
    double max_range = 6.0;     // m from the sensor
    double self_padding = 0.05; // m around the footprint: returns from the robot's own body
    Footprint footprint;
    InflationConfig inflation;
};

class LocalCostmap {
public:
    explicit LocalCostmap(LocalCostmapConfig config = {});

    const LocalCostmapConfig& config() const { return config_; }
    // Rebuilds the window around `robot` from `sweep` (sensor frame), placed in the map frame
    // by `map_from_sensor`. `floor_z` is the floor height in the map frame.
    void update(const PointCloud& sweep, const Pose3& map_from_sensor, const Pose2& robot, double floor_z = 0.0);
    // Same for a sweep taken while moving: each point is placed with the sensor pose at its
    // own time (per-point time offsets), interpolated between the sweep's first and last pose.
    void update(const PointCloud& sweep, const Pose3& map_from_sensor_start, const Pose3& map_from_sensor_end,
                const Pose2& robot, double floor_z = 0.0);
    // Forgets all obstacles (recovery "clear costmaps"); the next update brings them back.
    void clear();
    const Costmap2D& costmap() const { return map_; }
    int obstacleCells() const { return obstacle_cells_; }

private:
    // Poses for the points [first, last) of the sweep; `pose_of(i)` picks one per point.
    template <class PoseOf>
    void rebuild(const PointCloud& sweep, PoseOf&& pose_of, const Pose2& robot, double floor_z);

    LocalCostmapConfig config_;
    Inflator inflator_;
    Costmap2D map_;
    int obstacle_cells_ = 0;
};

// SLAM's x, y and heading with the height, roll and pitch the robot itself knows (IMU and
// legs), to place a sweep in the local costmap: the costmap takes one floor height for the
// whole sweep, and one degree of SLAM pitch would lift the floor 9 cm at 5 m, into the
// obstacle band.
Pose3 levelledPose(const Pose2& planar, const Pose3& odom);

}  // namespace sitewalk::core::nav
