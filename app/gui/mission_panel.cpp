#include "app/gui/mission_panel.hpp"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>

namespace sitewalk::gui {

MissionPanel::MissionPanel(QWidget* parent) : QWidget(parent) {
    table_ = new QTableWidget(0, 3, this);
    table_->setObjectName("waypointTable");
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    run_ = new QPushButton(this);
    pause_ = new QPushButton(this);
    resume_ = new QPushButton(this);
    stop_ = new QPushButton(this);
    delete_ = new QPushButton(this);
    retry_ = new QPushButton(this);
    retry_->setObjectName("retryAnalysis");
    retry_->hide();
    repeat_ = new QCheckBox(this);
    repeat_->setObjectName("repeatRoute");
    run_->setObjectName("runRoute");
    pause_->setObjectName("pauseRoute");
    resume_->setObjectName("resumeRoute");
    stop_->setObjectName("stopRoute");
    record_ = new QPushButton(this);
    record_->setObjectName("recordRoute");
    record_->setCheckable(true);
    spacing_ = new QDoubleSpinBox(this);
    spacing_->setObjectName("recordSpacing");
    spacing_->setRange(0.3, 10.0);
    spacing_->setSingleStep(0.5);
    spacing_->setDecimals(1);
    spacing_->setValue(1.0);
    spacing_label_ = new QLabel(this);
    spacing_label_->setBuddy(spacing_);
    // Ctrl+R is the window's Mission ▸ Record route action (MissionControl binds it).
    progress_ = new QProgressBar(this);
    progress_->setRange(0, 1);
    progress_->setValue(0);
    status_ = new QLabel(this);
    status_->setObjectName("missionStatus");
    status_->setWordWrap(true);
    status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto* buttons = new QHBoxLayout;
    for (auto* b : {run_, pause_, resume_, stop_, delete_}) buttons->addWidget(b);
    auto* recording = new QHBoxLayout;
    recording->addWidget(record_);
    recording->addWidget(spacing_label_);
    recording->addWidget(spacing_);
    recording->addStretch(1);
    auto* options = new QHBoxLayout;
    options->addWidget(repeat_);
    options->addStretch(1);
    options->addWidget(retry_);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(table_, 1);
    layout->addLayout(buttons);
    layout->addLayout(recording);
    layout->addLayout(options);
    layout->addWidget(progress_);
    layout->addWidget(status_);
    connect(run_, &QPushButton::clicked, this, &MissionPanel::runRequested);
    connect(pause_, &QPushButton::clicked, this, &MissionPanel::pauseRequested);
    connect(resume_, &QPushButton::clicked, this, &MissionPanel::resumeRequested);
    connect(stop_, &QPushButton::clicked, this, &MissionPanel::stopRequested);
    connect(retry_, &QPushButton::clicked, this, &MissionPanel::retryRequested);
    connect(record_, &QPushButton::toggled, this, [this](bool on) {
        if (filling_) return;
        setRecording(on);
        emit recordToggled(on);
    });
    connect(delete_, &QPushButton::clicked, this, [this] {
        if (table_->currentRow() >= 0) emit deleteRequested(table_->currentRow());
    });
    connect(table_, &QTableWidget::currentCellChanged, this, [this](int row, int, int, int) {
        if (!filling_ && row >= 0) emit waypointSelected(row);
    });
    connect(table_, &QTableWidget::cellChanged, this, [this](int row, int) {
        if (filling_) return;
        auto num = [this, row](int col) {
            auto* item = table_->item(row, col);
            return item ? item->text().toDouble() : 0.0;
        };
        emit waypointEdited(row, num(0), num(1), num(2));
    });
    setRunState(RunState::Idle);
    retranslate();
}

void MissionPanel::retranslate() {
    table_->setHorizontalHeaderLabels({tr("x (m)"), tr("y (m)"), tr("heading (°)")});
    run_->setText(tr("&Run route"));
    pause_->setText(tr("&Pause"));
    resume_->setText(tr("Res&ume"));
    stop_->setText(tr("S&top route"));
    delete_->setText(tr("&Delete"));
    repeat_->setText(tr("Re&peat the route until stopped"));
    repeat_->setToolTip(tr("Walk the route again and again (a patrol) until you stop it"));
    record_->setText(recording_ ? tr("Stop recording") : tr("Record route"));
    record_->setToolTip(tr("Drive the robot with keyboard teleop (Ctrl+T) and a waypoint is added every few metres "
                           "and at each turn; press again to stop. Shortcut: Ctrl+R"));
    spacing_label_->setText(tr("a waypoint every"));
    spacing_->setSuffix(tr(" m", "metres"));
    spacing_->setToolTip(tr("Distance the robot walks between two recorded waypoints"));
    retry_->setText(tr("Retry analysis (%n frame(s))", nullptr, waiting_));
    retry_->setToolTip(tr("Send the frames that wait or failed to the AI stages again"));
    if (status_->text().isEmpty())
        status_->setText(tr("Add waypoints on the map (Waypoints tool) or record them while driving (Record route), "
                            "then run the route."));
}

void MissionPanel::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        status_->clear();
        retranslate();
    }
    QWidget::changeEvent(event);
}

void MissionPanel::showWaypoints(const WaypointList& list) {
    filling_ = true;
    table_->setRowCount(list.size());
    for (int i = 0; i < list.size(); ++i) {
        const auto& p = list.poses()[static_cast<std::size_t>(i)];
        const double values[3] = {p.x, p.y, p.yaw * 180.0 / M_PI};
        for (int c = 0; c < 3; ++c)
            table_->setItem(i, c, new QTableWidgetItem(QString::number(values[c], 'f', c == 2 ? 0 : 2)));
    }
    filling_ = false;
    setRunState(state_);
}

void MissionPanel::setProgress(int reached, int total, const QString& status) {
    progress_->setRange(0, std::max(1, total));
    progress_->setValue(reached);
    status_->setText(status);
}

void MissionPanel::setRunState(RunState state) {
    state_ = state;
    run_->setEnabled(state == RunState::Idle && table_->rowCount() > 0 && !recording_);
    pause_->setEnabled(state == RunState::Running);
    resume_->setEnabled(state == RunState::Paused);
    stop_->setEnabled(state != RunState::Idle);
    delete_->setEnabled(state == RunState::Idle && !recording_);
    record_->setEnabled(state == RunState::Idle || recording_);
    spacing_->setEnabled(!recording_);
}

void MissionPanel::setRecording(bool on) {
    recording_ = on;
    if (record_->isChecked() != on) {
        filling_ = true;  // no recordToggled for a state the control already knows
        record_->setChecked(on);
        filling_ = false;
    }
    setRunState(state_);
    retranslate();
}

double MissionPanel::recordSpacing() const { return spacing_->value(); }
void MissionPanel::setRecordSpacing(double metres) { spacing_->setValue(metres); }

bool MissionPanel::repeat() const { return repeat_->isChecked(); }
void MissionPanel::setRepeat(bool on) { repeat_->setChecked(on); }
QString MissionPanel::statusText() const { return status_->text(); }

void MissionPanel::setAnalysisWaiting(int waiting) {
    waiting_ = waiting;
    retry_->setVisible(waiting > 0);
    retranslate();
}

}  // namespace sitewalk::gui
