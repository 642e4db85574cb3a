#pragma once
// Video import (paper section 4.3): frames sampled with OpenCV at a fixed rate, each
// written into an inspection's frames/ folder under a name that carries its time stamp,
// e.g. frame_000012_t0012.000s.jpg, and recorded in the store.
//
// Threads: a long job; run it off the GUI thread (QtConcurrent). Progress and
// cancellation go through the callback, called on the calling thread.
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "ai/video/video_error.hpp"
#include "core/store/inspection_store.hpp"

namespace sitewalk::ai::video {

// Return false to cancel; `total` is the expected number of frames (0 if unknown).
using ProgressFn = std::function<bool(int done, int total)>;

struct ExtractOptions {
    double fps = 1.0;          // frames per second of video time
    int jpeg_quality = 90;
    int max_width = 0;         // downscale wider frames to this width (0 = keep)
};

struct VideoInfo {
    double fps = 0;            // the file's own frame rate
    int frame_count = 0;       // as the container says (may be approximate)
    double duration_s = 0;
    int width = 0, height = 0;
};

struct ExtractResult {
    int frames_written = 0;
    int first_index = 0;       // frame index of the first frame written
    double last_time_s = 0;
    bool cancelled = false;
    bool truncated = false;    // the file ended before its declared length
};

// Opens `video` and reads its header. Throws VideoError if it is missing, not a video,
// or has no decodable frame.
VideoInfo probeVideo(const std::filesystem::path& video);

// "frame_000012_t0012.000s.jpg"
std::string frameFileName(int index, double t_seconds, const std::string& extension = "jpg");

// A new inspection in `dir` for a video (source kind Video, source = the video's path).
std::unique_ptr<core::InspectionStore> createVideoInspection(const std::filesystem::path& dir,
                                                             const std::filesystem::path& video,
                                                             const std::string& site = "");

// Samples `video` at options.fps into `store` (frames appended after any already there;
// FrameRecord.source is "video:<file name>"). A video that stops decoding part way keeps
// the frames read so far and sets `truncated`; one that yields no frame throws VideoError.
ExtractResult importVideo(const std::filesystem::path& video, core::InspectionStore& store,
                          const ExtractOptions& options = {}, const ProgressFn& progress = {});

}  // namespace sitewalk::ai::video
