#pragma once
// Small analytic worlds for the SLAM tests: axis-aligned boxes ray cast exactly, scanned
// with a Helios-like 32-ring pattern while the sensor moves (so deskew matters).
#include <Eigen/Core>
#include <functional>
#include <random>
#include <vector>

#include "core/types/point_cloud.hpp"
#include "core/types/pose.hpp"

namespace sitewalk::core::slam::test {

struct Box {
    Eigen::Vector3d lo, hi;
    bool room = false;  // seen from inside (walls, floor, ceiling)
};

struct SyntheticScene {
    std::vector<Box> boxes;
    // Distance along unit `dir` to the first surface, or a negative value when none.
    double raycast(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double max_range) const;

    static SyntheticScene room();          // 12 x 8 x 3 m with furniture
    static SyntheticScene corridorLoop();  // a 2 m wide corridor around a 24 x 14 m block
};

struct ScanPattern {
    int rings = 32;
    int columns = 900;
    double min_elevation_deg = -25, max_elevation_deg = 15;
    double period = 0.1;        // s per sweep
    double range_noise = 0.01;  // m, Gaussian
    double max_range = 30;
};

using Trajectory = std::function<Pose3(double t)>;  // sensor pose in the world at time t

// One sweep starting at time t (s); each point taken at the sensor pose of its own time.
PointCloud simulateSweep(const SyntheticScene& scene, const Trajectory& trajectory, double t,
                         const ScanPattern& pattern, std::mt19937& rng);

// Walks through the room (a gentle S-curve at ~0.5 m/s) with gait vibration.
Pose3 roomTrajectory(double t);
// Once around the corridor loop (~80 m) at 1 m/s, starting and ending at the same place.
Pose3 corridorTrajectory(double t);
double corridorLoopDuration();

}  // namespace sitewalk::core::slam::test
