#include "core/slam/loop_closure.hpp"

#include <algorithm>
#include <Eigen/Eigenvalues>
#include <cmath>

namespace sitewalk::core::slam {

const char* toString(LoopVerdict verdict) {
    switch (verdict) {
    case LoopVerdict::Accepted: return "accepted";
    case LoopVerdict::PoorMatch: return "poor match";
    case LoopVerdict::NoOverlap: return "no overlap";
    case LoopVerdict::Inconsistent: return "inconsistent with odometry";
    case LoopVerdict::Degenerate: return "degenerate (corridor-like)";
    }
    return "unknown";
}

static Points transformed(const Points& points, const Pose3& T) {
    Points out(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) out[i] = T * points[i];
    return out;
}

double overlapShare(const Points& a, const Points& b, const Pose3& b_in_a, double distance) {
    if (a.empty() || b.empty()) return 0;
    VoxelHashMap map({std::max(0.1, 2 * distance), 4, 1e9});
    map.addPoints(transformed(b, b_in_a));
    IcpConfig c;
    c.quality_distance = distance;
    return scoreAlignment(a, map, Pose3::Identity(), c).fitness;
}

ScanContext LoopDetector::describe(const Points& cloud, const Pose3& map_pose) const {
    return makeScanContext(levelled(cloud, map_pose), config_.descriptor);
}

Eigen::Matrix3d translationStructure(const Points& source, const VoxelHashMap& map, const Pose3& pose, double distance) {
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    int n = 0;
    VoxelHashMap::Neighbor nb;
    for (const auto& p : source) {
        if (!map.nearest(pose * p, false, nb) || nb.dist2 > distance * distance || !nb.planar) continue;
        H += nb.normal * nb.normal.transpose();
        ++n;
    }
    return n ? Eigen::Matrix3d(H / n) : Eigen::Matrix3d::Zero();
}

double translationConstraint(const Points& source, const VoxelHashMap& map, const Pose3& pose, double distance) {
    return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(translationStructure(source, map, pose, distance)).eigenvalues()(0);
}

Matrix6d loopInformation(const Eigen::Matrix3d& structure, double sigma_t, double sigma_r, double floor) {
    // Surfaces facing every way give eigenvalues of about 1/3 each: full information there
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(structure);
    const Eigen::Vector3d share = (3.0 * es.eigenvalues().cwiseMax(0.0)).cwiseMin(1.0).cwiseMax(floor);
    Matrix6d I = Matrix6d::Zero();
    I.topLeftCorner<3, 3>() = es.eigenvectors() * share.asDiagonal() * es.eigenvectors().transpose() / (sigma_t * sigma_t);
    I.bottomRightCorner<3, 3>() = Eigen::Matrix3d::Identity() / (sigma_r * sigma_r);
    return I;
}

void LoopDetector::remember(int keyframe, ScanContext descriptor) {
    if (config_.scan_context && !descriptor.empty()) db_.add(keyframe, std::move(descriptor));
}

std::vector<LoopCandidate> LoopDetector::candidates(const std::vector<Keyframe>& kfs, const PoseGraph& graph,
                                                    int current, const ScanContext& query) const {
    std::vector<LoopCandidate> out;
    const Keyframe& cur = kfs[static_cast<std::size_t>(current)];
    const Pose3& cur_pose = graph.pose(current);
    auto oldEnough = [&](int id) {
        return id >= 0 && id < current && cur.path_length - kfs[static_cast<std::size_t>(id)].path_length >= config_.min_travel &&
               !kfs[static_cast<std::size_t>(id)].cloud.empty();
    };
    // Near the drifted estimate
    int best = -1;
    double best_d = config_.search_radius;
    for (int id = 0; id < current; ++id) {
        if (cur.path_length - kfs[static_cast<std::size_t>(id)].path_length < config_.min_travel) break;
        if (!oldEnough(id)) continue;
        const double d = (graph.pose(id).translation() - cur_pose.translation()).norm();
        if (d < best_d) best_d = d, best = id;
    }
    if (best >= 0) out.push_back({best, graph.pose(best).inverse() * cur_pose, false, 1.0});
    // Anywhere, by descriptor; the heading guess comes from the best column shift
    if (config_.scan_context && !query.empty()) {
        for (const auto& c : db_.query(query, oldEnough, config_.max_verifications)) {
            if (c.id == best) continue;
            Pose3 guess = Pose3::Identity();
            guess.linear() = levelToSensor(graph.pose(c.id)) *
                             Eigen::AngleAxisd(c.match.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                             levelToSensor(cur_pose).transpose();
            out.push_back({c.id, guess, true, c.match.distance});
        }
    }
    if (static_cast<int>(out.size()) > config_.max_verifications) out.resize(static_cast<std::size_t>(config_.max_verifications));
    return out;
}

LoopCheck LoopDetector::verify(const std::vector<Keyframe>& kfs, const PoseGraph& graph, int current,
                               const LoopCandidate& cand, bool check_drift) const {
    return verify(kfs, graph, current, kfs[static_cast<std::size_t>(current)].cloud, cand, check_drift);
}

LoopCheck LoopDetector::verify(const std::vector<Keyframe>& kfs, const PoseGraph& graph, int current, const Points& cloud,
                               const LoopCandidate& cand, bool check_drift) const {
    LoopCheck check;
    check.candidate = cand;
    const Keyframe& cur = kfs[static_cast<std::size_t>(current)];
    const Keyframe& tgt = kfs[static_cast<std::size_t>(cand.target)];
    // Target: the candidate's neighbourhood, in the candidate's sensor frame
    VoxelHashMap submap({0.2, 6, 1e9});
    const Pose3 tgt_inv = graph.pose(cand.target).inverse();
    const int n = static_cast<int>(kfs.size());
    for (int j = std::max(0, cand.target - config_.submap_half); j <= std::min(n - 1, cand.target + config_.submap_half); ++j) {
        const Keyframe& k = kfs[static_cast<std::size_t>(j)];
        if (cur.path_length - k.path_length < config_.min_travel || k.cloud.empty()) continue;
        submap.addPoints(transformed(k.cloud, tgt_inv * graph.pose(j)));
    }
    const PlaceMatch m = verifyPlace(cloud, submap, cand.guess, place_);
    check.measurement = m.pose;
    check.fitness = m.fitness;
    check.rmse = m.rmse;
    if (!m.accepted) return check;
    const Eigen::Matrix3d structure = translationStructure(cloud, submap, m.pose, IcpConfig{}.quality_distance);
    check.constraint = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(structure).eigenvalues()(0);
    const Eigen::Matrix3d R = m.pose.rotation();
    check.translation_structure = R.transpose() * structure * R;
    if (check.constraint < config_.min_constraint) {
        check.verdict = LoopVerdict::Degenerate;
        return check;
    }
    // Both ways: the candidate's own cloud must also lie on the aligned sweep
    check.overlap = overlapShare(tgt.cloud, cloud, m.pose, IcpConfig{}.quality_distance);
    if (check.overlap < config_.min_overlap) {
        check.verdict = LoopVerdict::NoOverlap;
        return check;
    }
    // The correction must be one the odometry can have drifted by since the candidate
    const Pose3 estimate = graph.pose(cand.target).inverse() * graph.pose(current);
    const Pose3 delta = estimate.inverse() * m.pose;
    const double travel = std::max(0.0, cur.path_length - tgt.path_length);
    check.correction_t = delta.translation().norm();
    check.correction_r = Eigen::AngleAxisd(delta.rotation()).angle();
    const bool too_far = check.correction_t > config_.drift_floor_t + config_.drift_rate_t * travel ||
                         check.correction_r > config_.drift_floor_r + config_.drift_rate_r * travel;
    if (check_drift && too_far) {
        check.verdict = LoopVerdict::Inconsistent;
        return check;
    }
    check.verdict = LoopVerdict::Accepted;
    return check;
}

}  // namespace sitewalk::core::slam
