#pragma once
// FrameFilter over ai/video's FrameSelector (image similarity + pose change). Header-only
// so that sitewalk_ai_stages does not depend on the video library.
#include "ai/stages/clause_retriever.hpp"
#include "ai/video/frame_selector.hpp"

namespace sitewalk::ai::stages {

class SelectorFrameFilter : public FrameFilter {
public:
    explicit SelectorFrameFilter(video::FrameSelectorConfig config = {}) : selector_(config) {}
    bool keep(const core::FrameRecord& frame, const std::vector<std::uint8_t>& image, std::string* reason) override {
        const auto sig = video::FrameSignature::fromEncoded(image.data(), image.size(), selector_.config().thumb_size);
        const auto d = selector_.offer(sig, frame.stamp, frame.pose);
        if (reason) *reason = d.reason;
        return d.keep;
    }

private:
    video::FrameSelector selector_;
};

}  // namespace sitewalk::ai::stages
