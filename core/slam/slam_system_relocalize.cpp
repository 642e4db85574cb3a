// SlamSystem: finding the robot again after tracking was lost (own map or loaded map).
#include <algorithm>

#include "core/slam/slam_system.hpp"

namespace sitewalk::core::slam {

namespace {
constexpr int kPlaceCheckEvery = 10;    // sweeps between place checks in localization mode
constexpr double kPlaceNear = 2.0;      // m: saved places that count as "here"
constexpr double kPlaceFar = 4.0;       // m: saved places that count as "elsewhere"
constexpr double kPlaceMargin = 0.08;   // descriptor distance by which elsewhere must look better
}  // namespace

static Points transformed(const Points& points, const Pose3& T) {
    Points out(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) out[i] = T * points[i];
    return out;
}

// Scan Context candidates among the loaded `places` (sensor poses, map frame), checked by ICP on `map`.
bool SlamSystem::relocalizeByDescriptor(const Points& frame, const std::vector<Pose3>& places, const VoxelHashMap& map,
                                        Pose3& found) const {
    const Pose3 now = odometry_.pose();
    const ScanContext q = loops_.describe(frame, now);
    ScanContextDatabase db(config_.loop.descriptor);
    for (std::size_t i = 0; i < places.size() && i < loaded_descriptors_.size(); ++i)
        if (!loaded_descriptors_[i].empty()) db.add(static_cast<int>(i), loaded_descriptors_[i]);
    for (const auto& c : db.query(q, [](int) { return true; }, config_.loop.max_verifications)) {
        const Pose3& place = places[static_cast<std::size_t>(c.id)];
        Pose3 guess = place;
        guess.linear() = place.rotation() * levelToSensor(place) *
                         Eigen::AngleAxisd(c.match.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * levelToSensor(now).transpose();
        const PlaceMatch m = verifyPlace(frame, map, guess, config_.place);
        if (m.accepted) {
            found = m.pose;
            return true;
        }
    }
    return false;
}

bool SlamSystem::relocalizeInOwnMap(const Points& frame) {
    if (keyframes_.empty()) return false;
    // The map built so far, around the places the descriptor points at
    std::vector<Pose3> places;
    for (const Keyframe& k : keyframes_) places.push_back(graph_.pose(k.id));
    VoxelHashMap map({0.2, 20, 1e9});
    const Pose3 now = odometry_.pose();
    const ScanContext q = loops_.describe(frame, now);
    for (const auto& c : loops_.descriptors().query(q, [](int) { return true; }, config_.loop.max_verifications)) {
        map.clear();
        const int n = static_cast<int>(keyframes_.size());
        for (int j = std::max(0, c.id - config_.loop_submap_half); j <= std::min(n - 1, c.id + config_.loop_submap_half); ++j)
            map.addPoints(transformed(keyframes_[static_cast<std::size_t>(j)].cloud, graph_.pose(j)));
        const Pose3& place = places[static_cast<std::size_t>(c.id)];
        Pose3 guess = place;
        guess.linear() = place.rotation() * levelToSensor(place) *
                         Eigen::AngleAxisd(c.match.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * levelToSensor(now).transpose();
        const PlaceMatch m = verifyPlace(frame, map, guess, config_.place);
        if (!m.accepted) continue;
        // Back into the odometry frame the newest keyframe hangs from
        odometry_.resetTo(correction(n - 1).inverse() * m.pose, true);
        relocalized_edge_ = true;
        ++stats_.relocalizations;
        return true;
    }
    return false;
}

bool SlamSystem::placeLooksElsewhere(const Points& frame, const Pose3& pose) const {
    const ScanContext q = loops_.describe(frame, pose);
    double here = 1.0, elsewhere = 1.0;
    for (std::size_t i = 0; i < loaded_places_.size() && i < loaded_descriptors_.size(); ++i) {
        if (loaded_descriptors_[i].empty()) continue;
        const double d = compareScanContexts(q, loaded_descriptors_[i]).distance;
        const double away = (loaded_places_[i].translation() - pose.translation()).norm();
        if (away < kPlaceNear) here = std::min(here, d);
        else if (away > kPlaceFar) elsewhere = std::min(elsewhere, d);
    }
    return elsewhere + kPlaceMargin < here;
}

void SlamSystem::watchForKidnap(const OdometryResult& r) {
    if (mode_ != SlamMode::Localization || !r.accepted) return;
    if (last_tracked_ && !kidnap_search_) {
        const double dt = r.stamp.seconds() - last_tracked_->stamp.seconds();
        const Pose3 d = last_tracked_->pose.inverse() * r.pose;
        const double moved = d.translation().norm(), turned = Eigen::AngleAxisd(d.rotation()).angle();
        if (dt > 0 && dt < 2.0 &&
            (moved > config_.jump_translation + config_.jump_speed * dt ||
             turned > config_.jump_rotation + config_.jump_turn_rate * dt)) {
            kidnap_search_ = true;
            search_sweeps_ = 0;
        }
    }
    // Every so often: does the sweep look more like a saved place elsewhere than like the
    // saved places around the tracked pose? Then the tracked pose is doubtful: search.
    if (!kidnap_search_ && !r.frame.empty() && ++place_checks_ % kPlaceCheckEvery == 0 && placeLooksElsewhere(r.frame, r.pose)) {
        kidnap_search_ = true;
        search_sweeps_ = 0;
    }
    last_tracked_.emplace();
    last_tracked_->stamp = r.stamp;
    last_tracked_->pose = r.pose;
    if (kidnap_search_) relocalize_now_ = relocalize_now_ || search_sweeps_++ % std::max(1, config_.relocalize_every) == 0;
}

bool SlamSystem::tryRelocalize(const Points& frame, Timestamp) {
    if (!place_map_ || loaded_places_.empty()) return false;
    Pose3 found;
    bool ok = relocalizeByDescriptor(frame, loaded_places_, *place_map_, found);
    if (!ok) {
        // Maps saved without descriptors: try every place and heading (slow)
        const bool any_descriptor = std::any_of(loaded_descriptors_.begin(), loaded_descriptors_.end(),
                                                [](const ScanContext& d) { return !d.empty(); });
        if (any_descriptor) return false;
        const PlaceMatch m = relocalize(voxelDownsample(frame, 0.3), *place_map_, loaded_places_, config_.place);
        if (!m.accepted) return false;
        found = m.pose;
    }
    odometry_.resetTo(found, false);
    ++stats_.relocalizations;
    kidnap_search_ = false;
    last_tracked_.reset();  // the jump to the found pose is no kidnap
    return true;
}

}  // namespace sitewalk::core::slam
