#pragma once
// Start → Laptop camera: a walk-through on foot. Opens the default camera (Qt Multimedia),
// feeds its frames to a CameraRecorder on a worker thread that stores them, at the
// configured rate, as a new inspection's frames. With no camera it says so plainly.
// Tests feed frames through their own QVideoSink with startWithSink. GUI thread only.
#include <QImage>
#include <QObject>
#include <QString>

#include "app/gui/camera_recorder.hpp"

class QCamera;
class QMediaCaptureSession;
class QThread;
class QVideoSink;

namespace sitewalk::gui {

class WalkThrough : public QObject {
    Q_OBJECT
public:
    explicit WalkThrough(QObject* parent = nullptr);
    ~WalkThrough() override;  // stops and closes the inspection

    static bool cameraAvailable();
    static QString noCameraMessage();

    // Starts the default camera into a new inspection in `dir`. Returns a message for the
    // user when it cannot start (no camera), else empty; later problems come as failed().
    QString start(const QString& dir, const CameraRecorderConfig& config);
    // The same with frames from `sink` (not owned; must outlive the walk-through).
    void startWithSink(QVideoSink* sink, const QString& camera_name, const QString& dir,
                       const CameraRecorderConfig& config);
    void stop();
    bool running() const { return running_; }
    int framesStored() const { return frames_; }

signals:
    void started(const QString& dir);
    void frameStored(int frames);
    void preview(const QImage& image);
    void failed(const QString& message);
    void finished(const QString& dir, int frames);

private:
    void ensureThread();

    QThread* thread_ = nullptr;
    CameraRecorder* recorder_ = nullptr;  // lives on thread_
    QCamera* camera_ = nullptr;
    QMediaCaptureSession* session_ = nullptr;
    QVideoSink* own_sink_ = nullptr;
    QMetaObject::Connection feed_;
    bool running_ = false;
    int frames_ = 0;
};

}  // namespace sitewalk::gui
