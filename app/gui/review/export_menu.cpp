#include "app/gui/review/export_menu.hpp"

#include <QDir>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>

#include <QPushButton>

#include "app/gui/job_progress.hpp"
#include "app/gui/review/review_panel.hpp"

namespace sitewalk::gui {
namespace {
using core::review::ExportFormat;
using core::review::kExportFormatCount;
using core::review::kExportFormats;
using core::review::MapFormat;
constexpr MapFormat kMapFormats[] = {MapFormat::Las, MapFormat::Ply, MapFormat::Pcd, MapFormat::RosMap, MapFormat::Png};
}  // namespace

ExportMenu::ExportMenu(ReviewPanel* review, JobProgress* progress, QWidget* parent)
    : QMenu(parent), review_(review), progress_(progress) {
    setObjectName("exportMenu");
    for (int i = 0; i < kExportFormatCount; ++i) {
        const ExportFormat f = kExportFormats[i];
        actions_[i] = addAction(QString(), this, [this, f] { choose(f); });
        actions_[i]->setObjectName(QStringLiteral("export_%1").arg(QString::fromLatin1(core::review::formatName(f))));
    }
    addSeparator();
    for (int i = 0; i < kMapFormatCount; ++i) {
        const MapFormat f = kMapFormats[i];
        map_actions_[i] = addAction(QString(), this, [this, f] { chooseMap(f); });
        map_actions_[i]->setObjectName(QStringLiteral("export_map_%1").arg(QString::fromLatin1(core::review::mapFormatName(f))));
    }
    map_job_ = new QFutureWatcher<MapResult>(this);
    connect(map_job_, &QFutureWatcher<MapResult>::finished, this, [this] {
        const MapResult r = map_job_->result();
        if (map_progress_) progress_->end();  // the bar may be a report export's
        map_progress_ = false;
        emit message(r.error.isEmpty() ? tr("Exported the map to %1").arg(r.files.join(QStringLiteral(", "))) : r.error);
        emit mapExportFinished(r.files, r.error);
    });
    connect(review_, &ReviewPanel::exportProgress, progress_, [this](int pct) { progress_->setProgress(pct, 100); });
    connect(progress_, &JobProgress::cancelRequested, review_, &ReviewPanel::cancelExport);
    connect(review_, &ReviewPanel::exportFinished, this, [this](const QString& out, const QString& error) {
        progress_->end();
        emit message(error.isEmpty() ? tr("Exported to %1").arg(out) : error);
        emit exportFinished(out, error);
    });
    retranslate();
}

QAction* ExportMenu::actionFor(ExportFormat format) const {
    for (int i = 0; i < kExportFormatCount; ++i)
        if (kExportFormats[i] == format) return actions_[i];
    return nullptr;
}

bool ExportMenu::ready() {
    if (review_->inspectionDir().isEmpty()) {
        emit message(tr("Open an inspection first (File → Open inspection), then export it."));
        return false;
    }
    if (review_->exporting()) {
        emit message(tr("An export is already running: wait for it or cancel it."));
        return false;
    }
    return true;
}

void ExportMenu::choose(ExportFormat format) {
    if (!ready()) return;
    // The dialog is the review panel's; the progress shows once the export starts.
    review_->exportWithDialog(format);
    if (review_->exporting()) progress_->begin(tr("Exporting…"), tr("Cancel"));
}

bool ExportMenu::exportTo(ExportFormat format, const QString& out_file) {
    if (!ready()) return false;
    progress_->begin(tr("Exporting to %1…").arg(QFileInfo(out_file).fileName()), tr("Cancel"));
    progress_->setProgress(0, 100);
    if (!review_->startExport(format, out_file)) {
        progress_->end();
        return false;
    }
    return true;
}

QAction* ExportMenu::actionFor(MapFormat format) const {
    for (int i = 0; i < kMapFormatCount; ++i)
        if (kMapFormats[i] == format) return map_actions_[i];
    return nullptr;
}

bool ExportMenu::mapReady(MapFormat format) {
    if (review_->inspectionDir().isEmpty()) {
        emit message(tr("Open an inspection first (File → Open inspection), then export it."));
        return false;
    }
    if (map_job_->isRunning()) {
        emit message(tr("A map export is already running: wait for it to finish."));
        return false;
    }
    bool has = false;
    try {
        has = core::review::hasMapFor(review_->inspectionDir().toStdString(), format);
    } catch (const std::exception& e) {
        emit message(tr("The inspection cannot be read: %1").arg(QString::fromUtf8(e.what())));
        return false;
    }
    if (!has) {
        emit message(core::review::isPointFormat(format)
                         ? tr("This inspection has no LiDAR map to export. Walk it with SLAM running, or export a report instead.")
                         : tr("This inspection has no floor plan to export. Walk it with SLAM running, or export a report instead."));
        return false;
    }
    return true;
}

void ExportMenu::chooseMap(MapFormat format) {
    if (!mapReady(format)) return;
    const QString dir = review_->inspectionDir();
    QString filter, suffix;
    switch (format) {
        case MapFormat::Las: filter = tr("LAS point clouds (*.las)"); suffix = ".las"; break;
        case MapFormat::Ply: filter = tr("PLY point clouds (*.ply)"); suffix = ".ply"; break;
        case MapFormat::Pcd: filter = tr("PCD point clouds (*.pcd)"); suffix = ".pcd"; break;
        case MapFormat::RosMap: filter = tr("ROS maps (*.yaml)"); suffix = ".yaml"; break;
        case MapFormat::Png: filter = tr("PNG images with a world file (*.png)"); suffix = ".png"; break;
    }
    const QString start = QDir(dir).filePath(QFileInfo(dir).fileName() + QStringLiteral("_map") + suffix);
    QString file = QFileDialog::getSaveFileName(parentWidget(), tr("Export the map"), start, filter);
    if (file.isEmpty()) return;
    if (QFileInfo(file).suffix().isEmpty()) file += suffix;
    exportMapTo(format, file);
}

bool ExportMenu::exportMapTo(MapFormat format, const QString& out_file) {
    if (!mapReady(format)) return false;
    const std::filesystem::path dir = review_->inspectionDir().toStdString(), out = out_file.toStdString();
    map_job_->setFuture(QtConcurrent::run([dir, out, format] {
        MapResult r;
        try {
            for (const auto& f : core::review::exportMap(dir, format, out)) r.files << QString::fromStdString(f.string());
        } catch (const std::exception& e) {
            r.error = tr("The map could not be exported: %1").arg(QString::fromUtf8(e.what()));
        }
        return r;
    }));
    // A busy bar only when the export takes more than a moment.
    QTimer::singleShot(300, this, [this, name = QFileInfo(out_file).fileName()] {
        if (!map_job_->isRunning() || progress_->active()) return;
        map_progress_ = true;
        progress_->begin(tr("Exporting the map to %1…").arg(name), tr("Wait"));
        progress_->cancelButton()->setEnabled(false);
        progress_->setProgress(0, 0);
    });
    return true;
}

void ExportMenu::retranslate() {
    setTitle(tr("E&xport"));
    const char* names[kExportFormatCount] = {QT_TR_NOOP("&PDF report…"), QT_TR_NOOP("&HTML page…"),
                                             QT_TR_NOOP("&Markdown…"),   QT_TR_NOOP("&CSV checklist…"),
                                             QT_TR_NOOP("&JSON trace…"), QT_TR_NOOP("&BCF issues for BIM tools…"),
                                             QT_TR_NOOP("MC&AP recording for Foxglove…")};
    for (int i = 0; i < kExportFormatCount; ++i) actions_[i]->setText(tr(names[i]));
    const char* map_names[kMapFormatCount] = {QT_TR_NOOP("Map as &LAS point cloud…"), QT_TR_NOOP("Map as PL&Y point cloud…"),
                                              QT_TR_NOOP("Map as PC&D point cloud…"), QT_TR_NOOP("Floor plan as &ROS map…"),
                                              QT_TR_NOOP("Floor plan as PN&G with world file…")};
    for (int i = 0; i < kMapFormatCount; ++i) map_actions_[i]->setText(tr(map_names[i]));
}

void ExportMenu::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QMenu::changeEvent(event);
}

}  // namespace sitewalk::gui
