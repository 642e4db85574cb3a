#pragma once
// LiDAR odometry from sweeps: filter, deskew, downsample, register against a bounded local
// map with a constant-velocity (or external odometry) guess, then grow the map.
// Poses are of the sensor, in the odometry frame. One owner, one thread at a time.
#include <optional>
#include <string>

#include "core/slam/adaptive_threshold.hpp"
#include "core/slam/preprocessing.hpp"
#include "core/slam/registration.hpp"
#include "core/slam/sweep_registration.hpp"
#include "core/slam/voxel_hash_map.hpp"
#include "core/types/point_cloud.hpp"
#include "core/types/pose.hpp"

namespace sitewalk::core::slam {

enum class TrackingState { Initializing, Ok, Degraded, Lost };
const char* toString(TrackingState state);

struct OdometryConfig {
    PreprocessConfig preprocess;
    double voxel_size = 0.2;         // m, local map voxel
    int max_points_per_voxel = 20;
    double map_radius = 30.0;        // m: local-map voxels farther from the sensor are dropped
    std::size_t max_map_points = 400000;  // local-map point budget (the farthest voxels go first)
    // m: the local map is trimmed to map_radius once the sensor has moved this far since the
    // last trim (the trim walks every voxel), and whenever it is over its point budget
    double trim_every = 1.0;
    double min_plane_spread = 0.03;  // m: VoxelMapConfig::min_plane_spread (one scan line is no plane)
    double map_voxel_factor = 0.5;   // frame inserted into the map at voxel_size * this
    double source_voxel_factor = 1.5;  // frame registered at voxel_size * this
    bool deskew = true;
    IcpConfig icp;
    ThresholdConfig threshold;
    double ok_fitness = 0.45;        // below: degraded (map not grown)
    double lost_fitness = 0.15;      // below for lost_after sweeps in a row: lost
    int lost_after = 3;
    double grow_fitness = 0.3;       // below: the sweep is not added to the local map
    int min_points = 100;            // fewer valid points: the sweep is skipped
    double max_gap = 1.0;            // s: a longer gap forgets the velocity
    double max_speed = 4.0;          // m/s: faster estimated motion is not believed
    SweepIcpConfig sweep_icp;        // the registration used (pose + in-sweep twist)
    std::size_t min_structure_points = 150;  // fewer non-floor points: judged on all points
    double retry_distance = 1.0;     // m: correspondence bound of the wide retry after a poor match
    double gravity_share = 0.5;      // share of the roll/pitch information given to the IMU's "up" (0: ignore it)
    // Without the IMU's "up": while the sensor is within young_map_distance of where the map
    // began, and the floor around it tells roll and pitch alike, the floor holds young_floor_share
    // of the roll/pitch information instead of SweepIcpConfig::floor_share. A young map is one
    // standing view, whose scan lines pull a walking sweep towards the standing attitude; the
    // floor does not. "Alike": the running mean (weight floor_isotropy_weight per sweep) of
    // SweepIcpResult::floor_isotropy is at least broad_floor_isotropy, which the strip of floor
    // a narrow corridor shows is not (there the walls hold roll better). See docs/BENCHMARKS.md.
    double young_map_distance = 3.0;  // m
    double young_floor_share = 0.95;  // 0: no boost
    double broad_floor_isotropy = 0.3;
    double floor_isotropy_weight = 0.2;
    // A sparse sensor's first sweeps after the map starts: added to the map at the motion
    // guess (the robot's odometry, else standing still) without being registered. One cloud of
    // the Unitree L1 (2,160 points, a pattern that never repeats) is too thin a map for the
    // next one to register against: the standing robot slid 0.18 m and 3.5 deg in its first
    // second. 0: register from the second sweep on (dense sensors).
    int warmup_sweeps = 0;
    // With an IMU's attitude only (MotionHints::attitude_only): how far the sweep's rotation may
    // stray from the gyro's (rad) and the in-sweep turn rate from its (rad/s). The LiDAR then
    // solves the translation and the in-sweep velocity.
    double imu_rotation_sigma = 0.01;
    double imu_turn_rate_sigma = 0.05;
};

// What the robot's other sensors (leg odometry, IMU) say about one sweep; all optional.
struct MotionHints {
    std::optional<Pose3> motion;        // sensor motion since the previous sweep (replaces constant velocity)
    std::optional<Pose3> sweep_motion;  // sensor motion from the sweep's first to its last firing (deskew)
    // "Up" (against gravity) in the sensor frame at the sweep's middle. Mapping only: the first
    // one ties "up" in the odometry frame, later ones keep roll and pitch from drifting
    // (a corridor tells pitch poorly, and a few tenths of a degree become centimetres per metre).
    std::optional<Eigen::Vector3d> up;
    // `motion` and `sweep_motion` come from an IMU alone (the Unitree L1's own, say): their
    // rotation is used, their translation is not (the velocity stays the LiDAR's).
    bool attitude_only = false;
};

struct OdometryResult {
    bool accepted = false;           // false: sweep skipped (see note), pose is the prediction
    TrackingState state = TrackingState::Initializing;
    Timestamp stamp;                 // the time `pose` refers to: the middle of the sweep
    Pose3 pose = Pose3::Identity();  // sensor pose at `stamp`, odometry frame
    Vector6d velocity = Vector6d::Zero();  // body twist per second
    double fitness = 0;              // share of points matching the map, floor excluded when possible
    double raw_fitness = 0;          // share of all points matching the map
    double rmse = 0;
    Vector6d sweep_twist = Vector6d::Zero();  // twist solved across this sweep (deskew)
    int iterations = 0;
    int correspondences = 0;         // of the registration's last iteration
    std::size_t structure_points = 0;  // of the registration: points not on the floor or ceiling
    Vector6d information = Vector6d::Zero();  // SweepIcpResult::information
    int held_directions = 0;         // SweepIcpResult::held_directions
    Pose3 predicted = Pose3::Identity();  // the initial guess the registration started from
    std::size_t valid_points = 0;
    bool floor_held_tilt = false;    // registered with the young map's floor share (OdometryConfig::young_floor_share)
    Points frame;                    // deskewed, map-resolution points, sensor frame at `stamp`
    std::string note;                // why skipped or degraded, for the log / UI
};

class LidarOdometry {
public:
    explicit LidarOdometry(const OdometryConfig& config = {});

    // `prior_motion`: sensor motion since the previous sweep from another source (leg
    // odometry / IMU), used instead of the constant-velocity guess when given.
    OdometryResult registerSweep(const PointCloud& sweep, const std::optional<Pose3>& prior_motion = std::nullopt);
    OdometryResult registerSweep(const PointCloud& sweep, const MotionHints& hints);

    // Localization mode: register against a fixed map (odometry frame = map frame) that is
    // never changed. An empty map returns to mapping behaviour.
    void setStaticMap(const Points& map_points);
    bool hasStaticMap() const { return static_map_; }
    // Start over at `pose`, forgetting velocity (relocalization, kidnap). Keeps a static map.
    void resetTo(const Pose3& pose, bool clear_local_map);

    const VoxelHashMap& map() const { return map_; }
    const Pose3& pose() const { return pose_; }
    TrackingState state() const { return state_; }
    const OdometryConfig& config() const { return config_; }
    double sigma() const { return threshold_.sigma(); }

private:
    OdometryResult skip(std::string why, TrackingState state);
    std::size_t fingerprint(const PointCloud& sweep) const;

    OdometryConfig config_;
    VoxelHashMap map_;
    AdaptiveThreshold threshold_;
    bool static_map_ = false;
    bool started_ = false;
    Pose3 pose_ = Pose3::Identity();
    Vector6d velocity_ = Vector6d::Zero();
    Timestamp last_stamp_;    // last registered sweep
    Timestamp newest_stamp_;  // newest sweep seen
    std::size_t last_fingerprint_ = 0;
    TrackingState state_ = TrackingState::Initializing;
    int bad_in_row_ = 0;
    std::optional<Eigen::Vector3d> frame_up_;  // "up" in the odometry frame, from the first hint
    std::optional<Eigen::Vector3d> trimmed_at_;  // sensor position at the last local-map trim
    Eigen::Vector3d map_start_ = Eigen::Vector3d::Zero();  // sensor position when the map began
    std::optional<double> floor_isotropy_;  // running mean of the sweeps' SweepIcpResult::floor_isotropy
    int warmup_left_ = 0;                   // sweeps still to add unregistered (OdometryConfig::warmup_sweeps)
};

}  // namespace sitewalk::core::slam
