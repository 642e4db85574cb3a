#pragma once
// Owns the VTK renderer on the 3D view's own thread, so a slow software-GL frame never
// holds up the GUI thread. Requests arrive as queued calls; each answer is one image.
#include <QImage>
#include <QObject>
#include <memory>

#include "app/gui/map_scene.hpp"
#include "app/gui/orbit_camera.hpp"
#include "app/gui/vtk_scene_renderer.hpp"

namespace sitewalk::gui {

struct RenderRequest {
    MapSceneSnapshot scene;
    OrbitCamera camera;
    QSize size;
    RenderStyle style;
};

class RenderWorker : public QObject {
    Q_OBJECT
public:
    using QObject::QObject;
    ~RenderWorker() override;

    // Render thread only.
    void render(const RenderRequest& request);
    void shutdown();  // drops the VTK objects; call on the render thread before it ends

signals:
    void frameReady(const QImage& image, double render_ms);
    void unavailable(const QString& reason);

private:
    std::unique_ptr<VtkSceneRenderer> renderer_;
    bool reported_ = false;
};

}  // namespace sitewalk::gui
