#include "app/gui/review/export_runner.hpp"

#include <QtConcurrent/QtConcurrentRun>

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

bool ExportRunner::start(const QString& dir, core::review::ExportFormat format, const QString& out_file) {
    if (running()) return false;
    out_ = out_file;
    cancel_ = std::make_shared<std::atomic<bool>>(false);
    // The destructor waits for the job, so `this` outlives it; queued calls to a deleted
    // object are dropped by Qt.
    auto cancel = cancel_;
    const std::string dir_s = dir.toStdString(), out_s = out_file.toStdString();
    watcher_.setFuture(QtConcurrent::run([this, cancel, dir_s, out_s, format]() -> QString {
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
            return QString::fromStdString(e.what());
        }
    }));
    return true;
}

}  // namespace sitewalk::gui
