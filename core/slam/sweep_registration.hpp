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
    // Also solve the in-sweep twist. LiDAR alone the twist guess is the velocity between the
    // last two sweeps, 0.1 s (a fifth of the 2 Hz gait) late: its pitch rate is off by up to
    // ~20 deg/s, so the sweep's ends were deskewed ~1 deg wrong, and on the simulator's corridor
    // (pitch told by the floor alone) that error grew into a +-1.5 deg, +-6 cm gait-rate wobble
    // of the map. Bench, 60 s LiDAR alone, constant-velocity deskew -> solved twist: corridor
    // ATE 0.044 -> 0.012 m, tilt RMS 1.14 -> 0.17 deg; A 0.027 -> 0.010, B 0.024 -> 0.009,
    // C 0.020 -> 0.013 m. LidarOdometry turns it off when the robot's odometry gives the
    // sweep's motion (better than the data: A 0.005 m with it, 0.007 solved).
    bool solve_twist = true;
    // Iterations when the twist is solved: the 12 unknowns converge slower, and cut short at 12
    // (or 20) the corridor's pitch wobble came back after 24 (50) s (ATE 0.027, 0.023 m). 60, not
    // 30: along the simulator's corridor the sweeps needed more and more iterations as the map
    // grew (10 at the start, the 30 cap from ~75 s on), and stopped at 30 they kept part of the
    // constant-velocity guess's gait pitch error (+-2-3 deg). From ~175 s (the corridor's end,
    // the 180 deg turn) one sweep in five kept -1.5..-2.9 deg, after the turn +5 deg / +0.2 m, was
    // grown into the map (fitness 0.75-0.9), and the map broke (pitch 18-22 deg at 230-240 s).
    // Whole route (240 s) LiDAR alone, odometry only: ATE 0.081 -> 0.020 m, tilt RMS 3.2 -> 0.11
    // deg, median 7.3 -> 6.0 ms (converged sweeps stop earlier); with loop closure 0.084 -> 0.021 m.
    // (The growth was the update rotating about the map origin, not the map: solved about the
    // sensor since, the corridor's sweeps take 10-16 iterations on average and rarely reach 30.)
    int twist_iterations = 60;
    // LidarOdometry's cap when the previous sweep was not tracked (lost, degraded, a gap): from a
    // stale guess the longer solve slid further (SlamBadInput frozen-sensor test: 0.17 m > 0.12
    // at 60, passes at 30)
    int recovery_twist_iterations = 30;
    double point_sigma = 0.02;       // m: expected residual of a good match
    double twist_sigma_t = 0.3;      // m/s: how far the in-sweep twist may stray from its guess
    double twist_sigma_r = 0.5;      // rad/s
    double pose_sigma_t = 2.0;       // m: weak pull to the initial guess (keeps flat scenes solvable)
    double pose_sigma_r = 1.0;       // rad
    bool wide = false;               // search 27 voxels per point (recovery from a poor guess; slower)
    double horizontal_normal_z = 0.9;  // |n.z| above: a floor/ceiling match (constrains z, roll, pitch only)
    // Floor matches (planar, horizontal, floor_below or more under the sensor) carry at least this
    // share of the roll/pitch information (their z, roll and pitch terms weighted up, at most
    // floor_max_gain times). LiDAR alone the walls' many matches hold roll/pitch where the map's
    // earlier sweeps had it: the floor is what the gait's tilt shows against (bench, 60 s LiDAR
    // alone, with the plane spread test: B ATE 0.23 -> 0.024 m, C 0.35 -> 0.020 m, tilt error RMS
    // 1.7 -> 0.5-0.6 deg). 0.5 rather than 0.3 (solved twist, 120 s of the simulator's corridor
    // LiDAR alone): 0.3 loses pitch at 78 s (ATE 0.063 m, tilt 1.4 deg), 0.5 holds it (0.012 m,
    // 0.12 deg). 0.5 needs the weight kept to z, roll and pitch (see alignSweep): weighting the
    // floor rows whole drifted the synthetic corridor's map (relocalization test 2.9 m > 0.4).
    // 0: the floor counts as any match.
    double floor_share = 0.5;
    double floor_below = 0.35;       // m under the sensor (0.52 m high on the standing Go2)
    // At most this gain, and none with fewer floor matches than floor_min_matches (a few points
    // below the sensor are no floor to hold the tilt by). 100 was too low: at the start of a walk
    // the map is one standing view whose walls are single scan lines (matched point to point,
    // 1600 of 2000 matches), and the ~90 floor matches stayed under their share at the cap. The
    // first walking sweeps then kept the gait's roll (-0.8 deg), grew it into the map, and the
    // whole route carried a 0.45 deg tilt (bench, scene A, 240 s LiDAR alone, odometry only:
    // ATE 0.064 m, z -0.09 m at 15 m). Cap 100 -> 1e4 with the 20-match minimum, same bench:
    // A 0.064 -> 0.037 m (tilt RMS 0.36 -> 0.23 deg), B 0.038 -> 0.020, C 0.008 -> 0.014,
    // corridor 0.019 -> 0.017 m. (No cap and no minimum: A 0.031, B 0.027, C 0.016, corridor
    // 0.017; the minimum is kept so a few points under the sensor never hold half the tilt.)
    double floor_max_gain = 1e4;
    int floor_min_matches = 20;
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
