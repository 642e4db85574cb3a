#pragma once
// Robot status and controls: link, mode, battery, latency; stand up / lie down; the speed
// limit; keyboard teleop on/off. The emergency stop itself lives in the main window's
// tool bar so it is always visible. GUI thread only.
#include <QWidget>

#include "robot/link/robot_link.hpp"

class QCheckBox;
class QLabel;
class QPushButton;
class QSlider;

namespace sitewalk::gui {

class RobotPanel : public QWidget {
    Q_OBJECT
public:
    explicit RobotPanel(QWidget* parent = nullptr);

    void setState(const robot::RobotState& state);
    void setLinkName(const QString& name);
    double speedLimit() const;          // m/s
    void setSpeedLimit(double m_s);
    bool teleopEnabled() const;
    void setTeleopChecked(bool on);
    void setTeleopActive(bool moving);  // shows whether the dead-man is held
    // The robot's mode and link health in the interface language (robot/ names them in English).
    static QString modeName(robot::RobotMode mode);
    static QString healthName(robot::LinkHealth health);

signals:
    void standUpRequested();
    void lieDownRequested();
    void speedLimitChanged(double m_s);
    void teleopToggled(bool on);

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslate();

    QLabel *link_, *mode_, *battery_, *latency_, *speed_label_, *teleop_hint_;
    QLabel *link_title_, *mode_title_, *battery_title_, *latency_title_;
    QPushButton *stand_, *lie_;
    QSlider* speed_;
    QCheckBox* teleop_;
    QString link_name_;
    robot::RobotState state_;
    bool moving_ = false;
};

}  // namespace sitewalk::gui
