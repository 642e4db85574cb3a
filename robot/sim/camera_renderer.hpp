#pragma once
// The simulated front camera: the scene drawn offscreen with VTK (lit, printed sign faces as
// textures) at a camera pose, read back and encoded as JPEG. VTK needs an X display here:
// run under Xvfb (`xvfb-run -a ...`). The constructor throws std::runtime_error with that
// advice when no display can be opened. Not thread-safe: the thread that renders owns it.
#include <memory>
#include <optional>
#include <string>

#include "core/types/image.hpp"
#include "core/types/pose.hpp"
#include "robot/sim/camera_config.hpp"
#include "robot/sim/scene.hpp"

namespace sitewalk::robot::sim {

class CameraRenderer {
public:
    CameraRenderer(const Scene& scene, CameraConfig cfg);
    ~CameraRenderer();
    CameraRenderer(const CameraRenderer&) = delete;
    CameraRenderer& operator=(const CameraRenderer&) = delete;

    // world <- camera (x forward, y left, z up). JPEG bytes with stamp and size.
    core::EncodedImage render(const core::Pose3& world_T_camera, core::Timestamp stamp);
    const CameraConfig& config() const { return cfg_; }

    // Empty when an X display can be opened, else a message saying what to do.
    static std::optional<std::string> displayProblem();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    CameraConfig cfg_;
};

}  // namespace sitewalk::robot::sim
