#pragma once
// Every registered sweep's pose, so any time stamp (a camera frame) gets a pose. Poses are
// kept in the odometry frame together with the keyframe they hang from; the map-frame pose
// applies that keyframe's pose-graph correction, so loop closures move old poses too.
// Not thread-safe; one owner.
#include <deque>
#include <functional>
#include <optional>

#include "core/types/pose.hpp"
#include "core/types/time.hpp"

namespace sitewalk::core::slam {

class Trajectory {
public:
    // Correction for keyframe k: map_T_odom that applies to poses anchored on it.
    using Correction = std::function<Pose3(int keyframe)>;

    explicit Trajectory(std::size_t max_samples = 200000) : max_samples_(max_samples) {}

    // Stamps must grow; an older one is ignored (returns false).
    bool add(Timestamp stamp, const Pose3& odom_pose, int keyframe);
    void clear() { samples_.clear(); }
    std::size_t size() const { return samples_.size(); }
    bool empty() const { return samples_.empty(); }
    Timestamp begin() const { return samples_.front().stamp; }
    Timestamp end() const { return samples_.back().stamp; }

    // Map-frame pose at `t`, interpolated between the two samples around it; outside the
    // covered span it extrapolates at most `max_extrapolation` seconds, else nothing.
    std::optional<Pose3> poseAt(Timestamp t, const Correction& correction, double max_extrapolation = 0.2) const;

    struct Sample {
        Timestamp stamp;
        Pose3 odom_pose;
        int keyframe;
    };
    const std::deque<Sample>& samples() const { return samples_; }

private:
    std::size_t max_samples_;
    std::deque<Sample> samples_;
};

}  // namespace sitewalk::core::slam
