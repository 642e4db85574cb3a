#include "core/slam/adaptive_threshold.hpp"

#include <algorithm>
#include <cmath>

namespace sitewalk::core::slam {

static double displacement(const Pose3& T, double range) {
    const double angle = Eigen::AngleAxisd(T.rotation()).angle();
    return T.translation().norm() + 2.0 * range * std::sin(0.5 * std::abs(angle));
}

void AdaptiveThreshold::update(const Pose3& deviation, const Pose3& motion) {
    if (displacement(motion, config_.lever) < config_.min_motion) return;
    const double e = displacement(deviation, config_.lever);
    sum2_ += e * e;
    ++samples_;
}

double AdaptiveThreshold::sigma() const {
    if (samples_ < 1) return config_.initial;
    return std::max(config_.floor, std::sqrt(sum2_ / samples_));
}

}  // namespace sitewalk::core::slam
