#include "core/dataset/slam_run.hpp"

#include <algorithm>
#include <stdexcept>

namespace sitewalk::core::dataset {

Pose3 poseAtTime(const PoseSamples& samples, Timestamp t) {
    auto it = std::lower_bound(samples.begin(), samples.end(), t,
                               [](const PoseSample& s, Timestamp v) { return s.t < v; });
    if (it == samples.begin()) return samples.front().pose;
    if (it == samples.end()) return samples.back().pose;
    const PoseSample& a = *(it - 1);
    const double u = double(t.ns - a.t.ns) / double(std::max<std::int64_t>(1, it->t.ns - a.t.ns));
    return interpolate(a.pose, it->pose, u);
}

Pose3 odometryInSweep(const PoseSamples& odometry, const PointCloud& sweep, double u) {
    const auto& offsets = sweep.time_offset;
    const float last = offsets.empty() ? 0.f : *std::max_element(offsets.begin(), offsets.end());
    return poseAtTime(odometry, sweep.stamp + u * static_cast<double>(last));
}

nlohmann::json errorJson(const slam::TrajectoryError& e) {
    return {{"ate_m", e.ate_m},           {"ate_aligned_m", e.ate_aligned_m}, {"rte_percent", e.rte_percent},
            {"end_drift_m", e.end_drift_m}, {"path_m", e.path_m},             {"rte_segment_m", e.rte_segment_m},
            {"rte_segments", e.rte_segments}, {"tilt_rms_deg", e.tilt_rms_deg}};
}

namespace {

slam::SlamConfig withInputs(slam::SlamConfig config, SlamInputs inputs) {
    config.odometry_attitude_only = inputs == SlamInputs::WithImu;
    return config;
}

}  // namespace

SlamRun::SlamRun(const slam::SlamConfig& config, SlamInputs inputs, const PoseSamples* odometry)
    : system_(withInputs(config, inputs)), inputs_(inputs), odometry_(odometry) {
    if (inputs_ != SlamInputs::LidarOnly && (!odometry_ || odometry_->empty()))
        throw std::invalid_argument("SlamRun: odometry inputs without odometry samples");
}

slam::SlamUpdate SlamRun::process(const PointCloud& sweep) {
    // An IMU tells the attitude, not where the robot went: the translation is dropped here
    // too, so nothing of the leg odometry reaches the SLAM
    auto at = [&](double u) {
        Pose3 p = odometryInSweep(*odometry_, sweep, u);
        if (inputs_ == SlamInputs::WithImu) p.translation().setZero();
        return p;
    };
    const slam::SlamUpdate u = inputs_ != SlamInputs::LidarOnly ? system_.processSweep(sweep, at(0.5), at(0), at(1))
                                                                : system_.processSweep(sweep);
    if (u.processed) stamps_.push_back(u.stamp);
    return u;
}

slam::TrajectoryError SlamRun::error(const std::function<Pose3(Timestamp)>& truth_at) const {
    std::vector<Pose3> est, gt;
    if (!stamps_.empty()) {
        const Pose3 gt0inv = truth_at(stamps_.front()).inverse();
        for (const Timestamp s : stamps_) {
            const auto e = system_.poseAt(s);
            if (!e) continue;
            est.push_back(*e);
            gt.push_back(gt0inv * truth_at(s));
        }
    }
    return slam::trajectoryError(est, gt);
}

}  // namespace sitewalk::core::dataset
