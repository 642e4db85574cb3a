#include "runtime/frame_recorder.hpp"

namespace sitewalk::runtime {

FrameRecorder::FrameRecorder(core::InspectionStore& store, std::string source)
    : store_(store), source_(std::move(source)) {}

core::FrameRecord FrameRecorder::record(const core::EncodedImage& image, const std::optional<core::Pose3>& pose,
                                        const std::optional<core::FrameTruth>& truth) {
    core::FrameRecord rec;
    rec.index = store_.nextFrameIndex();
    rec.stamp = image.stamp;
    rec.width = image.width;
    rec.height = image.height;
    rec.pose = pose;
    rec.source = source_;
    rec.id = store_.addFrame(rec, image.bytes, "jpg");
    if (truth) {
        core::FrameTruth t = *truth;
        t.frame_id = rec.id;
        store_.setFrameTruth(t);
    }
    ++stored_;
    for (const Sink& sink : sinks_) sink(rec);
    return rec;
}

}  // namespace sitewalk::runtime
