#pragma once
// The console's sources without a robot: importing a video file and a walk-through with
// the laptop camera. Each makes a new inspection (under the user's inspections folder),
// shows its progress with a Cancel/Stop button, and asks the window to open the result so
// the timeline shows the frames and the analysis can run on them. Problems a user can
// meet get a plain message (status bar and a non-modal box). GUI thread only.
#include <QMessageBox>
#include <QObject>
#include <QPointer>
#include <QString>
#include <QTimer>

#include "app/gui/camera_recorder.hpp"

class QImage;
class QVideoSink;
class QWidget;

namespace sitewalk::gui {

class JobProgress;
class VideoImportJob;
class WalkThrough;
struct VideoImportResult;

class MediaSources : public QObject {
    Q_OBJECT
public:
    // `window` parents the message boxes; `progress` shows the running job.
    MediaSources(QWidget* window, JobProgress* progress);
    ~MediaSources() override;

    // Where new inspections go (default: the user's inspections folder).
    void setInspectionsRoot(const QString& root) { root_ = root; }
    QString newInspectionDir(const QString& label) const;

    bool busy() const;
    void importVideo(const QString& file, double fps);
    void startCamera(double fps);
    void startCameraWithSink(QVideoSink* sink, const QString& name, double fps);  // tests, other feeds
    void stop();  // cancels an import, ends a walk-through

    VideoImportJob* importJob() const { return import_; }
    WalkThrough* walkThrough() const { return walk_; }
    QString lastProblem() const { return last_problem_; }
    QMessageBox* problemBox() const { return box_; }

signals:
    void openRequested(const QString& dir);  // open this inspection (finished or live)
    void framesAdded();                      // the live inspection grew (at most once a second)
    void liveImage(const QImage& image);
    void message(const QString& text);
    void problem(const QString& text);

private:
    void onImported(const VideoImportResult& r);
    void report(const QString& text);
    void beginCamera();

    QWidget* window_;
    JobProgress* progress_;
    VideoImportJob* import_;
    WalkThrough* walk_;
    QString root_, last_problem_, video_;
    QPointer<QMessageBox> box_;
    QTimer grew_;
};

}  // namespace sitewalk::gui
