#pragma once
// Renders a MapScene with VTK into an offscreen window and reads the pixels back into a
// QImage. No VTK widget: Debian's VTK Qt module is built against Qt 5, which a Qt 6
// process must never load.
// Threads: create, use and destroy on one thread (the view's render thread).
#include <QImage>
#include <QSize>
#include <QString>
#include <memory>

#include "app/gui/map_scene.hpp"
#include "app/gui/orbit_camera.hpp"

namespace sitewalk::gui {

struct RenderStyle {
    bool daylight = false;  // light background for bright sun
};

class VtkSceneRenderer {
public:
    VtkSceneRenderer();
    ~VtkSceneRenderer();
    VtkSceneRenderer(const VtkSceneRenderer&) = delete;
    VtkSceneRenderer& operator=(const VtkSceneRenderer&) = delete;

    // False (with a reason) when no OpenGL window can be made, e.g. no X display.
    bool available() const;
    QString unavailableReason() const;

    QImage render(const MapScene& scene, const OrbitCamera& camera, QSize size,
                  const RenderStyle& style = {});

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace sitewalk::gui
