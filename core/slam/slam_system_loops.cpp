// SlamSystem: loop closure on new keyframes, redundant keyframe clouds, the display map
// after a loop.
#include <algorithm>

#include "core/slam/slam_system.hpp"

namespace sitewalk::core::slam {

static Points transformed(const Points& points, const Pose3& T) {
    Points out(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) out[i] = T * points[i];
    return out;
}

static Matrix6d information(double sigma_t, double sigma_r) {
    Matrix6d I = Matrix6d::Zero();
    I.diagonal() << Eigen::Vector3d::Constant(1 / (sigma_t * sigma_t)), Eigen::Vector3d::Constant(1 / (sigma_r * sigma_r));
    return I;
}

void SlamSystem::dropRedundantCloud(Keyframe& k) {
    if (keyframes_.size() < 2) return;
    const Pose3& pose = graph_.pose(k.id);
    const double d2 = config_.keyframe_redundant_distance * config_.keyframe_redundant_distance;
    for (const Keyframe& o : keyframes_) {
        if (o.id >= k.id - 1) break;  // the previous keyframe is never "older" enough to stand in
        if (o.cloud.empty()) continue;
        const Pose3 d = graph_.pose(o.id).inverse() * pose;
        if (d.translation().squaredNorm() < d2 && Eigen::AngleAxisd(d.rotation()).angle() < config_.keyframe_redundant_angle) {
            Points().swap(k.cloud);
            return;
        }
    }
}

bool SlamSystem::tryLoopClosure(const ScanContext& descriptor) {
    const Keyframe& cur = keyframes_.back();
    if (cur.path_length - last_loop_path_ < config_.loop.cooldown) return false;
    for (const LoopCandidate& c : loops_.candidates(keyframes_, graph_, cur.id, descriptor)) {
        ++stats_.loop_candidates;
        const double from = keyframes_[static_cast<std::size_t>(c.target)].path_length;
        const bool across_break = std::any_of(break_paths_.begin(), break_paths_.end(), [&](double b) { return b >= from; });
        const LoopCheck check = loops_.verify(keyframes_, graph_, cur.id, c, !across_break);
        if (check.verdict == LoopVerdict::PoorMatch) ++stats_.loops_poor_match;
        if (check.verdict == LoopVerdict::NoOverlap) ++stats_.loops_no_overlap;
        if (check.verdict == LoopVerdict::Inconsistent) ++stats_.loops_inconsistent;
        if (check.verdict == LoopVerdict::Degenerate) ++stats_.loops_degenerate;
        if (check.verdict != LoopVerdict::Accepted) continue;
        PoseGraphEdge e;
        e.from = c.target;
        e.to = cur.id;
        e.measurement = check.measurement;
        e.loop = true;
        e.information = information(config_.loop_sigma_t, config_.loop_sigma_r);
        graph_.addEdge(e);
        const OptimizeReport rep = graph_.optimize();
        stats_.loops_rejected += rep.rejected_loops;
        if (!graph_.edges().back().active) continue;
        ++stats_.loops_accepted;
        if (c.by_descriptor) ++stats_.loops_by_descriptor;
        last_loop_path_ = cur.path_length;
        return true;
    }
    return false;
}

void SlamSystem::rebuildPointMap() {
    point_map_.clear();
    for (const Keyframe& k : keyframes_)
        if (!k.cloud.empty()) point_map_.add(transformed(k.cloud, graph_.pose(k.id)));
}

}  // namespace sitewalk::core::slam
