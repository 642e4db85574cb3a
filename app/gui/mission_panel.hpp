#pragma once
// The mission: the route's waypoints as a table (edited on the map or here), run / pause /
// resume / stop, repeat the route until stopped, record a route while driving by teleop
// (a waypoint every few metres and at turns; Ctrl+R starts and stops it), the mission's
// progress in plain words, and a retry for frames whose analysis could not run.
// GUI thread only.
#include <QWidget>

#include "app/gui/waypoint_list.hpp"

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace sitewalk::gui {

class MissionPanel : public QWidget {
    Q_OBJECT
public:
    explicit MissionPanel(QWidget* parent = nullptr);

    void showWaypoints(const WaypointList& list);
    void setProgress(int reached, int total, const QString& status);
    // Idle: run enabled (with waypoints); Running: pause and stop; Paused: resume and stop.
    enum class RunState { Idle, Running, Paused };
    void setRunState(RunState state);
    void setRunning(bool running) { setRunState(running ? RunState::Running : RunState::Idle); }
    RunState runState() const { return state_; }
    bool repeat() const;
    void setRepeat(bool on);
    // Recording a route: the toggle shows it (without emitting recordToggled); while it
    // records, Run and Delete are off.
    void setRecording(bool on);
    bool recording() const { return recording_; }
    // Metres between recorded waypoints (the "every … m" box).
    double recordSpacing() const;
    void setRecordSpacing(double metres);
    // Shows the retry button (with how many frames wait) or hides it (waiting 0).
    void setAnalysisWaiting(int waiting);
    QString statusText() const;
    QTableWidget* table() const { return table_; }
    QPushButton* runButton() const { return run_; }
    QPushButton* pauseButton() const { return pause_; }
    QPushButton* resumeButton() const { return resume_; }
    QPushButton* stopButton() const { return stop_; }
    QPushButton* retryButton() const { return retry_; }
    QPushButton* recordButton() const { return record_; }

signals:
    void runRequested();
    void pauseRequested();
    void resumeRequested();
    void stopRequested();
    void retryRequested();
    void waypointSelected(int index);
    void waypointEdited(int index, double x, double y, double yaw_deg);
    void deleteRequested(int index);
    // The inspector pressed Record route (on) or pressed it again to stop (off).
    void recordToggled(bool on);

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslate();

    QTableWidget* table_;
    QPushButton *run_, *pause_, *resume_, *stop_, *delete_, *retry_, *record_;
    QCheckBox* repeat_;
    QDoubleSpinBox* spacing_;
    QLabel* spacing_label_;
    QProgressBar* progress_;
    QLabel* status_;
    RunState state_ = RunState::Idle;
    int waiting_ = 0;
    bool filling_ = false, recording_ = false;
};

}  // namespace sitewalk::gui
