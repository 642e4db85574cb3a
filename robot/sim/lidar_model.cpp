#include "robot/sim/lidar_model.hpp"

#include <cmath>
#include <numbers>

namespace sitewalk::robot::sim {

std::vector<double> LidarConfig::heliosElevations() {
    // 32 beams over -55..+15 degrees: sparse below -25 (ground near the robot), 1.5 degree
    // spacing around the horizon where walls and objects are.
    std::vector<double> e;
    for (int i = 0; i < 8; ++i) e.push_back(-55.0 + i * (30.0 / 8.0));  // -55 .. -28.75
    for (int i = 0; i < 24; ++i) e.push_back(-25.0 + i * (40.0 / 23.0));  // -25 .. +15
    return e;
}

LidarModel::LidarModel(LidarConfig cfg, std::uint64_t seed)
    : cfg_(std::move(cfg)), rng_(seed), noise_(0.f, static_cast<float>(cfg_.range_noise_m)) {
    const int rings = static_cast<int>(cfg_.elevations_deg.size());
    dirs_.reserve(std::size_t(cfg_.columns) * std::size_t(rings));
    for (int c = 0; c < cfg_.columns; ++c) {
        // Spins clockwise seen from above, starting behind the robot.
        const double az = std::numbers::pi - 2 * std::numbers::pi * c / cfg_.columns;
        for (int r = 0; r < rings; ++r) {
            const double el = cfg_.elevations_deg[std::size_t(r)] * std::numbers::pi / 180;
            dirs_.emplace_back(float(std::cos(el) * std::cos(az)), float(std::cos(el) * std::sin(az)),
                               float(std::sin(el)));
        }
    }
}

core::PointCloud LidarModel::scan(const RayCaster& caster, core::Timestamp t0,
                                  const std::function<core::Pose3(double)>& sensor_pose_at) {
    core::PointCloud cloud;
    cloud.stamp = t0;
    cloud.reserve(dirs_.size());
    const int rings = static_cast<int>(cfg_.elevations_deg.size());
    const double col_dt = period() / cfg_.columns;
    RayCaster::Hit hit;
    for (int c = 0; c < cfg_.columns; ++c) {
        const double offset = c * col_dt;
        const core::Pose3 T = sensor_pose_at(offset);
        const Eigen::Matrix3f R = T.linear().cast<float>();
        const Eigen::Vector3f o = T.translation().cast<float>();
        for (int r = 0; r < rings; ++r) {
            const Eigen::Vector3f& dl = dirs_[std::size_t(c) * std::size_t(rings) + std::size_t(r)];
            const Eigen::Vector3f dw = R * dl;
            if (!caster.cast(o, dw, float(cfg_.max_range_m), hit, float(cfg_.min_range_m))) continue;
            const float range = hit.t + noise_(rng_);
            if (range < cfg_.min_range_m) continue;
            cloud.points.push_back(dl * range);
            cloud.intensity.push_back(255.f * hit.reflectivity * std::abs(hit.normal.dot(dw)));
            cloud.time_offset.push_back(static_cast<float>(offset));
            cloud.ring.push_back(static_cast<std::uint16_t>(r));
        }
    }
    return cloud;
}

}  // namespace sitewalk::robot::sim
