// SlamSystem: finding the robot again after tracking was lost (own map or loaded map).
#include <algorithm>

#include "core/slam/slam_system.hpp"

namespace sitewalk::core::slam {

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
    return true;
}

}  // namespace sitewalk::core::slam
