#pragma once
// SlamSystem: the one object the autonomy worker drives, one call per LiDAR sweep.
// Mapping mode: odometry + keyframes + loop closure + pose graph + maps. Localization mode
// (after loadMap): tracks against the saved map without changing it, relocalizes when lost.
// Poses are of the robot base in the map frame (the base frame at the start of mapping).
// Not thread-safe: one thread calls it; other threads hand sweeps over via LatestSweepSlot.
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "core/slam/keyframe.hpp"
#include "core/slam/lidar_odometry.hpp"
#include "core/slam/occupancy_grid.hpp"
#include "core/slam/occupancy_grid_builder.hpp"
#include "core/slam/octomap_builder.hpp"
#include "core/slam/place_recognition.hpp"
#include "core/slam/point_map.hpp"
#include "core/slam/pose_graph.hpp"
#include "core/slam/trajectory.hpp"

namespace sitewalk::core::slam {

enum class SlamMode { Mapping, Localization };

struct SlamConfig {
    OdometryConfig odometry;
    Pose3 lidar_extrinsic = Pose3::Identity();  // base <- lidar
    double keyframe_distance = 0.5;              // m
    double keyframe_angle = 0.25;                // rad
    double keyframe_voxel = 0.1;                 // m, keyframe cloud thinning
    bool loop_closure = true;
    double loop_search_radius = 3.0;             // m, around the drifted estimate
    double loop_min_travel = 12.0;               // m travelled since the candidate
    int loop_submap_half = 3;                    // keyframes each side in the target submap
    PlaceConfig place;
    PoseGraphConfig graph;
    double odom_sigma_t = 0.02, odom_sigma_r = 0.005;  // per keyframe edge
    double loop_sigma_t = 0.05, loop_sigma_r = 0.01;
    double display_voxel = 0.1;                  // m, point map for display
    GridConfig grid;
    OctoMapConfig octomap;
    int relocalize_every = 5;                    // sweeps between relocalization tries when lost
};

struct SlamUpdate {
    bool processed = false;              // false: sweep skipped (see note)
    TrackingState state = TrackingState::Initializing;
    Timestamp stamp;                     // the time `pose` refers to
    Pose3 pose = Pose3::Identity();      // base, map frame
    double fitness = 0;
    bool keyframe_added = false;
    bool loop_closed = false;
    bool relocalized = false;
    std::uint64_t map_version = 0;
    std::string note;
};

struct SlamStats {
    std::size_t sweeps = 0, skipped = 0, keyframes = 0;
    int loops_accepted = 0, loops_rejected = 0, relocalizations = 0;
};

class SlamSystem {
public:
    explicit SlamSystem(const SlamConfig& config = {});

    // `odom_base`: the robot's own odometry (odom <- base) at the sweep stamp, optional.
    SlamUpdate processSweep(const PointCloud& sweep, const std::optional<Pose3>& odom_base = std::nullopt);

    SlamMode mode() const { return mode_; }
    TrackingState state() const { return state_; }
    const SlamStats& stats() const { return stats_; }
    Pose3 currentPose() const;
    // Base pose (map frame) at any time covered by the processed sweeps, interpolated.
    std::optional<Pose3> poseAt(Timestamp t) const;

    // Maps (mapping mode: built so far; localization mode: the loaded one).
    PointMapDelta mapDelta(std::uint64_t since_version) const { return point_map_.deltaSince(since_version); }
    std::uint64_t mapVersion() const { return point_map_.version(); }
    OccupancyGrid occupancyGrid() const;
    std::unique_ptr<octomap::OcTree> octoMap() const;
    std::vector<Pose3> keyframePoses() const;  // base, map frame

    // Writes map.pcd, map.bt and graph.json into `dir` (created if missing).
    bool saveMap(const std::filesystem::path& dir, std::string* error) const;
    // Loads a saved map and switches to localization mode; the robot is assumed at the
    // map's origin until a relocalization says otherwise.
    bool loadMap(const std::filesystem::path& dir, std::string* error);
    // Forces a relocalization attempt on the next sweep (operator says "kidnapped").
    void requestRelocalization() { relocalize_now_ = true; }

private:
    Pose3 correction(int keyframe) const;
    void addKeyframe(const OdometryResult& r);
    bool tryLoopClosure();
    void rebuildPointMap();
    bool tryRelocalize(const Points& frame, Timestamp stamp);

    SlamConfig config_;
    SlamMode mode_ = SlamMode::Mapping;
    LidarOdometry odometry_;
    PoseGraph graph_;
    std::vector<Keyframe> keyframes_;
    Trajectory trajectory_;
    PointMap point_map_;
    SlamStats stats_;
    TrackingState state_ = TrackingState::Initializing;
    std::optional<Pose3> last_odom_base_;
    double path_length_ = 0;
    Pose3 last_odom_pose_ = Pose3::Identity();
    bool relocalize_now_ = false;
    int lost_sweeps_ = 0;
    // Localization mode: the loaded map
    std::vector<Eigen::Vector3f> loaded_points_;
    std::vector<Pose3> loaded_places_;  // sensor poses of the saved keyframes
    std::shared_ptr<VoxelHashMap> place_map_;
};

// Hands sweeps from the link thread to the SLAM thread: a newer sweep replaces one that
// was not taken yet, and that drop is counted. Thread-safe.
class LatestSweepSlot {
public:
    struct Item {
        PointCloud sweep;
        std::optional<Pose3> odom_base;
    };
    void put(PointCloud sweep, std::optional<Pose3> odom_base = std::nullopt);
    std::optional<Item> take();
    std::size_t dropped() const;

private:
    mutable std::mutex mutex_;
    std::optional<Item> item_;
    std::size_t dropped_ = 0;
};

}  // namespace sitewalk::core::slam
