#include "app/gui/media_sources.hpp"

#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QMessageBox>
#include <QPushButton>
#include <QRegularExpression>

#include "app/common/user_paths.hpp"
#include "app/gui/job_progress.hpp"
#include "app/gui/video_import.hpp"
#include "app/gui/walk_through.hpp"

namespace sitewalk::gui {

MediaSources::MediaSources(QWidget* window, JobProgress* progress)
    : QObject(window), window_(window), progress_(progress) {
    import_ = new VideoImportJob(this);
    walk_ = new WalkThrough(this);
    connect(import_, &VideoImportJob::progress, this, [this](int done, int total) {
        progress_->setProgress(done, total);
        progress_->setText(tr("Importing %1: %n frame(s)", nullptr, done).arg(QFileInfo(video_).fileName()));
    });
    connect(import_, &VideoImportJob::finished, this, &MediaSources::onImported);
    connect(progress_, &JobProgress::cancelRequested, this, &MediaSources::stop);

    grew_.setSingleShot(true);
    grew_.setInterval(1000);
    connect(&grew_, &QTimer::timeout, this, &MediaSources::framesAdded);
    connect(walk_, &WalkThrough::started, this, [this](const QString& dir) {
        emit openRequested(dir);
        emit message(tr("Walk-through started: frames are stored in %1").arg(dir));
    });
    connect(walk_, &WalkThrough::frameStored, this, [this](int n) {
        progress_->setProgress(n, 0);
        progress_->setText(tr("Walk-through: %n frame(s) stored", nullptr, n));
        if (!grew_.isActive()) grew_.start();
    });
    connect(walk_, &WalkThrough::preview, this, &MediaSources::liveImage);
    connect(walk_, &WalkThrough::failed, this, [this](const QString& why) {
        progress_->end();
        report(why);
        walk_->stop();
    });
    connect(walk_, &WalkThrough::finished, this, [this](const QString& dir, int n) {
        progress_->end();
        grew_.stop();
        emit message(tr("Walk-through ended: %n frame(s) stored.", nullptr, n));
        if (n > 0) emit openRequested(dir);  // re-open: the whole, closed inspection
    });
}

MediaSources::~MediaSources() = default;

QString MediaSources::newInspectionDir(const QString& label) const {
    const QString root = root_.isEmpty() ? app::defaultInspectionsDir() : root_;
    QString safe = label;
    safe.replace(QRegularExpression("[^A-Za-z0-9_-]+"), "-");
    const QString base = root + "/" + QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss") + "-" + safe;
    QString dir = base;
    for (int i = 2; QFileInfo::exists(dir); ++i) dir = base + "-" + QString::number(i);
    return dir;
}

bool MediaSources::busy() const { return import_->running() || walk_->running(); }

void MediaSources::report(const QString& text) {
    last_problem_ = text;
    emit message(text);
    emit problem(text);
    if (!window_) return;
    // Non-modal: the window keeps working (and tests keep running) while it is shown.
    if (box_) box_->close();
    box_ = new QMessageBox(QMessageBox::Warning, tr("SiteWalk"), text, QMessageBox::Ok, window_);
    box_->setObjectName("sourceProblemBox");
    box_->setAttribute(Qt::WA_DeleteOnClose);
    box_->open();
}

void MediaSources::importVideo(const QString& file, double fps) {
    if (busy()) {
        emit message(tr("Another import or walk-through is running: stop it first."));
        return;
    }
    video_ = file;
    last_problem_.clear();
    const QString dir = newInspectionDir(QFileInfo(file).completeBaseName());
    progress_->begin(tr("Importing %1…").arg(QFileInfo(file).fileName()), tr("Cancel"));
    import_->start(file, dir, fps);
}

void MediaSources::onImported(const VideoImportResult& r) {
    progress_->end();
    if (!r.message.isEmpty()) report(r.message);
    if (r.ok()) {
        if (r.message.isEmpty()) emit message(tr("Imported %n frame(s) from the video.", nullptr, r.frames));
        emit openRequested(r.inspection_dir);
    }
}

void MediaSources::beginCamera() {
    progress_->begin(tr("Walk-through: starting the camera…"), tr("Stop"));
    progress_->setProgress(0, 0);
}

void MediaSources::startCamera(double fps) {
    if (busy()) {
        emit message(tr("Another import or walk-through is running: stop it first."));
        return;
    }
    last_problem_.clear();
    CameraRecorderConfig config;
    config.fps = fps;
    const QString dir = newInspectionDir("walk-through");
    const QString why = walk_->start(dir, config);
    if (!why.isEmpty()) {
        report(why);
        return;
    }
    beginCamera();
}

void MediaSources::startCameraWithSink(QVideoSink* sink, const QString& name, double fps) {
    if (busy()) return;
    last_problem_.clear();
    CameraRecorderConfig config;
    config.fps = fps;
    const QString dir = newInspectionDir("walk-through");
    walk_->startWithSink(sink, name, dir, config);
    beginCamera();
}

void MediaSources::stop() {
    if (import_->running()) import_->cancel();
    if (walk_->running()) walk_->stop();
}

}  // namespace sitewalk::gui
