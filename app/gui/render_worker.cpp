#include "app/gui/render_worker.hpp"

#include <QElapsedTimer>

namespace sitewalk::gui {

RenderWorker::~RenderWorker() = default;

void RenderWorker::render(const RenderRequest& request) {
    if (!renderer_) renderer_ = std::make_unique<VtkSceneRenderer>();
    if (!renderer_->available()) {
        if (!reported_) emit unavailable(renderer_->unavailableReason());
        reported_ = true;
        emit frameReady(QImage(), 0.0);
        return;
    }
    QElapsedTimer timer;
    timer.start();
    static const MapScene kEmpty;
    QImage image = renderer_->render(request.scene ? *request.scene : kEmpty, request.camera,
                                     request.size, request.style);
    emit frameReady(image, static_cast<double>(timer.nsecsElapsed()) * 1e-6);
}

void RenderWorker::shutdown() { renderer_.reset(); }

}  // namespace sitewalk::gui
