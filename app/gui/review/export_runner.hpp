#pragma once
// Runs one export off the GUI thread (QtConcurrent) and reports progress back to it.
// Owned and driven by the GUI thread; the worker opens its own read-only store.
#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <atomic>
#include <memory>
#include <string>

#include "core/review/exporter.hpp"

namespace sitewalk::gui {

class ExportRunner : public QObject {
    Q_OBJECT
public:
    explicit ExportRunner(QObject* parent = nullptr);
    ~ExportRunner() override;  // cancels and waits for a running export

    // False when an export is already running.
    bool start(const QString& inspection_dir, core::review::ExportFormat format, const QString& out_file);
    bool running() const { return watcher_.isRunning(); }
    void cancel();

    // A plain sentence when `out_file`'s folder can't be made or written, else empty.
    static QString folderProblem(const QString& out_file);
    // The exporter's error as a user should read it (disk full, folder not writable).
    static QString plainError(const QString& out_file, const std::string& what);

signals:
    void progress(int percent);
    // error is empty on success; cancelled exports report tr("cancelled") as error.
    void finished(const QString& out_file, const QString& error);

private:
    QFutureWatcher<QString> watcher_;
    std::shared_ptr<std::atomic<bool>> cancel_;
    QString out_;
};

}  // namespace sitewalk::gui
