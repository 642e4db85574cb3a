#include "core/slam/sweep_registration.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>

namespace sitewalk::core::slam {

namespace {

constexpr int kBins = 128;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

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

// One time bin's share of the normal equations in the pose's 6 unknowns. A point's twist
// Jacobian is its pose Jacobian moved into the sensor frame of its bin and scaled by the bin's
// time, so rows are summed in 6 unknowns and expanded to the 12 (pose, twist) once per bin,
// not as a 12x12 outer product per row (that was ~30 % of the odometry's time).
struct BinNormal {
    Matrix6d A;
    Vector6d b;
    bool used = false;

    void start() {
        if (used) return;
        A.setZero();
        b.setZero();
        used = true;
    }
    // Point to plane: residual e along n
    void addPlane(const Eigen::Vector3d& q, const Eigen::Vector3d& n, double e, double w) {
        start();
        Vector6d J;
        J << n, q.cross(n);
        A.noalias() += (w * J) * J.transpose();
        b.noalias() += (w * e) * J;
    }
    // Point to point: residual r, one row per axis a with J = (e_a, q x e_a), summed in closed form
    void addPoint(const Eigen::Vector3d& q, const Eigen::Vector3d& r, double w) {
        start();
        const Eigen::Matrix3d Q = skew(q);
        A.topLeftCorner<3, 3>().diagonal().array() += w;
        A.block<3, 3>(0, 3).noalias() += w * Q.transpose();
        A.block<3, 3>(3, 0).noalias() += w * Q;
        A.block<3, 3>(3, 3).noalias() += w * (q.squaredNorm() * Eigen::Matrix3d::Identity() - q * q.transpose());
        b.head<3>() += w * r;
        b.tail<3>() += w * q.cross(r);
    }
};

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
    // The pose is solved in a frame centred on the guess's position, not on the map origin: the
    // update rotates about the sensor. About the origin, a rotation of d rad moved a sensor r m
    // away by r * d, so the translation part of each update (and the convergence test on it)
    // grew with the distance travelled: along the simulator's corridor, LiDAR alone, 10
    // iterations per sweep 1 m from the start, 25 at 10 m, 40 at 30 m, for the same pose
    // error. The pose prior (pose_sigma_t) likewise now means metres at the sensor.
    const Eigen::Vector3d centre = initial.translation();
    Pose3 initial_c = initial;  // the guess in the centred frame
    initial_c.translation() -= centre;
    Pose3 T = initial_c;
    Vector6d twist = twist_guess;
    std::array<Motion, kBins + 1> table;
    VoxelHashMap::Neighbor nn;
    std::array<BinNormal, kBins + 1> rest_bins, floor_bins;  // per time bin: floor matches and the rest
    const bool solve = config.solve_twist;
    const int iterations = solve ? std::max(config.max_iterations, config.twist_iterations) : config.max_iterations;
    for (int it = 0; it < iterations; ++it) {
        poseTable(bins, T, twist, table);
        for (auto& b : rest_bins) b.used = false;
        for (auto& b : floor_bins) b.used = false;
        int n = 0, matched = 0, matched_flat = 0, floor_rows = 0;
        double sum2 = 0;
        for (std::size_t i = 0; i < points.size(); ++i) {
            const std::uint8_t bin = bins.bin[i];
            const Motion& S = table[bin];
            const Eigen::Vector3d q = S.R * points[i] + S.t;  // centred frame
            if (!(config.wide ? map.nearest(q + centre, true, nn) : map.match(q + centre, nn))) continue;
            nn.point -= centre;
            if (config.wide && nn.planar) nn.dist2 = std::pow(nn.normal.dot(q - nn.point), 2);
            if (nn.dist2 > max2) continue;
            const bool below = q.z() - T.translation().z() < -config.floor_below;
            if (config.sparse_floor_planes && below && !nn.planar) {
                // See SweepIcpConfig::sparse_floor_planes: the floor's level, not its point
                nn.planar = true;
                nn.normal = Eigen::Vector3d::UnitZ();
                nn.dist2 = std::pow(q.z() - nn.point.z(), 2);
                if (nn.dist2 > max2) continue;
            }
            const bool horizontal = nn.planar && std::abs(nn.normal.z()) > config.horizontal_normal_z;
            if (nn.dist2 < q2) {
                ++matched;
                sum2 += nn.dist2;
                // Floor and ceiling planes, and single scan lines on the floor (no plane, but floor)
                if (nn.planar ? horizontal : nn.level && below) ++matched_flat;
            }
            const double w = gemanMcClure(nn.dist2, k2);
            const bool floor_row = config.floor_share > 0 && horizontal && below;
            floor_rows += floor_row;
            BinNormal& acc = (floor_row ? floor_bins : rest_bins)[solve ? bin : 0];
            if (nn.planar)
                acc.addPlane(q, nn.normal, nn.normal.dot(q - nn.point), w);
            else
                acc.addPoint(q, q - nn.point, w);
            ++n;
        }
        // Expand to the 12 unknowns (left pose perturbation, body twist): the twist row of a
        // point in bin k is tau_k * L_k times its pose row, L_k taking the map-frame (centred)
        // Jacobian into the bin's sensor frame (m = R^T n, p x m = R^T (q x n - t x n))
        Mat12 H = Mat12::Zero(), H_floor = Mat12::Zero();
        Vec12 g = Vec12::Zero(), g_floor = Vec12::Zero();
        auto expand = [&](const std::array<BinNormal, kBins + 1>& sums, Mat12& HH, Vec12& gg) {
            for (std::size_t k = 0; k <= kBins; ++k) {
                const BinNormal& s = sums[k];
                if (!s.used) continue;
                HH.topLeftCorner<6, 6>() += s.A;
                gg.head<6>() += s.b;
                if (!solve) continue;
                const Eigen::Matrix3d Rt = bins.tau[k] * table[k].R.transpose();
                Matrix6d B;
                B << Rt, Eigen::Matrix3d::Zero(), -Rt * skew(table[k].t), Rt;
                const Matrix6d BA = B * s.A;
                HH.block<6, 6>(6, 0) += BA;
                HH.block<6, 6>(0, 6) += BA.transpose();
                HH.bottomRightCorner<6, 6>().noalias() += BA * B.transpose();
                gg.tail<6>().noalias() += B * s.b;
            }
        };
        expand(rest_bins, H, g);
        expand(floor_bins, H_floor, g_floor);
        result.iterations = it + 1;
        result.correspondences = n;
        result.fitness = static_cast<double>(matched) / static_cast<double>(points.size());
        result.structure_points = points.size() - static_cast<std::size_t>(matched_flat);
        result.structure_fitness = result.structure_points
                                       ? static_cast<double>(matched - matched_flat) / result.structure_points
                                       : 0.0;
        result.rmse = matched ? std::sqrt(sum2 / matched) : 0.0;
        if (n < config.min_correspondences) break;
        result.floor_isotropy.reset();
        if (floor_rows >= config.floor_min_matches) {
            Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(H_floor.block<2, 2>(3, 3), Eigen::EigenvaluesOnly);
            const Eigen::Vector2d ev = es.eigenvalues();  // ascending
            if (ev(1) > 0) result.floor_isotropy = std::max(0.0, ev(0)) / ev(1);
        }
        // Floor: at least floor_share of the roll/pitch information (see SweepIcpConfig)
        const double info_rest = H(3, 3) + H(4, 4), info_floor = H_floor(3, 3) + H_floor(4, 4);
        double floor_gain = 1.0;
        if (info_floor > 0 && config.floor_share < 1 && floor_rows >= config.floor_min_matches)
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
        dev << log(T * initial_c.inverse()), twist - twist_guess;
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
        // Degeneracy (see SweepIcpConfig::degenerate_information): eigen-directions of the pose
        // information the matches tell too little about are held to the guess, and so are the
        // same directions of the twist
        {
            Vector6d scale;
            scale << Eigen::Vector3d::Ones(), Eigen::Vector3d::Constant(config.degenerate_lever);
            const Matrix6d Hs = scale.asDiagonal().inverse() * H.topLeftCorner<6, 6>() * scale.asDiagonal().inverse();
            Eigen::SelfAdjointEigenSolver<Matrix6d> es(Hs);
            result.information = es.eigenvalues();
            result.held_directions = 0;
            if (config.degenerate_information > 0) {
                for (int k = 0; k < 6; ++k) {
                    const double missing = config.degenerate_information - es.eigenvalues()(k);
                    if (missing <= 0) continue;
                    ++result.held_directions;
                    // Back to unscaled unknowns (H is in points: one match at weight 1 adds 1)
                    const Vector6d v = scale.asDiagonal() * es.eigenvectors().col(k);
                    const Matrix6d P = missing * v * v.transpose();
                    H.topLeftCorner<6, 6>() += P;
                    g.head<6>() += P * dev.head<6>();
                    if (solve) {
                        const Matrix6d Pt = P * (half * half);
                        H.bottomRightCorner<6, 6>() += Pt;
                        g.tail<6>() += Pt * dev.tail<6>();
                    }
                }
            }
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
    T.translation() += centre;
    result.pose = T;
    result.twist = twist;
    return result;
}

}  // namespace sitewalk::core::slam
