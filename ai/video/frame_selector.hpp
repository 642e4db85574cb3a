#pragma once
// Frame selection (beyond the paper, its section 7.3): skip frames that show nearly the
// same view as the last frame kept, so the VLM is not asked twice about one view. A frame
// is kept when its image differs enough from the last kept one, or the robot moved or
// turned enough since then, or too long has passed. Plain class; one per stream.
#include <cstdint>
#include <optional>
#include <vector>

#include "core/types/image.hpp"
#include "core/types/pose.hpp"
#include "core/types/time.hpp"

namespace sitewalk::ai::video {

// A small grey-level thumbnail of a frame: what is compared.
struct FrameSignature {
    int width = 0, height = 0;           // of the thumbnail
    std::vector<std::uint8_t> thumb;     // row-major grey
    bool valid() const { return !thumb.empty(); }

    // From an encoded image (JPEG/PNG); invalid signature if it cannot be decoded.
    static FrameSignature fromEncoded(const std::uint8_t* data, std::size_t size, int thumb_size = 32);
    static FrameSignature fromEncoded(const core::EncodedImage& image, int thumb_size = 32);
    // From 8-bit BGR (3 channels) or grey (1 channel) pixels.
    static FrameSignature fromPixels(const std::uint8_t* pixels, int width, int height, int channels,
                                     int stride_bytes, int thumb_size = 32);
};

// 0 = identical, 1 = completely different: the mean absolute difference of the two
// thumbnails once their mean brightness is removed (an exposure change alone is no new view),
// 1 at an average of 64 grey levels.
double frameDifference(const FrameSignature& a, const FrameSignature& b);

struct FrameSelectorConfig {
    double min_difference = 0.08;     // keep when the view changed at least this much
    double min_translation_m = 0.75;  // ... or the robot moved this far
    double min_rotation_rad = 0.35;   // ... or turned this much (about 20 degrees)
    double max_interval_s = 8.0;      // ... or this long passed since the last kept frame
    int thumb_size = 32;
};

struct SelectionDecision {
    bool keep = false;
    const char* reason = "";          // "first" | "image" | "pose" | "interval" | "duplicate" | "undecodable"
    double difference = 0;
};

class FrameSelector {
public:
    explicit FrameSelector(FrameSelectorConfig config = {});

    // Decides about the next frame of the stream, in capture order. An undecodable image
    // (invalid signature) is kept so the analysis can report it.
    SelectionDecision offer(const FrameSignature& signature, core::Timestamp stamp,
                            const std::optional<core::Pose3>& pose = std::nullopt);
    SelectionDecision offer(const core::EncodedImage& image,
                            const std::optional<core::Pose3>& pose = std::nullopt);
    void reset();

    const FrameSelectorConfig& config() const { return config_; }

private:
    FrameSelectorConfig config_;
    FrameSignature last_sig_;
    std::optional<core::Pose3> last_pose_;
    std::optional<core::Timestamp> last_stamp_;
};

}  // namespace sitewalk::ai::video
