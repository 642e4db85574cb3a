// MainWindow: the live mission (SLAM, navigation, recording and analysis) through
// MissionControl, and the live inspection it records, read back for traces and findings.
#include <QAction>
#include <QElapsedTimer>
#include <QLoggingCategory>
#include <QMenu>

#include "app/gui/camera_panel.hpp"
#include "app/gui/findings_panel.hpp"
#include "app/gui/main_window.hpp"
#include "app/gui/map_view.hpp"
#include "app/gui/mission_control.hpp"
#include "app/gui/ollama_probe.hpp"
#include "app/gui/robot_panel.hpp"
#include "app/gui/verdict_timeline.hpp"
#include "app/gui/review/review_panel.hpp"

Q_LOGGING_CATEGORY(lcLive, "sitewalk.gui.live", QtInfoMsg)

namespace sitewalk::gui {

void MainWindow::wireLive() {
    MissionControlPanels panels;
    panels.map = map_;
    panels.mission = mission_;
    panels.timeline = timeline_;
    panels.indicators = indicators_;
    panels.live = live_;
    panels.say = [this](const QString& text) { say(text); };
    mission_control_ = new MissionControl(std::move(panels), this);
    retry_analysis_ = new QAction(this);
    retry_analysis_->setObjectName("retryAnalysisAction");
    mission_menu_->addSeparator();
    mission_menu_->addAction(retry_analysis_);
    mission_control_->bindActions(run_, pause_, stop_route_, retry_analysis_, record_route_);
    mission_control_->setSettings(settings_);
    mission_control_->setSpeedLimit(robot_panel_->speedLimit());
    connect(robot_panel_, &RobotPanel::speedLimitChanged, mission_control_, &MissionControl::setSpeedLimit);
    connect(mission_control_, &MissionControl::frameAnalysed, camera_, &CameraPanel::setLiveVerdict);
    connect(ollama_, &OllamaProbe::statusChanged, mission_control_, [this](OllamaProbe::Status s, const QStringList&) {
        if (s == OllamaProbe::Status::Ok) mission_control_->ollamaAvailable();
    });
    // The live inspection: read it back (on the reader's thread) once it exists, and again
    // when its report is written, so findings trace like those of a past inspection.
    connect(mission_control_, &MissionControl::inspectionStarted, this, [this](const QString& dir) {
        reader_->open(dir.toStdString(), [this](InspectionSnapshot s) { onLiveSnapshot(std::move(s), false); });
    });
    connect(mission_control_, &MissionControl::reportReady, this, [this](const QString&) {
        reader_->refresh([this](InspectionSnapshot s) { onLiveSnapshot(std::move(s), true); });
    });
}

void MainWindow::onLiveSnapshot(InspectionSnapshot s, bool with_report) {
    // GUI thread: say which part was slow when a read-back takes long (the GUI-stall budget is 50 ms).
    QElapsedTimer clock;
    clock.start();
    qint64 lists_ms = 0, review_ms = 0;
    if (!s.error.isEmpty()) {
        say(s.error);
        return;
    }
    // Live verdicts may be newer than what was read: keep a verdict over a pending one.
    std::unordered_map<core::Id, Verdict> shown;
    for (const auto& v : timeline_->frames()) shown[v.frame_id] = v.verdict;
    for (const auto& v : s.verdicts) {
        const auto it = shown.find(v.frame_id);
        if (it == shown.end() || v.verdict != Verdict::Pending || it->second == Verdict::Pending)
            timeline_->upsertFrame(v);
    }
    snapshot_ = std::move(s);
    followWebhook(snapshot_.dir);
    findings_->setFindings(snapshot_.findings,
                           snapshot_.report ? QString::fromStdString(snapshot_.report->rendered_text) : QString());
    map_->setFindingMarkers(findingMarkers(snapshot_.findings, snapshot_.frames));
    lists_ms = clock.elapsed();
    if (with_report && !review_->setInspection(QString::fromStdString(snapshot_.dir.string())))
        say(tr("The report can be read but not edited: %1").arg(review_->lastError()));
    review_ms = clock.elapsed() - lists_ms;
    retranslate();
    if (clock.elapsed() > 20)
        qCInfo(lcLive, "live read-back took %lld ms on the GUI thread: timeline/findings/markers %lld ms, "
                       "review panel %lld ms, the rest %lld ms (%zu frames, %zu findings)",
               static_cast<long long>(clock.elapsed()), static_cast<long long>(lists_ms),
               static_cast<long long>(review_ms), static_cast<long long>(clock.elapsed() - lists_ms - review_ms),
               snapshot_.frames.size(), snapshot_.findings.size());
}

}  // namespace sitewalk::gui
