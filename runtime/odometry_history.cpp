#include "runtime/odometry_history.hpp"

#include <algorithm>

namespace sitewalk::runtime {

void OdometryHistory::add(core::Timestamp stamp, const core::Pose3& odom_base) {
    if (!samples_.empty()) {
        const core::Timestamp newest = samples_.back().stamp;
        if (newest - stamp > config_.max_gap_s) samples_.clear();  // the clock started again
        else if (stamp <= newest) return;
    }
    samples_.push_back({stamp, odom_base});
    while (samples_.size() > 2 && samples_.back().stamp - samples_.front().stamp > config_.keep_s) samples_.pop_front();
}

std::optional<core::Pose3> OdometryHistory::at(core::Timestamp t) const {
    if (samples_.empty() || t < samples_.front().stamp) return std::nullopt;
    const Sample& newest = samples_.back();
    if (t >= newest.stamp) {
        if (t - newest.stamp > config_.max_extrapolate_s) return std::nullopt;
        return newest.pose;
    }
    // The first state after t, and the one before it.
    const auto after = std::upper_bound(samples_.begin(), samples_.end(), t,
                                        [](core::Timestamp v, const Sample& s) { return v < s.stamp; });
    const Sample& b = *after;
    const Sample& a = *(after - 1);
    const double span = b.stamp - a.stamp;
    if (span > config_.max_gap_s) return std::nullopt;
    return core::interpolate(a.pose, b.pose, span > 0 ? (t - a.stamp) / span : 0.0);
}

SweepOdometry OdometryHistory::forSweep(const core::PointCloud& sweep) const {
    double lo = 0, hi = 0;
    if (sweep.hasTimes()) {
        const auto [mn, mx] = std::minmax_element(sweep.time_offset.begin(), sweep.time_offset.end());
        lo = *mn;
        hi = *mx;
    }
    SweepOdometry o;
    o.first = at(sweep.stamp + lo);
    o.middle = at(sweep.stamp + 0.5 * (lo + hi));
    o.last = at(sweep.stamp + hi);
    return o;
}

}  // namespace sitewalk::runtime
