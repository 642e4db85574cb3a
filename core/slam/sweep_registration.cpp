#include "core/slam/sweep_registration.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <cmath>

namespace sitewalk::core::slam {

namespace {

constexpr int kBins = 128;

// Poses at evenly spaced times across the sweep: exp() per point would cost more than ICP.
struct TimeBins {
    double t0 = 0, span = 0;
    std::vector<std::uint8_t> bin;  // per point
    std::array<double, kBins + 1> tau{};

    explicit TimeBins(const std::vector<double>& times) {
        if (times.empty()) return;
        const auto [lo, hi] = std::minmax_element(times.begin(), times.end());
        t0 = *lo;
        span = *hi - *lo;
        bin.resize(times.size());
        for (std::size_t i = 0; i < times.size(); ++i) {
            const long b = span > 0 ? std::lround((times[i] - t0) / span * kBins) : 0;
            bin[i] = static_cast<std::uint8_t>(std::clamp<long>(b, 0, kBins));
        }
        for (int b = 0; b <= kBins; ++b) tau[static_cast<std::size_t>(b)] = t0 + span * b / kBins;
    }
};

struct Motion {
    Eigen::Matrix3d R;
    Eigen::Vector3d t;
};

void poseTable(const TimeBins& bins, const Pose3& T, const Vector6d& twist, std::array<Motion, kBins + 1>& out) {
    for (std::size_t b = 0; b <= kBins; ++b) {
        const Pose3 S = T * exp(bins.tau[b] * twist);
        out[b] = {S.linear(), S.translation()};
    }
}

double gemanMcClure(double e2, double k2) {
    const double s = k2 / (k2 + e2);
    return s * s;
}

}  // namespace

Points deskewPoints(const Points& points, const std::vector<double>& times, const Vector6d& twist) {
    if (points.size() != times.size()) return points;
    const TimeBins bins(times);
    std::array<Motion, kBins + 1> table;
    poseTable(bins, Pose3::Identity(), twist, table);
    Points out(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Motion& S = table[bins.bin[i]];
        out[i] = S.R * points[i] + S.t;
    }
    return out;
}

SweepIcpResult alignSweep(const Points& points, const std::vector<double>& times, const VoxelHashMap& map,
                          const Pose3& initial, const Vector6d& twist_guess, double max_distance, double kernel,
                          const SweepIcpConfig& config, const GravityPrior* gravity) {
    using Mat12 = Eigen::Matrix<double, 12, 12>;
    using Vec12 = Eigen::Matrix<double, 12, 1>;
    SweepIcpResult result;
    result.pose = initial;
    result.twist = twist_guess;
    if (points.empty() || points.size() != times.size() || map.empty()) return result;
    const TimeBins bins(times);
    const double max2 = max_distance * max_distance, k2 = kernel * kernel;
    const double q2 = config.quality_distance * config.quality_distance;
    const double s2 = config.point_sigma * config.point_sigma;
    // Priors, in units of squared point residuals
    Vec12 prior;
    prior << Eigen::Vector3d::Constant(s2 / (config.pose_sigma_t * config.pose_sigma_t)),
        Eigen::Vector3d::Constant(s2 / (config.pose_sigma_r * config.pose_sigma_r)),
        Eigen::Vector3d::Constant(s2 / (config.twist_sigma_t * config.twist_sigma_t)),
        Eigen::Vector3d::Constant(s2 / (config.twist_sigma_r * config.twist_sigma_r));
    const double half = 0.5 * bins.span;  // twist error -> displacement at the sweep's ends
    Pose3 T = initial;
    Vector6d twist = twist_guess;
    std::array<Motion, kBins + 1> table;
    VoxelHashMap::Neighbor nn;
    const bool solve = config.solve_twist;
    const int iterations = solve ? std::max(config.max_iterations, config.twist_iterations) : config.max_iterations;
    for (int it = 0; it < iterations; ++it) {
        poseTable(bins, T, twist, table);
        Mat12 H = Mat12::Zero(), H_floor = Mat12::Zero();
        Vec12 g = Vec12::Zero(), g_floor = Vec12::Zero();
        int n = 0, matched = 0, matched_flat = 0;
        double sum2 = 0;
        for (std::size_t i = 0; i < points.size(); ++i) {
            const Motion& S = table[bins.bin[i]];
            const Eigen::Vector3d& p = points[i];
            const Eigen::Vector3d q = S.R * p + S.t;
            if (!(config.wide ? map.nearest(q, true, nn) : map.match(q, nn))) continue;
            if (config.wide && nn.planar) nn.dist2 = std::pow(nn.normal.dot(q - nn.point), 2);
            if (nn.dist2 > max2) continue;
            if (nn.dist2 < q2) {
                ++matched;
                sum2 += nn.dist2;
                // Floor and ceiling planes, and single scan lines on the floor (no plane, but floor)
                if (nn.planar ? std::abs(nn.normal.z()) > config.horizontal_normal_z
                              : nn.level && q.z() - T.translation().z() < -config.floor_below)
                    ++matched_flat;
            }
            const double tau = solve ? bins.tau[bins.bin[i]] : 0.0;
            const double w = gemanMcClure(nn.dist2, k2);
            const bool floor_row = config.floor_share > 0 && nn.planar &&
                                   std::abs(nn.normal.z()) > config.horizontal_normal_z &&
                                   q.z() - T.translation().z() < -config.floor_below;
            Mat12& HH = floor_row ? H_floor : H;
            Vec12& gg = floor_row ? g_floor : g;
            // One row per residual direction: n for a plane, each axis for a point (d(n.q)/d(pose,
            // twist) with left pose perturbation and body twist; small fixed outer products only)
            auto addRow = [&](const Eigen::Vector3d& nrm, double e) {
                Vec12 J;
                J.head<3>() = nrm;
                J.segment<3>(3) = q.cross(nrm);
                if (solve) {
                    const Eigen::Vector3d m = S.R.transpose() * nrm;
                    J.segment<3>(6) = tau * m;
                    J.segment<3>(9) = tau * p.cross(m);
                    HH.noalias() += (w * J) * J.transpose();
                    gg.noalias() += (w * e) * J;
                } else {
                    const Vector6d J6 = J.head<6>();
                    HH.topLeftCorner<6, 6>().noalias() += (w * J6) * J6.transpose();
                    gg.head<6>().noalias() += (w * e) * J6;
                }
            };
            if (nn.planar) {
                addRow(nn.normal, nn.normal.dot(q - nn.point));
            } else {
                const Eigen::Vector3d r = q - nn.point;
                for (int a = 0; a < 3; ++a) addRow(Eigen::Vector3d::Unit(a), r(a));
            }
            ++n;
        }
        result.iterations = it + 1;
        result.correspondences = n;
        result.fitness = static_cast<double>(matched) / static_cast<double>(points.size());
        result.structure_points = points.size() - static_cast<std::size_t>(matched_flat);
        result.structure_fitness = result.structure_points
                                       ? static_cast<double>(matched - matched_flat) / result.structure_points
                                       : 0.0;
        result.rmse = matched ? std::sqrt(sum2 / matched) : 0.0;
        if (n < config.min_correspondences) break;
        // Floor: at least floor_share of the roll/pitch information (see SweepIcpConfig)
        const double info_rest = H(3, 3) + H(4, 4), info_floor = H_floor(3, 3) + H_floor(4, 4);
        double floor_gain = 1.0;
        if (info_floor > 0 && config.floor_share < 1)
            floor_gain = std::clamp(config.floor_share / (1.0 - config.floor_share) * info_rest / info_floor, 1.0,
                                    std::max(1.0, config.floor_max_gain));
        // The extra weight goes only to what a floor tells: z, roll and pitch (and their rates).
        // Scaled whole, the floor rows' terms in x, y and yaw (a fitted normal is never exactly
        // vertical) were scaled up to floor_max_gain times too, and at floor_share 0.5 the
        // synthetic corridor's map drifted along its weak axis (relocalization 2.9 m off).
        constexpr std::array<int, 6> kFloorTold{2, 3, 4, 8, 9, 10};
        H += H_floor;
        g += g_floor;
        for (const int a : kFloorTold) {
            g(a) += (floor_gain - 1.0) * g_floor(a);
            for (const int b : kFloorTold) H(a, b) += (floor_gain - 1.0) * H_floor(a, b);
        }
        // Priors: the pose stays near the guess when the scene cannot tell, the twist near its guess
        Vec12 dev;
        dev << log(T * initial.inverse()), twist - twist_guess;
        // Gravity: residual R * up_sensor - up_map, d/d(rotation) = -[v]x (left perturbation);
        // weighted as a share of what the points say about roll and pitch
        if (gravity && gravity->share > 0 && gravity->share < 1) {
            const Eigen::Vector3d v = T.linear() * gravity->up_sensor;
            Eigen::Matrix3d Jg;
            Jg << 0, v.z(), -v.y(), -v.z(), 0, v.x(), v.y(), -v.x(), 0;  // -[v]x
            const Eigen::Matrix3d JtJ = Jg.transpose() * Jg;  // I - v v^T: roll and pitch only
            const double points_info = (H.block<3, 3>(3, 3) * JtJ).trace() / 2.0;
            const double w = gravity->share / (1.0 - gravity->share) * points_info;
            H.block<3, 3>(3, 3) += w * JtJ;
            g.segment<3>(3) += w * Jg.transpose() * (v - gravity->up_map);
        }
        H.diagonal() += prior;
        g += prior.cwiseProduct(dev);
        Vec12 dx = Vec12::Zero();
        if (solve) {
            dx = H.ldlt().solve(-g);
        } else {
            dx.head<6>() = H.topLeftCorner<6, 6>().ldlt().solve(-g.head<6>());
        }
        if (!dx.allFinite()) break;
        T = exp(dx.head<6>()) * T;
        twist += dx.tail<6>();
        if (dx.head<6>().norm() + half * dx.tail<6>().norm() < config.convergence) {
            result.converged = true;
            break;
        }
    }
    result.pose = T;
    result.twist = twist;
    return result;
}

}  // namespace sitewalk::core::slam
