#pragma once
// Start → Import a video: decodes a video file with OpenCV (ai/video) into a new
// inspection's frames on a worker thread (QtConcurrent), with progress and cancellation.
// A file that stops decoding part way keeps the frames read so far and says so plainly.
// Owned and driven by the GUI thread; the worker owns the store it writes.
#include <QFutureWatcher>
#include <QMetaType>
#include <QObject>
#include <QString>
#include <atomic>
#include <memory>

namespace sitewalk::gui {

struct VideoImportResult {
    enum class Problem { None, NotFound, NotAVideo, CannotCreate, Failed };
    Problem problem = Problem::None;
    QString detail;          // the library's own words, for the log and "Failed"
    QString inspection_dir;  // where the frames went (empty when nothing was kept)
    int frames = 0;          // frames stored
    double last_time_s = 0;  // video time of the last stored frame
    bool cancelled = false;
    bool truncated = false;  // the file ended early or is damaged part way
    QString message;         // for the user: what happened and what to do; empty = all fine
    bool ok() const { return frames > 0; }
};

class VideoImportJob : public QObject {
    Q_OBJECT
public:
    explicit VideoImportJob(QObject* parent = nullptr);
    ~VideoImportJob() override;  // cancels and waits for a running import

    // Samples `video` at `fps` frames per second of video time into a new inspection in
    // `inspection_dir` (made; must be absent or empty). False when one is already running.
    bool start(const QString& video, const QString& inspection_dir, double fps);
    bool running() const { return watcher_.isRunning(); }
    void cancel();
    // The next import cancels itself once `frames` frames are stored, exactly as if Cancel
    // were pressed right then (0 = never). For tests: a cancel sent from the GUI thread races
    // the decoder, which may finish a short video first.
    void cancelAfterFrames(int frames) { cancel_after_ = frames; }

    // The message for a result (used by finished; public for tests).
    static QString describe(const VideoImportResult& r, const QString& video);

signals:
    void progress(int done, int total);  // total 0 = unknown
    void finished(const sitewalk::gui::VideoImportResult& result);

private:
    QFutureWatcher<VideoImportResult> watcher_;
    std::shared_ptr<std::atomic<bool>> cancel_;
    int cancel_after_ = 0;
    QString video_;
};

}  // namespace sitewalk::gui

Q_DECLARE_METATYPE(sitewalk::gui::VideoImportResult)
