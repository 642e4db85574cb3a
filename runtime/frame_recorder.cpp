#include "runtime/frame_recorder.hpp"

namespace sitewalk::runtime {

FrameRecorder::FrameRecorder(core::InspectionStore& store, std::string source)
    : store_(store), source_(std::move(source)) {}

core::FrameRecord FrameRecorder::record(const FrameCapture& frame) {
    core::FrameRecord rec;
    rec.index = store_.nextFrameIndex();
    rec.stamp = frame.image.stamp;
    rec.width = frame.image.width;
    rec.height = frame.image.height;
    rec.pose = frame.pose;
    rec.source = source_;
    rec.id = store_.addFrame(rec, frame.image.bytes, "jpg");
    if (frame.truth) {
        core::FrameTruth truth = *frame.truth;
        truth.frame_id = rec.id;
        store_.setFrameTruth(truth);
    }
    ++stored_;
    for (const Sink& sink : sinks_) sink(rec);
    return rec;
}

}  // namespace sitewalk::runtime
