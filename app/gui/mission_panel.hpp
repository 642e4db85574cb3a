#pragma once
// The mission: the route's waypoints as a table (edited on the map or here), run / pause /
// stop, and the mission's progress. GUI thread only.
#include <QWidget>

#include "app/gui/waypoint_list.hpp"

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
    void setRunning(bool running);
    QTableWidget* table() const { return table_; }

signals:
    void runRequested();
    void pauseRequested();
    void stopRequested();
    void waypointSelected(int index);
    void waypointEdited(int index, double x, double y, double yaw_deg);
    void deleteRequested(int index);

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslate();

    QTableWidget* table_;
    QPushButton *run_, *pause_, *stop_, *delete_;
    QProgressBar* progress_;
    QLabel* status_;
    bool filling_ = false;
};

}  // namespace sitewalk::gui
