#include "app/gui/review/foxglove_record_action.hpp"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QEvent>
#include <QFileDialog>
#include <QSignalBlocker>

#include "runtime/live_runtime.hpp"

namespace sitewalk::gui {

FoxgloveRecordAction::FoxgloveRecordAction(runtime::LiveRuntime* live, QWidget* dialog_parent)
    : QAction(dialog_parent), live_(live), dialog_parent_(dialog_parent) {
    setObjectName("recordFoxglove");
    setCheckable(true);
    connect(this, &QAction::triggered, this, &FoxgloveRecordAction::toggle);
    retranslate();
}

void FoxgloveRecordAction::toggle(bool on) {
    if (!on) {
        stop();
        return;
    }
    const QString start = QDir::home().filePath(
        QStringLiteral("sitewalk_%1.mcap").arg(QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd_HHmmss"))));
    const QString file =
        QFileDialog::getSaveFileName(dialog_parent_, tr("Record for Foxglove"), start, tr("MCAP recordings (*.mcap)"));
    if (file.isEmpty() || !startTo(file.endsWith(QLatin1String(".mcap")) ? file : file + QStringLiteral(".mcap"))) {
        const QSignalBlocker block(this);
        setChecked(false);
    }
}

bool FoxgloveRecordAction::startTo(const QString& file) {
    try {
        live_->startFoxgloveRecording(file.toStdString());
    } catch (const std::exception& e) {
        emit message(tr("Recording for Foxglove could not start: %1").arg(QString::fromUtf8(e.what())));
        const QSignalBlocker block(this);
        setChecked(false);
        return false;
    }
    file_ = file;
    {
        const QSignalBlocker block(this);
        setChecked(true);
    }
    emit message(tr("Recording for Foxglove into %1: every LiDAR sweep, frame and verdict from now on. "
                    "Uncheck File ▸ Record for Foxglove to finish the file.")
                     .arg(file));
    return true;
}

bool FoxgloveRecordAction::stop() {
    std::optional<core::review::McapRecordingStats> stats;
    try {
        stats = live_->stopFoxgloveRecording();
    } catch (const std::exception& e) {
        emit message(tr("The recording for Foxglove could not be finished: %1").arg(QString::fromUtf8(e.what())));
    }
    {
        const QSignalBlocker block(this);
        setChecked(false);
    }
    if (!stats) return false;
    const auto count = [&](const char* topic) {
        const auto it = stats->messages.find(topic);
        return it == stats->messages.end() ? 0ull : static_cast<unsigned long long>(it->second);
    };
    emit message(tr("Recorded for Foxglove in %1: %2 LiDAR sweeps, %3 frames, %4 verdicts.")
                     .arg(file_)
                     .arg(count(core::review::mcap_topic::kLidarPoints))
                     .arg(count(core::review::mcap_topic::kImage))
                     .arg(count(core::review::mcap_topic::kVerdicts)));
    return true;
}

void FoxgloveRecordAction::retranslate() {
    setText(tr("&Record for Foxglove…"));
    setStatusTip(tr("Record the live walk as an MCAP file for Foxglove while it runs."));
}

bool FoxgloveRecordAction::event(QEvent* e) {
    if (e->type() == QEvent::LanguageChange) retranslate();
    return QAction::event(e);
}

}  // namespace sitewalk::gui
