#include "core/slam/trajectory.hpp"

#include <algorithm>

namespace sitewalk::core::slam {

bool Trajectory::add(Timestamp stamp, const Pose3& odom_pose, int keyframe) {
    if (!samples_.empty() && stamp <= samples_.back().stamp) return false;
    samples_.push_back({stamp, odom_pose, keyframe});
    while (samples_.size() > max_samples_) samples_.pop_front();
    return true;
}

std::optional<Pose3> Trajectory::poseAt(Timestamp t, const Correction& correction, double max_extrapolation) const {
    if (samples_.empty()) return std::nullopt;
    auto mapPose = [&](const Sample& s) { return correction(s.keyframe) * s.odom_pose; };
    if (samples_.size() == 1) {
        if (std::abs(t - samples_.front().stamp) > max_extrapolation) return std::nullopt;
        return mapPose(samples_.front());
    }
    auto it = std::lower_bound(samples_.begin(), samples_.end(), t,
                               [](const Sample& s, Timestamp v) { return s.stamp < v; });
    // Pick the bracketing pair (or the nearest end pair for extrapolation)
    std::size_t hi = static_cast<std::size_t>(it - samples_.begin());
    if (hi == 0) hi = 1;
    if (hi >= samples_.size()) hi = samples_.size() - 1;
    const Sample& a = samples_[hi - 1];
    const Sample& b = samples_[hi];
    if (t < a.stamp && a.stamp - t > max_extrapolation) return std::nullopt;
    if (t > b.stamp && t - b.stamp > max_extrapolation) return std::nullopt;
    const double span = b.stamp - a.stamp;
    const double u = span > 0 ? (t - a.stamp) / span : 0.0;
    const Pose3 A = mapPose(a), B = mapPose(b);
    if (u >= 0 && u <= 1) return interpolate(A, B, u);
    // Extrapolate with the pair's twist
    const Vector6d xi = log(A.inverse() * B);
    return A * exp(u * xi);
}

}  // namespace sitewalk::core::slam
