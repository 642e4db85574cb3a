#include "app/gui/mission_control.hpp"

#include <QAction>
#include <QEvent>
#include <QTimer>
#include <QFutureWatcher>
#include <QMessageBox>
#include <QtConcurrent/QtConcurrentRun>
#include <filesystem>
#include <algorithm>

#include "app/common/user_paths.hpp"
#include "app/gui/background.hpp"
#include "app/gui/map_view.hpp"
#include "app/gui/mission_panel.hpp"
#include "app/gui/status_indicators.hpp"
#include "app/gui/verdict_timeline.hpp"
#include "runtime/scene_route.hpp"

namespace sitewalk::gui {

using core::nav::MissionEvent;
using core::nav::MissionState;

namespace {
bool active(MissionState s) { return s == MissionState::Running || s == MissionState::Paused; }
}  // namespace

MissionControl::MissionControl(MissionControlPanels panels, QObject* parent)
    : QObject(parent), panels_(std::move(panels)), mission_(panels_.live->mission()), ai_(panels_.live->analysis()) {
    connect(mission_, &runtime::MissionWorker::progress, this, &MissionControl::onProgress);
    connect(mission_, &runtime::MissionWorker::note, this, &MissionControl::onNote);
    connect(mission_, &runtime::MissionWorker::pathChanged, this,
            [this](const std::vector<Eigen::Vector3d>& path) { panels_.map->setPlannedPath(path); });

    connect(panels_.live->autonomy(), &runtime::AutonomyWorker::mapFromOdomChanged, this,
            [this](const core::Pose3& correction, bool tracking) {
                map_from_odom_ = correction;
                map_tracking_ = tracking;
            });
    connect(panels_.live, &runtime::LiveRuntime::problem, this, [this](const QString& text) { panels_.say(text); });

    connect(ai_, &AiWorker::frameStored, this, [this](const FrameVerdict& v) { panels_.timeline->upsertFrame(v); });
    connect(ai_, &AiWorker::frameAnalysed, this, [this](const FrameVerdict& v) {
        panels_.timeline->upsertFrame(v);
        emit frameAnalysed(v);
    });
    connect(ai_, &AiWorker::queueChanged, this, [this](int done, int total) { panels_.indicators->setQueue(done, total); });
    connect(ai_, &AiWorker::problem, this, [this](const QString& text) { panels_.say(text); });
    connect(ai_, &AiWorker::serversChanged, this,
            [this](const QString& text, bool all_up) { panels_.indicators->setServers(text, all_up); });
    connect(ai_, &AiWorker::retrievalPreparing, this, [this](const QString& model) {
        const QString details = tr("Preparing hybrid retrieval: the regulations are embedded with %1, once (later "
                                   "analyses reuse them); the frames wait meanwhile.").arg(model);
        embedding_details_ = details;
        panels_.indicators->setQueueNote(tr("Embedding regulations…"), details);
        panels_.say(details);
    });
    connect(ai_, &AiWorker::retrievalProgress, this, [this](int done, int total) {
        // %v and %m are the bar's own: clauses embedded so far, and in all.
        panels_.indicators->setQueueNote(tr("Embedding regulations %v/%m"), embedding_details_, done, total);
    });
    connect(ai_, &AiWorker::retrievalPrepared, this, [this](bool hybrid, double seconds) {
        panels_.indicators->setQueueNote({});
        if (hybrid) panels_.say(tr("Hybrid retrieval is ready: the regulations were embedded in %1 s.").arg(seconds, 0, 'f', 1));
    });
    connect(ai_, &AiWorker::stalledChanged, this, [this](bool stalled, int waiting) {
        waiting_ = stalled ? waiting : 0;
        panels_.mission->setAnalysisWaiting(waiting_);
        updateActions();
    });
    connect(ai_, &AiWorker::inspectionCreated, this, [this](const QString& dir) {
        emit inspectionStarted(dir);
    });
    connect(ai_, &AiWorker::reportReady, this, [this](const QString& dir, qint64) {
        panels_.say(tr("The report is written: its findings are in the Report panel."));
        emit reportReady(dir);
    });

    connect(panels_.mission, &MissionPanel::runRequested, this, &MissionControl::runRoute);
    connect(panels_.mission, &MissionPanel::pauseRequested, this, &MissionControl::pauseOrResume);
    connect(panels_.mission, &MissionPanel::resumeRequested, this, &MissionControl::pauseOrResume);
    connect(panels_.mission, &MissionPanel::stopRequested, this, &MissionControl::stopRoute);
    connect(panels_.mission, &MissionPanel::retryRequested, this, &MissionControl::retryAnalysis);
    connect(panels_.mission, &MissionPanel::recordToggled, this, &MissionControl::setRecording);
    connect(panels_.map, &MapView::goalRequested, this, &MissionControl::goTo);
    connect(panels_.map, &MapView::waypointsChanged, this, &MissionControl::updateActions);

    panels_.mission->installEventFilter(this);
}

MissionControl::~MissionControl() {
    for (auto& c : robot_connections_) disconnect(c);
}

void MissionControl::bindActions(QAction* run, QAction* pause, QAction* stop, QAction* retry, QAction* record) {
    run_ = run;
    pause_ = pause;
    stop_ = stop;
    retry_ = retry;
    record_ = record;
    // Pressed while a route runs, it says why it cannot record (setRecording).
    if (record_) connect(record_, &QAction::triggered, this, [this] { setRecording(!recording_); });
    connect(run_, &QAction::triggered, this, &MissionControl::runRoute);
    connect(pause_, &QAction::triggered, this, &MissionControl::pauseOrResume);
    connect(stop_, &QAction::triggered, this, &MissionControl::stopRoute);
    if (retry_) connect(retry_, &QAction::triggered, this, &MissionControl::retryAnalysis);
    updateActions();
}

void MissionControl::setSettings(const AppSettings& settings) { settings_ = settings; }

void MissionControl::setSpeedLimit(double linear_m_s) {
    QMetaObject::invokeMethod(mission_, [w = mission_, linear_m_s] { w->setSpeedLimit(linear_m_s, 1.0); },
                              Qt::QueuedConnection);
}

bool MissionControl::missionActive() const { return active(progress_.state); }

AiWorkerOptions analysisWorkerOptions(const AppSettings& settings, const StartChoice& choice,
                                      const QString& inspections_dir) {
    AiWorkerOptions o;
    o.session.ollama.endpoint = QUrl(settings.ollama_endpoint);
    // The CLI's rule: a first load never waits less than any later request.
    o.session.ollama.first_token_timeout_ms = settings.first_token_timeout_s * 1000;
    o.session.ollama.first_load_timeout_ms = std::max(settings.first_load_timeout_s, settings.first_token_timeout_s) * 1000;
    // A servers file gives each stage its pool of servers, as `sitewalk-cli --servers` does.
    o.session.servers_file = app::serversFile().toStdString();
    o.session.keys_dir = app::apiKeysDir().toStdString();
    auto& models = o.session.settings.models;
    models.caption = settings.model_b1.toStdString();
    models.rules = settings.model_b2.toStdString();
    models.assess = settings.model_b3.toStdString();
    models.report = settings.model_b4.toStdString();
    for (const auto& [category, threshold] : settings.severity_threshold)
        o.session.settings.severity.per_category[category] = threshold;
    // Settings > Retrieval: keywords (BM25) or hybrid (keywords + embeddings, issue #8).
    o.session.retrieval_mode = settings.retrieval_mode;
    o.session.embedding_model = settings.embedding_model.trimmed().isEmpty()
                                    ? std::string(ai::stages::kDefaultEmbeddingModel)
                                    : settings.embedding_model.trimmed().toStdString();
    o.session.embedding_cache = app::embeddingCacheFile().toStdString();
    o.frame_rate = settings.frame_rate > 0 ? settings.frame_rate : 1.0;
    o.inspections = (inspections_dir.isEmpty() ? app::defaultInspectionsDir() : inspections_dir).toStdString();
    if (choice.kind == StartChoice::Kind::Go2) {
        o.label = QStringLiteral("go2");
        o.setup.kind = runtime::SourceKind::Go2;
        o.setup.site = "Go2 on " + choice.go2_interface.toStdString();
        o.setup.source = choice.go2_interface.toStdString();
    } else {
        const std::string scene = choice.scene.isEmpty() ? "A" : choice.scene.toStdString();
        o.label = QStringLiteral("sim-%1").arg(QString::fromStdString(scene));
        o.setup.kind = runtime::SourceKind::Simulator;
        o.setup.site = "Scene " + scene + " (simulated)";
        o.setup.source = scene;
    }
    return o;
}

AiWorkerOptions MissionControl::aiOptions(const StartChoice& choice) const {
    return analysisWorkerOptions(settings_, choice, inspections_dir_);
}

RobotWorker* MissionControl::attachRobot(runtime::RobotLinkFactory factory, const StartChoice& choice) {
    detachRobot();
    RobotWorker* robot = panels_.live->attachRobot(std::move(factory), aiOptions(choice));
    robot_ = robot;
    robot_connections_ << connect(robot, &RobotWorker::stateChanged, this, &MissionControl::onRobotState);
    robot_mode_ = robot::RobotMode::Unknown;
    map_from_odom_ = core::Pose3::Identity();
    map_tracking_ = false;
    robot_map_pose_.reset();
    waiting_ = 0;
    panels_.mission->setAnalysisWaiting(0);
    panels_.timeline->setFrames({});
    panels_.indicators->setQueue(0, 0);

    // The simulator knows its scene's route: offer it as the waypoints (in the SLAM map frame).
    scene_route_.reset();
    if (choice.kind == StartChoice::Kind::Simulator) {
        const std::string scene = choice.scene.toStdString();
        auto* watcher = new QFutureWatcher<std::optional<core::nav::Mission>>(this);
        connect(watcher, &QFutureWatcherBase::finished, this, [this, watcher] {
            watcher->deleteLater();
            const auto route = watcher->result();
            if (!route || !robot_ || recording_ || !panels_.map->waypoints().empty()) return;
            scene_route_ = route;
            for (const auto& w : route->waypoints) panels_.map->waypoints().add(w.pose);
            panels_.map->refreshWaypoints();
            setStatus(tr("The scene's inspection route is loaded (%n waypoint(s)); press Run route (F5).", nullptr,
                         static_cast<int>(route->waypoints.size())));
        });
        watcher->setFuture(QtConcurrent::run(backgroundPool(), [scene]() -> std::optional<core::nav::Mission> {
            enterBackgroundJob();
            try {
                return runtime::sceneRouteInMap(scene);
            } catch (const std::exception&) {
                return std::nullopt;  // the link reports a broken scene itself
            }
        }));
    }
    updateActions();
    return robot;
}

void MissionControl::detachRobot() {
    if (!robot_ && robot_connections_.isEmpty()) return;
    if (recording_) stopRecording();  // what was recorded stays
    for (auto& c : robot_connections_) disconnect(c);
    robot_connections_.clear();
    panels_.live->detachRobot();
    robot_ = nullptr;
    progress_ = {};
    panels_.mission->setRunState(MissionPanel::RunState::Idle);
    panels_.map->setPlannedPath({});
    updateActions();
}

core::nav::Mission MissionControl::routeMission() const {
    const auto& poses = panels_.map->waypoints().poses();
    core::nav::Mission m;
    // The scene's own route keeps its headings and pauses while the operator has not edited it.
    bool same = scene_route_ && scene_route_->waypoints.size() == poses.size();
    for (std::size_t i = 0; same && i < poses.size(); ++i)
        same = scene_route_->waypoints[i].pose.distanceTo(poses[i]) < 1e-6;
    if (same) {
        m = *scene_route_;
    } else {
        m.name = "route";
        for (const auto& p : poses) m.waypoints.push_back({p, false, {}, {}});
    }
    m.loops = panels_.mission->repeat() ? 0 : 1;
    return m;
}

void MissionControl::runRoute() {
    if (!robot_) {
        setStatus(tr("Connect a robot first (Robot ▸ Connect), then run the route."), true);
        return;
    }
    if (panels_.map->waypoints().empty()) {
        setStatus(tr("The route has no waypoints: add some on the map with the Waypoints tool (W)."), true);
        return;
    }
    if (missionActive()) return;
    if (recording_) {
        setStatus(tr("A route is being recorded: stop the recording (Ctrl+R) before running it."), true);
        return;
    }
    if (robot_mode_ == robot::RobotMode::Damping || robot_mode_ == robot::RobotMode::LieDown) {
        setStatus(tr("The robot is not standing (emergency stop or lying down): stand it up (Ctrl+Up), then run the "
                     "route again."),
                  true);
        return;
    }
    panels_.live->startMission(routeMission());
}

void MissionControl::pauseOrResume() {
    if (progress_.state == MissionState::Running)
        QMetaObject::invokeMethod(mission_, &runtime::MissionWorker::pause, Qt::QueuedConnection);
    else if (progress_.state == MissionState::Paused)
        QMetaObject::invokeMethod(mission_, &runtime::MissionWorker::resume, Qt::QueuedConnection);
}

void MissionControl::stopRoute() { QMetaObject::invokeMethod(mission_, &runtime::MissionWorker::abort, Qt::QueuedConnection); }

void MissionControl::goTo(const core::Pose2& goal) {
    if (!robot_) return;  // the window says to connect a robot
    if (robot_mode_ == robot::RobotMode::Damping || robot_mode_ == robot::RobotMode::LieDown) {
        setStatus(tr("The robot is not standing: stand it up (Ctrl+Up) before sending it to a goal."), true);
        return;
    }
    panels_.live->goTo(goal);
}

void MissionControl::retryAnalysis() {
    QMetaObject::invokeMethod(ai_, &AiWorker::retry, Qt::QueuedConnection);
    setStatus(tr("Analysing the waiting frames again…"), true);
}

void MissionControl::ollamaAvailable() {
    if (waiting_ > 0) retryAnalysis();
}

void MissionControl::emergencyStop() { panels_.live->haltMission(); }

void MissionControl::onProgress(const MissionProgress& p) {
    const bool was_active = active(progress_.state);
    progress_ = p;
    const bool now_active = active(p.state);
    panels_.mission->setRunState(p.state == MissionState::Running  ? MissionPanel::RunState::Running
                                 : p.state == MissionState::Paused ? MissionPanel::RunState::Paused
                                                                   : MissionPanel::RunState::Idle);
    const int total = p.goal ? 1 : p.total;
    const int reached = p.state == MissionState::Succeeded ? total : std::min(p.reached, total);
    panels_.mission->setProgress(reached, total, panels_.mission->statusText());
    if (was_active && !now_active) {
        panels_.map->setGoal(std::nullopt);  // the runtime writes the report and saves the map
        emit missionFinished(p.state == MissionState::Succeeded, panels_.mission->statusText());
    }
    updateActions();
}

void MissionControl::onNote(const MissionNote& n) {
    using T = MissionEvent::Type;
    const int wp = n.waypoint + 1, total = progress_.goal ? 1 : progress_.total;
    switch (n.type) {
        case T::Started:
            setStatus(progress_.goal ? tr("Going to the goal.") : tr("Route started."));
            break;
        case T::PathPlanned:
        case T::Replanned:
            if (progress_.goal) setStatus(tr("On the way to the goal."));
            else setStatus(tr("On the way to waypoint %1 of %2.").arg(wp).arg(total));
            break;
        case T::WaypointReached:
            if (!progress_.goal) setStatus(tr("Reached waypoint %1 of %2.").arg(wp).arg(total));
            break;
        case T::CaptureFrame: break;  // the runtime takes the frame
        case T::RecoveryStarted:
            setStatus(tr("The way to waypoint %1 is blocked; trying to get free (%2).").arg(wp).arg(n.message), true);
            break;
        case T::LocalizationLost:
            setStatus(tr("Localization lost: the robot stopped and waits for SLAM to find its place."), true);
            break;
        case T::LocalizationRestored: setStatus(tr("Localization is back; the route goes on."), true); break;
        case T::Paused: setStatus(tr("Route paused. Resume (F6) goes on from here."), true); break;
        case T::Resumed: setStatus(tr("Route resumed.")); break;
        case T::LoopCompleted:
            if (!progress_.goal && progress_.loops != 1)
                setStatus(tr("Route completed %n time(s); walking it again.", nullptr, progress_.loops_done + 1));
            break;
        case T::Succeeded:
            setStatus(progress_.goal ? tr("Goal reached.") : tr("Route complete: every waypoint reached."), true);
            break;
        case T::Failed: setStatus(tr("The mission failed: %1").arg(n.message), true); break;
        case T::Aborted: setStatus(tr("Route stopped."), true); break;
        case T::ActionStarted:
        case T::ActionFinished:
        case T::ClearCostmaps: break;
    }
}

void MissionControl::onRobotState(const robot::RobotState& state) {
    robot_mode_ = state.mode;
    // Only poses SLAM has placed: before it tracks, the odometry's frame is not the map's.
    if (!map_tracking_) {
        robot_map_pose_.reset();
        if (recording_ && !told_waiting_)
            setStatus(tr("Recording waits for SLAM to place the robot on the map; keep it still a moment."), true);
        told_waiting_ = recording_;
        return;
    }
    told_waiting_ = false;
    robot_map_pose_ = core::toPose2(toMap(state.odom_pose));
    if (!recording_ || !recorder_.addPose(*robot_map_pose_)) return;
    panels_.map->waypoints().add(*robot_map_pose_);
    panels_.map->refreshWaypoints();
    setStatus(tr("Recording the route: %n waypoint(s) so far. Press Stop recording (Ctrl+R) when done.", nullptr,
                 panels_.map->waypoints().size()));
}

void MissionControl::setRecording(bool on) {
    if (on == recording_) {
        panels_.mission->setRecording(recording_);
        return;
    }
    on ? startRecording() : stopRecording();
    panels_.mission->setRecording(recording_);
    updateActions();
}

void MissionControl::startRecording() {
    if (!robot_) {
        setStatus(tr("Connect a robot first (Robot ▸ Connect), then record the route while you drive it."), true);
        return;
    }
    if (missionActive()) {
        setStatus(tr("A route is running: stop it (Shift+F5) before recording a new one."), true);
        return;
    }
    WaypointList& list = panels_.map->waypoints();
    if (!list.empty()) {
        const QString question =
            tr("Recording makes a new route. Replace the %n waypoint(s) of the current route? (Save it first with "
               "Save route… to keep it.)", nullptr, list.size());
        const bool yes = panels_.confirm ? panels_.confirm(question)
                                         : QMessageBox::question(panels_.mission, tr("Record a new route"), question) ==
                                               QMessageBox::Yes;
        if (!yes) return;
    }
    list.clear();
    scene_route_.reset();
    core::nav::RouteRecorderConfig cfg = recorder_config_;
    cfg.min_distance = panels_.mission->recordSpacing();
    recorder_ = core::nav::RouteRecorder(cfg);
    recorder_.start("recorded route");
    recording_ = true;
    if (robot_map_pose_ && recorder_.addPose(*robot_map_pose_)) list.add(*robot_map_pose_);  // where it stands now
    panels_.map->refreshWaypoints();
    setStatus(tr("Recording the route: drive the robot with keyboard teleop (Ctrl+T, then hold Shift with W/A/S/D, "
                 "Q/E). A waypoint is added every %1 m and at each turn. Press Stop recording (Ctrl+R) when done.")
                  .arg(cfg.min_distance, 0, 'f', 1),
              true);
}

void MissionControl::stopRecording() {
    const std::size_t shown = recorder_.mission().waypoints.size();
    const core::nav::Mission m = recorder_.finish();
    recording_ = false;
    // The list already holds what was recorded (and any edit made meanwhile): add the end.
    WaypointList& list = panels_.map->waypoints();
    for (std::size_t i = shown; i < m.waypoints.size(); ++i) list.add(m.waypoints[i].pose);
    panels_.map->refreshWaypoints();
    if (list.empty())
        setStatus(tr("Recording stopped: no waypoint was recorded (the robot's position was not known yet)."), true);
    else
        setStatus(tr("Route recorded: %n waypoint(s). Move them on the map or edit the table, save the route (Save "
                     "route…) or run it (F5).", nullptr, list.size()),
                  true);
}

void MissionControl::setStatus(const QString& text, bool tell) {
    panels_.mission->setProgress(std::min(progress_.reached, std::max(1, progress_.total)), progress_.total, text);
    if (tell) panels_.say(text);
}

void MissionControl::updateActions() {
    const bool has_route = !panels_.map->waypoints().empty();
    if (run_) run_->setEnabled(robot_ && has_route && !missionActive() && !recording_);
    if (pause_) {
        pause_->setEnabled(missionActive());
        pause_->setText(progress_.state == MissionState::Paused ? tr("&Resume route") : tr("&Pause route"));
    }
    if (stop_) stop_->setEnabled(missionActive());
    if (retry_) {
        retry_->setText(tr("Retry &analysis of waiting frames"));
        retry_->setEnabled(waiting_ > 0);
    }
    if (record_) {
        record_->setText(recording_ ? tr("Stop rec&ording") : tr("Rec&ord route"));
        record_->setToolTip(tr("Drive the robot by keyboard teleop (Ctrl+T) and a waypoint is recorded every few "
                               "metres; press again to stop. Key: Ctrl+R"));
        record_->setChecked(recording_);
    }
}

bool MissionControl::eventFilter(QObject* watched, QEvent* event) {
    // The window retranslates its actions on a language switch; ours follow right after.
    if (event->type() == QEvent::LanguageChange) QTimer::singleShot(0, this, &MissionControl::updateActions);
    return QObject::eventFilter(watched, event);
}

}  // namespace sitewalk::gui
