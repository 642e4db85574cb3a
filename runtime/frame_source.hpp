#pragma once
// Where an inspection's frames come from: the simulator's camera, the Go2's, a video file or
// the laptop's camera. Each source hands its frames, one at a time, to the sink it is
// started with (the recorder, directly or through the live analysis); what a frame carries
// is the same whatever the source.
#include <functional>
#include <memory>
#include <optional>

#include "core/store/records.hpp"
#include "core/types/image.hpp"
#include "core/types/pose.hpp"

namespace sitewalk::runtime {

struct SourceFrame {
    core::EncodedImage image;                       // a JPEG, its size, its stamp on the source's clock
    std::optional<core::Pose3> odom_base;           // the robot's odometry (odom <- base) when it came; none without a robot
    std::shared_ptr<const core::FrameTruth> truth;  // what was truly in view: from the simulator only
    std::optional<core::CameraModel> camera{};      // the camera with its mount on the robot; none off a robot
};

class FrameSource {
public:
    using Sink = std::function<void(const SourceFrame&)>;

    virtual ~FrameSource() = default;
    virtual core::SourceKind kind() const = 0;
    // From now on frames go to `sink`. A live source (a robot, a camera) calls it on its own
    // thread until stop(); a file is read to its end, or until stop(), inside start(), on the
    // caller's thread. The sink may throw (a full disk): a file source then stops and rethrows.
    virtual void start(Sink sink) = 0;
    // Any thread: once it returns no frame reaches the sink.
    virtual void stop() = 0;
};

}  // namespace sitewalk::runtime
