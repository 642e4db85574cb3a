#pragma once
// Sweep clean-up before registration: drop invalid and out-of-range points, undo the motion
// during the sweep (deskew), and voxel downsampling. Pure functions, any thread.
#include <Eigen/Core>
#include <vector>

#include "core/types/point_cloud.hpp"
#include "core/types/pose.hpp"

namespace sitewalk::core::slam {

using Points = std::vector<Eigen::Vector3d>;

struct PreprocessConfig {
    double min_range = 0.4;   // m: the robot's own legs and body lie inside
    double max_range = 30.0;  // m
};

// Finite points within [min_range, max_range], with their time offsets (0 when absent).
struct FilteredSweep {
    Points points;
    std::vector<double> times;  // seconds after the sweep stamp
};
FilteredSweep filterSweep(const PointCloud& cloud, const PreprocessConfig& config);

// Middle of the sweep's time span (s after the stamp): the time its pose refers to. Deskewing
// to the middle, not the start, keeps the velocity estimate from feeding back on itself.
double midTime(const FilteredSweep& sweep);

// Moves every point into the sensor frame at `t_ref` (s after the stamp), assuming the sensor
// moves with the constant body twist `velocity` (per second, (rho, phi) order).
Points deskew(const FilteredSweep& sweep, const Vector6d& velocity, double t_ref);

// One point per occupied voxel (the first one seen, which keeps real measurements).
Points voxelDownsample(const Points& points, double voxel_size);
// The same, keeping each kept point's time.
FilteredSweep voxelDownsample(const FilteredSweep& sweep, double voxel_size);
// filterSweep and voxelDownsample in one pass over a full sweep (no copy of every point).
FilteredSweep filterAndDownsample(const PointCloud& cloud, const PreprocessConfig& config, double voxel_size);

}  // namespace sitewalk::core::slam
