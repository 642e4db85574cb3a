#include "core/slam/registration.hpp"

#include <Eigen/Cholesky>
#include <cmath>

namespace sitewalk::core::slam {

IcpResult scoreAlignment(const Points& source, const VoxelHashMap& map, const Pose3& pose, const IcpConfig& config) {
    IcpResult r;
    r.pose = pose;
    if (source.empty()) return r;
    const double q2 = config.quality_distance * config.quality_distance;
    double sum2 = 0;
    int matched = 0;
    VoxelHashMap::Neighbor nn;
    for (const auto& p : source) {
        if (map.nearest(pose * p, false, nn) && nn.dist2 < q2) {
            ++matched;
            sum2 += nn.dist2;
        }
    }
    r.correspondences = matched;
    r.fitness = static_cast<double>(matched) / static_cast<double>(source.size());
    r.rmse = matched ? std::sqrt(sum2 / matched) : 0.0;
    return r;
}

IcpResult alignToMap(const Points& source, const VoxelHashMap& map, const Pose3& initial, double max_distance,
                     double kernel, bool wide, const IcpConfig& config) {
    IcpResult result;
    result.pose = initial;
    if (source.empty() || map.empty()) return result;
    const double max2 = max_distance * max_distance;
    const double k2 = kernel * kernel;
    // Solved in a frame centred on the guess's position, so an update rotates about the sensor
    // and its size (the convergence test) does not grow with the distance from the map origin
    // (see alignSweep)
    const Eigen::Vector3d centre = initial.translation();
    Pose3 T = initial;
    T.translation() -= centre;
    VoxelHashMap::Neighbor nn;
    for (int it = 0; it < config.max_iterations; ++it) {
        Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
        Eigen::Matrix<double, 6, 1> g = Eigen::Matrix<double, 6, 1>::Zero();
        int n = 0;
        for (const auto& p : source) {
            const Eigen::Vector3d q = T * p;  // centred frame
            if (!map.nearest(q + centre, wide, nn) || nn.dist2 > max2) continue;
            const Eigen::Vector3d r = q + centre - nn.point;
            // Left perturbation: d(q)/d(rho, phi) = [I, -[q]x]
            Eigen::Matrix<double, 3, 6> J;
            J.leftCols<3>().setIdentity();
            J.rightCols<3>() = -skew(q);
            if (nn.planar) {
                // Point-to-plane: slides along surfaces instead of snapping to sampled points
                const double e = nn.normal.dot(r);
                const Eigen::Matrix<double, 1, 6> Jn = nn.normal.transpose() * J;
                const double s = k2 / (k2 + e * e);
                const double w = s * s;  // Geman-McClure
                H.noalias() += w * Jn.transpose() * Jn;
                g.noalias() += w * Jn.transpose() * e;
            } else {
                const double s = k2 / (k2 + nn.dist2);
                const double w = s * s;
                H.noalias() += w * J.transpose() * J;
                g.noalias() += w * J.transpose() * r;
            }
            ++n;
        }
        result.iterations = it + 1;
        result.correspondences = n;
        if (n < config.min_correspondences) break;
        const Vector6d dx = H.ldlt().solve(-g);
        if (!dx.allFinite()) break;
        T = exp(dx) * T;
        if (dx.norm() < config.convergence) {
            result.converged = true;
            break;
        }
    }
    T.translation() += centre;
    const IcpResult score = scoreAlignment(source, map, T, config);
    result.pose = T;
    result.fitness = score.fitness;
    result.rmse = score.rmse;
    if (result.correspondences >= config.min_correspondences && !result.converged)
        result.converged = result.iterations >= config.max_iterations;
    return result;
}

}  // namespace sitewalk::core::slam
