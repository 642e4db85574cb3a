#pragma once
// File → Export: one entry per format (PDF, HTML, Markdown, CSV, JSON, BCF, MCAP). Choosing one asks
// for a file name (ReviewPanel::exportWithDialog), then the export runs off the GUI thread
// with a progress bar and a Cancel button in the status bar; problems (no inspection open,
// folder not writable, disk full) come back as plain sentences. Below them the inspection's
// maps (LAS, PLY, PCD, ROS map, PNG with its world file), written by the same library code
// as `sitewalk-cli export` (core/review/map_export.hpp) on a pool thread, with a busy bar
// once it takes more than a moment. GUI thread only.
#include <QFutureWatcher>
#include <QMenu>
#include <QStringList>

#include "core/review/exporter.hpp"
#include "core/review/map_export.hpp"

namespace sitewalk::gui {

class JobProgress;
class ReviewPanel;

class ExportMenu : public QMenu {
    Q_OBJECT
public:
    ExportMenu(ReviewPanel* review, JobProgress* progress, QWidget* parent = nullptr);

    QAction* actionFor(core::review::ExportFormat format) const;
    // Starts an export to `out_file` without asking (tests, "export again").
    bool exportTo(core::review::ExportFormat format, const QString& out_file);

    QAction* actionFor(core::review::MapFormat format) const;
    // Starts a map export to `out_file` without asking; false (and message()) when it cannot start.
    bool exportMapTo(core::review::MapFormat format, const QString& out_file);

signals:
    void message(const QString& text);
    void exportFinished(const QString& out_file, const QString& error);
    // Every file written (a ROS map's .yaml and .pgm, a PNG and its .pgw), or the error.
    void mapExportFinished(const QStringList& files, const QString& error);

protected:
    void changeEvent(QEvent* event) override;

private:
    void choose(core::review::ExportFormat format);
    void chooseMap(core::review::MapFormat format);
    bool ready();
    bool mapReady(core::review::MapFormat format);
    void retranslate();

    struct MapResult {
        QStringList files;
        QString error;
    };
    static constexpr int kMapFormatCount = 5;

    ReviewPanel* review_;
    JobProgress* progress_;
    QAction* actions_[core::review::kExportFormatCount];
    QAction* map_actions_[kMapFormatCount];
    QFutureWatcher<MapResult>* map_job_;
    bool map_progress_ = false;  // the status bar's progress is the map export's
};

}  // namespace sitewalk::gui
