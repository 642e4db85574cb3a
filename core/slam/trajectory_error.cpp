#include "core/slam/trajectory_error.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace sitewalk::core::slam {

TrajectoryError trajectoryError(const std::vector<Pose3>& estimate, const std::vector<Pose3>& truth,
                                double rte_segment_m) {
    TrajectoryError f;
    const std::size_t n = std::min(estimate.size(), truth.size());
    if (n < 2) return f;
    f.poses = n;
    constexpr double kDeg = 180.0 / M_PI;
    Eigen::Matrix3Xd est(3, n), gt(3, n);
    std::vector<double> path(n, 0.0);
    double tilt2 = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const auto c = static_cast<Eigen::Index>(i);
        est.col(c) = estimate[i].translation();
        gt.col(c) = truth[i].translation();
        const Eigen::Vector3d rpy = rollPitchYaw(truth[i].linear().transpose() * estimate[i].linear());
        tilt2 += 0.5 * (rpy.x() * rpy.x() + rpy.y() * rpy.y());
        if (i) path[i] = path[i - 1] + (gt.col(c) - gt.col(c - 1)).norm();
    }
    const double count = static_cast<double>(n);
    f.ate_m = std::sqrt((est - gt).colwise().squaredNorm().sum() / count);
    const Eigen::Matrix4d fit = Eigen::umeyama(est, gt, false);  // rotation and translation, no scale
    const Eigen::Matrix3Xd moved = (fit.topLeftCorner<3, 3>() * est).colwise() + fit.topRightCorner<3, 1>();
    f.ate_aligned_m = std::sqrt((moved - gt).colwise().squaredNorm().sum() / count);
    f.tilt_rms_deg = std::sqrt(tilt2 / count) * kDeg;
    f.path_m = path.back();
    f.end_drift_m = (est.col(static_cast<Eigen::Index>(n - 1)) - gt.col(static_cast<Eigen::Index>(n - 1))).norm();
    // RTE: every start pose with a segment of path after it; a short path uses half its length
    const double seg = path.back() >= rte_segment_m ? rte_segment_m : 0.5 * path.back();
    f.rte_segment_m = seg;
    double sum = 0;
    std::size_t j = 0;
    for (std::size_t i = 0; i < n && seg > 0.5; ++i) {
        while (j < n && path[j] - path[i] < seg) ++j;
        if (j >= n) break;
        const Pose3 de = estimate[i].inverse() * estimate[j], dg = truth[i].inverse() * truth[j];
        sum += (de.translation() - dg.translation()).norm() / (path[j] - path[i]) * 100.0;
        ++f.rte_segments;
    }
    f.rte_percent = f.rte_segments ? sum / static_cast<double>(f.rte_segments) : 0;
    return f;
}

}  // namespace sitewalk::core::slam
