#pragma once
// The console's live recording for Foxglove (core/review/mcap_recording.hpp), as the workers
// see it: the recording in progress, if any, and SLAM's newest map <- odom correction to
// record with each sweep. LiveRuntime owns it and sets the recording; the link's thread
// (sweeps), SLAM's (the correction) and the analysis's (frames, verdicts) read it. Thread-safe.
#include <memory>
#include <mutex>

#include "core/review/mcap_recording.hpp"

namespace sitewalk::runtime {

class FoxgloveSlot {
public:
    std::shared_ptr<core::review::McapRecording> recording() const {
        std::lock_guard lock(mutex_);
        return recording_;
    }
    void setRecording(std::shared_ptr<core::review::McapRecording> r) {
        std::lock_guard lock(mutex_);
        recording_ = std::move(r);
    }
    core::Pose3 mapFromOdom() const {
        std::lock_guard lock(mutex_);
        return map_from_odom_;
    }
    void setMapFromOdom(const core::Pose3& p) {
        std::lock_guard lock(mutex_);
        map_from_odom_ = p;
    }

private:
    mutable std::mutex mutex_;
    std::shared_ptr<core::review::McapRecording> recording_;
    core::Pose3 map_from_odom_ = core::Pose3::Identity();
};

}  // namespace sitewalk::runtime
