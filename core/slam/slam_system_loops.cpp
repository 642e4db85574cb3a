// SlamSystem's back end: loop searches queued per keyframe and checked one candidate per
// sweep, redundant keyframe clouds, and the display map rebuilt a bounded slice per sweep
// after a loop moved the keyframes.
#include <algorithm>

#include "core/slam/slam_system.hpp"

namespace sitewalk::core::slam {

namespace {

Points transformed(const Points& points, const Pose3& T) {
    Points out(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) out[i] = T * points[i];
    return out;
}

constexpr std::size_t kMaxQueuedSearches = 8;       // older searches give way to newer ones
constexpr std::size_t kRebuildPointsPerSweep = 60000;  // display map rebuild slice
constexpr double kLoopInformationFloor = 0.05;    // share of information along a free direction
// The display map's budget: past kDisplayVoxelLimit voxels (drift on long runs puts the same
// walls into new voxels lap after lap) it is rebuilt from at most kDisplayPointsBudget
// keyframe points, the older keyframes' clouds thinned (every n-th point), the newest whole.
constexpr std::size_t kDisplayVoxelLimit = 300000;
constexpr std::size_t kDisplayPointsBudget = 300000;
constexpr int kDisplayKeepNewest = 20;             // keyframes never thinned

}  // namespace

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

void SlamSystem::queueLoopSearch(const Keyframe& k, const ScanContext& descriptor) {
    if (k.cloud.empty()) return;
    PendingLoop p;
    p.keyframe = k.id;
    p.cloud = k.cloud;
    p.descriptor = descriptor;
    loop_queue_.push_back(std::move(p));
    while (loop_queue_.size() > kMaxQueuedSearches) loop_queue_.pop_front();
}

bool SlamSystem::stepBackEnd() {
    const bool closed = config_.loop_closure && stepLoopClosure();
    enforceCloudBudget();
    if (rebuild_next_ < 0 && point_map_.size() > kDisplayVoxelLimit) {
        rebuild_next_ = 0;
        rebuild_end_ = static_cast<int>(keyframes_.size());
        rebuild_map_ = PointMap(config_.display_voxel);
    }
    stepMapRebuild();
    return closed;
}

// Memory stays bounded however long the run and however the graph drifts: past the budget,
// the cloud standing closest to another kept cloud goes (the newest few always stay).
void SlamSystem::enforceCloudBudget() {
    std::size_t total = 0;
    for (const Keyframe& k : keyframes_) total += k.cloud.size();
    const int keep_newest = 2;  // a queued loop search holds its own copy of its cloud
    while (total > config_.keyframe_points_budget) {
        int victim = -1;
        double best = 1e300;
        const int n = static_cast<int>(keyframes_.size()) - keep_newest;
        for (int i = 0; i < n; ++i) {
            if (keyframes_[static_cast<std::size_t>(i)].cloud.empty()) continue;
            const Eigen::Vector3d pi = graph_.pose(i).translation();
            for (int j = 0; j < static_cast<int>(keyframes_.size()); ++j) {
                if (j == i || keyframes_[static_cast<std::size_t>(j)].cloud.empty()) continue;
                const double d = (graph_.pose(j).translation() - pi).squaredNorm();
                if (d < best) best = d, victim = i;
            }
        }
        if (victim < 0) break;
        Keyframe& k = keyframes_[static_cast<std::size_t>(victim)];
        total -= k.cloud.size();
        Points().swap(k.cloud);
        loops_.forget(victim);
    }
    // The dropped clouds' points stay on the display map (a kept cloud stands next to each)
    // until the next rebuild: rebuilding for every drop reset the viewers every few seconds.
}

// One ICP check per call: the oldest queued keyframe's next candidate.
bool SlamSystem::stepLoopClosure() {
    while (!loop_queue_.empty()) {
        PendingLoop& p = loop_queue_.front();
        const Keyframe& cur = keyframes_[static_cast<std::size_t>(p.keyframe)];
        if (cur.path_length - last_loop_path_ < config_.loop.cooldown) {
            loop_queue_.pop_front();
            continue;
        }
        if (!p.searched) {
            // Candidates from the graph as it is now (an earlier loop may have moved it)
            p.candidates = loops_.candidates(keyframes_, graph_, p.keyframe, p.descriptor);
            std::reverse(p.candidates.begin(), p.candidates.end());  // best last: popped first
            p.searched = true;
        }
        if (p.candidates.empty()) {
            loop_queue_.pop_front();
            continue;
        }
        const LoopCandidate c = p.candidates.back();
        p.candidates.pop_back();
        ++stats_.loop_candidates;
        // A candidate's guess came from the graph when it was searched; refresh its position
        LoopCandidate fresh = c;
        if (!c.by_descriptor) fresh.guess = graph_.pose(c.target).inverse() * graph_.pose(p.keyframe);
        const double from = keyframes_[static_cast<std::size_t>(c.target)].path_length;
        const bool across_break = std::any_of(break_paths_.begin(), break_paths_.end(), [&](double b) { return b >= from; });
        const LoopCheck check = loops_.verify(keyframes_, graph_, p.keyframe, p.cloud, fresh, !across_break);
        if (check.verdict == LoopVerdict::PoorMatch) ++stats_.loops_poor_match;
        if (check.verdict == LoopVerdict::NoOverlap) ++stats_.loops_no_overlap;
        if (check.verdict == LoopVerdict::Inconsistent) ++stats_.loops_inconsistent;
        if (check.verdict == LoopVerdict::Degenerate) ++stats_.loops_degenerate;
        if (check.verdict != LoopVerdict::Accepted) return false;
        PoseGraphEdge e;
        e.from = c.target;
        e.to = p.keyframe;
        e.measurement = check.measurement;
        e.loop = true;
        e.information = config_.loop.geometric_information
                            ? loopInformation(check.translation_structure, config_.loop_sigma_t, config_.loop_sigma_r,
                                              kLoopInformationFloor)
                            : loopInformation(Eigen::Matrix3d::Identity() / 3.0, config_.loop_sigma_t,
                                              config_.loop_sigma_r, 1.0);
        // Heading from sigma_r, roll and pitch (about the current sensor's level axes) weaker
        const Eigen::Vector3d up = graph_.pose(p.keyframe).rotation().transpose() * Eigen::Vector3d::UnitZ();
        const Eigen::Matrix3d yaw_part = up * up.transpose();
        e.information.bottomRightCorner<3, 3>() =
            yaw_part / (config_.loop_sigma_r * config_.loop_sigma_r) +
            (Eigen::Matrix3d::Identity() - yaw_part) / (config_.loop_sigma_tilt * config_.loop_sigma_tilt);
        graph_.addEdge(e);
        const OptimizeReport rep = graph_.optimize();
        stats_.loops_rejected += rep.rejected_loops;
        ++graph_version_;  // the solve moved nodes even when it switched this loop off
        rebuild_next_ = 0;
        rebuild_end_ = static_cast<int>(keyframes_.size());
        rebuild_map_ = PointMap(config_.display_voxel);
        if (!graph_.edges().back().active) return false;
        ++stats_.loops_accepted;
        if (c.by_descriptor) ++stats_.loops_by_descriptor;
        last_loop_path_ = cur.path_length;
        loop_queue_.pop_front();
        return true;
    }
    return false;
}

void SlamSystem::addToPointMap(const Keyframe& k) {
    if (k.cloud.empty()) return;
    const Points pts = transformed(k.cloud, graph_.pose(k.id));
    point_map_.add(pts);
    if (rebuild_next_ >= 0) rebuild_map_.add(pts);
}

// After a loop: the keyframes' clouds at their new poses go into a fresh map a slice per
// sweep; the finished map replaces the shown one (viewers get one reset delta).
void SlamSystem::stepMapRebuild() {
    if (rebuild_next_ < 0) return;
    // Thinning of the older clouds so all of them together fit the display budget
    const int newest_from = rebuild_end_ - kDisplayKeepNewest;
    std::size_t old_points = 0, new_points = 0;
    for (int i = 0; i < rebuild_end_; ++i) (i < newest_from ? old_points : new_points) += keyframes_[static_cast<std::size_t>(i)].cloud.size();
    const std::size_t room = kDisplayPointsBudget > new_points ? kDisplayPointsBudget - new_points : 1;
    const std::size_t stride = std::max<std::size_t>(1, (old_points + room - 1) / room);
    std::size_t budget = kRebuildPointsPerSweep;
    while (rebuild_next_ < rebuild_end_ && budget > 0) {
        const int id = rebuild_next_++;
        const Keyframe& k = keyframes_[static_cast<std::size_t>(id)];
        if (k.cloud.empty()) continue;
        const Pose3& T = graph_.pose(k.id);
        const std::size_t step = id < newest_from ? stride : 1;
        Points pts;
        pts.reserve(k.cloud.size() / step + 1);
        for (std::size_t i = 0; i < k.cloud.size(); i += step) pts.push_back(T * k.cloud[i]);
        rebuild_map_.add(pts);
        budget -= std::min(budget, k.cloud.size());
    }
    if (rebuild_next_ < rebuild_end_) return;
    point_map_.replaceWith(std::move(rebuild_map_));
    rebuild_map_ = PointMap(config_.display_voxel);
    rebuild_next_ = -1;
}

}  // namespace sitewalk::core::slam
