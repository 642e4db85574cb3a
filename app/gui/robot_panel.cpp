#include "app/gui/robot_panel.hpp"

#include <QCheckBox>
#include <QEvent>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QVBoxLayout>

namespace sitewalk::gui {

RobotPanel::RobotPanel(QWidget* parent) : QWidget(parent) {
    link_ = new QLabel(this);
    mode_ = new QLabel(this);
    battery_ = new QLabel(this);
    latency_ = new QLabel(this);
    link_title_ = new QLabel(this);
    mode_title_ = new QLabel(this);
    battery_title_ = new QLabel(this);
    latency_title_ = new QLabel(this);
    stand_ = new QPushButton(this);
    lie_ = new QPushButton(this);
    speed_ = new QSlider(Qt::Horizontal, this);
    speed_->setRange(5, 100);  // cm/s
    speed_->setValue(15);
    speed_label_ = new QLabel(this);
    teleop_ = new QCheckBox(this);
    teleop_hint_ = new QLabel(this);
    teleop_hint_->setWordWrap(true);

    auto* form = new QFormLayout;
    form->addRow(link_title_, link_);
    form->addRow(mode_title_, mode_);
    form->addRow(battery_title_, battery_);
    form->addRow(latency_title_, latency_);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(stand_);
    buttons->addWidget(lie_);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addLayout(buttons);
    layout->addWidget(speed_label_);
    layout->addWidget(speed_);
    layout->addWidget(teleop_);
    layout->addWidget(teleop_hint_);
    layout->addStretch(1);

    connect(stand_, &QPushButton::clicked, this, &RobotPanel::standUpRequested);
    connect(lie_, &QPushButton::clicked, this, &RobotPanel::lieDownRequested);
    connect(speed_, &QSlider::valueChanged, this, [this](int cm) {
        retranslate();
        emit speedLimitChanged(cm / 100.0);
    });
    connect(teleop_, &QCheckBox::toggled, this, [this](bool on) {
        retranslate();
        emit teleopToggled(on);
    });
    retranslate();
}

void RobotPanel::retranslate() {
    link_title_->setText(tr("Link"));
    mode_title_->setText(tr("Mode"));
    battery_title_->setText(tr("Battery"));
    latency_title_->setText(tr("Latency"));
    stand_->setText(tr("Stand &up"));
    lie_->setText(tr("&Lie down"));
    speed_label_->setText(tr("Speed limit: %1 m/s").arg(speedLimit(), 0, 'f', 2));
    speed_->setAccessibleName(tr("Speed limit"));
    teleop_->setText(tr("&Keyboard teleop"));
    teleop_hint_->setText(!teleop_->isChecked()
                              ? tr("Off. Turn on to drive with the keyboard.")
                              : moving_ ? tr("Moving: release Shift to stop.")
                                        : tr("Hold Shift (dead-man) with W/S forward/back, A/D sideways, Q/E turn."));
    link_->setText(link_name_.isEmpty() ? tr("not connected")
                                        : tr("%1 (%2)").arg(link_name_, healthName(state_.health)));
    mode_->setText(modeName(state_.mode));
    battery_->setText(state_.battery_percent < 0 ? tr("unknown")
                                                 : tr("%1 % (%2 V)").arg(state_.battery_percent, 0, 'f', 0).arg(state_.battery_voltage, 0, 'f', 1));
    latency_->setText(state_.latency_ms < 0 ? tr("unknown") : tr("%1 ms").arg(state_.latency_ms, 0, 'f', 0));
}

QString RobotPanel::modeName(robot::RobotMode mode) {
    using M = robot::RobotMode;
    switch (mode) {
        case M::Idle: return tr("idle", "robot mode");
        case M::BalanceStand: return tr("balance stand", "robot mode");
        case M::Locomotion: return tr("walking", "robot mode");
        case M::LieDown: return tr("lying down", "robot mode");
        case M::Damping: return tr("damped (emergency stop)", "robot mode");
        case M::RecoveryStand: return tr("recovery stand", "robot mode");
        case M::Unknown: break;
    }
    return tr("unknown");
}

QString RobotPanel::healthName(robot::LinkHealth health) {
    using H = robot::LinkHealth;
    switch (health) {
        case H::Disconnected: return tr("disconnected", "robot link");
        case H::Connecting: return tr("connecting", "robot link");
        case H::Ok: return tr("ok", "robot link");
        case H::Degraded: return tr("degraded", "robot link");
        case H::Lost: return tr("lost", "robot link");
    }
    return tr("unknown");
}

void RobotPanel::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QWidget::changeEvent(event);
}

void RobotPanel::setState(const robot::RobotState& state) {
    state_ = state;
    retranslate();
}

void RobotPanel::setLinkName(const QString& name) {
    link_name_ = name;
    retranslate();
}

double RobotPanel::speedLimit() const { return speed_->value() / 100.0; }
void RobotPanel::setSpeedLimit(double m_s) { speed_->setValue(static_cast<int>(m_s * 100 + 0.5)); }
bool RobotPanel::teleopEnabled() const { return teleop_->isChecked(); }

void RobotPanel::setTeleopChecked(bool on) {
    const QSignalBlocker block(teleop_);
    teleop_->setChecked(on);
    retranslate();
}

void RobotPanel::setTeleopActive(bool moving) {
    if (moving == moving_) return;
    moving_ = moving;
    retranslate();
}

}  // namespace sitewalk::gui
