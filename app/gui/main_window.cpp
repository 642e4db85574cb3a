#include "app/gui/main_window.hpp"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QKeyEvent>
#include <QLineEdit>
#include <QMenuBar>
#include <QScrollArea>
#include <QSettings>
#include <QAbstractSpinBox>
#include <QStatusBar>
#include <QTextEdit>
#include <QToolBar>
#include <QToolButton>

#include "app/common/user_paths.hpp"
#include "app/gui/background.hpp"
#include "app/gui/camera_panel.hpp"
#include "app/gui/findings_panel.hpp"
#include "app/gui/job_progress.hpp"
#include "app/common/program_language.hpp"
#include "app/gui/floor_plan_view.hpp"
#include "app/gui/language.hpp"
#include "app/gui/latency_probe.hpp"
#include "app/gui/map_view.hpp"
#include "app/gui/mission_control.hpp"
#include "app/gui/mission_panel.hpp"
#include "app/gui/ollama_probe.hpp"
#include "app/gui/robot_panel.hpp"
#include "app/gui/status_indicators.hpp"
#include "app/gui/theme.hpp"
#include "app/gui/toolbar_labels.hpp"
#include "app/gui/trace_panel.hpp"
#include "app/gui/verdict_timeline.hpp"
#include "app/gui/review/export_menu.hpp"
#include "app/gui/review/foxglove_record_action.hpp"
#include "app/gui/review/review_panel.hpp"

namespace sitewalk::gui {
namespace {
// 2: the Drive / Review arrangements (a saved layout of version 1 is replaced by Drive).
constexpr int kLayoutVersion = 2;
}

MainWindow::MainWindow(QWidget* parent) : MainWindow(MainWindowServices{}, parent) {}

MainWindow::MainWindow(MainWindowServices services, QWidget* parent)
    : QMainWindow(parent), services_(std::move(services)) {
    setObjectName("sitewalkMainWindow");
    QSettings store;
    settings_ = AppSettings::load(store);
    languages_ = new LanguageManager(this);
    reader_ = std::make_unique<InspectionReader>(this);
    setDockNestingEnabled(true);
    setDockOptions(AnimatedDocks | AllowNestedDocks | AllowTabbedDocks);

    buildPanels();
    buildActions();
    buildMenus();
    wirePanels();
    auto* review = new ReviewPanel(this);
    review->setObjectName("reviewPanel");
    review_ = review;
    setReportWidget(review);
    connect(review, &ReviewPanel::findingSelected, this, &MainWindow::selectFinding);
    connect(review, &ReviewPanel::findingsChanged, this, [this] {
        reader_->refresh([this](InspectionSnapshot s) {
            if (!s.error.isEmpty()) return;
            snapshot_.verdicts = s.verdicts;
            snapshot_.findings = s.findings;
            timeline_->setFrames(snapshot_.verdicts);
            findings_->setFindings(snapshot_.findings);
        });
    });
    // The open inspection's webhook events go out on their own thread; an edit may have written one.
    webhooks_ = new runtime::WebhookDelivery(app::webhookSecretsDir().toStdString(), {}, this);
    connect(webhooks_, &runtime::WebhookDelivery::statusChanged, indicators_, &StatusIndicators::setWebhook);
    connect(review, &ReviewPanel::findingsChanged, webhooks_, &runtime::WebhookDelivery::wake);
    connect(review, &ReviewPanel::frameVerdictChanged, this, [this](core::Id) {
        reader_->refresh([this](InspectionSnapshot s) {
            if (s.error.isEmpty()) timeline_->setFrames(s.verdicts);
        });
    });
    // File → Export: a format per entry; Ctrl+E opens the same choice where the window is.
    auto* exports = new ExportMenu(review, export_jobs_, this);
    export_menu_ = exports;
    file_menu_->insertMenu(export_, exports);
    file_menu_->removeAction(export_);
    connect(exports, &ExportMenu::message, this, &MainWindow::say);
    connect(export_, &QAction::triggered, this, [this, exports] { exports->popup(mapToGlobal(rect().center())); });

    // The live inspection's workers (SLAM, navigation, analysis, the robot link) on their threads.
    live_ = new runtime::LiveRuntime(this);
    connect(live_->autonomy(), &runtime::AutonomyWorker::mapUpdated, this,
            [this](std::shared_ptr<const std::vector<Eigen::Vector3f>> pts) { map_->setMapPoints(std::move(pts)); });
    // The live floor plan: SLAM's costmap (made into an image off this thread) and the path planned.
    connect(live_->autonomy(), &runtime::AutonomyWorker::costmapUpdated, floor_plan_, &FloorPlanView::setLiveCostmap);
    connect(live_->mission(), &runtime::MissionWorker::pathChanged, floor_plan_, &FloorPlanView::setLivePlannedPath);
    connect(live_->autonomy(), &runtime::AutonomyWorker::localizationChanged, this,
            [this](const QString& s) { indicators_->setLocalization(s); });
    // File ▸ Record for Foxglove, under Export.
    auto* record = new FoxgloveRecordAction(live_, this);
    {
        const QList<QAction*> items = file_menu_->actions();
        const qsizetype at = items.indexOf(exports->menuAction()) + 1;
        if (at > 0 && at < items.size()) file_menu_->insertAction(items[at], record);
        else file_menu_->addAction(record);
    }
    connect(record, &FoxgloveRecordAction::message, this, &MainWindow::say);

    ollama_ = new OllamaProbe(this);
    connect(ollama_, &OllamaProbe::statusChanged, this, [this](OllamaProbe::Status s, const QStringList& models) {
        switch (s) {
            case OllamaProbe::Status::Ok:
                indicators_->setOllama(tr("%n model(s)", nullptr, static_cast<int>(models.size())), true);
                break;
            case OllamaProbe::Status::Unreachable:
                indicators_->setOllama(tr("not reachable"), false);
                break;
            default: indicators_->setOllama(tr("checking…"), false); break;
        }
    });
    ollama_->setPeriodic(15000);
    wireLive();  // run/pause/stop, click-to-goal, recording and live analysis
    connect(mission_control_, &MissionControl::reportReady, webhooks_, &runtime::WebhookDelivery::wake);

    latency_ = new LatencyProbe(10, this);
    latency_->start();

    teleop_timer_.setInterval(100);  // 10 Hz keeps the link's 0.25 s command time-out fed
    connect(&teleop_timer_, &QTimer::timeout, this, &MainWindow::sendTeleop);
    qApp->installEventFilter(this);

    resize(1440, 900);
    layout_ = store.value("window/layout").toString() == "review" ? Layout::Review : Layout::Drive;
    drive_layout_->setChecked(layout_ == Layout::Drive);
    review_layout_->setChecked(layout_ == Layout::Review);
    restoreGeometry(store.value("window/geometry").toByteArray());
    restored_layout_ = restoreState(store.value("window/state").toByteArray(), kLayoutVersion);
    applySettings(settings_);
    retranslate();
}

MainWindow::~MainWindow() {
    qApp->removeEventFilter(this);
    stopRobot();
}

QDockWidget* MainWindow::addPanel(QWidget* panel, const char* object_name, Qt::DockWidgetArea area) {
    auto* dock = new QDockWidget(this);
    dock->setObjectName(object_name);
    dock->setWidget(panel);
    dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
                      QDockWidget::DockWidgetClosable);
    addDockWidget(area, dock);
    return dock;
}

void MainWindow::buildPanels() {
    map_ = new MapView(this);
    camera_ = new CameraPanel(this);
    timeline_ = new VerdictTimeline(this);
    findings_ = new FindingsPanel(this);
    trace_ = new TracePanel(this);
    mission_ = new MissionPanel(this);
    robot_panel_ = new RobotPanel(this);
    // A small central area keeps docks resizable; the map is the natural centre.
    map_dock_ = addPanel(map_, "mapDock", Qt::LeftDockWidgetArea);
    floor_plan_ = new FloorPlanView(this);
    floor_plan_dock_ = addPanel(floor_plan_, "floorPlanDock", Qt::LeftDockWidgetArea);
    camera_dock_ = addPanel(camera_, "cameraDock", Qt::RightDockWidgetArea);
    trace_dock_ = addPanel(trace_, "traceDock", Qt::RightDockWidgetArea);
    report_dock_ = addPanel(findings_, "reportDock", Qt::RightDockWidgetArea);
    timeline_dock_ = addPanel(timeline_, "timelineDock", Qt::BottomDockWidgetArea);
    // The mission and robot panels scroll rather than hold their docks' tab group open at
    // their full size: on a 1366×768 screen that group shares a column with the camera.
    auto scrolled = [this](QWidget* panel) {
        auto* area = new QScrollArea(this);
        area->setWidget(panel);
        area->setWidgetResizable(true);
        area->setFrameShape(QFrame::NoFrame);
        return area;
    };
    mission_dock_ = addPanel(scrolled(mission_), "missionDock", Qt::LeftDockWidgetArea);
    robot_dock_ = addPanel(scrolled(robot_panel_), "robotDock", Qt::LeftDockWidgetArea);
    // Left: the map over mission/robot (tabbed); right: camera over trace/report (tabbed);
    // bottom: the timeline, kept short.
    splitDockWidget(map_dock_, camera_dock_, Qt::Horizontal);
    splitDockWidget(map_dock_, mission_dock_, Qt::Vertical);
    tabifyDockWidget(mission_dock_, robot_dock_);
    mission_dock_->raise();
    tabifyDockWidget(map_dock_, floor_plan_dock_);
    map_dock_->raise();
    splitDockWidget(camera_dock_, trace_dock_, Qt::Vertical);
    tabifyDockWidget(trace_dock_, report_dock_);
    trace_dock_->raise();
    resizeDocks({map_dock_, camera_dock_}, {820, 560}, Qt::Horizontal);
    resizeDocks({map_dock_, mission_dock_}, {560, 200}, Qt::Vertical);
    resizeDocks({camera_dock_, trace_dock_}, {330, 430}, Qt::Vertical);
    indicators_ = new StatusIndicators(statusBar());
    jobs_ = new JobProgress(statusBar());
    export_jobs_ = new JobProgress(statusBar());
    statusBar()->addPermanentWidget(jobs_);
    statusBar()->addPermanentWidget(export_jobs_);
    connect(map_, &MapView::message, this, &MainWindow::say);
}

void MainWindow::buildActions() {
    auto make = [this](const QKeySequence& key = {}) {
        auto* a = new QAction(this);
        if (!key.isEmpty()) a->setShortcut(key);
        addAction(a);
        return a;
    };
    estop_ = make();  // Space is handled in eventFilter so no widget can swallow it
    estop_->setObjectName("emergencyStopAction");
    start_ = make(QKeySequence::New);
    open_ = make(QKeySequence::Open);
    import_ = make(QKeySequence(Qt::CTRL | Qt::Key_I));
    camera_action_ = make(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_C));
    export_ = make(QKeySequence(Qt::CTRL | Qt::Key_E));
    quit_ = make(QKeySequence::Quit);
    settings_action_ = make(QKeySequence(Qt::CTRL | Qt::Key_Comma));
    webhook_action_ = make();
    webhook_action_->setObjectName("webhookAction");
    daylight_ = make(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_D));
    daylight_->setCheckable(true);
    large_ = make(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_L));
    large_->setCheckable(true);
    reset_layout_ = make();
    full_screen_ = make(QKeySequence::FullScreen);
    full_screen_->setCheckable(true);
    connect_ = make(QKeySequence(Qt::CTRL | Qt::Key_K));
    disconnect_ = make(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_K));
    connect_->setObjectName("connectAction");
    disconnect_->setObjectName("disconnectAction");
    stand_ = make(QKeySequence(Qt::CTRL | Qt::Key_Up));
    lie_ = make(QKeySequence(Qt::CTRL | Qt::Key_Down));
    teleop_ = make(QKeySequence(Qt::CTRL | Qt::Key_T));
    teleop_->setCheckable(true);
    run_ = make(QKeySequence(Qt::Key_F5));
    pause_ = make(QKeySequence(Qt::Key_F6));
    stop_route_ = make(QKeySequence(Qt::SHIFT | Qt::Key_F5));
    // Anywhere in the window: the inspector's hands are on the keyboard, driving.
    record_route_ = make(QKeySequence(Qt::CTRL | Qt::Key_R));
    record_route_->setObjectName("recordRouteAction");
    record_route_->setCheckable(true);
    drive_layout_ = make(QKeySequence(Qt::CTRL | Qt::Key_1));
    drive_layout_->setObjectName("driveLayoutAction");
    review_layout_ = make(QKeySequence(Qt::CTRL | Qt::Key_2));
    review_layout_->setObjectName("reviewLayoutAction");
    for (auto* a : {drive_layout_, review_layout_}) a->setCheckable(true);
    back_to_live_ = make(QKeySequence(Qt::Key_Escape));
    back_to_live_->setObjectName("backToLiveAction");
    shortcuts_ = make(QKeySequence::HelpContents);
    diagnostics_ = make();
    about_ = make();

    safety_bar_ = addToolBar(QString());
    safety_bar_->setObjectName("safetyBar");
    safety_bar_->setMovable(false);
    safety_bar_->setFloatable(false);
    safety_bar_->toggleViewAction()->setEnabled(false);  // the stop can never be hidden
    safety_bar_->toggleViewAction()->setVisible(false);
    safety_bar_->addAction(estop_);
    if (auto* b = qobject_cast<QToolButton*>(safety_bar_->widgetForAction(estop_))) {
        b->setObjectName("emergencyStop");
        b->setMinimumSize(190, 56);  // the largest target on the screen, for a gloved hand
    }
    safety_bar_->addSeparator();
    for (auto* a : {start_, open_}) safety_bar_->addAction(a);
    safety_bar_->addSeparator();
    for (auto* a : {run_, pause_, stop_route_}) safety_bar_->addAction(a);
    safety_bar_->addSeparator();
    for (auto* a : {stand_, lie_, teleop_}) safety_bar_->addAction(a);
    safety_bar_->addSeparator();
    safety_bar_->addAction(daylight_);
    safety_bar_->addSeparator();
    safety_bar_->addActions({drive_layout_, review_layout_});
    using L = ToolbarLabels::Label;
    new ToolbarLabels(safety_bar_, {{start_, L::New}, {open_, L::Open}, {run_, L::Run}, {pause_, L::Pause},
                                    {stop_route_, L::StopRoute}, {stand_, L::Stand}, {lie_, L::Lie},
                                    {teleop_, L::Teleop}, {daylight_, L::Daylight}, {drive_layout_, L::Drive},
                                    {review_layout_, L::Review}});
    // The run controls are touch targets as tall as the stop (ToolbarLabels keeps the minimum).
    for (auto* a : {run_, pause_, stop_route_})
        if (QWidget* b = safety_bar_->widgetForAction(a)) b->setMinimumHeight(56);
    connect(drive_layout_, &QAction::triggered, this, [this] { setLayoutPreset(Layout::Drive); });
    connect(review_layout_, &QAction::triggered, this, [this] { setLayoutPreset(Layout::Review); });
}

void MainWindow::buildMenus() {
    file_menu_ = menuBar()->addMenu(QString());
    file_menu_->addActions({start_, open_, import_, camera_action_});
    file_menu_->addSeparator();
    file_menu_->addAction(export_);
    file_menu_->addSeparator();
    file_menu_->addAction(quit_);
    edit_menu_ = menuBar()->addMenu(QString());
    edit_menu_->addAction(settings_action_);
    edit_menu_->addAction(webhook_action_);
    view_menu_ = menuBar()->addMenu(QString());
    for (auto* d : {map_dock_, floor_plan_dock_, camera_dock_, timeline_dock_, report_dock_, trace_dock_, mission_dock_,
                    robot_dock_})
        view_menu_->addAction(d->toggleViewAction());
    view_menu_->addSeparator();
    view_menu_->addActions({drive_layout_, review_layout_, back_to_live_});
    view_menu_->addSeparator();
    view_menu_->addActions({daylight_, large_, full_screen_, reset_layout_});
    view_menu_->addSeparator();
    view_menu_->addActions({map_->findRobotAction(), map_->voxelsAction()});
    robot_menu_ = menuBar()->addMenu(QString());
    robot_menu_->setObjectName("robotMenu");
    robot_menu_->addAction(estop_);
    robot_menu_->addSeparator();
    robot_menu_->addActions({connect_, disconnect_, stand_, lie_, teleop_});
    mission_menu_ = menuBar()->addMenu(QString());
    mission_menu_->setObjectName("missionMenu");
    mission_menu_->addActions({run_, pause_, stop_route_});
    mission_menu_->addSeparator();
    mission_menu_->addAction(record_route_);
    help_menu_ = menuBar()->addMenu(QString());
    help_menu_->addActions({shortcuts_, diagnostics_, about_});
}

void MainWindow::retranslate() {
    setWindowTitle(snapshot_.info.site.empty()
                       ? tr("SiteWalk")
                       : tr("SiteWalk – %1").arg(QString::fromStdString(snapshot_.info.site)));
    map_dock_->setWindowTitle(tr("3D map"));
    floor_plan_dock_->setWindowTitle(tr("Floor plan"));
    camera_dock_->setWindowTitle(tr("Camera"));
    timeline_dock_->setWindowTitle(tr("Verdict timeline"));
    report_dock_->setWindowTitle(tr("Report"));
    trace_dock_->setWindowTitle(tr("Trace"));
    mission_dock_->setWindowTitle(tr("Mission"));
    robot_dock_->setWindowTitle(tr("Robot"));
    safety_bar_->setWindowTitle(tr("Safety"));
    file_menu_->setTitle(tr("&File"));
    edit_menu_->setTitle(tr("&Edit"));
    view_menu_->setTitle(tr("&View"));
    robot_menu_->setTitle(tr("&Robot"));
    mission_menu_->setTitle(tr("&Mission"));
    help_menu_->setTitle(tr("&Help"));
    estop_->setText(tr("STOP (Space)"));
    estop_->setToolTip(tr("Emergency stop: the robot stops and its motors go soft. Key: Space"));
    start_->setText(tr("&New inspection…"));
    open_->setText(tr("&Open inspection…"));
    import_->setText(tr("&Import video…"));
    camera_action_->setText(tr("&Walk-through with the laptop camera…"));
    export_->setText(tr("&Export report…"));
    quit_->setText(tr("&Quit"));
    settings_action_->setText(tr("&Settings…"));
    webhook_action_->setText(tr("&Webhook…"));
    webhook_action_->setToolTip(tr("Send this inspection's events (report ready, a finding's status changed) to a "
                                   "site office's system"));
    daylight_->setText(tr("&Daylight theme"));
    large_->setText(tr("&Large controls"));
    reset_layout_->setText(tr("&Reset layout"));
    full_screen_->setText(tr("&Full screen"));
    connect_->setText(tr("&Connect"));
    disconnect_->setText(tr("&Disconnect"));
    stand_->setText(tr("Stand &up"));
    lie_->setText(tr("&Lie down"));
    teleop_->setText(tr("&Keyboard teleop"));
    teleop_->setToolTip(tr("Drive with W/A/S/D and Q/E while holding Shift (dead-man key)"));
    run_->setText(tr("&Run route"));
    pause_->setText(tr("&Pause route"));
    stop_route_->setText(tr("&Stop route"));
    drive_layout_->setText(tr("&Drive layout"));
    drive_layout_->setToolTip(tr("Camera and map large, for driving the robot (Ctrl+1)"));
    review_layout_->setText(tr("Re&view layout"));
    review_layout_->setToolTip(tr("Report and trace large, for reviewing the findings (Ctrl+2)"));
    back_to_live_->setText(tr("&Back to live camera"));
    back_to_live_->setToolTip(tr("Leave review and show the live camera (Esc)"));
    shortcuts_->setText(tr("&Keyboard shortcuts"));
    diagnostics_->setText(tr("&Diagnostics"));
    about_->setText(tr("&About SiteWalk"));
    indicators_->retranslate();
    showLinkTitle();  // a simulated scene's title follows the language
}

void MainWindow::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QMainWindow::changeEvent(event);
}

void MainWindow::resetLayout() { setLayoutPreset(layout_); }

void MainWindow::closeEvent(QCloseEvent* event) {
    QSettings store;
    store.setValue("window/geometry", saveGeometry());
    store.setValue("window/state", saveState(kLayoutVersion));
    settings_.save(store);
    stopRobot();
    event->accept();
}

void MainWindow::showEvent(QShowEvent* event) {
    QMainWindow::showEvent(event);
    // Sizes only stick once the window has its real size.
    if (first_show_ && !restored_layout_) setLayoutPreset(layout_);
    if (first_show_ && services_.ask_on_start) QTimer::singleShot(0, this, &MainWindow::showStartDialog);
    first_show_ = false;
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
    const auto type = event->type();
    if (type == QEvent::KeyPress || type == QEvent::KeyRelease || type == QEvent::ShortcutOverride) {
        auto* key = static_cast<QKeyEvent*>(event);
        auto* focus = qobject_cast<QWidget*>(watched);
        const bool typing = qobject_cast<QLineEdit*>(focus) || qobject_cast<QTextEdit*>(focus) ||
                            qobject_cast<QAbstractSpinBox*>(focus);
        const bool ours = focus && focus->window() == this;
        // Space stops the robot from anywhere in the window, except while typing text.
        if (ours && !typing && key->key() == Qt::Key_Space && key->modifiers() == Qt::NoModifier) {
            if (type == QEvent::KeyPress && !key->isAutoRepeat()) emergencyStop();
            return true;
        }
        if (ours && !typing && teleop_->isChecked() && Teleop::isTeleopKey(key->key())) {
            if (type == QEvent::KeyPress) teleop_keys_.press(key->key());
            if (type == QEvent::KeyRelease && !key->isAutoRepeat()) teleop_keys_.release(key->key());
            if (type != QEvent::ShortcutOverride) sendTeleop();
            return true;
        }
    } else if (type == QEvent::ApplicationDeactivate && teleop_->isChecked()) {
        teleop_keys_.releaseAll();  // losing focus counts as letting go of the dead-man key
        sendTeleop();
    }
    return QMainWindow::eventFilter(watched, event);
}

void MainWindow::say(const QString& text) {
    statusBar()->showMessage(text, 8000);
    emit statusMessage(text);
}

void MainWindow::applySettings(const AppSettings& settings) {
    // No language chosen: the system's, or English when we have no translation for it.
    QString wanted = settings.language;
    if (wanted.isEmpty()) {
        wanted = app::systemLanguageCode();
        if (!LanguageManager::available().contains(wanted)) wanted = QStringLiteral("en");
    }
    const bool language_changed = wanted != languages_->language();
    settings_ = settings;
    if (auto* app = qobject_cast<QApplication*>(QCoreApplication::instance()))
        applyTheme(*app, themeFromName(settings_.theme), settings_.large_controls);
    {
        const QSignalBlocker b1(daylight_), b2(large_);
        daylight_->setChecked(settings_.theme == "daylight");
        large_->setChecked(settings_.large_controls);
    }
    map_->setDaylight(settings_.theme == "daylight");
    if (language_changed && !languages_->setLanguage(wanted))
        say(tr("No translation for language \"%1\"; keeping the current one.").arg(wanted));
    ollama_->setEndpoint(QUrl(settings_.ollama_endpoint));
    indicators_->setOllamaEndpoint(QUrl(settings_.ollama_endpoint));
    if (mission_control_) mission_control_->setSettings(settings_);
}

}  // namespace sitewalk::gui
