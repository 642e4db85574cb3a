#pragma once
// The simulated front camera's settings (shared by the renderer and the visibility test).
namespace sitewalk::robot::sim {

struct CameraConfig {
    int width = 1280;
    int height = 720;
    double hfov_deg = 100;     // wide angle; the vertical field follows from the aspect ratio
    double rate_hz = 2;        // frames per simulated second (0 = only on request)
    int jpeg_quality = 88;
    double vfov_deg() const;
};

}  // namespace sitewalk::robot::sim
