#pragma once
// Registration of a whole sweep against the voxel map, motion during the sweep included:
// the sensor pose at the sweep's middle and its constant twist across the sweep are solved
// together (12 unknowns, Gauss-Newton), so gait pitch and roll that change from one sweep to
// the next are undone by the data, not guessed from the previous sweep. Point-to-plane where
// the map voxel is planar, point-to-point elsewhere, Geman-McClure kernel. Pure function.
#include <optional>
#include <vector>

#include "core/slam/voxel_hash_map.hpp"
#include "core/types/pose.hpp"

namespace sitewalk::core::slam {

struct SweepIcpConfig {
    int max_iterations = 12;
    double convergence = 5e-4;       // stop when the update is smaller (m, rad, m/s, rad/s scaled)
    double quality_distance = 0.1;   // m: a point closer than this to the map counts as matched
    int min_correspondences = 30;
    // Also solve the in-sweep twist. Otherwise the twist is the velocity between the last two
    // sweeps, which lags the gait's pitch and roll by a tenth of a second. LidarOdometry turns
    // it off when the robot's odometry gives the sweep's motion. See docs/BENCHMARKS.md.
    bool solve_twist = true;
    // Iteration cap when the twist is solved: the 12 unknowns converge slower than the pose alone.
    int twist_iterations = 60;
    // LidarOdometry's cap when the previous sweep was not tracked (lost, degraded, a gap): from a
    // stale guess a longer solve slides further.
    int recovery_twist_iterations = 30;
    double point_sigma = 0.02;       // m: expected residual of a good match
    double twist_sigma_t = 0.3;      // m/s: how far the in-sweep twist may stray from its guess
    double twist_sigma_r = 0.5;      // rad/s
    double pose_sigma_t = 2.0;       // m: weak pull to the initial guess (keeps flat scenes solvable)
    double pose_sigma_r = 1.0;       // rad
    bool wide = false;               // search 27 voxels per point (recovery from a poor guess; slower)
    double horizontal_normal_z = 0.9;  // |n.z| above: a floor/ceiling match (constrains z, roll, pitch only)
    // Floor matches (planar, horizontal, floor_below or more under the sensor) carry at least this
    // share of the roll/pitch information: their z, roll and pitch terms (only those) are weighted
    // up, at most floor_max_gain times. LiDAR alone the walls' many matches hold roll/pitch where
    // the map's earlier sweeps had it; the floor is what the gait's tilt shows against.
    // 0: the floor counts as any match. See docs/BENCHMARKS.md.
    double floor_share = 0.5;
    double floor_below = 0.35;       // m under the sensor (0.52 m high on the standing Go2)
    // At most this gain, and none with fewer floor matches than floor_min_matches (a few points
    // below the sensor are no floor to hold the tilt by).
    double floor_max_gain = 1e4;
    int floor_min_matches = 20;
    // Degeneracy: where the matches' information about the pose (rotation in metres at
    // degenerate_lever m) is below this, in units of one full-weight match, the pose is
    // held to its guess along that eigen-direction with the missing information, and the
    // in-sweep twist to its guess likewise. A sparse sensor that sees a thin band of wall
    // tells x, y or yaw from a few dozen points, and an unheld solve slides along them with the
    // noise. 0: off (dense sensors). See docs/BENCHMARKS.md, "The Go2's Unitree L1".
    double degenerate_information = 0;
    // A point floor_below or more under the sensor whose map voxel is no fitted plane is matched
    // to the level of that voxel's points (a horizontal plane: z, roll and pitch only), not to
    // its nearest point. A sparse sensor's floor voxels hold a few scattered points for many
    // sweeps, and point-to-point matches to them pull x and y back to where the map saw them:
    // the estimate lags the walk. false: point to point (dense sensors fit floor planes at once).
    bool sparse_floor_planes = false;
    double degenerate_lever = 2.0;   // m
};

struct SweepIcpResult {
    Pose3 pose = Pose3::Identity();      // sensor pose at the reference time (t = 0)
    Vector6d twist = Vector6d::Zero();   // body twist per second across the sweep
    int iterations = 0;
    int correspondences = 0;
    double fitness = 0;            // share of points within quality_distance of the map
    double structure_fitness = 0;  // the same, floor and ceiling matches left out (scan lines on the floor too)
    std::size_t structure_points = 0;  // points not matched to a floor or ceiling
    // How evenly the floor matches tell roll and pitch: the smaller eigenvalue of their
    // roll/pitch information over the larger (1: a floor seen all round, near 0: a strip, as in
    // a corridor). Unset with fewer than floor_min_matches floor matches.
    std::optional<double> floor_isotropy;
    double rmse = 0;               // m, over matched points
    bool converged = false;
    // Eigenvalues (ascending) of the matches' pose information, rotation scaled to
    // degenerate_lever m, in units of one full-weight match; and how many directions were held.
    Vector6d information = Vector6d::Zero();
    int held_directions = 0;
};

// "Up" from the IMU: pulls roll and pitch (never yaw) towards it.
struct GravityPrior {
    Eigen::Vector3d up_sensor = Eigen::Vector3d::UnitZ();  // unit, sensor frame at the reference time
    Eigen::Vector3d up_map = Eigen::Vector3d::UnitZ();     // unit, map frame
    double share = 0.5;  // of the roll/pitch information: 0 ignores the IMU, near 1 trusts only it
};

// `points` in the sensor frame at their own firing times `times` (s, relative to the
// reference time). `max_distance` bounds correspondences, `kernel` is the robust scale (m).
SweepIcpResult alignSweep(const Points& points, const std::vector<double>& times, const VoxelHashMap& map,
                          const Pose3& initial, const Vector6d& twist_guess, double max_distance, double kernel,
                          const SweepIcpConfig& config, const GravityPrior* gravity = nullptr);

// Moves points into the sensor frame at time 0 for the body twist `twist` (per second):
// the same model alignSweep uses (pose tables in 128 time bins).
Points deskewPoints(const Points& points, const std::vector<double>& times, const Vector6d& twist);

}  // namespace sitewalk::core::slam
