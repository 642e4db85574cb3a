// MainWindow: the Drive and Review arrangements of the docks, switched in one click from the
// toolbar or View menu and remembered between runs.
//   Drive:  the 3D map large on the left (trace and report tabs behind it); the camera on the
//           right over the floor plan, mission and robot (tabs); the timeline along the bottom.
//   Review: the report on the left, the trace beside it (mission and robot behind it), the
//           camera over the floor plan (the 3D map behind it) on the right; the timeline
//           along the bottom.
// GUI thread only.
#include <QAction>
#include <QDockWidget>
#include <QSettings>
#include <QTimer>
#include <algorithm>

#include "app/gui/main_window.hpp"
#include "app/gui/map_view.hpp"
#include "app/gui/review/review_panel.hpp"

namespace sitewalk::gui {

QAction* MainWindow::findRobotAction() const { return map_->findRobotAction(); }

void MainWindow::setLayoutPreset(Layout layout) {
    layout_ = layout;
    {
        const QSignalBlocker b1(drive_layout_), b2(review_layout_);
        drive_layout_->setChecked(layout == Layout::Drive);
        review_layout_->setChecked(layout == Layout::Review);
    }
    QSettings store;
    store.setValue("window/layout", layout == Layout::Review ? "review" : "drive");
    arrangeDocks(layout);
    // Dock sizes only hold once the new arrangement has been laid out: size again after it.
    sizeDocks(layout);
    QTimer::singleShot(0, this, [this, layout] {
        if (layout_ == layout) sizeDocks(layout);
    });
}

void MainWindow::arrangeDocks(Layout layout) {
    const QList<QDockWidget*> all{map_dock_,   floor_plan_dock_, camera_dock_,  trace_dock_,
                                  report_dock_, timeline_dock_,   mission_dock_, robot_dock_};
    for (auto* d : all) {
        removeDockWidget(d);
        d->setFloating(false);
    }
    auto place = [this](QDockWidget* d, Qt::DockWidgetArea area) {
        addDockWidget(area, d);
        d->show();
    };
    if (layout == Layout::Drive) {
        place(map_dock_, Qt::LeftDockWidgetArea);
        place(camera_dock_, Qt::RightDockWidgetArea);
        splitDockWidget(map_dock_, camera_dock_, Qt::Horizontal);
        floor_plan_dock_->show();
        splitDockWidget(camera_dock_, floor_plan_dock_, Qt::Vertical);
        for (auto* d : {mission_dock_, robot_dock_}) {
            d->show();
            tabifyDockWidget(floor_plan_dock_, d);
        }
        // The report and trace behind the map: driving, a selection shows in the camera and
        // on the map and plan, and the trace is a tab away.
        for (auto* d : {trace_dock_, report_dock_}) {
            d->show();
            tabifyDockWidget(map_dock_, d);
        }
        map_dock_->raise();
        floor_plan_dock_->raise();
    } else {
        place(report_dock_, Qt::LeftDockWidgetArea);
        trace_dock_->show();
        splitDockWidget(report_dock_, trace_dock_, Qt::Horizontal);
        camera_dock_->show();
        splitDockWidget(trace_dock_, camera_dock_, Qt::Horizontal);
        floor_plan_dock_->show();
        splitDockWidget(camera_dock_, floor_plan_dock_, Qt::Vertical);
        // Two tabs under the camera, so their titles fit a 1366 px screen in full; mission
        // and robot behind the trace.
        map_dock_->show();
        tabifyDockWidget(floor_plan_dock_, map_dock_);
        for (auto* d : {mission_dock_, robot_dock_}) {
            d->show();
            tabifyDockWidget(trace_dock_, d);
        }
        trace_dock_->raise();
        floor_plan_dock_->raise();
    }
    place(timeline_dock_, Qt::BottomDockWidgetArea);
}

void MainWindow::sizeDocks(Layout layout) {
    const int w = std::max(width(), 800), h = std::max(height(), 600);
    resizeDocks({timeline_dock_}, {std::clamp(h / 8, 90, 130)}, Qt::Vertical);
    if (layout == Layout::Drive) {
        resizeDocks({map_dock_, camera_dock_}, {w * 58 / 100, w * 42 / 100}, Qt::Horizontal);
        resizeDocks({camera_dock_, floor_plan_dock_}, {h * 60 / 100, h * 40 / 100}, Qt::Vertical);
    } else {
        // The report as wide as its tools need (none in the » menu), at least 40 %.
        const int report = std::clamp(review_ ? review_->toolsWidth() : 0, w * 40 / 100, w * 55 / 100);
        // The trace takes what its columns need (at least a fifth); the camera the rest, at
        // least 22 % (as much as 29 %).
        const int trace = std::max(trace_dock_->minimumSizeHint().width(), w * 20 / 100);
        const int camera = std::clamp(w - report - trace, w * 22 / 100, w * 29 / 100);
        resizeDocks({report_dock_, trace_dock_, camera_dock_}, {report, w - report - camera, camera}, Qt::Horizontal);
        resizeDocks({camera_dock_, floor_plan_dock_}, {h * 48 / 100, h * 52 / 100}, Qt::Vertical);
        if (review_) review_->showTableRows(8);
    }
}

}  // namespace sitewalk::gui
