#pragma once
// Our Qt 6 host for VTK: the scene is rendered offscreen on a render thread and the image
// painted here. Mouse: left-drag orbits, right/middle-drag (or Shift+left) pans, the wheel
// zooms; keys: arrows orbit (pan with Shift), +/- zoom. Redraws are coalesced: requests
// set a dirty flag and at most one frame is in flight. GUI thread only.
#include <QImage>
#include <QPointF>
#include <QTimer>
#include <QWidget>

#include "app/gui/map_scene.hpp"
#include "app/gui/orbit_camera.hpp"
#include "app/gui/render_worker.hpp"

class QThread;

namespace sitewalk::gui {

class VtkView : public QWidget {
    Q_OBJECT
public:
    explicit VtkView(QWidget* parent = nullptr);
    ~VtkView() override;

    void setScene(MapSceneSnapshot scene);
    const OrbitCamera& camera() const { return camera_; }
    void setCamera(const OrbitCamera& camera);
    void setStyle(const RenderStyle& style);
    // When on, the left button reports floor points instead of orbiting.
    void setLeftButtonPicks(bool on) { left_picks_ = on; }

    QImage lastFrame() const { return frame_; }
    int framesRendered() const { return frames_; }
    double lastRenderMs() const { return last_ms_; }

public slots:
    void requestRender();

signals:
    void floorPressed(QPointF xy);
    void floorDragged(QPointF xy);
    void floorReleased(QPointF xy);
    void cameraChanged();
    void frameShown();

protected:
    void paintEvent(QPaintEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void showEvent(QShowEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;

private:
    void pump();
    void onFrame(const QImage& image, double ms);
    std::optional<QPointF> floorAt(QPointF pos) const;

    QThread* thread_ = nullptr;
    RenderWorker* worker_ = nullptr;
    QTimer pump_timer_;
    MapSceneSnapshot scene_;
    OrbitCamera camera_;
    RenderStyle style_;
    QImage frame_;
    QString unavailable_;
    bool dirty_ = true, in_flight_ = false, left_picks_ = false, picking_ = false;
    Qt::MouseButton drag_button_ = Qt::NoButton;
    QPointF last_pos_;
    int frames_ = 0;
    double last_ms_ = 0;
};

}  // namespace sitewalk::gui
