#include "app/gui/review/export_runner.hpp"

#include <QDir>
#include <QFileInfo>
#include <QTemporaryFile>
#include <QtConcurrent/QtConcurrentRun>

#include "app/gui/background.hpp"

namespace sitewalk::gui {

ExportRunner::ExportRunner(QObject* parent) : QObject(parent) {
    connect(&watcher_, &QFutureWatcher<QString>::finished, this, [this] {
        emit finished(out_, watcher_.result());
    });
}

ExportRunner::~ExportRunner() {
    cancel();
    watcher_.waitForFinished();
}

void ExportRunner::cancel() {
    if (cancel_) cancel_->store(true);
}

QString ExportRunner::folderProblem(const QString& out_file) {
    const QString folder = QFileInfo(out_file).absolutePath();
    if (!QDir().mkpath(folder))
        return tr("The folder %1 does not exist and cannot be made here. Choose another folder for the export.")
            .arg(folder);
    // A real write is the only reliable test (read-only mounts, ACLs, root on a read-only stick).
    QTemporaryFile probe(folder + "/.sitewalk-export-XXXXXX");
    if (!probe.open())
        return tr("SiteWalk cannot write into the folder %1 (%2). Choose a folder you can write to, such as your "
                  "Documents folder or a USB drive, and export again.")
            .arg(folder, probe.errorString());
    return {};
}

QString ExportRunner::plainError(const QString& out_file, const std::string& what) {
    // The exporter's write failures ("Could not write ...") mean the disk is full or the
    // file is too big for it; anything else is passed on as it is.
    if (what.rfind("Could not write", 0) == 0)
        return tr("The export could not be written to %1: the disk is full (or the file is too big for it). Free "
                  "some space or choose another drive, then export again.")
            .arg(out_file);
    if (what.rfind("Cannot write", 0) == 0) return folderProblem(out_file).isEmpty()
                                                        ? QString::fromStdString(what)
                                                        : folderProblem(out_file);
    return QString::fromStdString(what);
}

bool ExportRunner::start(const QString& dir, core::review::ExportFormat format, const QString& out_file) {
    if (running()) return false;
    out_ = out_file;
    if (const QString problem = folderProblem(out_file); !problem.isEmpty()) {
        // Said the same way as a failed export, on the next turn of the event loop.
        QMetaObject::invokeMethod(this, [this, problem] { emit finished(out_, problem); }, Qt::QueuedConnection);
        return true;
    }
    cancel_ = std::make_shared<std::atomic<bool>>(false);
    // The destructor waits for the job, so `this` outlives it; queued calls to a deleted
    // object are dropped by Qt.
    auto cancel = cancel_;
    const std::string dir_s = dir.toStdString(), out_s = out_file.toStdString();
    watcher_.setFuture(QtConcurrent::run(backgroundPool(), [this, cancel, dir_s, out_s, format]() -> QString {
        enterBackgroundJob();
        int last = -1;
        auto report = [&](int done, int total) {
            const int pct = total > 0 ? 100 * done / total : 100;
            if (pct != last) {
                last = pct;
                QMetaObject::invokeMethod(this, [this, pct] { emit this->progress(pct); }, Qt::QueuedConnection);
            }
            return !cancel->load();
        };
        try {
            core::review::exportInspection(dir_s, format, out_s, report);
            return {};
        } catch (const core::review::ExportCancelled&) {
            return ExportRunner::tr("The export was cancelled.");
        } catch (const std::exception& e) {
            return plainError(QString::fromStdString(out_s), e.what());
        }
    }));
    return true;
}

}  // namespace sitewalk::gui
