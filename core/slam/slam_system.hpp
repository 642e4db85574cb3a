#pragma once
// SlamSystem: the one object the autonomy worker drives, one call per LiDAR sweep.
// Mapping mode: odometry + keyframes + loop closure + pose graph + maps. Localization mode
// (after loadMap): tracks against the saved map without changing it, relocalizes when lost.
// Poses are of the robot base in the map frame (the base frame at the start of mapping).
// Not thread-safe: one thread calls it; other threads hand sweeps over via LatestSweepSlot.
#include <deque>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "core/slam/keyframe.hpp"
#include "core/slam/lidar_odometry.hpp"
#include "core/slam/loop_closure.hpp"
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
    // The odometry poses processSweep is given are an IMU's attitude only (the Unitree L1's
    // own IMU, no leg odometry): their rotations turn and level the sweeps, their
    // translations are not used (MotionHints::attitude_only).
    bool odometry_attitude_only = false;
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
    // ... growing with the edge's turn: LiDAR odometry loses most heading in turns, and edges
    // as stiff as straight ones made the pose graph switch off the right loops that correct it.
    double odom_sigma_r_per_rad = 0.1, odom_sigma_t_per_rad = 0.1;
    double loop_sigma_t = 0.05, loop_sigma_r = 0.01;
    // Roll and pitch of a loop edge (about the current sensor's level axes); the heading has
    // loop_sigma_r. See docs/BENCHMARKS.md for why it is not weaker.
    double loop_sigma_tilt = 0.01;
    double display_voxel = 0.1;                  // m, point map for display
    GridConfig grid;
    OctoMapConfig octomap;
    int relocalize_every = 5;                    // sweeps between relocalization tries when lost
    // Localization mode: a pose change faster than this between two sweeps is a kidnap (a
    // corridor's saved map matches a sweep almost anywhere, so fitness alone misses it).
    double jump_translation = 0.3, jump_speed = 1.5;  // m, plus m/s times the gap
    double jump_rotation = 0.3, jump_turn_rate = 3.0; // rad, plus rad/s times the gap
    // Loop closure details; its search_radius, min_travel and submap_half are taken from
    // loop_search_radius, loop_min_travel and loop_submap_half above.
    LoopConfig loop;
    // Memory stays bounded on long runs: keyframe clouds are range-capped, and a keyframe
    // taken where an older one already holds a cloud keeps only its pose.
    double keyframe_max_range = 20.0;            // m
    double keyframe_redundant_distance = 0.75;   // m
    double keyframe_redundant_angle = 0.6;       // rad
    // Hard cap on the points all keyframe clouds hold together (24 bytes each): past it, the
    // cloud of the keyframe with the nearest other cloud is dropped (it keeps its pose).
    std::size_t keyframe_points_budget = 1000000;
    int lost_after_skips = 10;                   // unusable sweeps in a row before tracking is lost
    int mapping_relocalize_tries = 3;            // mapping mode: tries against the own map, then a new local map
    double break_sigma_t = 10.0, break_sigma_r = 1.0;  // edge across a lost stretch that was not relocalized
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
    // Loop candidates checked, and why the failing ones failed (loops_rejected counts the
    // pose graph's rejections of loops that passed these checks)
    int loop_candidates = 0, loops_poor_match = 0, loops_no_overlap = 0, loops_inconsistent = 0, loops_degenerate = 0;
    int loops_by_descriptor = 0;   // accepted loops found by Scan Context (not by proximity)
    int tracking_lost = 0;         // times tracking was lost
    int map_breaks = 0;            // mapping mode: lost stretches bridged by a weak edge
};

// How big the maps are (for memory checks on long runs).
struct SlamMapSizes {
    std::size_t keyframes = 0, keyframe_clouds = 0, keyframe_points = 0;
    std::size_t point_map_voxels = 0, local_map_voxels = 0, local_map_points = 0;
    std::size_t trajectory_samples = 0, graph_edges = 0, descriptors = 0;
};

class SlamSystem {
public:
    explicit SlamSystem(const SlamConfig& config = {});

    // `odom_base`: the robot's own odometry (odom <- base) at the sweep stamp, optional.
    SlamUpdate processSweep(const PointCloud& sweep, const std::optional<Pose3>& odom_base = std::nullopt);
    // The same with the odometry at the sweep's first and last firing as well (odom <- base):
    // the motion during the sweep then deskews it (the gait pitches the body several degrees
    // per second, which the velocity of the previous sweeps does not predict). The odometry
    // frame must be level (z up, as the robot's IMU keeps it): its roll and pitch hold the map's,
    // and `odom_base` must then be at the sweep's middle (SlamUpdate::stamp).
    SlamUpdate processSweep(const PointCloud& sweep, const std::optional<Pose3>& odom_base,
                            const std::optional<Pose3>& odom_first, const std::optional<Pose3>& odom_last);

    SlamMode mode() const { return mode_; }
    TrackingState state() const { return state_; }
    const SlamStats& stats() const { return stats_; }
    Pose3 currentPose() const;
    // Base pose (map frame) at any time covered by the processed sweeps, interpolated.
    std::optional<Pose3> poseAt(Timestamp t) const;
    // The same from the odometry alone, without loop-closure corrections (for comparisons).
    std::optional<Pose3> odometryPoseAt(Timestamp t) const;

    // Maps (mapping mode: built so far; localization mode: the loaded one).
    PointMapDelta mapDelta(std::uint64_t since_version) const { return point_map_.deltaSince(since_version); }
    std::uint64_t mapVersion() const { return point_map_.version(); }
    OccupancyGrid occupancyGrid() const;
    std::unique_ptr<octomap::OcTree> octoMap() const;
    std::vector<Pose3> keyframePoses() const;  // base, map frame
    std::vector<Timestamp> keyframeStamps() const;  // per keyframe (== pose-graph node)
    SlamMapSizes mapSizes() const;
    const PoseGraph& poseGraph() const { return graph_; }

    // Writes map.pcd, map.bt, graph.json and the occupancy grid (map.pgm + map.yaml, the ROS
    // map_server format) into `dir` (created if missing).
    bool saveMap(const std::filesystem::path& dir, std::string* error) const;
    // Loads a saved map and switches to localization mode; the robot is assumed at the
    // map's origin until a relocalization says otherwise.
    bool loadMap(const std::filesystem::path& dir, std::string* error);
    // Forces a relocalization attempt on the next sweep (operator says "kidnapped").
    void requestRelocalization() { relocalize_now_ = true; }

private:
    Pose3 correction(int keyframe) const;
    void addKeyframe(const OdometryResult& r);
    // Back end (slam_system_loops.cpp): a new keyframe's loop search waits in a queue and
    // one candidate is checked per sweep, so no sweep pays for several ICP checks; after a
    // loop the display map is rebuilt a bounded number of points per sweep, then swapped in.
    struct PendingLoop {
        int keyframe = -1;
        Points cloud;  // kept until checked (a revisit keyframe drops its own)
        ScanContext descriptor;
        std::vector<LoopCandidate> candidates;
        bool searched = false;
    };
    void queueLoopSearch(const Keyframe& k, const ScanContext& descriptor);
    bool stepBackEnd();  // true when a loop closed
    bool stepLoopClosure();
    void stepMapRebuild();
    void addToPointMap(const Keyframe& k);
    void enforceCloudBudget();
    bool tryRelocalize(const Points& frame, Timestamp stamp);
    void watchForKidnap(const OdometryResult& r);
    bool placeLooksElsewhere(const Points& frame, const Pose3& pose) const;
    bool relocalizeInOwnMap(const Points& frame);
    bool relocalizeByDescriptor(const Points& frame, const std::vector<Pose3>& places, const VoxelHashMap& map,
                                Pose3& found) const;
    void dropRedundantCloud(Keyframe& k);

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
    bool kidnap_search_ = false;    // localization: a jump was seen, searching the map until found
    int search_sweeps_ = 0, place_checks_ = 0;
    std::optional<OdometryResult> last_tracked_;  // localization: previous sweep (pose, stamp only)
    int lost_sweeps_ = 0;
    int skip_streak_ = 0;
    int mapping_tries_ = 0;
    bool chain_broken_ = false;     // mapping: the next keyframe edge crosses a lost stretch
    bool relocalized_edge_ = false; // mapping: the next keyframe edge comes from a relocalization
    double last_loop_path_ = -1e9;
    std::vector<double> break_paths_;  // path length at each map break
    LoopDetector loops_;
    std::deque<PendingLoop> loop_queue_;
    PointMap rebuild_map_;               // the display map being rebuilt after a loop
    int rebuild_next_ = -1, rebuild_end_ = 0;  // keyframes [next, end) still to add; -1: none
    std::uint64_t graph_version_ = 0;    // bumped when a loop moves old keyframes
    mutable std::unique_ptr<octomap::OcTree> octomap_cache_;  // mapping mode, grows with keyframes
    mutable int octomap_inserted_ = 0;   // keyframes already in the cache
    mutable std::uint64_t octomap_graph_version_ = 0;
    std::vector<ScanContext> loaded_descriptors_;  // per loaded place (empty when not saved)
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
