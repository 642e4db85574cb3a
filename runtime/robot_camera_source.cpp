#include "runtime/robot_camera_source.hpp"

#include "robot/sim/sim_link.hpp"
#include "runtime/sim_truth.hpp"

namespace sitewalk::runtime {

RobotCameraSource::RobotCameraSource(robot::RobotLink& link)
    : link_(link),
      kind_(dynamic_cast<robot::sim::SimLink*>(&link) ? core::SourceKind::Simulator : core::SourceKind::Go2) {}

void RobotCameraSource::install(robot::RobotLink::Listener& listener) {
    if (auto* sim = dynamic_cast<robot::sim::SimLink*>(&link_)) {
        // The SLAM map frame is the base where the robot was put down: the truth is told in it.
        sim->setSimSink({}, [this, scene_from_map = sim->groundTruthPose()](const robot::sim::SimCameraFrame& f) {
            deliver({f.frame.image, f.odom_base,
                     std::make_shared<const core::FrameTruth>(simFrameTruth(f, scene_from_map))});
        });
        return;
    }
    listener.on_camera = [this](const robot::CameraFrame& f) {
        deliver({f.image, link_.latestState().odom_pose, nullptr});
    };
}

void RobotCameraSource::start(Sink sink) {
    const std::lock_guard lock(mutex_);
    sink_ = std::move(sink);
}

void RobotCameraSource::stop() {
    const std::lock_guard lock(mutex_);
    sink_ = nullptr;
}

void RobotCameraSource::deliver(SourceFrame frame) {
    // The Go2's front camera at the link's own mount, at the size this frame has.
    frame.camera = core::goTwoFrontCamera(link_.cameraExtrinsic());
    if (frame.image.width > 0 && frame.image.height > 0) {
        frame.camera->width = frame.image.width;
        frame.camera->height = frame.image.height;
    }
    const std::lock_guard lock(mutex_);
    if (sink_) sink_(frame);
}

}  // namespace sitewalk::runtime
