#pragma once
// A RoboSense Helios-32-like spinning LiDAR: 32 beams from -55 to +15 degrees (denser near
// the horizon), 0.2 degree azimuth steps, 10 Hz, about 57,600 points per sweep, Gaussian range
// noise (sigma 1 cm, so +-2 cm at two sigma). Points are returned in the sensor frame at
// their own firing time, with per-point time offsets: moving while scanning distorts the
// sweep exactly as a real spinning LiDAR does. Not thread-safe (owns its noise generator).
#include <Eigen/Core>
#include <functional>
#include <random>
#include <vector>

#include "core/types/point_cloud.hpp"
#include "core/types/pose.hpp"
#include "robot/sim/ray_caster.hpp"

namespace sitewalk::robot::sim {

struct LidarConfig {
    std::vector<double> elevations_deg = heliosElevations();
    int columns = 1800;          // 360 / 0.2 degrees
    double rate_hz = 10;
    double range_noise_m = 0.01; // sigma
    double min_range_m = 0.3;
    double max_range_m = 100;
    static std::vector<double> heliosElevations();
};

class LidarModel {
public:
    LidarModel(LidarConfig cfg, std::uint64_t seed);

    // One sweep starting at `t0`. `sensor_pose_at(offset_s)` gives world <- sensor at
    // t0 + offset (offset in [0, 1 / rate)); it is called once per column.
    core::PointCloud scan(const RayCaster& caster, core::Timestamp t0,
                          const std::function<core::Pose3(double)>& sensor_pose_at);
    double period() const { return 1.0 / cfg_.rate_hz; }
    const LidarConfig& config() const { return cfg_; }
    std::size_t raysPerSweep() const { return dirs_.size(); }

private:
    LidarConfig cfg_;
    std::vector<Eigen::Vector3f> dirs_;   // column-major: column * rings + ring
    std::mt19937_64 rng_;
    std::normal_distribution<float> noise_;
};

}  // namespace sitewalk::robot::sim
