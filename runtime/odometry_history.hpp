#pragma once
// The robot's odometry over the last couple of seconds, by robot-clock stamp: the pose at
// any time inside that window, interpolated between the two states round it. SLAM wants the
// odometry at a sweep's first, middle and last firing (deskew, and the IMU's "up" holding
// roll and pitch); the link's states come at 50-500 Hz, the sweep after its last firing.
// Plain class; the caller guards it when several threads use it.
#include <deque>
#include <optional>

#include "core/types/point_cloud.hpp"
#include "core/types/pose.hpp"
#include "core/types/time.hpp"

namespace sitewalk::runtime {

// The odometry (odom <- base) at a sweep's first firing, its middle and its last firing.
struct SweepOdometry {
    std::optional<core::Pose3> first, middle, last;
    bool complete() const { return first && middle && last; }
};

struct OdometryHistoryConfig {
    double keep_s = 2.0;           // states older than this (behind the newest) are forgotten
    double max_gap_s = 0.25;       // no interpolation across a longer gap between two states
    double max_extrapolate_s = 0.05;  // a stamp this far past the newest state takes the newest
};

class OdometryHistory {
public:
    explicit OdometryHistory(OdometryHistoryConfig config = {}) : config_(config) {}

    // States in time order; one older than or as old as the newest is ignored, and a clock
    // that jumps back by more than max_gap_s (a new link, a restarted robot) starts afresh.
    void add(core::Timestamp stamp, const core::Pose3& odom_base);
    // The pose at `t`; nullopt before the oldest state, past the newest by more than
    // max_extrapolate_s, across a gap, or with no states at all.
    std::optional<core::Pose3> at(core::Timestamp t) const;
    // The odometry at the sweep's first, middle and last firing (per-point times; a sweep
    // without them is taken at its stamp).
    SweepOdometry forSweep(const core::PointCloud& sweep) const;
    std::size_t size() const { return samples_.size(); }
    void clear() { samples_.clear(); }

private:
    struct Sample {
        core::Timestamp stamp;
        core::Pose3 pose;
    };
    OdometryHistoryConfig config_;
    std::deque<Sample> samples_;
};

}  // namespace sitewalk::runtime
