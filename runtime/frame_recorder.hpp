#pragma once
// The one place a frame becomes a stored frame: its image, the pose the robot believed
// when it was taken (localization's, never the simulator's truth) and, from the simulator
// only, what was truly in view, stored apart where only evaluation reads it. Each stored
// frame then goes to the sinks (the live analysis queue, the console's timeline).
// Plain class on the caller's thread; it does not own the store.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/store/inspection_store.hpp"
#include "core/types/image.hpp"
#include "core/types/pose.hpp"

namespace sitewalk::runtime {

class FrameRecorder {
public:
    using Sink = std::function<void(const core::FrameRecord&)>;

    FrameRecorder(core::InspectionStore& store, std::string source);

    // Stores the frame (the next index): `image` a JPEG with its stamp and size, `pose` the
    // base in the map frame as localization had it, `truth` the simulator's (its frame_id is
    // set here). Then hands the record to the sinks. Throws core::StoreError (a full disk, a
    // broken folder); nothing is handed on then.
    core::FrameRecord record(const core::EncodedImage& image, const std::optional<core::Pose3>& pose,
                             const std::optional<core::FrameTruth>& truth = std::nullopt);
    void addSink(Sink sink) { sinks_.push_back(std::move(sink)); }

    int stored() const { return stored_; }
    const std::string& source() const { return source_; }

private:
    core::InspectionStore& store_;
    std::string source_;
    std::vector<Sink> sinks_;
    int stored_ = 0;
};

}  // namespace sitewalk::runtime
